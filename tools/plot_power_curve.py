#!/usr/bin/env python3
"""P(C) curve of `wec optimise`: reads DIR/power_curve.csv and DIR/optimum.json, writes a PNG.

Usage: /usr/bin/python3 tools/plot_power_curve.py DIR [--output FILE.png]
"""
import json
import os

import numpy as np
from rom_plot_common import parse_args, read_csv, save

import matplotlib.pyplot as plt  # noqa: E402  (after rom_plot_common selects Agg)


def main():
    a = parse_args(__doc__, "optimise")
    rows = read_csv(os.path.join(a.dir, "power_curve.csv"))
    data = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    with open(os.path.join(a.dir, "optimum.json")) as f:
        opt = json.load(f)
    order = np.argsort(data["C"])
    C, P = data["C"][order], data["P"][order]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.semilogx(C, P, "o-", ms=3, lw=1, label="ROM evaluations (scan + local)")
    ax.semilogx([opt["C_opt"]], [opt["P_opt"]], "r*", ms=12,
                label="optimum C = {:.4g} {}, P = {:.4g} W".format(opt["C_opt"], opt["pto_units"],
                                                                   opt["P_opt"]))
    if "linear_C_opt" in opt:
        ax.axvline(opt["linear_C_opt"], color="gray", ls="--", lw=0.8,
                   label="linear closed form C = {:.4g}".format(opt["linear_C_opt"]))
    w = opt["wave"]
    ax.set_title("{} — {}\nH = {} m, T = {} s, CWR = {:.3f} (deep water)".format(
        os.path.basename(opt["device"]), opt["fidelity"], w["H"], w["T"], opt["cwr_deep"]),
        fontsize=9)
    ax.set_xlabel("PTO damping C ({})".format(opt["pto_units"]))
    ax.set_ylabel("mean absorbed power P (W)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, a, "power_curve.png")


if __name__ == "__main__":
    main()
