#!/usr/bin/env python3
"""NumPy peer of bench_lamps: the same chain written straightforwardly with NumPy.

    lamps_numpy.py TABLE_DIR SPECTRA.csv MIN_TIME_S

TABLE_DIR holds the CIE CSVs (resources/colorimetry). SPECTRA.csv has a header
"wavelength_nm,s0,s1,..." on 380-780 nm at 1 nm. For every spectrum: CIE 1931 XYZ, CCT/Duv
(Ohno 2013: 1 % table + two 10-step cascades, triangular/parabolic), CIE 13.3 Ra and R1-R14
(the 5 nm TCS interpolated to 1 nm by the same Sprague rule as the C++ side), TM-30 Rf/Rg
with CAM02-UCS and the 1 nm CES. Prints one JSON object: the results for the first spectrum
and the timings.
"""
import json
import sys
import time

import numpy as np

C2 = 1.4388e-2


def load(path):
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return data[:, 0], data[:, 1:]


def sprague_to_1nm(values5):
    """CIE 15 Sprague interpolation of 5 nm columns (rows = wavelengths) to 1 nm."""
    c = np.array([[884, -1960, 3033, -2648, 1080, -180], [508, -540, 488, -367, 144, -24],
                  [-24, 144, -367, 488, -540, 508], [-180, 1080, -2648, 3033, -1960, 884]]) / 209.0
    y = np.vstack([c[0] @ values5[:6], c[1] @ values5[:6], values5, c[2] @ values5[-6:], c[3] @ values5[-6:]])
    n = values5.shape[0]
    out = np.empty((5 * (n - 1) + 1, values5.shape[1]))
    x = np.arange(5)[:, None] / 5.0
    for i in range(n - 1):
        p0, p1, p2, p3, p4, p5 = y[i:i + 6]
        a1 = (2 * p0 - 16 * p1 + 16 * p3 - 2 * p4) / 24
        a2 = (-p0 + 16 * p1 - 30 * p2 + 16 * p3 - p4) / 24
        a3 = (-9 * p0 + 39 * p1 - 70 * p2 + 66 * p3 - 33 * p4 + 7 * p5) / 24
        a4 = (13 * p0 - 64 * p1 + 126 * p2 - 124 * p3 + 61 * p4 - 12 * p5) / 24
        a5 = (-5 * p0 + 25 * p1 - 50 * p2 + 50 * p3 - 25 * p4 + 5 * p5) / 24
        out[5 * i:5 * i + 5] = p2 + x * (a1 + x * (a2 + x * (a3 + x * (a4 + x * a5))))
    out[-1] = values5[-1]
    return out


class Tables:
    def __init__(self, folder):
        wl, cmf = load(f"{folder}/cie1931_2deg_cmf.csv")
        self.cmf_full = cmf                                  # 360-830 nm, for Planck
        self.lam_full = wl * 1e-9
        sel = (wl >= 380) & (wl <= 780)
        self.cmf2 = cmf[sel]
        wl10, cmf10 = load(f"{folder}/cie1964_10deg_cmf.csv")
        self.cmf10 = cmf10[(wl10 >= 380) & (wl10 <= 780)]
        self.wl = np.arange(380, 781, dtype=float)
        wld, comps = load(f"{folder}/cie_d_series_components.csv")
        self.S = np.stack([np.interp(self.wl, wld, comps[:, k]) for k in range(3)], axis=1)
        wlt, tcs = load(f"{folder}/cie_tcs_13_3.csv")
        tcs1 = sprague_to_1nm(tcs)
        wlt1 = np.arange(wlt[0], wlt[-1] + 1)
        self.tcs = tcs1[(wlt1 >= 380) & (wlt1 <= 780)]
        _, self.ces = load(f"{folder}/tm30_ces99_1nm.csv")
        T = [1000.0]
        while T[-1] < 100000.0 * 1.01:
            T.append(T[-1] * 1.01)
        self.T = np.array(T[:-1])
        self.uvT = self.planck_uv(self.T)

    def planck_uv(self, T):
        lam = self.lam_full[None, :]
        m = 1.0 / (lam ** 5 * np.expm1(C2 / (lam * np.asarray(T)[:, None])))
        XYZ = m @ self.cmf_full
        return uv60(XYZ)


def uv60(XYZ):
    X, Y, Z = XYZ[..., 0], XYZ[..., 1], XYZ[..., 2]
    d = X + 15 * Y + 3 * Z
    return np.stack([4 * X / d, 6 * Y / d], axis=-1)


def cct_ohno(t, uv):
    d = np.hypot(*(t.uvT - uv).T)
    i = int(np.argmin(d))
    lo, hi = t.T[i - 1], t.T[i + 1]
    for _ in range(2):
        Ts = lo * (hi / lo) ** (np.arange(11) / 10.0)
        uvs = t.planck_uv(Ts)
        ds = np.hypot(*(uvs - uv).T)
        j = int(np.argmin(ds[1:-1])) + 1
        lo, mid, hi = Ts[j - 1], Ts[j], Ts[j + 1]
        u0, u1, u2 = uvs[j - 1], uvs[j], uvs[j + 1]
        d0, d1, d2 = ds[j - 1], ds[j], ds[j + 1]
    l = np.hypot(*(u2 - u0))
    x = (d0 ** 2 - d2 ** 2 + l ** 2) / (2 * l)
    Tx = lo + (hi - lo) * x / l
    vx = u0[1] + (u2[1] - u0[1]) * x / l
    sign = 1.0 if uv[1] - vx >= 0 else -1.0
    duv = sign * np.sqrt(max(0.0, d0 ** 2 - x ** 2))
    if abs(duv) < 0.002:
        return Tx, duv
    X = (hi - mid) * (lo - hi) * (mid - lo)
    a = (lo * (d2 - d1) + mid * (d0 - d2) + hi * (d1 - d0)) / X
    b = -(lo ** 2 * (d2 - d1) + mid ** 2 * (d0 - d2) + hi ** 2 * (d1 - d0)) / X
    c = -(d0 * (hi - mid) * mid * hi + d1 * (lo - hi) * lo * hi + d2 * (mid - lo) * lo * mid) / X
    Tp = -b / (2 * a)
    return Tp, sign * (a * Tp ** 2 + b * Tp + c)


def planck(t, T):
    lam = t.wl * 1e-9
    return 1.0 / (lam ** 5 * np.expm1(C2 / (lam * T)))


def daylight(t, T, rounded):
    if T <= 7000:
        x = -4.6070e9 / T ** 3 + 2.9678e6 / T ** 2 + 0.09911e3 / T + 0.244063
    else:
        x = -2.0064e9 / T ** 3 + 1.9018e6 / T ** 2 + 0.24748e3 / T + 0.237040
    y = -3.0 * x * x + 2.87 * x - 0.275
    M = 0.0241 + 0.2562 * x - 0.7341 * y
    M1 = (-1.3515 - 1.7703 * x + 5.9114 * y) / M
    M2 = (0.0300 - 31.4424 * x + 30.0717 * y) / M
    if rounded:
        M1, M2 = np.round(M1, 3), np.round(M2, 3)
    return t.S[:, 0] + M1 * t.S[:, 1] + M2 * t.S[:, 2]


def cri(t, spd, T):
    ref = planck(t, T) if T < 5000 else daylight(t, T, True)

    def coords(s):
        XYZw = s @ t.cmf2
        XYZ = (t.tcs * s[:, None]).T @ t.cmf2 * (100.0 / XYZw[1])
        uvw, uvi = uv60(XYZw), uv60(XYZ)
        c = lambda u, v: (4 - u - 10 * v) / v
        d = lambda u, v: (1.708 * v + 0.404 - 1.481 * u) / v
        return XYZ, uvw, uvi, c(*uvw), d(*uvw), c(uvi[:, 0], uvi[:, 1]), d(uvi[:, 0], uvi[:, 1])

    XYZk, uvk, uvki, ck, dk, cki, dki = coords(spd)
    XYZr, uvr, uvri, cr, dr, _, _ = coords(ref)
    cc, dd = cr / ck * cki, dr / dk * dki
    den = 16.518 + 1.481 * cc - dd
    uk, vk = (10.872 + 0.404 * cc - 4 * dd) / den, 5.520 / den

    def UVW(Y, u, v):
        W = 25 * np.cbrt(Y) - 17
        return np.stack([13 * W * (u - uvr[0]), 13 * W * (v - uvr[1]), W], axis=1)

    dE = np.linalg.norm(UVW(XYZk[:, 1], uk, vk) - UVW(XYZr[:, 1], uvri[:, 0], uvri[:, 1]), axis=1)
    R = 100 - 4.6 * dE
    return R[:8].mean(), R


M_CAT = np.array([[0.7328, 0.4296, -0.1624], [-0.7036, 1.6975, 0.0061], [0.0030, 0.0136, 0.9834]])
M_HPE_CATINV = np.array([[0.7409792, 0.2180250, 0.0410058], [0.2853532, 0.6242014, 0.0904454],
                         [-0.0096280, -0.0056980, 1.0153260]])


def cam02ucs(XYZ, XYZw):
    LA, Yb, c, Nc = 100.0, 20.0, 0.69, 1.0
    k = 1 / (5 * LA + 1)
    FL = 0.2 * k ** 4 * 5 * LA + 0.1 * (1 - k ** 4) ** 2 * np.cbrt(5 * LA)
    n = Yb / XYZw[1]
    Nbb = 0.725 * (1 / n) ** 0.2
    z = 1.48 + np.sqrt(n)
    gain = XYZw[1] / (M_CAT @ XYZw)

    def compress(xyz):
        p = (M_HPE_CATINV @ (gain[:, None] * (M_CAT @ xyz.T))).T
        f = (FL * np.abs(p) / 100) ** 0.42
        return np.sign(p) * 400 * f / (27.13 + f) + 0.1

    rgb = compress(np.atleast_2d(XYZ))
    rgbw = compress(XYZw[None, :])[0]
    Aw = (2 * rgbw[0] + rgbw[1] + rgbw[2] / 20 - 0.305) * Nbb
    a = rgb[:, 0] - 12 * rgb[:, 1] / 11 + rgb[:, 2] / 11
    b = (rgb[:, 0] + rgb[:, 1] - 2 * rgb[:, 2]) / 9
    h = np.mod(np.arctan2(b, a), 2 * np.pi)
    A = (2 * rgb[:, 0] + rgb[:, 1] + rgb[:, 2] / 20 - 0.305) * Nbb
    J = 100 * (A / Aw) ** (c * z)
    et = 0.25 * (np.cos(h + 2) + 3.8)
    t = 50000 / 13 * Nc * Nbb * et * np.hypot(a, b) / (rgb[:, 0] + rgb[:, 1] + 21 / 20 * rgb[:, 2])
    C = t ** 0.9 * np.sqrt(J / 100) * (1.64 - 0.29 ** n) ** 0.73
    M = C * FL ** 0.25
    Mp = np.log1p(0.0228 * M) / 0.0228
    return np.stack([1.7 * J / (1 + 0.007 * J), Mp * np.cos(h), Mp * np.sin(h)], axis=1)


def tm30(t, spd, T):
    if T < 4000:
        ref = planck(t, T)
    elif T <= 5000:
        p, d = planck(t, T), daylight(t, T, False)
        m = (T - 4000) / 1000
        ref = (1 - m) * p / (p @ t.cmf2[:, 1]) + m * d / (d @ t.cmf2[:, 1])
    else:
        ref = daylight(t, T, False)

    def jab(s):
        XYZw = s @ t.cmf10
        k = 100 / XYZw[1]
        XYZ = (t.ces * s[:, None]).T @ t.cmf10 * k
        return cam02ucs(XYZ, XYZw * k)

    jt, jr = jab(spd), jab(ref)
    dE = np.linalg.norm(jt - jr, axis=1)
    rf = lambda de: 10 * np.log(np.exp((100 - 6.73 * de) / 10) + 1)
    hbin = np.minimum(15, (np.mod(np.arctan2(jr[:, 2], jr[:, 1]), 2 * np.pi) / (2 * np.pi / 16)).astype(int))
    at = np.array([jt[hbin == j, 1:].mean(axis=0) for j in range(16)])
    ar = np.array([jr[hbin == j, 1:].mean(axis=0) for j in range(16)])
    area = lambda p: 0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - p[:, 1] * np.roll(p[:, 0], -1))
    return rf(dE.mean()), 100 * area(at) / area(ar)


UMOL_PER_J_NM = 1e-9 / (6.62607015e-34 * 299792458.0) / 6.02214076e23 * 1e6  # CODATA 2018


def photons(nm, spd, Y):
    """Photon shares of the 400–780 nm flux and PPFD per klx: ∫ Φ λ dλ exact for Φ linear
    between samples (Simpson per interval), the bands' edges on the 1 nm grid."""
    a, b, fa, fb = nm[:-1], nm[1:], spd[:-1], spd[1:]
    seg = (b - a) / 6 * (fa * a + (fa + fb) * (a + b) + fb * b)
    band = lambda lo, hi: seg[(a >= lo) & (b <= hi)].sum()
    par, total = band(400, 700), band(400, 780)
    return {"par_fraction": float(par / total), "ppfd_per_klx": float(1000 * UMOL_PER_J_NM * par / (683.0 * Y))}


def analyse(t, spd, nm):
    XYZ = spd @ t.cmf2
    T, duv = cct_ohno(t, uv60(XYZ))
    Ra, R = cri(t, spd, T)
    Rf, Rg = tm30(t, spd, T)
    return {"cct_K": float(T), "duv": float(duv), "Ra": float(Ra), "R": [float(r) for r in R],
            "Rf": float(Rf), "Rg": float(Rg), **photons(nm, spd, XYZ[1])}


def main():
    folder, spectra_path, min_time = sys.argv[1], sys.argv[2], float(sys.argv[3])
    t = Tables(folder)
    nm, spectra = load(spectra_path)
    first = analyse(t, spectra[:, 0], nm)
    # Single spectrum, repeated until min_time has passed.
    runs, start = 0, time.perf_counter()
    while True:
        analyse(t, spectra[:, 0], nm)
        runs += 1
        elapsed = time.perf_counter() - start
        if elapsed >= min_time and runs >= 3:
            break
    single = elapsed / runs
    start = time.perf_counter()
    for k in range(spectra.shape[1]):
        analyse(t, spectra[:, k], nm)
    batch = time.perf_counter() - start
    print(json.dumps({"numpy": np.__version__, "first": first, "seconds_per_spectrum": single,
                      "batch_spectra": spectra.shape[1], "batch_seconds": batch}))


if __name__ == "__main__":
    main()
