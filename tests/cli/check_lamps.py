#!/usr/bin/env python3
"""Lamps CLI tests for the photon quantities: the real verstak-cli on spectrum files
written here, checked against closed forms computed here (E = h c / λ, Planck's law
integrated by its series), and the range-checked options.

usage: check_lamps.py CASE CLI SOURCE_DIR WORK_DIR
"""
import json
import math
import os
import subprocess
import sys

PDF = b"%PDF-"
H, C, NA = 6.62607015e-34, 299792458.0, 6.02214076e23  # CODATA 2018, exact
UMOL_PER_J_NM = 1e-9 / (H * C) / NA * 1e6              # 1 J of photons at 1 nm, in µmol
C2 = 1.438776877e7                                     # h c / k in nm K


def run(cli, *args, expect=0):
    proc = subprocess.run([cli, *args], capture_output=True, text=True, timeout=600)
    if proc.returncode != expect:
        sys.exit(f"FAIL: {' '.join(args)} exited {proc.returncode}, expected {expect}\n"
                 f"stdout: {proc.stdout[-2000:]}\nstderr: {proc.stderr[-2000:]}")
    return proc


def near(name, value, expected, rel):
    if value is None or abs(value - expected) > rel * abs(expected):
        sys.exit(f"FAIL: {name} = {value}, expected {expected} (±{rel:g} relative)")


def planck_photons(a, b, t):
    """∫ λ · λ⁻⁵/(exp(c2/λT) − 1) dλ over [a, b] nm, by the series Σₖ ∫ x² e^(−kx) dx."""
    x1, x2 = C2 / (b * t), C2 / (a * t)
    prim = lambda x, k: -math.exp(-k * x) * (x * x / k + 2 * x / k ** 2 + 2 / k ** 3)
    return (t / C2) ** 3 * sum(prim(x2, k) - prim(x1, k) for k in range(1, 60))


def case_line(cli, src, work):
    """1 W at 550 nm (a triangle 549–551 nm in W/nm) is 550e-9/(h c) photons/s."""
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, "line550.csv")
    with open(path, "w") as f:
        f.write("wavelength [nm],flux [W/nm]\n")
        for w in range(380, 781):
            f.write(f"{w},{1.0 if w == 550 else 0.0}\n")
    r = json.loads(run(cli, "lamps", "analyze", path, "--power", "2", "--out", os.path.join(work, "out"),
                       "--json", "--quiet").stdout)
    expected = 550e-9 / (H * C) / NA * 1e6
    near("ppf_umol_per_s", r["ppf_umol_per_s"], expected, 1e-9)
    near("green_umol_per_s", r["green_umol_per_s"], expected, 1e-9)
    near("ppf_efficacy_umol_per_J", r["ppf_efficacy_umol_per_J"], expected / 2, 1e-9)
    near("green_fraction", r["green_fraction"], 1.0, 1e-12)
    near("ppfd_per_klx", r["ppfd_per_klx"], 1000 * expected / (683 * 0.994950), 1e-6)


def case_blackbody(cli, src, work):
    """A relative 3000 K blackbody in µm with a decimal comma, scaled to 1000 lm: the
    photon shares follow Planck's law; PPF = 1000 lm × PPFD/klx / 1000."""
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, "planck3000_um.txt")
    t = 3000.0
    shape = lambda w: w ** -5 / math.expm1(C2 / (w * t))
    peak = max(shape(w / 2) for w in range(760, 1561))
    with open(path, "w") as f:
        f.write("Wavelength [um];Value\n")
        for i in range(760, 1561):  # 380–780 nm in 0.5 nm steps
            w = i / 2
            f.write(f"{w / 1000:.5f};{shape(w) / peak:.12e}".replace(".", ",") + "\n")
    r = json.loads(run(cli, "lamps", "analyze", path, "--wavelength-unit", "um", "--flux", "1000", "--power", "60",
                       "--out", os.path.join(work, "out"), "--json", "--quiet").stdout)
    near("flux_lm", r["flux_lm"], 1000.0, 1e-9)
    total = planck_photons(400, 780, t)
    near("par_fraction", r["par_fraction"], planck_photons(400, 700, t) / total, 1e-4)
    near("blue_fraction", r["blue_fraction"], planck_photons(400, 500, t) / total, 1e-4)
    near("far_red_fraction", r["far_red_fraction"], planck_photons(700, 780, t) / total, 1e-4)
    near("ppf_umol_per_s", r["ppf_umol_per_s"], r["ppfd_per_klx"], 1e-9)  # 1000 lm: PPF = PPFD/klx
    near("ppf_efficacy_umol_per_J", r["ppf_efficacy_umol_per_J"], r["ppf_umol_per_s"] / 60, 1e-12)
    with open(os.path.join(work, "out", "report.pdf"), "rb") as f:
        if f.read(5) != PDF:
            sys.exit("FAIL: no report.pdf")
    for name in ("spectrum_absolute.png", "photon_spectrum.png", "photosynthetic.csv"):
        if not os.path.isfile(os.path.join(work, "out", name)):
            sys.exit(f"FAIL: {name} not written: {sorted(os.listdir(os.path.join(work, 'out')))}")

    # Without --wavelength-unit the µm file is refused, and says how to read it.
    proc = run(cli, "lamps", "analyze", path, "--out", os.path.join(work, "bad"), expect=65)
    if "look like µm" not in proc.stderr or "planck3000_um.txt" not in proc.stderr:
        sys.exit(f"FAIL: µm wavelengths not explained: {proc.stderr!r}")


def case_options(cli, src, work):
    """Out-of-range options are refused, naming the option and the range."""
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, "flat.csv")
    with open(path, "w") as f:
        f.write("wavelength,value\n" + "".join(f"{w},1\n" for w in range(380, 781, 5)))
    for args, message in ((["--power", "-3"], "--power: expected 0.001…100000, found -3"),
                          (["--flux", "1e9"], "--flux: expected 0.001…1e+07"),
                          (["--flux", "100", "--radiant-flux", "1"], "not both"),
                          (["--wavelength-unit", "mm"], "--wavelength-unit: expected nm or um"),
                          (["--column", "2"], "no value column 2")):
        proc = run(cli, "lamps", "analyze", path, *args, "--out", os.path.join(work, "x"), expect=65)
        if message not in proc.stderr:
            sys.exit(f"FAIL: {args}: expected '{message}' in {proc.stderr!r}")
    # A relative spectrum: PPF is null and the note says why; the shares are there.
    r = json.loads(run(cli, "lamps", "analyze", path, "--out", os.path.join(work, "rel"), "--json", "--quiet").stdout)
    if r["ppf_umol_per_s"] is not None or "PPF" not in r["note"]:
        sys.exit(f"FAIL: relative spectrum: ppf {r['ppf_umol_per_s']}, note {r['note']!r}")
    near("blue_fraction", r["blue_fraction"], (500 ** 2 - 400 ** 2) / (780 ** 2 - 400 ** 2), 1e-12)


def case_article(cli, src, work):
    """The article study: five lamps, scaled to Table 3's flux, with PPF and µmol/J."""
    out = os.path.join(work, "article")
    r = json.loads(run(cli, "lamps", "run", os.path.join(src, "resources/studies/lamps/article.json"), "--out", out,
                       "--json", "--quiet").stdout)
    lamps = r["lamps"]
    if len(lamps) != 5:
        sys.exit(f"FAIL: expected 5 lamps, got {len(lamps)}")
    for lamp, flux, power in zip(lamps, (271.2, 299.8, 609.24, 602.94, 643.66), (15.27, 21.19, 15.37, 15.15, 15.23)):
        near(lamp["name"] + " flux_lm", lamp["flux_lm"], flux, 1e-9)
        near(lamp["name"] + " µmol/J", lamp["ppf_efficacy_umol_per_J"], lamp["ppf_umol_per_s"] / power, 1e-12)
    with open(os.path.join(out, "photosynthetic.csv"), encoding="utf-8") as f:
        if "Sylvania Aquastar (model)" not in f.read():
            sys.exit("FAIL: photosynthetic.csv has no Aquastar row")


CASES = {"line": case_line, "blackbody": case_blackbody, "options": case_options, "article": case_article}

if __name__ == "__main__":
    case, cli, src, work = sys.argv[1:5]
    CASES[case](cli, src, work)
    print(f"lamps {case}: ok")
