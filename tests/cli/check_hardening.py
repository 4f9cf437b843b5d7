#!/usr/bin/env python3
"""Bad input against the real verstak-cli (issue 13): every case asserts the exit code,
that stderr is one short line naming the file and the field or line, and that memory
stays bounded (peak RSS of the process, under an address-space limit so that a runaway
cannot take the machine).

usage: check_hardening.py CASE CLI SOURCE_DIR WORK_DIR
"""
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import threading
import time

DOMAINS = {
    "sdre": "resources/studies/sdre/article.json",
    "lamps": "resources/studies/lamps/article.json",
    "dock": "resources/studies/dock/network.json",
    "cluster": "resources/studies/cluster/small.json",
    "column": "resources/studies/column/article.json",
}
BAD_INPUT, RUN_FAILED, USAGE, CANCELLED = 65, 70, 64, 130
# AddressSanitizer reserves terabytes of shadow address space at start-up, so an address-
# space limit kills a sanitized CLI before main(); scripts/sanitize sets ASAN_OPTIONS, and
# there the memory bound is left to the RSS check, with room for ASan's shadow memory and
# quarantine (the normal build keeps both bounds at their tight values).
SANITIZED = "ASAN_OPTIONS" in os.environ
# Peak resident memory any refusal may take (a normal start of the CLI is ~150 MB).
REFUSAL_RSS_MB = 1200 if SANITIZED else 400
ADDRESS_SPACE_LIMIT = 8 << 30


def fail(message):
    sys.exit("FAIL: " + message)


def limit_address_space():
    if not SANITIZED:
        resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE_LIMIT, ADDRESS_SPACE_LIMIT))


class Result:
    def __init__(self, code, stdout, stderr, rss_mb, seconds):
        self.code, self.stdout, self.stderr, self.rss_mb, self.seconds = code, stdout, stderr, rss_mb, seconds


def run(cli, args, expect, cwd=None, timeout=300, rss_mb=REFUSAL_RSS_MB, env=None, on_start=None):
    """Run the CLI with `args` (str or bytes); check the exit code and its own peak RSS."""
    started = time.monotonic()
    proc = subprocess.Popen([cli, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=cwd,
                            preexec_fn=limit_address_space, env=env)
    output = {}

    def drain(name, stream):
        output[name] = stream.read()

    readers = [threading.Thread(target=drain, args=(n, s)) for n, s in (("out", proc.stdout), ("err", proc.stderr))]
    for r in readers:
        r.start()
    if on_start:
        on_start(proc)
    # wait4, not wait: the rusage of this one child, not the maximum over all of them.
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            break
        if time.monotonic() - started > timeout:
            proc.kill()
            os.wait4(proc.pid, 0)
            fail(f"{show(args)} did not finish within {timeout} s")
        time.sleep(0.01)
    proc.returncode = os.waitstatus_to_exitcode(status)
    for r in readers:
        r.join()
    peak = usage.ru_maxrss / 1024.0
    res = Result(proc.returncode, output["out"].decode("utf-8", "replace"), output["err"].decode("utf-8", "replace"),
                 peak, time.monotonic() - started)
    if expect is not None and res.code != expect:
        fail(f"{show(args)} exited {res.code}, expected {expect}\nstderr: {res.stderr[-2000:]}")
    if rss_mb is not None and peak > rss_mb:
        fail(f"{show(args)} peaked at {peak:.0f} MB resident, more than {rss_mb} MB")
    return res


def show(args):
    return " ".join(a.decode("utf-8", "backslashreplace") if isinstance(a, bytes) else a for a in args)[:300]


def error_line(res, *needles, max_length=400):
    """stderr's last line: starts with 'verstak-cli: error:', is short, contains the needles."""
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    if not lines:
        fail("nothing on stderr")
    line = lines[-1]
    if not line.startswith("verstak-cli: error: "):
        fail(f"expected 'verstak-cli: error: ...', found {line[:300]!r}")
    if len(line) > max_length:
        fail(f"the error line has {len(line)} characters (more than {max_length}): {line[:200]}...")
    for needle in needles:
        if needle not in line:
            fail(f"the error line does not contain {needle!r}: {line}")
    return line


def study(src, domain):
    with open(os.path.join(src, DOMAINS[domain]), encoding="utf-8") as f:
        return json.load(f)


def write_study(work, name, content):
    path = os.path.join(work, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write(content if isinstance(content, str) else json.dumps(content, indent=1, ensure_ascii=False))
    return path


def case_utf8(cli, src, work):
    """Defect 1: a non-UTF-8 --set value aborted (SIGABRT) in every domain; non-UTF-8 file
    names could not be opened, --out wrote elsewhere."""
    for domain, path in DOMAINS.items():
        res = run(cli, [domain, "run", os.path.join(src, path), "--set", b"name=\xff\xfe", "--no-figures"], BAD_INPUT)
        error_line(res, "--set name", "not UTF-8")
    # A study whose name is not UTF-8, written to a directory whose name is not UTF-8.
    os.makedirs(work, exist_ok=True)
    name = os.path.join(os.fsencode(work), b"st\xff.json")
    shutil.copy(os.path.join(src, DOMAINS["sdre"]), name)
    run(cli, ["sdre", "run", name, "--no-figures", "--quiet"], 0, cwd=work)
    if not os.path.isfile(os.path.join(os.fsencode(work), b"st\xff-sdre", b"result.json")):
        fail("the default output directory 'st\\xff-sdre' was not written by its bytes")
    out = os.path.join(os.fsencode(work), b"o\xff")
    shutil.rmtree(out, ignore_errors=True)
    run(cli, ["sdre", "run", name, "--out", out, "--quiet"], 0)
    for f in (b"result.json", b"report.pdf", b"x_t.png"):
        if not os.path.isfile(os.path.join(out, f)):
            fail(f"--out o\\xff: {f.decode()} is missing")
    leftovers = [e for e in os.listdir(out) if e.startswith(b".")]
    if leftovers:
        fail(f"staging left in the output directory: {leftovers}")
    spectrum = os.path.join(os.fsencode(work), b"sp\xff.csv")
    shutil.copy(os.path.join(src, "tests/fuzz/corpus/lamps_spectrum/plain.csv"), spectrum)
    run(cli, ["lamps", "analyze", spectrum, "--out", os.path.join(out, b"lamp"), "--no-figures", "--quiet"], 0)
    # A study file with invalid UTF-8 inside a string: refused with line and column.
    bad = os.path.join(work, "bad_utf8.json")
    with open(os.path.join(src, DOMAINS["sdre"]), "rb") as f:
        content = f.read().replace(b'"name": "', b'"name": "\xff', 1)
    with open(bad, "wb") as f:
        f.write(content)
    error_line(run(cli, ["sdre", "run", bad], BAD_INPUT), "bad_utf8.json:", "UTF-8")


def case_numbers(cli, src, work):
    """Defect 3: 1e400 and a 100 000-digit number gave exit 70 with the JSON library's
    text; defect 8: 2^64 - 1 was read as -1."""
    os.makedirs(work, exist_ok=True)
    text = json.dumps(study(src, "sdre"), indent=1)
    overflow = write_study(work, "overflow.json", text.replace('"horizon_s": 5', '"horizon_s": 1e400'))
    line = next(i for i, l in enumerate(text.splitlines(), 1) if '"horizon_s"' in l)
    error_line(run(cli, ["sdre", "run", overflow], BAD_INPUT), f"overflow.json:{line}:", "horizon_s", "out of range")
    digits = write_study(work, "digits.json", text.replace('"horizon_s": 5', '"horizon_s": ' + "9" * 100000))
    error_line(run(cli, ["sdre", "run", digits], BAD_INPUT), "digits.json:", "horizon_s", "out of range")
    uint64 = write_study(work, "uint64.json", text.replace('"samples": 501', '"samples": 18446744073709551615'))
    error_line(run(cli, ["sdre", "run", uint64], BAD_INPUT), "uint64.json", "samples", "18446744073709551615")
    for domain, path in DOMAINS.items():
        error_line(run(cli, [domain, "run", os.path.join(src, path), "--set", "name=1e400"], BAD_INPUT),
                   "--set name", "out of range")
    s = study(src, "sdre")
    s["x0"] = "@DEEP@"
    deep = write_study(work, "deep.json", json.dumps(s).replace('"@DEEP@"', "[" * 100000 + "]" * 100000))
    error_line(run(cli, ["sdre", "run", deep], BAD_INPUT), "deep.json:", "x0", "nested deeper")


def case_files(cli, src, work):
    """Defect 4: /dev/zero or a huge file was read until memory ran out; defect 7: a Dock
    csv_file that is a directory, empty or /dev/null was taken as 'no measurements'."""
    os.makedirs(work, exist_ok=True)
    fifo = os.path.join(work, "fifo.json")
    if os.path.exists(fifo):
        os.remove(fifo)
    os.mkfifo(fifo)
    huge = os.path.join(work, "huge.json")
    with open(huge, "wb") as f:
        f.truncate(3 << 30)  # sparse: 3 GiB of zeros on no disk
    for path, needle in (("/dev/zero", "character device"), (work, "directory"), (fifo, "FIFO"),
                         (huge, "more than"), (os.path.join(work, "missing.json"), "no such file")):
        res = run(cli, ["sdre", "run", path], BAD_INPUT, timeout=20)
        error_line(res, path, needle)
    error_line(run(cli, ["lamps", "analyze", "/dev/zero"], BAD_INPUT, timeout=20), "/dev/zero", "spectrum")
    error_line(run(cli, ["lamps", "analyze", huge], BAD_INPUT, timeout=20), "huge.json", "more than")
    empty = os.path.join(work, "empty.csv")
    open(empty, "w").close()
    network = os.path.join(src, DOMAINS["dock"])
    for path, needle in (("/dev/zero", "character device"), ("/dev/null", "character device"), (work, "directory"),
                         (fifo, "FIFO"), (empty, "no measured angles")):
        res = run(cli, ["dock", "run", network, "--set", f"measured_angles={{\"csv_file\": \"{path}\"}}"], BAD_INPUT,
                  timeout=20)
        error_line(res, os.path.basename(path) if path != work else path, needle)
    os.remove(huge)
    os.remove(fifo)


def case_messages(cli, src, work):
    """Defect 8: error lines echoed the whole bad value (up to 1 MB)."""
    os.makedirs(work, exist_ok=True)
    s = study(src, "sdre")
    s["controllers"] = ["z" * 1_000_000]
    path = write_study(work, "long_value.json", s)
    error_line(run(cli, ["sdre", "run", path], BAD_INPUT), "long_value.json", "controllers[0]", max_length=300)
    s = study(src, "sdre")
    s["plant"]["f"] = ["x1 +* " + "y" * 1_000_000]
    path = write_study(work, "long_expression.json", s)
    error_line(run(cli, ["sdre", "run", path], BAD_INPUT), "long_expression.json", "plant.f[0]", max_length=400)
    res = run(cli, ["sdre", "run", os.path.join(src, DOMAINS["sdre"]), "--set", "x" * 100_000 + ".y=1"], BAD_INPUT)
    error_line(res, "--set", max_length=300)


def case_help(cli, src, work):
    """Defect 8: --help listed --threads twice."""
    res = run(cli, ["--help"], 0)
    synopses = [l for l in res.stdout.splitlines() if any(l.startswith("      " + d + " ") for d in DOMAINS)]
    if len(synopses) < len(DOMAINS):
        fail(f"--help has {len(synopses)} command synopses")
    for line in synopses:
        for option in ("--threads", "--first", "--count", "--power"):
            if line.count(option) > 1:
                fail(f"--help lists {option} twice: {line.strip()}")
    if "--allow-large" not in res.stdout:
        fail("--help does not mention --allow-large")


def refused(cli, src, domain, sets, *needles, study_path=None, command="run", extra=()):
    """`domain run` with --set assignments: exit 65, the field named, memory bounded."""
    args = [domain, command, study_path or os.path.join(src, DOMAINS[domain]), *extra]
    for assignment in sets:
        args += ["--set", assignment]
    return error_line(run(cli, args, BAD_INPUT, timeout=120), *needles)


def case_limits(cli, src, work):
    """Defect 5: sizes without upper bounds multiplied memory or time; defect 7: 1e308
    passed validation and put NaN/null into result.json; defect 8: errors raised during the
    run did not name the file, zero-size Dock blocks were accepted, --count 0 exited 0."""
    os.makedirs(work, exist_ok=True)
    small = os.path.join(src, "resources/studies/cluster/small.json")
    refused(cli, src, "cluster", ["tool.clusters[0].ports=30000"], "small.json", "tool.clusters[0].ports",
            "expected 2…64, found 30000")
    refused(cli, src, "cluster", ["schedule_search.histogram_bins=10000000"], "schedule_search.histogram_bins",
            "10000000")
    refused(cli, src, "cluster", ["recipes[0].type=" + "t" * 100000], "recipes[0].type", "at most 100 characters")
    refused(cli, src, "cluster", ["recipes[0].count=1000000"], "small.json", "recipes[0].count")
    refused(cli, src, "cluster", ["schedule_search.threads=100000"], "schedule_search.threads")
    refused(cli, src, "cluster", [], "--count", command="search-layout", extra=["--count", "0"])
    refused(cli, src, "cluster", [], "--threads", study_path=small, extra=["--threads", "100000"])
    # The lot of the article is 6435 orders; 60 wafers of 4 types is ~10^33 launch orders.
    refused(cli, src, "cluster", ["recipes[0].count=15", "recipes[1].count=15", "schedule_search.exhaustive_limit=1000",
                                  "schedule_search.restarts=1000000", "schedule_search.local_search_evaluations=1000000"],
            "schedule_search.restarts", "--allow-large", study_path=small)
    refused(cli, src, "cluster", ["recipes[0].count=15", "recipes[1].count=15",
                                  "schedule_search.exhaustive_limit=1000000000"],
            "schedule_search.exhaustive_limit", "--allow-large", study_path=small)
    column = os.path.join(src, DOMAINS["column"])
    refused(cli, src, "column", ["sample_s=1e-6"], "sample_s", "expected 0.01…60")
    refused(cli, src, "column", ["scenario.duration_s=1e30"], "scenario.duration_s")
    refused(cli, src, "column", ["columns[1].drum_holdup_kmol=1e308"], "columns[1].drum_holdup_kmol")
    refused(cli, src, "column", ["scenario.duration_s=2592000", "sample_s=0.01"], "article.json", "scenario.duration_s",
            "controller samples", "--allow-large")
    refused(cli, src, "column", ["scenario.duration_s=2592000", "record_s=1", "sample_s=1"], "record_s",
            "of memory", "--allow-large")
    refused(cli, src, "column", ["columns[1].steam_header_MPa=1e308"], "columns[1].steam_header_MPa")
    isolated = os.path.join(src, "resources/studies/dock/isolated.json")
    refused(cli, src, "dock", ["pose_error.gamma_arcsec=1e308"], "isolated.json", "pose_error.gamma_arcsec",
            study_path=isolated)
    refused(cli, src, "dock", ["instrument.delta_T_arcsec=1e308"], "instrument.delta_T_arcsec")
    refused(cli, src, "dock", ["blocks[0].size_m=[12, 0, 8]"], "blocks[0].size_m[1]", "positive")
    refused(cli, src, "dock", ["pose.a_m=1e308"], "pose.a_m")
    refused(cli, src, "dock", ["monte_carlo={\"max_trials\": 100000000}"], "monte_carlo.max_trials", "--allow-large")
    refused(cli, src, "dock", ['measured_angles={"csv": "P1,T1,1e308,0\\n"}'], "measured_angles.csv:1", "A_deg")
    # A 10 MB one-line CSV: refused without building millions of cells.
    line = os.path.join(work, "one_line.csv")
    with open(line, "w") as f:
        f.write("P1" + "," * 10_000_000 + "\n")
    refused(cli, src, "dock", [f'measured_angles={{"csv_file": "{line}"}}'], "one_line.csv:1", "expected 4 columns")
    # Errors raised while running name the study file too.
    feed_step = os.path.join(src, "resources/studies/column/feed_step.json")
    res = run(cli, ["column", "run", feed_step, "--set", "columns[1].steam_header_MPa=0.05", "--no-figures"],
              None, timeout=300, rss_mb=None)
    if res.code not in (0, BAD_INPUT, RUN_FAILED):
        fail(f"column run with a weak steam header exited {res.code}")
    if res.code != 0:
        error_line(res, "feed_step.json")


def case_threads(cli, src, work):
    """Defect 2: a thread the system could not create aborted the run (SIGABRT)."""
    os.makedirs(work, exist_ok=True)
    article = os.path.join(src, "resources/studies/cluster/article.json")
    limit = 1_000_000 * 1024  # ulimit -v 1000000: 200 thread stacks of 8 MiB do not fit

    if SANITIZED:
        print("note: no address-space limit under AddressSanitizer; the thread cap is checked by the normal build")
        return

    def small_address_space():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    proc = subprocess.run([cli, "cluster", "run", article, "--threads", "200", "--no-figures", "--quiet",
                           "--out", os.path.join(work, "out")], capture_output=True, preexec_fn=small_address_space,
                          timeout=300)
    stderr = proc.stderr.decode("utf-8", "replace")
    if proc.returncode == 0:
        print("note: 200 threads fitted in the address space here; nothing to check")
        return
    if proc.returncode != RUN_FAILED:
        fail(f"--threads 200 in 1 GB of address space exited {proc.returncode}, expected {RUN_FAILED}: {stderr[-500:]}")
    if "thread" not in stderr:
        fail(f"the error does not say a thread could not be started: {stderr[-500:]}")


def case_signals(cli, src, work):
    """Defect 6: SIGTERM and Ctrl+C were ignored by long runs and by figure/report writing.
    Every phase stops within a second with exit 130 and leaves no file under --out."""
    os.makedirs(work, exist_ok=True)
    article = os.path.join(src, DOMAINS["column"])
    for sig in (signal.SIGTERM, signal.SIGINT):
        for phase, wait_for in (("run", "[  "), ("output", "[100%]")):
            out = os.path.join(work, f"{phase}-{sig.name}")
            shutil.rmtree(out, ignore_errors=True)
            sent = {}

            def interrupt(proc):
                # Follow the progress on stderr until the phase is reached, then signal.
                deadline = time.monotonic() + 240
                while (time.monotonic() < deadline and proc.poll() is None
                       and wait_for.encode() not in progress_log.get()):
                    time.sleep(0.02)
                if phase == "output":
                    time.sleep(0.2)  # into the figures and the report
                sent["at"] = time.monotonic()
                proc.send_signal(sig)

            progress_log = Tail()
            res = run_signalled(cli, ["column", "run", article, "--out", out], interrupt, progress_log)
            elapsed = res.finished - sent.get("at", res.finished)
            if res.code != CANCELLED:
                fail(f"{sig.name} during {phase}: exit {res.code}, expected {CANCELLED}: {res.stderr[-500:]}")
            if elapsed > 1.0:
                fail(f"{sig.name} during {phase}: {elapsed:.2f} s until exit, more than 1 s")
            left = os.listdir(out) if os.path.isdir(out) else []
            if left:
                fail(f"{sig.name} during {phase}: files left under --out: {left[:5]}")
            print(f"{sig.name} during {phase}: exit 130 after {elapsed:.2f} s, nothing under --out")


class Tail:
    """stderr of a running process, collected by a thread."""
    def __init__(self):
        self.data = b""
        self.lock = threading.Lock()

    def add(self, chunk):
        with self.lock:
            self.data += chunk

    def get(self):
        with self.lock:
            return self.data


class Finished:
    def __init__(self, code, stderr, finished):
        self.code, self.stderr, self.finished = code, stderr, finished


def run_signalled(cli, args, interrupt, log):
    proc = subprocess.Popen([cli, *args], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            preexec_fn=limit_address_space)

    def drain():
        while True:
            chunk = proc.stderr.read1(4096)
            if not chunk:
                return
            log.add(chunk)

    reader = threading.Thread(target=drain)
    reader.start()
    interrupt(proc)
    try:
        proc.wait(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        fail(f"{show(args)} did not stop within 60 s of the signal")
    finished = time.monotonic()
    reader.join()
    return Finished(proc.returncode, log.get().decode("utf-8", "replace"), finished)


def case_warnings(cli, src, work):
    """Defect 8: a power factor above 1 in 'lamps analyze' passed without a warning."""
    os.makedirs(work, exist_ok=True)
    spectrum = os.path.join(src, "tests/fuzz/corpus/lamps_spectrum/plain.csv")
    res = run(cli, ["lamps", "analyze", spectrum, "--power", "100", "--voltage", "220", "--current", "0.1",
                    "--out", os.path.join(work, "pf"), "--no-figures"], 0)
    if "verstak-cli: warning: power factor" not in res.stderr:
        fail(f"no warning about the power factor 4.5 on stderr: {res.stderr[-500:]}")


CASES = {name[5:]: f for name, f in globals().items() if name.startswith("case_")}

if __name__ == "__main__":
    if len(sys.argv) != 5 or sys.argv[1] not in CASES:
        sys.exit(__doc__ + "\ncases: " + ", ".join(CASES))
    _, case, cli_path, source_dir, work_dir = sys.argv
    CASES[case](os.path.abspath(cli_path), os.path.abspath(source_dir), os.path.abspath(work_dir))
    print(f"ok: {case}")
