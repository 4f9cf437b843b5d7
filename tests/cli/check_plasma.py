#!/usr/bin/env python3
"""CLI tests of the Plasma domain: the simulated hardening run with its recording, the
offline analysis of that recording and of the shipped short one, and bad recordings.

usage: check_plasma.py CASE CLI SOURCE_DIR WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys


def run(cli, *args, expect=0):
    proc = subprocess.run([cli, *args], capture_output=True, text=True, timeout=900)
    if proc.returncode != expect:
        sys.exit(f"FAIL: {' '.join(args)} exited {proc.returncode}, expected {expect}\n"
                 f"stdout: {proc.stdout[-2000:]}\nstderr: {proc.stderr[-2000:]}")
    return proc


def case_run(cli, src, work):
    study = os.path.join(src, "resources/studies/plasma/hardening_run.json")
    recording = os.path.join(work, "run.h5")
    out = os.path.join(work, "run")
    proc = run(cli, "plasma", "run", study, "--record", recording, "--out", out, "--json")
    result = json.loads(proc.stdout)
    if result["missed_changes"] != 0:
        sys.exit(f"FAIL: {result['missed_changes']} scripted state changes were not detected: {result['detection']}")
    if result["dropped_samples"] != 0:
        sys.exit(f"FAIL: {result['dropped_samples']} samples dropped")
    if result["recording"]["samples"] != result["samples"] or result["samples"] != 28_000_000:
        sys.exit(f"FAIL: recorded {result['recording']['samples']} of {result['samples']} samples")
    if len(result["records"]) != 28 or result["latency_ms_max"] >= 1000:
        sys.exit(f"FAIL: {len(result['records'])} records, latency max {result['latency_ms_max']} ms")
    for name in ("result.json", "report.pdf", "states.png", "band_powers.png", "state_spectra.png", "events.csv"):
        if not os.path.isfile(os.path.join(out, name)):
            sys.exit(f"FAIL: {name} was not written")
    # Offline: the recording reopens and gives the same records, states and checksum.
    proc = run(cli, "plasma", "analyze", recording, "--json")
    offline = json.loads(proc.stdout)
    if offline["checksum"] != result["checksum"] or offline["samples"] != result["samples"]:
        sys.exit("FAIL: the recording does not hold what was acquired")
    if [r["state"] for r in offline["records"]] != [r["state"] for r in result["records"]]:
        sys.exit("FAIL: offline states differ from the live run's")
    if offline["stored_records"] != 28:
        sys.exit(f"FAIL: {offline['stored_records']} records stored in the file")
    print(f"run: {result['samples_per_s'] / 1e6:.2f} MS/s, analysis {result['analysis_ms_mean']:.2f} ms/record, "
          f"latency max {result['latency_ms_max']:.2f} ms")


def case_short(cli, src, work):
    recording = os.path.join(src, "resources/recordings/plasma/short_run.h5")
    proc = run(cli, "plasma", "analyze", recording, "--json", "--out", os.path.join(work, "short"))
    result = json.loads(proc.stdout)
    states = sorted({r["state"] for r in result["records"]} - {"unknown"})
    if len(result["records"]) < 8 or len(states) < 5:
        sys.exit(f"FAIL: short recording: {len(result['records'])} records, states {states}")
    # A record is "unknown" only where it holds the blend of a scripted change (the source
    # study's schedule changes state at the starts of those records).
    with open(os.path.join(src, "resources/studies/plasma/short_run_source.json")) as f:
        schedule = json.load(f)["schedule"]
    changes, t = set(), 0.0
    for step in schedule[:-1]:
        t += step["duration_s"]
        changes.add(round(t, 6))
    unknown = [r["start_s"] for r in result["records"] if r["state"] == "unknown"]
    if any(round(s, 6) not in changes for s in unknown):
        sys.exit(f"FAIL: short recording: unknown records at {unknown}, changes at {sorted(changes)}")


def case_bad(cli, src, work):
    os.makedirs(work, exist_ok=True)
    text = os.path.join(work, "text.h5")
    with open(text, "w") as f:
        f.write("not HDF5\n" * 10)
    proc = run(cli, "plasma", "analyze", text, expect=65)
    if "text.h5" not in proc.stderr or "not an HDF5 file" not in proc.stderr:
        sys.exit(f"FAIL: message does not name the file and the problem: {proc.stderr}")
    good = os.path.join(src, "resources/recordings/plasma/short_run.h5")
    cut = os.path.join(work, "cut.h5")
    with open(good, "rb") as f:
        data = f.read()
    with open(cut, "wb") as f:
        f.write(data[: len(data) // 2])
    proc = run(cli, "plasma", "analyze", cut, expect=65)
    if "cut.h5" not in proc.stderr:
        sys.exit(f"FAIL: message does not name the file: {proc.stderr}")
    # Wrong header and wrong dtype (the fuzz corpus's seeds): the file and the field.
    corpus = os.path.join(src, "tests/fuzz/corpus/plasma_recording")
    for name, field in (("float_wrong_format.h5", "format: expected \"verstak-plasma-recording\""),
                        ("float_signal.h5", "/signal: expected int16 or int32 samples")):
        proc = run(cli, "plasma", "analyze", os.path.join(corpus, name), expect=65)
        if name not in proc.stderr or field not in proc.stderr:
            sys.exit(f"FAIL: message does not name the file and the field ({field}): {proc.stderr}")
    # Bytes changed under a checksum: refused at once (a SWMR reader's retries must not hang).
    proc = run(cli, "plasma", "analyze", os.path.join(corpus, "wrong_format.h5"), expect=65)
    if "wrong_format.h5" not in proc.stderr:
        sys.exit(f"FAIL: message does not name the file: {proc.stderr}")
    bad = os.path.join(work, "bad.json")
    with open(os.path.join(src, "resources/studies/plasma/hardening_run.json")) as f:
        study = json.load(f)
    study["records"]["length_s"] = 100
    with open(bad, "w") as f:
        json.dump(study, f)
    proc = run(cli, "plasma", "run", bad, expect=65)
    if "bad.json" not in proc.stderr or "records.length_s" not in proc.stderr:
        sys.exit(f"FAIL: message does not name the file and field: {proc.stderr}")


def case_channels(cli, src, work):
    study = os.path.join(src, "resources/studies/plasma/hardening_trials.json")
    out = os.path.join(work, "trials")
    proc = run(cli, "plasma", "channels", study, "--json", "--out", out)
    result = json.loads(proc.stdout)
    trials = result["channels"]["trials"]
    if len(trials) != 5 or trials[2]["origin"] != "frames" or trials[2]["frames"] != 200:
        sys.exit(f"FAIL: trials {[(t['name'], t['origin'], t.get('frames')) for t in trials]}")
    # The article's finding the trials were made to show: Δρ_Σ falls with the heating rate.
    fit = result["channels"]["comparison"]["density_on_rate"]
    if not (fit["slope"] < 0 and fit["r2"] > 0.8):
        sys.exit(f"FAIL: Δρ_Σ on V_heat {fit}")
    for name in ("report.pdf", "density_vs_heating_rate.png", "cloud_vs_max_temperature.png", "trials.csv", "distribution_fits.csv"):
        if not os.path.isfile(os.path.join(out, name)):
            sys.exit(f"FAIL: {name} was not written")
    # A bad row in a trial's series: the file, the line and the column.
    bad_dir = os.path.join(work, "bad")
    shutil.copytree(os.path.join(src, "resources/studies/plasma/trials"), os.path.join(bad_dir, "trials"))
    with open(os.path.join(bad_dir, "trials/run_b_temperature.csv"), "a") as f:
        f.write("91,21.5x\n")
    shutil.copy(study, bad_dir)
    proc = run(cli, "plasma", "channels", os.path.join(bad_dir, "hardening_trials.json"), expect=65)
    if "run_b_temperature.csv:93: temperature_c: expected a number, found '21.5x'" not in proc.stderr:
        sys.exit(f"FAIL: message does not name the file, line and column: {proc.stderr}")
    # A damaged frame: its file.
    shutil.copy(os.path.join(src, "resources/studies/plasma/trials/run_b_temperature.csv"), os.path.join(bad_dir, "trials"))
    with open(os.path.join(bad_dir, "trials/run_c_frames/frame_000400.jpg"), "r+b") as f:
        f.truncate(100)
    proc = run(cli, "plasma", "channels", os.path.join(bad_dir, "hardening_trials.json"), expect=65)
    if "frame_000400.jpg" not in proc.stderr:
        sys.exit(f"FAIL: message does not name the damaged frame: {proc.stderr}")


def case_supervise(cli, src, work):
    study = os.path.join(src, "resources/studies/plasma/hardening_run.json")
    proc = run(cli, "plasma", "supervise", study, "--json", "--out", os.path.join(work, "loop"))
    runs = json.loads(proc.stdout)["supervisor"]["runs"]
    if len(runs) != 6:
        sys.exit(f"FAIL: {len(runs)} closed loops")
    # The trade-off: the slowest heating the loop can hold gains the most hardness, the
    # fastest targets drive the discharge into micro-arcing, which the detector catches.
    density = [r["density_increment"] for r in runs]
    if density[-1] != min(density) or max(density[:3]) - density[-1] < 0.02:
        sys.exit(f"FAIL: Δρ_Σ over the targets {density}")
    if runs[-1]["high_state_s"] <= 0 or runs[-1]["alarms"] < 1 or runs[3]["alarms"] != 0 or runs[3]["high_state_s"] != 0:
        sys.exit(f"FAIL: arcing at the highest target only: {[(r['target_c_s'], r['high_state_s'], r['alarms']) for r in runs]}")
    # The slowest target needs less power than the stable glow holds: the cloud pulsates,
    # the detector sees it and the supervisor raises its floor.
    if runs[0]["low_state_s"] <= 0 or runs[0]["final_floor"] <= 0.2:
        sys.exit(f"FAIL: the lowest target {runs[0]}")
    if not os.path.isfile(os.path.join(work, "loop", "tradeoff_hardness.png")):
        sys.exit("FAIL: the trade-off figure was not written")


def main():
    case, cli, src, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    {"run": case_run, "short": case_short, "bad": case_bad, "channels": case_channels, "supervise": case_supervise}[case](cli, src, work)
    print(f"cli.plasma_{case}: ok")


if __name__ == "__main__":
    main()
