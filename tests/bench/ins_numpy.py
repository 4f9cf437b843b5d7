#!/usr/bin/python3
"""NumPy peer of bench_ins: the same 8-state platform-model Kalman filter (Euler
discretisation Φ = I + F T, Qd = Qc T, the article's matrix (11)) run over the same
per-step contexts and GPS velocity measurements.

    ins_numpy.py DATA.json  ->  prints one JSON line {"seconds": ..., "final_dVE": ...}

DATA.json (written by bench_ins): step, R (m²/s²), mu (1/s), Qc (8x8), P0 (8x8),
context [[g, R_earth, aE, aN, tan_lat] per step], measurements [[step, zE, zN], ...].
"""
import json
import sys
import time

import numpy as np


def main():
    with open(sys.argv[1]) as f:
        d = json.load(f)
    T = d["step"]
    Qd = np.array(d["Qc"]) * T
    P = np.array(d["P0"])
    x = np.zeros(8)
    H = np.zeros((2, 8))
    H[0, 0] = H[1, 1] = 1.0
    R = np.eye(2) * d["R"]
    mu = d["mu"]
    context = d["context"]
    measurements = {int(m[0]): np.array(m[1:3]) for m in d["measurements"]}
    I = np.eye(8)
    start = time.perf_counter()
    F = np.zeros((8, 8))
    for k in range(len(context)):
        if k > 0:
            g, Re, aE, aN, tl = context[k - 1]
            F[:] = 0.0
            F[0, 3] = -g
            F[0, 4] = aN
            F[1, 2] = g
            F[1, 4] = -aE
            F[2, 1] = -1.0 / Re
            F[3, 0] = 1.0 / Re
            F[4, 0] = tl / Re
            for i in range(3):
                F[2 + i, 5 + i] = 1.0
                F[5 + i, 5 + i] = -mu
            Phi = I + F * T
            x = Phi @ x
            P = Phi @ P @ Phi.T + Qd
            P = 0.5 * (P + P.T)
        z = measurements.get(k)
        if z is not None:
            u = z - H @ x
            S = H @ P @ H.T + R
            K = P @ H.T @ np.linalg.inv(S)
            x = x + K @ u
            IKH = I - K @ H
            P = IKH @ P @ IKH.T + K @ R @ K.T
            P = 0.5 * (P + P.T)
    seconds = time.perf_counter() - start
    print(json.dumps({"seconds": seconds, "final_dVE": float(x[0])}))


if __name__ == "__main__":
    main()
