#!/usr/bin/env python3
"""INS CLI tests: run the real verstak-cli on the shipped INS studies and check result.json,
the files it writes, bad-input errors and the Monte Carlo split under mpirun.

usage: check_ins.py CASE CLI SOURCE_DIR WORK_DIR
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
    proc = subprocess.run([cli, *args], capture_output=True, text=True, timeout=600, env=env)
    if proc.returncode != expect:
        sys.exit(f"FAIL: {' '.join(args)} exited {proc.returncode}, expected {expect}\n"
                 f"stdout: {proc.stdout[-2000:]}\nstderr: {proc.stderr[-2000:]}")
    return proc


def check_file(path, magic, min_size):
    if not os.path.isfile(path) or os.path.getsize(path) < min_size:
        sys.exit(f"FAIL: {path} missing or smaller than {min_size} bytes")
    with open(path, "rb") as f:
        if f.read(len(magic)) != magic:
            sys.exit(f"FAIL: {path} is not a {magic!r} file")


def all_finite(value, where="result"):
    if isinstance(value, float) and not math.isfinite(value):
        sys.exit(f"FAIL: {where} is not finite")
    if isinstance(value, dict):
        for k, v in value.items():
            all_finite(v, f"{where}.{k}")
    if isinstance(value, list):
        for i, v in enumerate(value):
            all_finite(v, f"{where}[{i}]")


def case_article(cli, src, work):
    """The article's set-up: 350 s at 100 Hz, GPS every second, all five estimators with
    their series, innovations, metrics and measured cost; the figures and the report."""
    out = os.path.join(work, "article")
    shutil.rmtree(out, ignore_errors=True)
    proc = run(cli, "ins", "run", os.path.join(src, "resources/studies/ins/article.json"), "--out", out, "--json")
    r = json.loads(proc.stdout)
    all_finite(r)
    if [e["id"] for e in r["estimators"]] != ["kf", "akf", "nkf", "nakf", "gmdh_nkf"]:
        sys.exit(f"FAIL: estimators {[e['id'] for e in r['estimators']]}")
    n = len(r["time_s"])
    if n != 3501:
        sys.exit(f"FAIL: expected 3501 samples at 10 Hz over 350 s, got {n}")
    if len(r["gnss_epochs_s"]) != 351:
        sys.exit(f"FAIL: expected 351 GPS epochs, got {len(r['gnss_epochs_s'])}")
    for e in r["estimators"]:
        for state in r["state_ids"]:
            if len(e["estimate"][state]) != n or len(e["sigma"][state]) != n:
                sys.exit(f"FAIL: {e['id']}.{state} series length")
        m = e["metrics"]
        if m["updates"] != 351 or m["predictions"] != 35000:
            sys.exit(f"FAIL: {e['id']}: {m['updates']} updates, {m['predictions']} predictions")
        if not m["ns_per_prediction"] > 0 or not m["ns_per_update"] > 0:
            sys.exit(f"FAIL: {e['id']}: cost not measured: {m}")
        if not 0 < m["correction_accuracy_pct"] <= 100:
            sys.exit(f"FAIL: {e['id']}: correction accuracy {m['correction_accuracy_pct']}")
        if len(e["innovations"]["time_s"]) != 351:
            sys.exit(f"FAIL: {e['id']}: innovations")
    gmdh = r["estimators"][-1]
    if gmdh["metrics"]["model_rebuilds"] < 100 or not gmdh["metrics"]["ns_per_model_rebuild"] > 0:
        sys.exit(f"FAIL: GMDH rebuilds every 3 s expected: {gmdh['metrics']}")
    for stem in ("state_dVE", "error_kf", "innovations_gmdh_nkf", "switches", "track"):
        check_file(os.path.join(out, stem + ".png"), PNG, 2000)
    check_file(os.path.join(out, "report.pdf"), PDF, 20000)
    with open(os.path.join(out, "comparison.csv")) as f:
        rows = f.read().strip().splitlines()
    if len(rows) != 6 or not rows[0].startswith('estimator,"correction accuracy, %"'):
        sys.exit(f"FAIL: comparison.csv: {rows[:2]}")


def case_bad(cli, src, work):
    """Bad input: exit 65 and one line naming the file and field."""
    os.makedirs(work, exist_ok=True)
    study = os.path.join(src, "resources/studies/ins/article.json")
    proc = run(cli, "ins", "run", study, "--set", "gnss.period_s=-1", "--out", os.path.join(work, "bad"), expect=65)
    lines = [l for l in proc.stderr.splitlines() if l.strip()]
    if len(lines) != 1 or "article.json: gnss.period_s: expected 0" not in lines[0]:
        sys.exit(f"FAIL: expected one line naming gnss.period_s: {proc.stderr!r}")
    proc = run(cli, "ins", "run", study, "--set", 'estimators=["kf","ekf"]', expect=65)
    if "estimators[1]: unknown estimator \"ekf\"" not in proc.stderr:
        sys.exit(f"FAIL: unknown estimator: {proc.stderr!r}")


def case_mpi(cli, src, work):
    """Monte Carlo runs split over 2 MPI processes: the result equals one process apart
    from the measured timings."""
    mpirun = shutil.which("mpirun")
    if not mpirun:
        print("SKIP: mpirun not found")
        sys.exit(77)
    study = os.path.join(src, "resources/studies/ins/article.json")
    args = ["ins", "run", study, "--set", "monte_carlo_runs=4", "--set", "duration_s=40", "--no-figures", "--json"]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    single = json.loads(run(cli, *args, "--out", os.path.join(work, "one"), "--quiet").stdout)
    proc = subprocess.run([mpirun, "-n", "2", cli, *args, "--out", os.path.join(work, "two")], capture_output=True,
                          text=True, timeout=600, env=env)
    if proc.returncode != 0:
        sys.exit(f"FAIL: mpirun -n 2 exited {proc.returncode}: {proc.stderr[-2000:]}")
    split = json.loads(proc.stdout)

    def drop(j):
        if isinstance(j, dict):
            return {k: drop(v) for k, v in j.items()
                    if k not in ("ns_per_prediction", "ns_per_update", "ns_per_model_rebuild", "total_ms",
                                 "clock_overhead_ns", "ns")}
        if isinstance(j, list):
            return [drop(v) for v in j]
        return j

    if drop(single) != drop(split):
        sys.exit("FAIL: the Monte Carlo result under mpirun -n 2 differs from one process")
    if split["monte_carlo"]["runs"] != 4:
        sys.exit("FAIL: 4 runs expected")


def case_walk(cli, src, work):
    """The real walking log: every estimator aided and through 10, 30 and 60 s outages,
    the figures, tables and the report; bad log files name the file and the line."""
    out = os.path.join(work, "walk")
    shutil.rmtree(out, ignore_errors=True)
    study = os.path.join(src, "resources/studies/ins/walk.json")
    r = json.loads(run(cli, "ins", "run", study, "--out", out, "--json", "--quiet").stdout)
    all_finite(r)
    if r["kind"] != "log" or r["imu"]["samples"] != 20455 or r["gnss"]["fixes"] != 536:
        sys.exit(f"FAIL: log summary {r['imu']} {r['gnss']}")
    if [e["id"] for e in r["estimators"]] != ["kf", "akf", "nkf", "nakf"]:
        sys.exit("FAIL: estimators")
    for e in r["estimators"]:
        if [o["end_s"] - o["start_s"] for o in e["outages"]] != [10, 30, 60]:
            sys.exit(f"FAIL: {e['id']} outages")
        if not e["aided"]["max_distance_m"] < 0.5:
            sys.exit(f"FAIL: {e['id']} aided {e['aided']['max_distance_m']} m from the GNSS track")
        if not e["cost"]["mechanisation_ns"] > 0 or not e["cost"]["update_ns"] > 0:
            sys.exit(f"FAIL: {e['id']} cost {e['cost']}")
    for stem in ("log_track", "log_outage_60s", "log_innovations_nkf", "log_nis", "log_sigma", "log_heading"):
        check_file(os.path.join(out, stem + ".png"), PNG, 2000)
    check_file(os.path.join(out, "report.pdf"), PDF, 20000)
    with open(os.path.join(out, "log_outages.csv")) as f:
        if len(f.read().strip().splitlines()) != 13:
            sys.exit("FAIL: log_outages.csv rows")

    # A log with a line cut short in the middle, and an outage past the end of the log.
    bad = os.path.join(work, "bad")
    os.makedirs(bad, exist_ok=True)
    with open(os.path.join(src, "resources/recordings/ins/walk-0827/gnss_1730_sf.pos")) as f:
        lines = f.read().splitlines()
    lines[100] = " ".join(lines[100].split()[:20])
    with open(os.path.join(bad, "cut.pos"), "w") as f:
        f.write("\n".join(lines) + "\n")
    proc = run(cli, "ins", "run", study, "--set", "log.gnss_file=" + os.path.join(bad, "cut.pos"), "--quiet",
               "--out", os.path.join(bad, "out"), expect=65)
    if "cut.pos: line 101: expected 24 columns, found 20" not in proc.stderr:
        sys.exit(f"FAIL: cut .pos line: {proc.stderr!r}")
    proc = run(cli, "ins", "run", study, "--set", "outages.lengths_s=[10,300]", "--quiet",
               "--out", os.path.join(bad, "out2"), expect=65)
    if "gnss_1730_sf.pos: the outage 40…340 s ends after the last GNSS fix (132.54 s)" not in proc.stderr:
        sys.exit(f"FAIL: outage past the end: {proc.stderr!r}")
    proc = run(cli, "ins", "run", study, "--set", 'estimators=["gmdh_nkf"]', "--quiet", expect=65)
    if "estimators[0]: \"gmdh_nkf\": on recorded logs" not in proc.stderr:
        sys.exit(f"FAIL: gmdh on logs: {proc.stderr!r}")


def case_walk_mpi(cli, src, work):
    """The log study's cases split over 3 MPI processes equal one process (timings aside)."""
    mpirun = shutil.which("mpirun")
    if not mpirun:
        print("SKIP: mpirun not found")
        sys.exit(77)
    study = os.path.join(src, "resources/studies/ins/walk.json")
    args = ["ins", "run", study, "--set", 'estimators=["kf","nkf"]', "--no-figures", "--json"]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    single = json.loads(run(cli, *args, "--out", os.path.join(work, "one"), "--quiet").stdout)
    proc = subprocess.run([mpirun, "-n", "3", cli, *args, "--out", os.path.join(work, "three")], capture_output=True,
                          text=True, timeout=600, env=env)
    if proc.returncode != 0:
        sys.exit(f"FAIL: mpirun -n 3 exited {proc.returncode}: {proc.stderr[-2000:]}")
    split = json.loads(proc.stdout)
    for r in (single, split):
        for e in r["estimators"]:
            e.pop("cost")
    if single != split:
        sys.exit("FAIL: the log study under mpirun -n 3 differs from one process")


CASES = {"ins_article": case_article, "ins_bad_input": case_bad, "ins_mpi": case_mpi, "ins_walk": case_walk,
         "ins_walk_mpi": case_walk_mpi}

if __name__ == "__main__":
    case, cli, src, work = sys.argv[1:5]
    CASES[case](cli, src, work)
    print(f"{case}: ok")
