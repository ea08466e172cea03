#!/usr/bin/python3
"""Issue-3 validation figures and numbers from `wec run` outputs (run.h5, docs/OUTPUT.md).

  plot_validation.py wave-tank RUN_DIR [--H 0.25 --T 2.8 --depth 3 --out fig.png]
      wave height (zero up-crossings) and period at each gauge after the ramp, and the two-gauge
      (Goda & Suzuki 1976) reflection coefficient from the first two gauges given by --pair.
  plot_validation.py decay RUN_DIR... [--t0 --t1 --label ... --out fig.png]
      natural period and damping of float.theta: least-squares damped-sinusoid fit (+ zero crossings)
  plot_validation.py zhao RUN_DIR... [--label ... --out fig.png]
      wedge V(t), force on 0.2 m vs the Zhao 1996 data (measured and the paper's 2-D nonlinear)
  plot_validation.py forced RUN_DIR... [--body float --settle-periods 2 --periods 2 --with-gravity
                                        --fit-stiffness --wec build/tools/wec]
      forced pitch runs: first-harmonic impedance Z = R1/Θ of the fluid moment (R = -M_fluid):
      B_eq = Im Z / ω (free of any hydrostatic model: the static moment is in phase with θ) and
      Re Z = K_static - ω² I_a, before `wec calibrate` has the whole plan; the period is the
      run's scene's (`wec scene show RUN --key bodies.BODY.prescribed.period`, its --set edits
      applied)
Prints one line per number; writes a PNG if --out is given.
"""
import argparse
import json
import os
import subprocess
import sys

import h5py
import numpy as np


def series(run):
    with h5py.File(os.path.join(run, "run.h5"), "r") as f:
        g = f["series"]
        return {k: np.array(g[k]) for k in g.keys()}


def crossings(t, x, up=True):
    """Times of zero up-crossings (linear interpolation)."""
    s = np.sign(x)
    idx = np.where((s[:-1] < 0) & (s[1:] >= 0))[0] if up else np.where((s[:-1] > 0) & (s[1:] <= 0))[0]
    return t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])


def wave_stats(t, eta, t0):
    m = t >= t0
    t, eta = t[m], eta[m] - np.mean(eta[m])
    up = crossings(t, eta)
    heights = [eta[(t >= a) & (t < b)].ptp() for a, b in zip(up[:-1], up[1:])]
    periods = np.diff(up)
    return np.array(heights), periods


def goda_reflection(t, e1, e2, dx, k, omega):
    """Two-gauge separation of incident and reflected amplitude at one frequency (Goda & Suzuki)."""
    def phasor(e):
        return 2 * np.mean(e * np.exp(-1j * omega * t))  # the e^{i w t} component
    a1, a2 = phasor(e1), phasor(e2)
    # eta = Re[(A_i e^{-ikx} + A_r e^{ikx}) e^{i w t}] sampled at x = 0 and x = dx
    m = np.array([[1, 1], [np.exp(-1j * k * dx), np.exp(1j * k * dx)]])
    ai, ar = np.linalg.solve(m, np.array([a1, a2]))
    return abs(ai), abs(ar)


def wave_tank(a):
    s = series(a.run)
    t = s["time"]
    omega = 2 * np.pi / a.T
    k = omega**2 / 9.81
    for _ in range(50):  # Newton on w^2 = g k tanh(k h)
        f = 9.81 * k * np.tanh(k * a.depth) - omega**2
        df = 9.81 * np.tanh(k * a.depth) + 9.81 * k * a.depth / np.cosh(k * a.depth) ** 2
        k -= f / df
    gauges = sorted([c for c in s if c.startswith("eta_")])
    t0 = a.t0 if a.t0 is not None else 3 * a.T + 2.0
    for g in gauges:
        h, p = wave_stats(t, s[g], t0)
        if len(h) < 2:
            print(f"{g}: fewer than 2 waves after t = {t0} s")
            continue
        print(f"{g}: H mean {h.mean():.4f} m ({(h.mean() / a.H - 1) * 100:+.1f}% of {a.H}), "
              f"min {h.min():.4f} max {h.max():.4f}, T mean {p.mean():.4f} s "
              f"({(p.mean() / a.T - 1) * 100:+.2f}%), {len(h)} waves")
    if a.pair:
        g1, g2, dx = a.pair[0], a.pair[1], float(a.pair[2])
        m = t >= t0
        # whole periods from t0, up to one sample interval short (samples fall on step times, so a
        # record that ends n periods after t0 spans slightly less), samples in [t0, t0 + n T) as in
        # tests/sph/waves/wave_tank_criterion.hpp
        n = int((t[m][-1] - t[m][0] + np.median(np.diff(t[m]))) / a.T)
        mm = m & (t < t[m][0] + n * a.T - 1e-9)
        ai, ar = goda_reflection(t[mm], s[g1][mm] - s[g1][mm].mean(), s[g2][mm] - s[g2][mm].mean(), dx, k, omega)
        print(f"reflection ({g1}, {g2}, dx = {dx} m, {n} periods): K_r = {ar / ai:.3f}, incident H = {2 * ai:.4f} m")
    if a.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(len(gauges), 1, figsize=(8, 1.6 * len(gauges)), sharex=True)
        for axi, g in zip(np.atleast_1d(ax), gauges):
            axi.plot(t, s[g], lw=0.8)
            axi.axhline(a.H / 2, color="k", lw=0.5, ls="--")
            axi.axhline(-a.H / 2, color="k", lw=0.5, ls="--")
            axi.set_ylabel(g)
        np.atleast_1d(ax)[-1].set_xlabel("t (s)")
        fig.tight_layout()
        fig.savefig(a.out, dpi=120)


def damped_fit(t, th):
    """Least-squares fit th = eq + e^{-s t} (a cos w t + b sin w t): grid over (w, s), linear in the
    rest. Returns (T_d = 2 pi / w, zeta = s / sqrt(s^2 + w^2), eq, rms residual)."""
    t = t - t[0]
    best = None
    for w in np.linspace(2 * np.pi / 4.0, 2 * np.pi / 0.8, 400):
        for sig in np.linspace(0.0, 2.0, 81):
            e = np.exp(-sig * t)
            A = np.column_stack([np.ones_like(t), e * np.cos(w * t), e * np.sin(w * t)])
            c, *_ = np.linalg.lstsq(A, th, rcond=None)
            r = np.sqrt(np.mean((A @ c - th) ** 2))
            if best is None or r < best[0]:
                best = (r, w, sig, c[0])
    r, w, sig, eq = best
    # refine w on a finer grid around the best one
    for w2 in np.linspace(w - 0.02, w + 0.02, 81):
        for sig2 in np.linspace(max(0.0, sig - 0.03), sig + 0.03, 13):
            e = np.exp(-sig2 * t)
            A = np.column_stack([np.ones_like(t), e * np.cos(w2 * t), e * np.sin(w2 * t)])
            c, *_ = np.linalg.lstsq(A, th, rcond=None)
            r2 = np.sqrt(np.mean((A @ c - th) ** 2))
            if r2 < r:
                r, w, sig, eq = r2, w2, sig2, c[0]
    return 2 * np.pi / w, sig / np.hypot(sig, w), eq, r


def decay(a):
    curves = []
    for run in a.run:
        s = series(run)
        t, th = s["time"], s[a.channel]
        m = (t >= a.t0) if a.t0 is not None else (t > 0.0)
        if a.t1 is not None:
            m &= t <= a.t1
        td, zeta, eq, r = damped_fit(t[m], th[m])
        both = np.sort(np.concatenate([crossings(t[m], th[m] - eq), crossings(t[m], -(th[m] - eq))]))
        half = 2 * np.diff(both)
        print(f"{run}: damped-sinusoid fit over t in [{t[m][0]:.2f}, {t[m][-1]:.2f}] s: period {td:.3f} s, "
              f"zeta {zeta:.3f}, equilibrium {eq:.4f} rad ({np.degrees(eq):.2f} deg), rms residual {r:.2e} rad; "
              f"zero-crossing half-cycle periods {np.round(half, 3).tolist()}")
        if a.equilibrium is not None:  # drift check about a given equilibrium (still water)
            print(f"{run}: theta initial {th[0]:.4f} rad, max |theta - {a.equilibrium}| after 1 s "
                  f"{np.abs(th[t > 1] - a.equilibrium).max():.4f} rad")
        curves.append((run, t, th))
    if a.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        plt.figure(figsize=(7, 3))
        labels = a.label or [os.path.basename(os.path.normpath(r)) for r, _, _ in curves]
        for (run, t, th), lab in zip(curves, labels):
            plt.plot(t, th, label=lab)
        plt.xlabel("t (s)")
        plt.ylabel(a.channel + " (rad)")
        plt.legend()
        plt.tight_layout()
        plt.savefig(a.out, dpi=120)


def zhao(a):
    # the header line follows '#' comment lines (genfromtxt's names=True would read a comment)
    with open(os.path.join(a.data, "wedge_zhao1996_drop_30deg.csv")) as fh:
        lines = [ln.strip() for ln in fh if ln.strip() and not ln.startswith("#")]
    cols = lines[0].split(",")
    rows = [dict(zip(cols, ln.split(","))) for ln in lines[1:]]
    num = lambda v: float(v) if v != "" else np.nan
    def table(kind):
        r = [x for x in rows if x["kind"] == kind]
        return np.rec.fromarrays([np.array([num(x[c]) for x in r]) for c in cols[1:5]], names=cols[1:5])
    frc, vel = table("force"), table("velocity")
    curves = []
    for run in a.run:
        s = series(run)
        t, v, f = s["time"], -s["wedge.velocity"], s["wedge.force_fluid"]
        # t = 0 when the keel reaches z = 0: it starts at keel_z0
        t_contact = np.interp(a.keel_z0, -s["wedge.position"], t)
        tm = (t - t_contact) * 1e3
        f_sec = 0.2 * f
        print(f"{run}: keel contact at t = {t_contact * 1e3:.3f} ms of the run")
        for row in frc:
            if 0 < row["t_ms"] < 14.0:
                fs = np.interp(row["t_ms"], tm, f_sec)
                print(f"t = {row['t_ms']:5.1f} ms: F(0.2 m) SPH {fs:7.0f} N, measured {row['F_meas_N']:6.0f} N "
                      f"({(fs / row['F_meas_N'] - 1) * 100:+.0f}%), 2-D nonlinear {row['F_nonlinear_N']:6.0f} N "
                      f"({(fs / row['F_nonlinear_N'] - 1) * 100:+.0f}%)")
        for row in vel:
            if 0 < row["t_ms"] <= 25.0 and row["t_ms"] <= tm[-1]:
                vs = np.interp(row["t_ms"], tm, v)
                print(f"t = {row['t_ms']:5.1f} ms: V SPH {vs:.3f} m/s, measured {row['V_m_s']:.3f} ({(vs / row['V_m_s'] - 1) * 100:+.1f}%)")
        curves.append((tm, f_sec, v))
    if a.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 1, figsize=(6.5, 6), sharex=True)
        labels = a.label or [os.path.basename(os.path.normpath(r)) for r in a.run]
        for (tm, f_sec, v), lab in zip(curves, labels):
            ax[0].plot(tm, f_sec, label="SPH x 0.2 m, " + lab)
            ax[1].plot(tm, v, label=lab)
        ax[0].plot(frc["t_ms"], frc["F_meas_N"], "ko", label="Zhao et al. 1996, measured")
        ax[0].plot(frc["t_ms"], frc["F_nonlinear_N"], "k--", label="Zhao et al. 1996, 2-D nonlinear")
        ax[0].axvline(14.0, color="0.6", lw=0.8)
        ax[0].set_ylabel("F on 0.2 m (N)")
        ax[0].legend(fontsize=7)
        ax[1].plot(vel["t_ms"], vel["V_m_s"], "ko", label="measured")
        ax[1].set_ylabel("V (m/s)")
        ax[1].set_xlabel("t after keel contact (ms)")
        ax[1].set_xlim(-3, 26)
        ax[1].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(a.out, dpi=120)


def scene_value(wec, run, key):
    """A value of the scene a run ran, its `wec run --set` edits applied: `wec scene show` (the
    edit syntax has one implementation, the C++ one)."""
    r = subprocess.run([wec, "scene", "show", run, "--key", key, "--json"], capture_output=True,
                       text=True)
    if r.returncode != 0:
        sys.exit(f"{run}: {r.stderr.strip() or f'{wec} scene show failed ({r.returncode})'}")
    return json.loads(r.stdout)


def forced(a):
    rows = []
    for run in a.run:
        T = float(scene_value(a.wec, run, f"bodies.{a.body}.prescribed.period"))
        s = series(run)
        t, th, m = s["time"], s[a.body + ".theta"], s[a.body + ".moment_fluid"]
        if a.with_gravity:
            m = m + s[a.body + ".moment_gravity"]
        w = 2 * np.pi / T
        t0 = a.settle_periods * T
        t1 = t0 + a.periods * T
        if t[-1] < t1 - 1e-9:
            print(f"{run}: ends at t = {t[-1]:.3f} s, before the window [{t0:.2f}, {t1:.2f}] s ends")
            continue
        sel = (t >= t0) & (t <= t1)
        phasor = lambda x: 2 * np.trapz(x[sel] * np.exp(-1j * w * t[sel]), t[sel]) / (t1 - t0)
        Z = -phasor(m) / phasor(th)
        print(f"{run}: T = {T:g} s, theta_a = {abs(phasor(th)):.4f} rad, window [{t0:.2f}, {t1:.2f}] s: "
              f"B_eq = {Z.imag / w:.5g} N.m.s/rad, Re Z = {Z.real:.5g} N.m/rad, mean moment "
              f"{np.mean(m[sel]):.5g} N.m")
        rows.append((w, Z.real))
    if a.fit_stiffness:
        # Re Z = K − ω² A over the runs: the restoring stiffness the particle body shows (with
        # --with-gravity, gravity + buoyancy) and a band-constant added inertia (docs/CALIBRATION.md)
        if len(rows) < 2:
            sys.exit("--fit-stiffness needs runs at two or more periods")
        w2 = np.array([r[0] ** 2 for r in rows]); re = np.array([r[1] for r in rows])
        slope, K = np.polyfit(w2, re, 1)
        misfit = np.sqrt(np.mean(((re - (K + slope * w2)) / w2) ** 2))
        print(f"Re Z = K - w^2 A over {len(rows)} runs: K = {K:.5g} N.m/rad, A = {-slope:.5g} kg.m^2, "
              f"misfit {misfit:.3g} kg.m^2")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    w = sub.add_parser("wave-tank")
    w.add_argument("run")
    w.add_argument("--H", type=float, default=0.25)
    w.add_argument("--T", type=float, default=2.8)
    w.add_argument("--depth", type=float, default=3.0)
    w.add_argument("--t0", type=float, default=None, help="start of the analysis (s)")
    w.add_argument("--pair", nargs=3, metavar=("G1", "G2", "DX"), default=None)
    w.add_argument("--out")
    d = sub.add_parser("decay")
    d.add_argument("run", nargs="+")
    d.add_argument("--channel", default="float.theta")
    d.add_argument("--t0", type=float, default=None, help="fit from (s; default: after t = 0)")
    d.add_argument("--t1", type=float, default=None, help="fit up to (s)")
    d.add_argument("--label", nargs="+", default=None, help="legend labels, one per run")
    d.add_argument("--equilibrium", type=float, default=None, help="also print the drift about it")
    d.add_argument("--out")
    z = sub.add_parser("zhao")
    z.add_argument("run", nargs="+")
    z.add_argument("--label", nargs="+", default=None, help="legend labels, one per run")
    z.add_argument("--keel-z0", type=float, default=0.02, help="initial keel height above the water (m)")
    z.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "data", "validation"),
                   help="folder of the reference tables")
    z.add_argument("--out")
    fo = sub.add_parser("forced")
    fo.add_argument("run", nargs="+")
    fo.add_argument("--body", default="float")
    fo.add_argument("--settle-periods", type=float, default=2.0, help="window starts after (periods)")
    fo.add_argument("--periods", type=float, default=2.0, help="window length (periods)")
    fo.add_argument("--with-gravity", action="store_true", help="moment_fluid + moment_gravity")
    fo.add_argument("--fit-stiffness", action="store_true", help="fit Re Z = K - w^2 A over the runs")
    fo.add_argument("--wec", default=os.path.join(os.path.dirname(__file__), "..", "build", "tools", "wec"),
                    help="the wec executable (reads the runs' scenes: wec scene show)")
    a = p.parse_args()
    {"wave-tank": wave_tank, "decay": decay, "zhao": zhao, "forced": forced}[a.what](a)


if __name__ == "__main__":
    main()
