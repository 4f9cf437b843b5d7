#!/usr/bin/env python3
"""CLI tests of the column domain's benchmark: the real verstak-cli on Skogestad and
Morari's column A.

usage: check_column.py CASE CLI SOURCE_DIR WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys


def run(cli, *args, expect=0):
    proc = subprocess.run([cli, *args], capture_output=True, text=True, timeout=600)
    if proc.returncode != expect:
        sys.exit(f"FAIL: {' '.join(args)} exited {proc.returncode}, expected {expect}\n"
                 f"stdout: {proc.stdout[-2000:]}\nstderr: {proc.stderr[-2000:]}")
    return proc


def case_open_loop(cli, src, work):
    """Open loop: responses and identification in result.json, figures and tables written."""
    study = os.path.join(src, "resources/studies/column/benchmark_column_a.json")
    out = os.path.join(work, "a")
    proc = run(cli, "column", "run", study, "--out", out, "--json", "--quiet")
    result = json.loads(proc.stdout)
    if result["kind"] != "open_loop":
        sys.exit(f"FAIL: kind {result['kind']}")
    design = result["design"][0]
    if abs(design["xd"] - 0.99) > 1e-4 or abs(design["xw"] - 0.01) > 1e-4:
        sys.exit(f"FAIL: column A steady state xD {design['xd']}, xB {design['xw']}")
    experiments = result["experiments"]
    if len(experiments) != 6:
        sys.exit(f"FAIL: {len(experiments)} experiments")
    step = experiments[0]
    xd, xw = step["columns"][0]["xd"], step["columns"][0]["xw"]
    # L +1 %: both compositions rise (the light key stays in the column).
    if not (xd[-1] > xd[0] and xw[-1] > xw[0]):
        sys.exit(f"FAIL: L step moved xD {xd[0]}→{xd[-1]}, xB {xw[0]}→{xw[-1]}")
    ident = result["identification"]
    g = ident["gain_step"]
    if not (g[0][0] > 0 > g[0][1] and g[1][0] > 0 > g[1][1]):
        sys.exit(f"FAIL: gain signs {g}")
    if ident["condition_number_step"] < 100:
        sys.exit(f"FAIL: condition number {ident['condition_number_step']}")
    tau = ident["slowest_time_constant_s"] / 60.0
    if not 150 < tau < 250:   # the literature: 194 min
        sys.exit(f"FAIL: slowest time constant {tau} min")
    for name in ("response_1.png", "response_1.pdf", "response_6.csv", "input_6.png", "time_constants.png",
                 "gains.csv", "identification.csv", "report.pdf"):
        if not os.path.isfile(os.path.join(out, name)):
            sys.exit(f"FAIL: {name} not written")
    # A PRBS on an input with ideal level control moving D is refused, naming the field.
    proc = run(cli, "column", "run", study, "--set", "columns[0].level_control=\"ideal\"",
               "--set", "experiments[0].input=\"D\"", expect=65)
    if "experiments[0].input" not in proc.stderr:
        sys.exit(f"FAIL: error does not name the field: {proc.stderr}")


def case_closed_loop(cli, src, work):
    """The article's two schemes on column A: both run, the balance closes, boil-up accounted."""
    study = os.path.join(src, "resources/studies/column/benchmark_column_a_control.json")
    out = os.path.join(work, "control")
    proc = run(cli, "column", "run", study, "--set", "scenario.duration_s=7200", "--out", out, "--json", "--quiet")
    result = json.loads(proc.stdout)
    for scheme in ("combined", "feedback"):
        a = result["schemes"][scheme]["accounting"]
        if a["balance"]["closure"] > 1e-6:
            sys.exit(f"FAIL: {scheme} balance closure {a['balance']['closure']}")
        if not a["boilup_kmol"][0] > 0:
            sys.exit(f"FAIL: {scheme} boil-up not accounted")
        if "FC-109.SP" not in result["schemes"][scheme]["series"]:
            sys.exit(f"FAIL: {scheme}: the boil-up loop FC-109 is missing")


CASES = {"open_loop": case_open_loop, "closed_loop": case_closed_loop}

if __name__ == "__main__":
    case, cli, src, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    CASES[case](cli, src, work)
    print(f"PASS: {case}")
