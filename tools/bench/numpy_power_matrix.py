#!/usr/bin/env python3
"""The frequency-domain linear level in numpy: the peer of `wec power-matrix --fidelity linear
--damping optimise` (rom/frequency_domain.cpp) written independently, vectorised over all sea
states and components at once.

Same inputs as wecsph: the device file's tables (I_a, B, |X| over omega, interpolated linearly,
|X| tapering to zero over one spacing outside the table), the inertia I, stiffness K and PTO lever
r at theta_eq that `wec optimise --fidelity linear --out DIR` writes to DIR/optimum.json
(linear_coefficients; numpy does not redo the hydrostatics), the JONSWAP components on the grid of
common/waves/wave_theory.cpp (omega_i = (i0 + i) d_omega, d_omega = 3.5 wp / n, a_i = sqrt(2 S d_omega),
n = max(64, ceil(1.05 * 3.5 * (ramp + record))) for the same record), I_a and B at the largest
component. Mean power P(C) = sum 1/2 C r^2 w^2 |X a|^2 / |K - w^2 (I + I_a) + i w (B + C r^2)|^2,
maximised over log10 C by a golden-section search run on all sea states together (60
iterations, bracket: the regular-wave optimum at wp x/÷ 10^1.5, as wecsph).

Usage: /usr/bin/python3 tools/bench/numpy_power_matrix.py DEVICE.toml OPTIMUM.json
           --Hs 0.04,... --Tp 1.6,... [--gamma 3.3] [--record-periods 200] [--ramp-periods 5]
           [--repeats 7] [--compare power_matrix.json]
Prints the median wall time of the matrix (after reading the inputs) and, with --compare, the
largest relative difference of P and C from wecsph's matrix.
"""
import argparse
import json
import statistics
import time
import tomllib

import numpy as np


def jonswap_area(gamma):
    if gamma == 1.0:
        return 1.0
    x = np.linspace(0.1, 2.5, 4001)
    h = x[1] - x[0]
    sigma = np.where(x <= 1.0, 0.07, 0.09)
    f = 5 * x**-5 * np.exp(-1.25 * x**-4) * (gamma ** np.exp(-(x - 1) ** 2 / (2 * sigma**2)) - 1)
    w = np.ones_like(x) * 2
    w[1::2] = 4
    w[0] = w[-1] = 1
    return 1.0 + np.sum(f * w) * h / 3


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("device")
    ap.add_argument("optimum")
    ap.add_argument("--Hs", required=True)
    ap.add_argument("--Tp", required=True)
    ap.add_argument("--gamma", type=float, default=3.3)
    ap.add_argument("--record-periods", type=float, default=200)
    ap.add_argument("--ramp-periods", type=float, default=5)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--compare")
    a = ap.parse_args()
    with open(a.device, "rb") as f:
        hydro = tomllib.load(f)["hydrodynamics"]
    with open(a.optimum) as f:
        lc = json.load(f)["linear_coefficients"]
    om = np.array(hydro["omega"])
    Ia_t, B_t, X_t = (np.array(hydro[k]) for k in
                      ("added_inertia", "radiation_damping", "excitation_amplitude"))
    I, K, r = lc["inertia"], lc["stiffness"], lc["lever"]
    Hs = np.array([float(x) for x in a.Hs.split(",")])
    Tp = np.array([float(x) for x in a.Tp.split(",")])
    n = max(64, int(np.ceil(1.05 * 3.5 * (a.ramp_periods + a.record_periods))))

    def excitation(w):
        x = np.interp(w, om, X_t)
        lo, hi = w < om[0], w > om[-1]
        x = np.where(lo, X_t[0] * np.maximum(0, 1 - (om[0] - w) / (om[1] - om[0])), x)
        return np.where(hi, X_t[-1] * np.maximum(0, 1 - (w - om[-1]) / (om[-1] - om[-2])), x)

    def matrix():
        area = jonswap_area(a.gamma)
        wp = 2 * np.pi / Tp                                   # (nt,)
        dw = 3.5 * wp / n
        i0 = np.ceil(0.5 * wp / dw)
        w = (i0[:, None] + np.arange(n)[None, :]) * dw[:, None]  # (nt, n)
        x = w / wp[:, None]
        sigma = np.where(x <= 1.0, 0.07, 0.09)
        shape = 5 * x**-5 * np.exp(-1.25 * x**-4) * a.gamma ** np.exp(-(x - 1) ** 2 / (2 * sigma**2))
        S1 = shape / (16 * wp[:, None] * area)                # S / Hs²
        amp1 = np.sqrt(2 * S1 * dw[:, None])                  # a_i / Hs
        rep = w[np.arange(len(Tp)), np.argmax(amp1, axis=1)]  # largest component
        M = I + np.interp(rep, om, Ia_t)
        B = np.interp(rep, om, B_t)
        F2 = (excitation(w) * amp1) ** 2                      # |X a|² / Hs²
        re = K - w**2 * M[:, None]
        # bracket: regular-wave optimum at wp (rom/linear_theory.cpp linear_optimal_damping)
        Bp, Mp = np.interp(wp, om, B_t), I + np.interp(wp, om, Ia_t)
        c0 = np.sqrt(Bp**2 + (K / wp - wp * Mp) ** 2) / r**2
        lo, hi = np.log10(c0) - 1.5, np.log10(c0) + 1.5

        def power(logC):  # P / Hs², (nt,)
            cr = 10.0**logC * r * r
            im = w * (B + cr)[:, None]
            return 0.5 * cr * np.sum(w**2 * F2 / (re**2 + im**2), axis=1)

        g = (np.sqrt(5) - 1) / 2
        x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
        f1, f2 = power(x1), power(x2)
        for _ in range(60):
            left = f1 > f2
            hi = np.where(left, x2, hi)
            lo = np.where(left, lo, x1)
            x2n = np.where(left, x1, lo + g * (hi - lo))
            x1n = np.where(left, hi - g * (hi - lo), x2)
            x1, x2 = x1n, x2n
            f1, f2 = power(x1), power(x2)
        xc = 0.5 * (lo + hi)
        P = Hs[:, None] ** 2 * power(xc)[None, :]             # (nh, nt)
        C = np.broadcast_to(10.0**xc, P.shape)
        return P, C

    times = []
    for _ in range(a.repeats):
        t0 = time.perf_counter()
        P, C = matrix()
        times.append(time.perf_counter() - t0)
    print(f"numpy peer: {len(Hs)} x {len(Tp)} sea states, {n} components each: median "
          f"{1e3 * statistics.median(times):.2f} ms (min {1e3 * min(times):.2f}, max "
          f"{1e3 * max(times):.2f}; {a.repeats} runs)")
    if a.compare:
        with open(a.compare) as f:
            m = json.load(f)
        Pw = np.array(m["P"], dtype=float).reshape(P.shape)
        Cw = np.array(m["C"], dtype=float).reshape(P.shape)
        ok = np.isfinite(Pw)
        print(f"  against {a.compare}: {ok.sum()} cells, max |P_numpy/P_wec - 1| = "
              f"{np.max(np.abs(P[ok] / Pw[ok] - 1)):.2e}, max |C_numpy/C_wec - 1| = "
              f"{np.max(np.abs(C[ok] / Cw[ok] - 1)):.2e}")


if __name__ == "__main__":
    main()
