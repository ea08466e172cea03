#!/usr/bin/env python3
"""P(C) curve of `wec optimise`: reads DIR/power_curve.csv and DIR/optimum.json, writes a PNG.

Usage: /usr/bin/python3 tools/plot_power_curve.py DIR [--output FILE.png]
"""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    """Columns of a CSV with '#' comment lines and one header line, as float arrays."""
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, body = rows[0], rows[1:]
    return {h: np.array([float(r[i]) for r in body]) for i, h in enumerate(header)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir", help="output directory of `wec optimise --out DIR`")
    ap.add_argument("--output", help="PNG file (default DIR/power_curve.png)")
    a = ap.parse_args()
    data = read_csv(os.path.join(a.dir, "power_curve.csv"))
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
    fig.tight_layout()
    out = a.output or os.path.join(a.dir, "power_curve.png")
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
