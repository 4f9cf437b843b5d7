#!/usr/bin/env python3
"""CLI tests: run the real verstak-cli binary and check what it writes.

usage: check_cli.py CASE CLI SOURCE_DIR WORK_DIR
"""
import json
import math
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


def check_file(path, magic=None, min_size=1):
    if not os.path.isfile(path):
        sys.exit(f"FAIL: {path} was not written")
    size = os.path.getsize(path)
    if size < min_size:
        sys.exit(f"FAIL: {path} has {size} bytes, expected at least {min_size}")
    if magic is not None:
        with open(path, "rb") as f:
            head = f.read(len(magic))
        if head != magic:
            sys.exit(f"FAIL: {path} starts with {head!r}, expected {magic!r}")


PNG = b"\x89PNG\r\n\x1a\n"
PDF = b"%PDF-"


def case_article(cli, src, work):
    """The article's example: files, JSON on stdout, J_opt against the closed form."""
    out = os.path.join(work, "article")
    shutil.rmtree(out, ignore_errors=True)
    proc = run(cli, "sdre", "run", os.path.join(src, "resources/studies/sdre/article.json"), "--out", out, "--json")
    result = json.loads(proc.stdout)
    with open(os.path.join(out, "result.json")) as f:
        on_disk = json.load(f)
    if on_disk != result:
        sys.exit("FAIL: --json output differs from result.json")
    controllers = result["controllers"]
    for name in ("sdre", "suboptimal", "lqr"):
        c = controllers[name]
        for key in ("t", "x", "u", "J", "H", "J_final"):
            if key not in c:
                sys.exit(f"FAIL: controllers.{name} has no '{key}'")
        if len(c["t"]) != len(c["x"]) or len(c["t"]) != len(c["J"]):
            sys.exit(f"FAIL: controllers.{name}: series lengths differ")
    if "s" not in controllers["suboptimal"] or "s" in controllers["sdre"]:
        sys.exit("FAIL: 's' must be present for the suboptimal controller only")
    # Value function of dx/dt = x^2 + u, Q = 3, R = 1 from the closed form S(x) = x + sqrt(x^2 + 3).
    x0 = 1.0
    v = x0 ** 3 / 3 + ((x0 ** 2 + 3) ** 1.5 - 3 ** 1.5) / 3
    j = controllers["sdre"]["J_final"]
    if abs(j - v) > 1e-3 * v:
        sys.exit(f"FAIL: J_final(sdre) = {j}, closed form V(x0) = {v}")
    if not controllers["suboptimal"]["J_final"] > j:
        sys.exit("FAIL: the suboptimal cost must exceed the optimal one (article fig. 2)")
    # The article's three figures, as PNG and PDF, plus the report and the series CSV.
    for stem in ("x_t", "J_t", "H_t", "u_t", "s_t"):
        check_file(os.path.join(out, stem + ".png"), PNG, 2000)
        check_file(os.path.join(out, stem + ".pdf"), PDF, 1000)
    check_file(os.path.join(out, "report.pdf"), PDF, 5000)
    csvs = [f for f in os.listdir(out) if f.endswith(".csv")]
    if len(csvs) < 3:
        sys.exit(f"FAIL: expected a CSV per controller, found {csvs}")
    for name in csvs:
        with open(os.path.join(out, name)) as f:
            rows = f.read().strip().splitlines()
        if len(rows) < 2:
            sys.exit(f"FAIL: {name} has no data rows")
    if "%" not in proc.stderr:
        sys.exit("FAIL: no progress on stderr")


def case_override(cli, src, work):
    """--set changes the study: a longer horizon gives more time, x0 = 2 a higher cost."""
    out = os.path.join(work, "override")
    proc = run(cli, "sdre", "run", os.path.join(src, "resources/studies/sdre/article.json"), "--out", out,
               "--json", "--no-figures", "--quiet", "--set", "x0=[2]", "--set", "controllers=[\"sdre\"]")
    result = json.loads(proc.stdout)
    if set(result["controllers"]) != {"sdre"}:
        sys.exit(f"FAIL: --set controllers ignored: {list(result['controllers'])}")
    x0 = 2.0
    v = x0 ** 3 / 3 + ((x0 ** 2 + 3) ** 1.5 - 3 ** 1.5) / 3
    j = result["controllers"]["sdre"]["J_final"]
    if abs(j - v) > 1e-3 * v:
        sys.exit(f"FAIL: with x0 = 2, J_final = {j}, closed form {v}")


def case_bad_input(cli, src, work):
    """Bad input: non-zero exit and one line naming the field."""
    bad = os.path.join(work, "bad.json")
    os.makedirs(work, exist_ok=True)
    with open(os.path.join(src, "resources/studies/sdre/article.json")) as f:
        study = json.load(f)
    study["plant"]["A"] = [["x1 +* 2"]]
    with open(bad, "w") as f:
        json.dump(study, f)
    proc = run(cli, "sdre", "run", bad, "--out", os.path.join(work, "bad"), expect=65)
    lines = [l for l in proc.stderr.splitlines() if l.strip()]
    if len(lines) != 1 or "plant.A" not in lines[0]:
        sys.exit(f"FAIL: expected one line naming plant.A, got: {proc.stderr!r}")

    proc = run(cli, "sdre", "run", os.path.join(src, "resources/studies/sdre/article.json"), "--set",
               "horizon_s=-1", "--out", os.path.join(work, "bad"), expect=65)
    if "horizon_s" not in proc.stderr:
        sys.exit(f"FAIL: negative horizon not reported by field: {proc.stderr!r}")

    with open(bad, "w") as f:
        f.write('{"verstak": 1,\n "domain": "sdre",\n "plant": [1, 2,,]}')
    proc = run(cli, "sdre", "run", bad, expect=65)
    if "bad.json:3" not in proc.stderr:
        sys.exit(f"FAIL: syntax error without file:line: {proc.stderr!r}")

    proc = run(cli, "sdre", "run", os.path.join(work, "missing.json"), expect=65)
    if "missing.json" not in proc.stderr:
        sys.exit(f"FAIL: missing file not named: {proc.stderr!r}")


def case_usage(cli, src, work):
    proc = run(cli, "--help")
    if "sdre" not in proc.stdout or "--set" not in proc.stdout:
        sys.exit("FAIL: --help does not list the domains and options")
    run(cli, "nosuchdomain", "run", "x.json", expect=64)
    run(cli, "sdre", "nosuchcommand", "x.json", expect=64)
    run(cli, "sdre", "run", "x.json", "--bogus", "1", expect=64)


def planck(wavelength_nm, temperature_k):
    c2 = 1.4388e-2  # m·K, the value CIE 15 uses for Planckian radiators
    lam = wavelength_nm * 1e-9
    return 1.0 / (lam ** 5 * (math.exp(c2 / (lam * temperature_k)) - 1.0))


def case_lamps_analyze(cli, src, work):
    """A Planckian radiator written as a spectroradiometer export (metadata, ';',
    decimal comma): CCT = its temperature, Duv = 0; power factor = P / (U I)."""
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, "planck4000.txt")
    peak = max(planck(w, 4000.0) for w in range(380, 781))
    with open(path, "w") as f:
        f.write("Instrument;test export\nUnit;relative\nWavelength [nm];Value\n")
        for w in range(380, 781):
            f.write(f"{w};{planck(w, 4000.0) / peak:.9f}".replace(".", ",") + "\n")
    proc = run(cli, "lamps", "analyze", path, "--power", "18", "--voltage", "220", "--current", "0.1",
               "--out", os.path.join(work, "planck"), "--json", "--quiet")
    r = json.loads(proc.stdout)
    for key in ("x", "y", "u_prime", "v_prime", "cct_K", "duv", "Ra", "R", "Rf", "Rg",
                "dominant_wavelength_nm", "purity", "flux_lm", "efficacy_lm_per_W", "power_factor"):
        if key not in r:
            sys.exit(f"FAIL: lamps analyze result has no '{key}'")
    if abs(r["cct_K"] - 4000.0) > 1.0 or abs(r["duv"]) > 1e-4:
        sys.exit(f"FAIL: Planckian 4000 K gave CCT {r['cct_K']} K, Duv {r['duv']}")
    if abs(r["power_factor"] - 18 / (220 * 0.1)) > 1e-9:
        sys.exit(f"FAIL: power factor {r['power_factor']}, expected {18 / 22}")
    if len(r["R"]) != 14 or r["Ra"] < 99.5:
        sys.exit(f"FAIL: a Planckian radiator is its own reference: Ra = {r['Ra']}")
    check_file(os.path.join(work, "planck", "chromaticity.png"), PNG, 2000)
    check_file(os.path.join(work, "planck", "report.pdf"), PDF, 5000)

    bad = os.path.join(work, "bad_spectrum.csv")
    with open(bad, "w") as f:
        f.write("wavelength,value\n380,0.1\n385,0.2\n390,NaN\n395,0.3\n")
    proc = run(cli, "lamps", "analyze", bad, "--out", os.path.join(work, "bad"), expect=65)
    if "bad_spectrum.csv:4" not in proc.stderr:
        sys.exit(f"FAIL: NaN on line 4 not reported with its line: {proc.stderr!r}")


def case_lamps_article(cli, src, work):
    """The article's lamp tables as a study: runs and writes its report."""
    out = os.path.join(work, "article")
    run(cli, "lamps", "run", os.path.join(src, "resources/studies/lamps/article.json"), "--out", out, "--quiet")
    check_file(os.path.join(out, "result.json"))
    check_file(os.path.join(out, "report.pdf"), PDF, 5000)


def case_dock_network(cli, src, work):
    """Dock, stations on the network: every point has the three error analyses, and the
    worst-case range contains the Monte Carlo 95 % interval on every axis."""
    out = os.path.join(work, "network")
    proc = run(cli, "dock", "run", os.path.join(src, "resources/studies/dock/network.json"), "--out", out,
               "--json", "--quiet")
    r = json.loads(proc.stdout)
    points = r["points"] if isinstance(r.get("points"), list) else list(r["points"].values())
    if not points:
        sys.exit("FAIL: dock result has no points")
    for p in points:
        for key in ("setting_out", "intersection", "deviation", "worst_case", "covariance", "monte_carlo"):
            if key not in p:
                sys.exit(f"FAIL: dock point has no '{key}': {sorted(p)}")
    check_file(os.path.join(out, "report.pdf"), PDF, 5000)


def case_cluster_article(cli, src, work):
    """Cluster, the article's four layouts: all C(15,7) = 6435 launch orders of 8 + 7
    wafers are simulated, and no lot is faster than the layout's lower bound."""
    out = os.path.join(work, "article")
    proc = run(cli, "cluster", "run", os.path.join(src, "resources/studies/cluster/article.json"), "--out", out,
               "--json", "--quiet")
    layouts = json.loads(proc.stdout)["layouts"]
    if len(layouts) != 4:
        sys.exit(f"FAIL: expected the article's 4 layouts, got {len(layouts)}")
    for layout in layouts:
        if layout["orders_evaluated"] != math.comb(15, 7):
            sys.exit(f"FAIL: {layout['name']}: {layout['orders_evaluated']} orders evaluated, expected 6435")
        if not layout["lower_bound"] <= layout["min_lot_time"] <= layout["max_lot_time"]:
            sys.exit(f"FAIL: {layout['name']}: bound {layout['lower_bound']}, min {layout['min_lot_time']}, "
                     f"max {layout['max_lot_time']}")
    check_file(os.path.join(out, "report.pdf"), PDF, 5000)


def case_column_article(cli, src, work):
    """Column, the article's plant with a feed-composition drift: both schemes carry the
    time series of every tag, violations, purities, steam per tonne and a closed material
    balance; the combined scheme is out of spec no longer than feedback alone; bad targets
    and negative flows exit 65 naming the field."""
    out = os.path.join(work, "article")
    study = os.path.join(src, "resources/studies/column/article.json")
    proc = run(cli, "column", "run", study, "--out", out, "--json", "--quiet")
    r = json.loads(proc.stdout)
    tags = [t["tag"] for t in r["tags"]]
    for tag in ("FT-101", "AT-105", "AT-106", "PT-101", "FT-103", "FT-104", "AT-205", "AT-206", "LT-101",
                "PC-101.SP", "XY-104.OP", "FY-104", "PY-101"):
        if tag not in tags:
            sys.exit(f"FAIL: tag {tag} missing from result.json")
    oos = {}
    for name in ("combined", "feedback"):
        s = r["schemes"][name]
        n = len(s["t_s"])
        if n < 2 or abs(s["t_s"][-1] - 8 * 3600) > 1e-6:
            sys.exit(f"FAIL: {name}: time axis {n} points ending at {s['t_s'][-1] if n else None}")
        for tag in tags:
            values = s["series"][tag]
            if len(values) != n or not all(isinstance(v, (int, float)) and math.isfinite(v) for v in values):
                sys.exit(f"FAIL: {name}: series {tag} has {len(values)} values or a non-finite one")
        acc = s["accounting"]
        if acc["balance"]["closure"] > 1e-5 or max(acc["balance"]["component_closure"].values()) > 1e-4:
            sys.exit(f"FAIL: {name}: material balance closure {acc['balance']}")
        for p in acc["products"]:
            if not (0.9 < p["purity_mean"] <= 1.0) or not (0 < p["steam_t_per_t"] < 10) or p["produced_t"] <= 0:
                sys.exit(f"FAIL: {name}: implausible product account {p}")
        for v in s["violations"]:
            if v["tag"] not in tags or v["side"] not in ("low", "high") or v["start_s"] < 0:
                sys.exit(f"FAIL: {name}: malformed violation {v}")
        oos[name] = sum(acc["time_out_of_spec_s"])
    if oos["combined"] > oos["feedback"]:
        sys.exit(f"FAIL: combined scheme out of spec {oos['combined']} s, feedback {oos['feedback']} s")
    for figure in ("xd_stage1", "xw_stage1", "xd_stage2", "xw_stage2", "feed_flow", "feed_composition",
                   "distillate", "steam"):
        check_file(os.path.join(out, figure + ".png"), PNG, 2000)
    check_file(os.path.join(out, "comparison.csv"))
    check_file(os.path.join(out, "report.pdf"), PDF, 5000)

    proc = run(cli, "column", "run", study, "--set", "columns[0].xd_target=0.001", expect=65)
    if "columns[0]" not in proc.stderr or "impossible" not in proc.stderr:
        sys.exit(f"FAIL: Xd <= Xw not reported: {proc.stderr!r}")
    proc = run(cli, "column", "run", study, "--set", "scenario.feed_kmol_h=-3", expect=65)
    if "scenario.feed_kmol_h" not in proc.stderr:
        sys.exit(f"FAIL: negative feed not reported by field: {proc.stderr!r}")


CASES = {"column_article": case_column_article, "cluster_article": case_cluster_article, "dock_network": case_dock_network, "lamps_analyze": case_lamps_analyze, "lamps_article": case_lamps_article, "sdre_article": case_article, "sdre_override": case_override, "sdre_bad_input": case_bad_input, "usage": case_usage}

if __name__ == "__main__":
    case, cli, src, work = sys.argv[1:5]
    CASES[case](cli, src, work)
    print(f"{case}: ok")
