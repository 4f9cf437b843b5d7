#!/usr/bin/python3
"""NumPy peer of bench_dock: the same nonlinear measurement chain of one point (network
approach, two stations) as a vectorised Monte Carlo, and the 200 x 200 placement heat map
from the closed-form first-order covariance and the intersection angle per candidate.

    dock_numpy.py PARAMS.json   ->  prints one JSON line with times and numbers

PARAMS.json (written by bench_dock): pose [a,b,c,psi,theta,gamma] (m, rad), drawing point
(m), stations [[x,y,z],[x,y,z]], limits {offset(3), attitude(3), drawing(3), angle,
station(3)}, trials, repeats, heat_repeats, grid {x_min,x_max,y_min,y_max,nx,ny,moving}.

Timing as in bench_dock: one warm-up call, then the median of `repeats` timed calls
(`heat_repeats` for the heat map).
"""
import json
import statistics
import sys
import time

import numpy as np


def rotation(yaw, pitch, roll):
    """R = Rz(psi) Ry(theta) Rx(gamma), vectorised over the leading axis."""
    cy, sy, cp, sp, cr, sr = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch), np.cos(roll), np.sin(roll)
    R = np.empty(np.shape(yaw) + (3, 3))
    R[..., 0, 0] = cy * cp
    R[..., 0, 1] = cy * sp * sr - sy * cr
    R[..., 0, 2] = cy * sp * cr + sy * sr
    R[..., 1, 0] = sy * cp
    R[..., 1, 1] = sy * sp * sr + cy * cr
    R[..., 1, 2] = sy * sp * cr - cy * sr
    R[..., 2, 0] = -sp
    R[..., 2, 1] = cp * sr
    R[..., 2, 2] = cp * cr
    return R


def monte_carlo(p):
    n = p["trials"]
    lim = p["limits"]
    rng = np.random.default_rng(12345)
    pose = np.array(p["pose"])
    drawing = np.array(p["drawing"])
    stations = np.array(p["stations"])
    u = lambda *shape: rng.uniform(-1.0, 1.0, size=(n,) + shape)
    offset = pose[:3] + u(3) * np.array(lim["offset"])
    att = pose[3:] + u(3) * np.array(lim["attitude"])
    p1 = drawing + u(3) * np.array(lim["drawing"])
    R = rotation(att[:, 0], att[:, 1], att[:, 2])
    actual = np.einsum("nij,nj->ni", R, p1) + offset
    normal = np.zeros((n, 3, 3))
    rhs = np.zeros((n, 3))
    eye = np.eye(3)
    for T in stations:
        position = T + u(3) * np.array(lim["station"])
        d = actual - position
        A = np.arctan2(d[:, 1], d[:, 0]) + u() * lim["angle"]
        phi = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1])) + u() * lim["angle"]
        direction = np.stack([np.cos(phi) * np.cos(A), np.cos(phi) * np.sin(A), np.sin(phi)], axis=1)
        P = eye - direction[:, :, None] * direction[:, None, :]
        normal += P
        rhs += P @ T
    measured = np.linalg.solve(normal, rhs[:, :, None])[:, :, 0]
    nominal = rotation(*pose[3:]) @ drawing + pose[:3]
    return measured - nominal


def heat_map(p):
    g = p["grid"]
    lim = p["limits"]
    pose = np.array(p["pose"])
    target = rotation(*pose[3:]) @ np.array(p["drawing"]) + pose[:3]
    xs = np.linspace(g["x_min"], g["x_max"], g["nx"])
    ys = np.linspace(g["y_min"], g["y_max"], g["ny"])
    X, Y = np.meshgrid(xs, ys)
    stations = np.array(p["stations"], dtype=float)
    moving = g["moving"]
    angle_var = lim["angle"] ** 2 / 3.0
    station_var = np.array(lim["station"]) ** 2 / 3.0
    shape = X.shape
    normal = np.zeros(shape + (3, 3))
    spread = np.zeros(shape + (3, 3))
    eye = np.eye(3)
    for k, T in enumerate(stations):
        if k == moving:
            pos = np.stack([X, Y, np.full(shape, T[2])], axis=-1)
        else:
            pos = np.broadcast_to(T, shape + (3,))
        d = target - pos
        rho = np.hypot(d[..., 0], d[..., 1])
        r = np.linalg.norm(d, axis=-1)
        unit = d / r[..., None]
        cA, sA = d[..., 0] / rho, d[..., 1] / rho
        cP, sP = rho / r, d[..., 2] / r
        eA = np.stack([-sA, cA, np.zeros(shape)], axis=-1)
        eP = np.stack([-sP * cA, -sP * sA, cP], axis=-1)
        P = eye - unit[..., :, None] * unit[..., None, :]
        normal += P
        spread += angle_var * ((rho ** 2)[..., None, None] * eA[..., :, None] * eA[..., None, :]
                               + (r ** 2)[..., None, None] * eP[..., :, None] * eP[..., None, :])
        spread += P @ (station_var[:, None] * P)
    inverse = np.linalg.inv(normal)
    C = inverse @ spread @ np.swapaxes(inverse, -1, -2)
    error = np.sqrt(np.trace(C, axis1=-2, axis2=-1))
    # The intersection angle of the best pair of lines of sight, as the C++ side reports it
    # per candidate; candidates under the point or with (nearly) parallel lines are empty.
    best_sine = np.full(shape, -1.0)
    angle = np.zeros(shape)
    sights = [(np.stack([X, Y, np.full(shape, T[2])], axis=-1) if k == moving else np.broadcast_to(T, shape + (3,)))
              - target for k, T in enumerate(stations)]
    for i in range(len(sights)):
        for k in range(i + 1, len(sights)):
            cross = np.linalg.norm(np.cross(sights[i], sights[k]), axis=-1)
            sine = cross / (np.linalg.norm(sights[i], axis=-1) * np.linalg.norm(sights[k], axis=-1))
            better = sine > best_sine
            best_sine = np.where(better, sine, best_sine)
            angle = np.where(better, np.arctan2(cross, np.einsum("...i,...i", sights[i], sights[k])), angle)
    under = np.hypot(target[0] - X, target[1] - Y) < 0.01
    error[(best_sine < 1e-3) | under] = np.nan
    return error, angle


def median_seconds(repeats, call):
    """Median wall time of `repeats` calls after a warm-up call, and the last result."""
    result = call()
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        result = call()
        times.append(time.perf_counter() - started)
    return statistics.median(times), result


def main():
    p = json.load(open(sys.argv[1]))
    mc_seconds, errors = median_seconds(p.get("repeats", 1), lambda: monte_carlo(p))
    heat_seconds, (error, angle) = median_seconds(p.get("heat_repeats", 1), lambda: heat_map(p))
    print(json.dumps({
        "trials": p["trials"],
        "mc_seconds": mc_seconds,
        "mc_std_mm": (errors.std(axis=0, ddof=1) * 1e3).tolist(),
        "heat_seconds": heat_seconds,
        "heat_best_mm": float(np.nanmin(error) * 1e3),
    }))


if __name__ == "__main__":
    main()
