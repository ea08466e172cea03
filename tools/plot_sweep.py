#!/usr/bin/env python3
"""Plot `wec sweep --out DIR`: P and CWR against the swept variable (DIR/sweep.csv, sweep.json).

Usage: /usr/bin/python3 tools/plot_sweep.py DIR [--output FILE.png]
"""
import json
import math
import os

from rom_plot_common import parse_args, read_csv, save

import matplotlib.pyplot as plt  # noqa: E402  (after rom_plot_common selects Agg)

UNITS = {"T": "s", "H": "m", "D": "m"}


def main():
    a = parse_args(__doc__, "sweep")
    with open(os.path.join(a.dir, "sweep.json")) as f:
        meta = json.load(f)
    rows = [{k: float(v) for k, v in r.items()} for r in read_csv(os.path.join(a.dir, "sweep.csv"))]
    rows = [r for r in rows if math.isfinite(r["P"])]
    var = meta["over"]
    x = [r["value"] for r in rows]
    unit = meta["pto_units"] if var == "C" else UNITS[var]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    logx = var in ("C", "D")
    plot = ax1.semilogx if logx else ax1.plot
    plot(x, [r["P"] for r in rows], "o-", ms=3)
    ax1.set_ylabel("mean absorbed power P (W)")
    if var == "D":
        ax1.set_yscale("log")
    plot2 = ax2.semilogx if logx else ax2.plot
    plot2(x, [r["cwr_deep"] for r in rows], "o-", ms=3, label="CWR (deep-water P_w)")
    plot2(x, [r["cwr_finite_depth"] for r in rows], "s--", ms=3, label="CWR (finite-depth P_w)")
    ax2.set_ylabel("capture width ratio")
    ax2.set_xlabel("{} ({})".format(var, unit))
    ax2.legend(fontsize=8)
    for ax in (ax1, ax2):
        ax.grid(True, which="both", alpha=0.3)
    damping = ("C = {:g} {}".format(meta["fixed_C"], meta["pto_units"]) if meta["fixed_C"] > 0
               else ("optimal C at each point" if var != "C" else ""))
    ax1.set_title("{} — {}: sweep over {}\nH = {} m, T = {} s {}".format(
        os.path.basename(meta["device"]), meta["fidelity"], var, meta["H"], meta["T"], damping),
        fontsize=9)
    save(fig, a, "sweep.png")


if __name__ == "__main__":
    main()
