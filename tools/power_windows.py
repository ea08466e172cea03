#!/usr/bin/python3
"""Mean PTO power of an SPH run over chosen time windows, and period by period.

Usage: /usr/bin/python3 tools/power_windows.py RUN_DIR_OR_H5 --T 2.8 [--body float]
           [--window 9.6:15.2 --window 15.6:24 ...] [--from 6.8]

The mean power over a window [a, b] is the PTO's work over it, (E(b) - E(a)) / (b - a), from the
run's `BODY.pto_energy` series (linear interpolation between rows). Each window is printed against
the last one given (the reference, e.g. the longest steady window), then every whole period from
--from to the end of the record: how long the start-up transient lasts decides the averaging
window of a spot-check (`wec spotcheck --end-time --periods`).
"""
import argparse
import os
import sys

import h5py
import numpy as np


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", help="a run folder (its run.h5) or a run.h5")
    ap.add_argument("--T", type=float, required=True, help="wave period, s")
    ap.add_argument("--body", default="float")
    ap.add_argument("--window", action="append", default=[], help="a:b in s (repeatable)")
    ap.add_argument("--from", dest="start", type=float, help="first period's start (default: T)")
    a = ap.parse_args(argv)
    path = os.path.join(a.run, "run.h5") if os.path.isdir(a.run) else a.run
    with h5py.File(path, "r") as f:
        t = f["series/time"][...]
        name = f"series/{a.body}.pto_energy"
        if name not in f:
            sys.exit(f"{path}: no {name} series (a body with a PTO?)")
        energy = f[name][...]

    def power(lo, hi):
        return (np.interp(hi, t, energy) - np.interp(lo, t, energy)) / (hi - lo)

    windows = [tuple(float(x) for x in w.split(":")) for w in a.window]
    for lo, hi in windows:
        if not (t[0] <= lo < hi <= t[-1] + 1e-9):
            sys.exit(f"window {lo}:{hi} is outside the record {t[0]:g}-{t[-1]:g} s")
    print(f"{path}: {a.body} PTO power, record {t[0]:g}-{t[-1]:g} s, T = {a.T:g} s")
    if windows:
        ref = power(*windows[-1])
        for lo, hi in windows:
            p = power(lo, hi)
            print(f"  [{lo:6.2f}, {hi:6.2f}] s  {p:10.4f} W  {100 * (p / ref - 1):+6.2f}% of the last")
    start = a.start if a.start is not None else a.T
    lo = start
    print("  period by period:")
    while lo + a.T <= t[-1] + 1e-9:
        print(f"  [{lo:6.2f}, {lo + a.T:6.2f}] s  {power(lo, lo + a.T):10.4f} W")
        lo += a.T
    return 0


if __name__ == "__main__":
    sys.exit(main())
