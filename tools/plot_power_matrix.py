#!/usr/bin/env python3
"""Plot `wec power-matrix --out DIR` as a heat map of mean power over (Tp, Hs).

Usage: /usr/bin/python3 tools/plot_power_matrix.py DIR [--output FILE.png]
"""
import json
import os

import numpy as np
from rom_plot_common import parse_args, save

import matplotlib.pyplot as plt  # noqa: E402  (after rom_plot_common selects Agg)


def main():
    a = parse_args(__doc__, "power-matrix")
    with open(os.path.join(a.dir, "power_matrix.json")) as f:
        m = json.load(f)
    Hs, Tp = np.array(m["Hs"]), np.array(m["Tp"])
    P = np.array([np.nan if v is None else v for v in m["P"]]).reshape(len(Hs), len(Tp))
    fig, ax = plt.subplots(figsize=(7, 5))
    im = ax.imshow(P, origin="lower", aspect="auto", cmap="viridis")
    ax.set_xticks(range(len(Tp)), ["{:.3g}".format(t) for t in Tp], fontsize=7)
    ax.set_yticks(range(len(Hs)), ["{:.3g}".format(h) for h in Hs], fontsize=7)
    for i in range(len(Hs)):
        for j in range(len(Tp)):
            if np.isfinite(P[i, j]):
                ax.text(j, i, "{:.3g}".format(P[i, j]), ha="center", va="center", fontsize=6,
                        color="w" if P[i, j] < np.nanmax(P) * 0.6 else "k")
    ax.set_xlabel("peak period Tp (s)")
    ax.set_ylabel("significant wave height Hs (m)")
    fig.colorbar(im, ax=ax, label="mean absorbed power (W)")
    title = "{} — {}\nJONSWAP γ = {}, {} Tp per sea state, C: {}".format(
        os.path.basename(m["device"]), m["fidelity"], m["gamma"], m["record_periods"],
        m["damping"])
    if "annual_energy_kWh" in m:
        title += ", annual energy {:.4g} kWh".format(m["annual_energy_kWh"])
    ax.set_title(title, fontsize=9)
    save(fig, a, "power_matrix.png")


if __name__ == "__main__":
    main()
