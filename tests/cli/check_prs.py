#!/usr/bin/env python3
"""CLI tests of `verstak-cli prs run`: the real binary on the shipped example studies.

usage: check_prs.py CASE CLI SOURCE_DIR WORK_DIR
Cases: published (files, result.json, the numbers against their definitions),
       bad_input (exit 65 naming the file and the field), mpi (mpirun -n 2 and -n 3 = one process, byte for byte).
"""
import json
import math
import os
import shutil
import subprocess
import sys

PNG = b"\x89PNG\r\n\x1a\n"
PDF = b"%PDF-"


def run(cli, *args, expect=0, env=None):
    proc = subprocess.run([cli, *args], capture_output=True, text=True, timeout=900, env=env)
    if proc.returncode != expect:
        sys.exit(f"FAIL: {' '.join(args)} exited {proc.returncode}, expected {expect}\n"
                 f"stdout: {proc.stdout[-2000:]}\nstderr: {proc.stderr[-2000:]}")
    return proc


def check_file(path, magic):
    if not os.path.isfile(path):
        sys.exit(f"FAIL: {path} was not written")
    with open(path, "rb") as f:
        if f.read(len(magic)) != magic:
            sys.exit(f"FAIL: {path} is not a {magic!r} file")


def close(a, b, rel, what):
    if not math.isclose(a, b, rel_tol=rel):
        sys.exit(f"FAIL: {what}: {a} vs {b}")


def case_published(cli, src, work):
    study = os.path.join(src, "resources/studies/prs/standard_published.json")
    out = os.path.join(work, "published")
    proc = run(cli, "prs", "run", study, "--out", out, "--json", "--set", "monte_carlo.samples=40")
    result = json.loads(proc.stdout)
    for name in ("result.json", "summary.csv", "contact_points.csv", "thread_loads.csv", "monte_carlo.csv"):
        if not os.path.isfile(os.path.join(out, name)):
            sys.exit(f"FAIL: {name} was not written")
    for stem in ("force_displacement", "thread_loads", "axial_section", "convergence", "mc_stiffness"):
        check_file(os.path.join(out, stem + ".png"), PNG)
        check_file(os.path.join(out, stem + ".pdf"), PDF)
    check_file(os.path.join(out, "report.pdf"), PDF)
    if len(result["contact_points"]) != 4:
        sys.exit("FAIL: expected four contact points (screw and nut, left and right flanks)")
    screw = result["contact_points"][0]
    nut = result["contact_points"][2]
    if not abs(screw["offset_from_axes_plane_mm"]) > 0.3 or abs(nut["offset_from_axes_plane_mm"]) > 1e-3:
        sys.exit(f"FAIL: offsets {screw['offset_from_axes_plane_mm']} / {nut['offset_from_axes_plane_mm']}")
    at = result["at_load"]
    loads = at["thread_loads_N"]["screw_left"]
    if len(loads) != 5 or any(len(row) != 31 for row in loads):
        sys.exit("FAIL: expected 5 rollers × 31 turns of thread loads")
    close(sum(map(sum, loads)), 5467.0, 1e-9, "sum of the thread loads")
    # K = F / X_vK and X_vK = X_v − X_v0, as result.json says.
    close(result["stiffness_N_per_mm"], 5467.0 / result["lost_motion_mm"], 1e-12, "K = F / X_vK")
    close(result["lost_motion_mm"], at["screw_displacement_mm"] - result["x_v0_mm"], 1e-9, "X_vK")
    fd = result["force_displacement"]
    if fd["loading_positive"]["force_N"][-1] != 5467 or fd["unloading_positive"]["force_N"][0] != 5467:
        sys.exit("FAIL: force-displacement branches do not reach the load")
    mc = {d["quantity"]: d for d in result["monte_carlo"]["distributions"]}
    k = mc["stiffness_N_per_mm"]
    if not k["p05"] <= k["p50"] <= k["p95"] or result["monte_carlo"]["samples"] != 40:
        sys.exit(f"FAIL: Monte Carlo percentiles {k}")


def case_bad_input(cli, src, work):
    study = os.path.join(src, "resources/studies/prs/standard_published.json")
    proc = run(cli, "prs", "run", study, "--set", "rollers.count=12", "--out", os.path.join(work, "bad"), expect=65)
    if "standard_published.json: rollers.count:" not in proc.stderr or "at most 11 fit" not in proc.stderr:
        sys.exit(f"FAIL: message does not name the file and the field: {proc.stderr}")
    proc = run(cli, "prs", "run", study, "--set", "nut.starts=4", "--out", os.path.join(work, "bad"), expect=65)
    if "nut.starts:" not in proc.stderr:
        sys.exit(f"FAIL: {proc.stderr}")
    proc = run(cli, "prs", "run", study, "--set", "screw.root_diameter_mm=-19", "--out", os.path.join(work, "bad"),
               expect=65)
    if "screw.root_diameter_mm: expected" not in proc.stderr or "-19" not in proc.stderr:
        sys.exit(f"FAIL: {proc.stderr}")


def case_mpi(cli, src, work):
    mpirun = shutil.which("mpirun")
    if not mpirun:
        print("SKIP: mpirun not found")
        sys.exit(77)
    study = os.path.join(src, "resources/studies/prs/standard_published.json")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    args = ["prs", "run", study, "--set", "monte_carlo.samples=30", "--no-figures", "--json"]
    single_out = os.path.join(work, "one")
    single = run(cli, *args, "--out", single_out, "--quiet")
    with open(os.path.join(single_out, "result.json")) as f:
        single_result = f.read()
    for processes in (2, 3):
        mpi_out = os.path.join(work, f"mpi{processes}")
        proc = subprocess.run([mpirun, "-n", str(processes), cli, *args, "--out", mpi_out], capture_output=True,
                              text=True, timeout=900, env=env)
        if proc.returncode != 0:
            sys.exit(f"FAIL: mpirun -n {processes} exited {proc.returncode}\nstderr: {proc.stderr[-3000:]}")
        if proc.stdout != single.stdout:
            sys.exit(f"FAIL: mpirun -n {processes} result differs from one process")
        with open(os.path.join(mpi_out, "result.json")) as f:
            if f.read() != single_result:
                sys.exit(f"FAIL: result.json differs between mpirun -n {processes} and one process")

if __name__ == "__main__":
    case, cli, src, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    {"published": case_published, "bad_input": case_bad_input, "mpi": case_mpi}[case](cli, src, work)
    print(f"ok: prs {case}")
