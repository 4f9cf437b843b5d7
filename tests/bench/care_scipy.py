#!/usr/bin/env python3
"""Python peer of bench_care: time scipy.linalg.solve_continuous_are on the CARE cases
that bench_care wrote (same matrices, bit for bit).

    care_scipy.py [--min-time SECONDS] [--table] CASES.json

Writes JSON to stdout: {"scipy": version, "numpy": version, "results": [{"n", "median_ms",
"repeats", "relative_residual", "X"}, ...]} in the order of the cases; --table prints a
human-readable table instead. Timing: median of at least 5 calls and at least --min-time
seconds, after one warm-up call, as in bench_care.
"""
import argparse
import json
import statistics
import sys
import time

try:
    import numpy as np
    import scipy
    from scipy.linalg import solve_continuous_are
except ImportError as error:  # e.g. a virtual environment's python3 without scipy
    sys.exit(f"care_scipy.py: {error}; run it with an interpreter that has scipy "
             f"(Debian: /usr/bin/python3 with python3-scipy; bench_care --python EXE)")


def relative_residual(A, B, Q, R, X):
    """Same definition as verstak::CareSolution::relativeResidual."""
    G = B @ np.linalg.solve(R, B.T)
    AtX, XA, XGX = A.T @ X, X @ A, X @ G @ X
    scale = sum(np.linalg.norm(M) for M in (AtX, XA, XGX, Q))
    return float(np.linalg.norm(AtX + XA - XGX + Q) / scale)


def median_ms(call, min_time):
    call()  # warm-up
    times = []
    start = time.perf_counter()
    while len(times) < 5 or (time.perf_counter() - start < min_time and len(times) < 100000):
        t0 = time.perf_counter()
        call()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e3, len(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", help="JSON file written by bench_care")
    parser.add_argument("--min-time", type=float, default=0.3)
    parser.add_argument("--table", action="store_true", help="print a table instead of JSON")
    args = parser.parse_args()

    with open(args.cases) as f:
        cases = json.load(f)["cases"]
    results = []
    for case in cases:
        A, B, Q, R = (np.array(case[key], dtype=float, ndmin=2) for key in "ABQR")
        X = solve_continuous_are(A, B, Q, R)
        ms, repeats = median_ms(lambda: solve_continuous_are(A, B, Q, R), args.min_time)
        results.append({"n": case["n"], "median_ms": ms, "repeats": repeats,
                        "relative_residual": relative_residual(A, B, Q, R, X), "X": X.tolist()})

    if args.table:
        print(f"# scipy {scipy.__version__} solve_continuous_are")
        print(f"# {'n':>4} {'scipy_ms':>12} {'relres':>10} {'repeats':>8}")
        for r in results:
            print(f"  {r['n']:>4} {r['median_ms']:>12.4f} {r['relative_residual']:>10.2e} {r['repeats']:>8}")
    else:
        json.dump({"scipy": scipy.__version__, "numpy": np.__version__, "results": results}, sys.stdout)
        sys.stdout.write("\n")


if __name__ == "__main__":
    main()
