#!/usr/bin/env python3
"""Start-up of the workbench as a user meets it: the real binary under X (Xvfb in CI),
fresh settings, every tab with its example loaded. The window must be exposed with
every tab's example loaded and none run but (perhaps) the tab in view; the time from exec
to the first exposed window (and from main()) is printed for the log, not asserted.

    check_startup.py VERSTAK_EXE WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys
import time


def main():
    exe, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    env = dict(os.environ, VERSTAK_STARTUP_REPORT="quit", QT_QPA_PLATFORM="xcb", HOME=work,
               XDG_CONFIG_HOME=os.path.join(work, "config"), XDG_DATA_HOME=os.path.join(work, "data"),
               LC_ALL="C.UTF-8", LANG="C.UTF-8")
    walls, exposed = [], []
    for attempt in range(3):
        started = time.perf_counter()
        process = subprocess.Popen([exe], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        report, wall = None, None
        for line in process.stdout:  # the line is printed (and flushed) at the first expose
            if line.startswith("verstak-startup "):
                wall = (time.perf_counter() - started) * 1e3
                report = json.loads(line[len("verstak-startup "):])
        stderr = process.stderr.read()
        if process.wait(timeout=300) != 0:
            sys.exit(f"verstak exited with {process.returncode}: {stderr[-2000:]}")
        if report is None:
            sys.exit(f"no start-up report (window never exposed?); stderr: {stderr[-2000:]}")
        tabs = report["tabs"]
        if len(tabs) < 5:
            sys.exit(f"only {len(tabs)} tabs: {tabs}")
        for tab in tabs:
            if not tab["study"]:
                sys.exit(f"tab {tab['domain']} has no example loaded at start-up")
            if not tab["current"] and (tab["has_output"] or tab["running"]):
                sys.exit(f"tab {tab['domain']} ran its example before it was shown")
        walls.append(wall)
        exposed.append(report["exposed_ms"])
        print(f"start-up {attempt + 1}: first window exposed {wall:.0f} ms after exec "
              f"({report['exposed_ms']:.0f} ms after main(); load average {os.getloadavg()[0]:.1f}); "
              f"tabs: {', '.join(t['domain'] + ('*' if t['current'] else '') for t in tabs)}")
    print(f"start-up: best of 3, first window exposed {min(walls):.0f} ms after exec "
          f"({min(exposed):.0f} ms after main())")


if __name__ == "__main__":
    main()
