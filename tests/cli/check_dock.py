#!/usr/bin/env python3
"""Dock CLI tests: the real verstak-cli on variants of the shipped network study.

usage: check_dock.py CASE CLI SOURCE_DIR WORK_DIR
"""
import csv
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_cli import PDF, check_file  # noqa: E402


def run(cli, *args, expect=0):
    """verstak-cli without a display: these cases need no 3D image (the report is written
    without it), and a display shared by parallel test runs is not to be relied on."""
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.run([cli, *args], capture_output=True, text=True, timeout=600, env=env)
    if proc.returncode != expect:
        sys.exit(f"FAIL: {' '.join(args)} exited {proc.returncode}, expected {expect}\n"
                 f"stdout: {proc.stdout[-2000:]}\nstderr: {proc.stderr[-2000:]}")
    return proc


def variant(src, work, name, edit):
    """network.json edited by `edit`, written to WORK/name.json (quick Monte Carlo, no heat map)."""
    with open(os.path.join(src, "resources/studies/dock/network.json"), encoding="utf-8") as f:
        study = json.load(f)
    study["monte_carlo"]["max_trials"] = 10000
    study.pop("heat_map", None)
    edit(study)
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, name + ".json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(study, f, ensure_ascii=False)
    return path


def rows(path):
    with open(path, encoding="utf-8") as f:
        return list(csv.reader(f))


def case_dock_plausibility(cli, src, work):
    """Angles pasted as surveying azimuths but read as A: the run still succeeds, and says
    loudly on stderr, in result.json and in the report that the points are implausible,
    naming the likely cause."""
    def as_azimuths(study):
        lines = study["measured_angles"]["csv"].strip().split("\n")
        out = [lines[0]]
        for line in lines[1:]:
            point, station, a, phi = line.split(",")
            out.append(f"{point},{station},{(90.0 - float(a)) % 360.0:.8f},{phi}")
        study["measured_angles"]["csv"] = "\n".join(out) + "\n"

    out = os.path.join(work, "out-azimuth")
    proc = run(cli, "dock", "run", variant(src, work, "azimuth", as_azimuths), "--out", out, "--quiet")
    if "warning: IMPLAUSIBLE" not in proc.stderr or "surveying azimuths" not in proc.stderr:
        sys.exit(f"FAIL: no plausibility warning with its cause on stderr: {proc.stderr!r}")
    with open(os.path.join(out, "result.json"), encoding="utf-8") as f:
        result = json.load(f)
    if not result["plausibility"] or "surveying azimuths" not in result["plausibility"][0]["likely_cause"]:
        sys.exit(f"FAIL: result.json plausibility: {result['plausibility']}")
    table = rows(os.path.join(out, "plausibility.csv"))
    if len(table) < 2:
        sys.exit("FAIL: plausibility.csv has no rows")
    check_file(os.path.join(out, "report.pdf"), PDF, 5000)
    # The shipped study passes: no warning at all.
    proc = run(cli, "dock", "run", variant(src, work, "plain", lambda s: None), "--out", os.path.join(work, "out-plain"),
               "--quiet")
    if "IMPLAUSIBLE" in proc.stderr:
        sys.exit(f"FAIL: the shipped measurements are called implausible: {proc.stderr!r}")


def case_dock_adjustment(cli, src, work):
    """The adjustment's residual table: one row per angle and station coordinate, the
    redundancy numbers summing to n − u, residuals in arc-seconds; the three solutions."""
    out = os.path.join(work, "out")
    run(cli, "dock", "run", variant(src, work, "network", lambda s: None), "--out", out, "--quiet", "--no-figures")
    with open(os.path.join(out, "result.json"), encoding="utf-8") as f:
        result = json.load(f)
    adjustment = result["adjustment"]
    table = rows(os.path.join(out, "residuals.csv"))
    header, body = table[0], table[1:]
    if len(body) != adjustment["observations_count"] or len(body) != 12 * 2 + 6:
        sys.exit(f"FAIL: residuals.csv has {len(body)} rows, the adjustment {adjustment['observations_count']}")
    r = sum(float(row[header.index("r")]) for row in body)
    if not math.isclose(r, adjustment["redundancy"], abs_tol=0.02):  # the CSV keeps 3 digits
        sys.exit(f"FAIL: redundancy numbers sum to {r}, n − u = {adjustment['redundancy']}")
    if not adjustment["global_test"]["passed"]:
        sys.exit(f"FAIL: the shipped measurements fail the global test: {adjustment}")
    solutions = rows(os.path.join(out, "solutions.csv"))
    if len(solutions) != 7:
        sys.exit(f"FAIL: solutions.csv has {len(solutions)} lines")
    for p in result["points"]:
        for key in ("adjustment", "min_distance", "plane_trig"):
            if key not in p["solutions"]:
                sys.exit(f"FAIL: {p['name']} has no {key} solution")


def case_dock_not_measured(cli, src, work):
    """Without measured angles no point has a deviation: 'not measured' in the results table and
    in result.json, never 0 mm."""
    out = os.path.join(work, "out")
    run(cli, "dock", "run", variant(src, work, "planning", lambda s: s.pop("measured_angles")), "--out", out, "--quiet",
        "--no-figures")
    with open(os.path.join(out, "result.json"), encoding="utf-8") as f:
        result = json.load(f)
    for p in result["points"]:
        if p["measured"] or p["deviation"].get("status") != "not measured" or "d_mm" in p["deviation"]:
            sys.exit(f"FAIL: {p['name']}: {p['deviation']}")
    for name in ("results.csv",):
        for row in rows(os.path.join(out, name))[1:]:
            if "not measured" not in row or any(cell in ("0", "0.0") for cell in row[1:4]):
                sys.exit(f"FAIL: {name}: {row}")


CASES = {"dock_plausibility": case_dock_plausibility, "dock_adjustment": case_dock_adjustment,
         "dock_not_measured": case_dock_not_measured}

if __name__ == "__main__":
    case, cli, src, work = sys.argv[1:5]
    CASES[case](cli, src, work)
    print(f"{case}: ok")
