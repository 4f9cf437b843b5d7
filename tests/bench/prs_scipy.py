#!/usr/bin/env python3
"""Peer of bench_prs: the same contact-point solve (two helicoids, collinear normals, the
connecting vector along them) with scipy.optimize.least_squares (MINPACK's
Levenberg–Marquardt, method='lm'), for the published standard PRS's screw–roller flank.

Prints: "<solves per second> <x> <y> <z>" of the contact on the screw.
"""
import math
import sys
import time

import numpy as np
from scipy.optimize import least_squares

P = 2.0
ALPHA = math.pi / 4
T = math.tan(ALPHA)


def screw_flank(rho, theta):
    # Screw: 5 starts right hand, tooth 0.82 mm thick on d = 19.5, the tooth on the +x side
    # of the roller's right flank, facing −x.
    h = 5 * P / (2 * math.pi)
    t = 0.41 - (rho - 9.75) * T
    x = P - t + h * theta
    dx = T
    return np.array([x, rho * math.cos(theta), rho * math.sin(theta)]), \
        np.array([dx, math.cos(theta), math.sin(theta)]), np.array([h, -rho * math.sin(theta), rho * math.cos(theta)]), -1


def roller_flank(rho, theta):
    # Roller 0 (axis at y = a = 13): 1 start right hand, arc flank R = r/sin 45°, tooth 0.99.
    h = P / (2 * math.pi)
    R, r, half = 3.25 / math.sin(ALPHA), 3.25, 0.495
    xc, rc = half - R * math.cos(ALPHA), r - R * math.sin(ALPHA)
    u = rho - rc
    w = math.sqrt(R * R - u * u)
    x = P / 2 - h * math.pi + xc + w + h * theta
    dx = -u / w
    return np.array([x, 13.0 + rho * math.cos(theta), rho * math.sin(theta)]), \
        np.array([dx, math.cos(theta), math.sin(theta)]), np.array([h, -rho * math.sin(theta), rho * math.cos(theta)]), 1


def normal(d_rho, d_theta, facing):
    n = np.cross(d_rho, d_theta)
    n /= np.linalg.norm(n)
    return n if n[0] * facing > 0 else -n


def residuals(v):
    pa, ra, ta, fa = screw_flank(v[0], v[1])
    pb, rb, tb, fb = roller_flank(v[2], v[3])
    na, nb = normal(ra, ta, fa), normal(rb, tb, fb)
    e1 = ra / np.linalg.norm(ra)
    e2 = np.cross(na, e1)
    d = pb - pa
    return [d @ e1, d @ e2, 3.25 * (nb @ e1), 3.25 * (nb @ e2)]


def solve():
    return least_squares(residuals, [9.75, 0.0, 3.25, math.pi], method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15)


def main():
    result = solve()
    count, start = 0, time.perf_counter()
    while time.perf_counter() - start < float(sys.argv[1]) if len(sys.argv) > 1 else 1.0:
        solve()
        count += 1
    rate = count / (time.perf_counter() - start)
    point = screw_flank(result.x[0], result.x[1])[0]
    print(f"{rate:.1f} {point[0]:.9f} {point[1]:.9f} {point[2]:.9f}")


if __name__ == "__main__":
    main()
