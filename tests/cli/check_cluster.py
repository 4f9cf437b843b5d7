#!/usr/bin/env python3
"""Cluster CLI tests: the real verstak-cli on the shipped cluster studies.

usage: check_cluster.py CASE CLI SOURCE_DIR WORK_DIR
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")


def run(cli, *args, expect=0, mpi=0):
    command = ([shutil.which("mpirun"), "-n", str(mpi)] if mpi else []) + [cli, *args]
    proc = subprocess.run(command, capture_output=True, text=True, timeout=900, env=MPI_ENV)
    if proc.returncode != expect:
        sys.exit(f"FAIL: {' '.join(command)} exited {proc.returncode}, expected {expect}\n"
                 f"stdout: {proc.stdout[-2000:]}\nstderr: {proc.stderr[-3000:]}")
    return proc


def read(path):
    with open(path) as f:
        return f.read()


def study(src, name):
    return os.path.join(src, "resources/studies/cluster", name)


def case_simulate(cli, src, work):
    """`cluster simulate` reproduces the lot times of `cluster run` for the best and the
    worst order of every layout, one order or a file of orders (one result line each)."""
    article = study(src, "article.json")
    small = study(src, "small.json")
    for path in (small, article):
        runs = json.loads(run(cli, "cluster", "run", path, "--json", "--quiet", "--no-figures",
                              "--out", os.path.join(work, "run")).stdout)
        orders = os.path.join(work, "orders.txt")
        for i, layout in enumerate(runs["layouts"]):
            with open(orders, "w") as f:
                f.write("# best and worst of layout %d\n%s\n\n%s\n" % (
                    i + 1, "".join(layout["best_order"]), " ".join(layout["worst_order"])))
            out = os.path.join(work, "sim-%d" % i)
            one = json.loads(run(cli, "cluster", "simulate", path, "--layout", str(i + 1), "--order",
                                 "".join(layout["best_order"]), "--json", "--quiet", "--out", out).stdout)
            if one["lot_time"] != layout["min_lot_time"] or one["lot_time_ticks"] != layout["min_lot_time_ticks"]:
                sys.exit(f"FAIL: layout {i + 1}: simulate gives {one['lot_time']}, run {layout['min_lot_time']}")
            if max(w["done"] for w in one["wafers"]) != one["lot_time"]:
                sys.exit("FAIL: the last wafer's done time is not the lot time")
            for name in ("result.json", "wafers.csv", "utilisation.csv", "gantt_events.csv", "gantt.png", "report.pdf"):
                if not os.path.isfile(os.path.join(out, name)):
                    sys.exit(f"FAIL: simulate did not write {name}")
            listing = os.path.join(work, "list-%d" % i)
            many = json.loads(run(cli, "cluster", "simulate", path, "--layout", str(i + 1), "--orders", orders,
                                  "--json", "--quiet", "--no-figures", "--out", listing).stdout)
            with open(os.path.join(listing, "lots.csv")) as f:
                rows = list(csv.reader(f))[1:]
            if [r[0] for r in rows] != ["2", "4"]:
                sys.exit(f"FAIL: lots.csv lines {[r[0] for r in rows]}, expected the file's lines 2 and 4")
            times = [r["lot_time"] for r in many["results"]]
            if times != [layout["min_lot_time"], layout["max_lot_time"]]:
                sys.exit(f"FAIL: layout {i + 1}: orders file gives {times}")
    with open(os.path.join(work, "bad.txt"), "w") as f:
        f.write("1122\n112\n")
    proc = run(cli, "cluster", "simulate", small, "--orders", os.path.join(work, "bad.txt"), expect=65)
    if "bad.txt:2" not in proc.stderr or "wafers of type 2" not in proc.stderr:
        sys.exit(f"FAIL: a short order is not reported by line: {proc.stderr!r}")
    run(cli, "cluster", "simulate", small, "--layout", "3", "--order", "1122", expect=65)


SEARCH = ["--set", "recipes[0].count=3", "--set", "recipes[1].count=3", "--no-figures", "--json"]


def case_mpi(cli, src, work):
    """search-layout under mpirun -n 2, parts dealt out on demand: result.json and --json
    equal the one-process run byte for byte, only rank 0 writes, both ranks did parts."""
    if not shutil.which("mpirun"):
        print("SKIP: mpirun not found (install openmpi-bin to run the MPI layout-search test)")
        sys.exit(77)
    article = study(src, "article.json")
    for name, extra in (("all-24", []), ("range", ["--first", "5", "--count", "11"])):
        single_out, mpi_out = os.path.join(work, name + "-1"), os.path.join(work, name + "-2")
        args = ["cluster", "search-layout", article, *SEARCH, *extra]
        single = run(cli, *args, "--out", single_out, "--quiet")
        proc = run(cli, *args, "--out", mpi_out, mpi=2)
        if proc.stdout != single.stdout:
            sys.exit(f"FAIL: {name}: mpirun -n 2 differs from one process:\n{proc.stdout[:1500]}\n---\n"
                     f"{single.stdout[:1500]}")
        if read(os.path.join(single_out, "result.json")) != read(os.path.join(mpi_out, "result.json")):
            sys.exit(f"FAIL: {name}: result.json differs between mpirun -n 2 and one process")
        if proc.stderr.count("wrote ") != 1:
            sys.exit(f"FAIL: {name}: expected one 'wrote' line (rank 0 only), stderr: {proc.stderr[-2000:]}")
        with open(os.path.join(mpi_out, "processes.csv")) as f:
            ranks = list(csv.reader(f))[1:]
        if len(ranks) != 2 or sum(int(r[1]) for r in ranks) != (24 if name == "all-24" else 11):
            sys.exit(f"FAIL: {name}: parts per process {ranks}")
        result = json.loads(proc.stdout)
        if result["best_lot_time"] < result["lower_bound"]:
            sys.exit(f"FAIL: {name}: best lot time below its bound")
        if name == "all-24" and not result["complete"]:
            sys.exit("FAIL: a search over all 24 layouts is not complete")


def case_checkpoint(cli, src, work):
    """--checkpoint: a search stopped by SIGINT resumes where it stopped and ends with the
    result of an uninterrupted run; a finished checkpoint reruns nothing; the checkpoint
    of another study is refused. Also under mpirun -n 2."""
    article = study(src, "article.json")
    args = ["cluster", "search-layout", article, "--set", 'layout_search.movable_modules=["1","3","5","7","8"]',
            "--no-figures", "--json", "--quiet"]
    fresh = run(cli, *args, "--out", os.path.join(work, "fresh")).stdout
    checkpoint = os.path.join(work, "search.checkpoint")
    if os.path.exists(checkpoint):
        os.remove(checkpoint)
    proc = subprocess.Popen([cli, *args, "--out", os.path.join(work, "stopped"), "--checkpoint", checkpoint],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 600
    while time.time() < deadline and proc.poll() is None:
        if os.path.exists(checkpoint) and len(read(checkpoint).splitlines()) >= 4:
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=300)
    if proc.returncode not in (0, 130):
        sys.exit(f"FAIL: interrupted search exited {proc.returncode}: {err[-2000:]}")
    stopped_parts = len(read(checkpoint).splitlines()) - 1
    if proc.returncode == 130 and stopped_parts >= 120:
        sys.exit("FAIL: cancelled, yet every part is in the checkpoint")
    resumed = run(cli, *args, "--out", os.path.join(work, "resumed"), "--checkpoint", checkpoint).stdout
    if resumed != fresh:
        sys.exit(f"FAIL: the resumed search differs from an uninterrupted one:\n{resumed[:1200]}\n---\n{fresh[:1200]}")
    lines = read(checkpoint).splitlines()
    if len(lines) != 1 + 120:
        sys.exit(f"FAIL: checkpoint has {len(lines)} lines, expected a header and 120 parts")
    start = time.time()
    again = run(cli, *args, "--out", os.path.join(work, "again"), "--checkpoint", checkpoint).stdout
    if again != fresh:
        sys.exit("FAIL: rerun from a complete checkpoint differs")
    if len(read(checkpoint).splitlines()) != len(lines):
        sys.exit("FAIL: rerun from a complete checkpoint added parts")
    proc = run(cli, *args, "--set", "recipes[0].count=7", "--checkpoint", checkpoint, expect=65)
    if "another run" not in proc.stderr:
        sys.exit(f"FAIL: a checkpoint of another study is not refused: {proc.stderr!r}")
    print(f"resumed after {stopped_parts} of 120 parts; rerun from the complete checkpoint {time.time() - start:.1f} s")
    if shutil.which("mpirun"):
        mpi_checkpoint = os.path.join(work, "mpi.checkpoint")
        with open(mpi_checkpoint, "w") as f:
            f.write("\n".join(lines[:1 + 40]) + "\n")  # the first 40 parts done
        mpi = run(cli, *args, "--out", os.path.join(work, "mpi"), "--checkpoint", mpi_checkpoint, mpi=2).stdout
        if mpi != fresh:
            sys.exit("FAIL: mpirun -n 2 resumed from a checkpoint differs")


CASES = {"cluster_simulate": case_simulate, "cluster_mpi": case_mpi, "cluster_checkpoint": case_checkpoint}

if __name__ == "__main__":
    case, cli, src, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    CASES[case](cli, src, work)
    print(f"{case}: ok")
