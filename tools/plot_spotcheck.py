#!/usr/bin/python3
"""Plot a `wec spotcheck` result: the ROM's P(C) curve and SPH's mean power at C_opt x factors.

Usage: /usr/bin/python3 tools/plot_spotcheck.py OUT/spotcheck.json [--out OUT/spotcheck.png]
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json")
    ap.add_argument("--out", help="PNG (default: the JSON's name with .png)")
    a = ap.parse_args(argv)
    with open(a.json) as f:
        r = json.load(f)
    out = a.out or a.json.rsplit(".", 1)[0] + ".png"
    pts = r["points"]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    w = r["wave"]
    inc = r.get("incident")
    ax.semilogx(r["rom_curve_C"], r["rom_curve_P"], "-", color="C0",
                label=f"ROM ({r['fidelity']})" + (f", H {inc['H']:.3g} m at the float"
                                                   if inc else ""))
    if inc:  # the ROM in the asked wave too: what the delivered wave changes
        ax.semilogx(r["rom_curve_C"], r["rom_curve_P_target_wave"], ":", color="C0",
                    label=f"ROM, asked H {w['H']:g} m")
    ax.semilogx([p["C"] for p in pts], [p["P_rom"] for p in pts], "o", color="C0")
    ax.semilogx([p["C"] for p in pts], [p["P_sph"] for p in pts], "s--", color="C3",
                label=f"SPH (dp = {pts[0]['dp']:g} m)")
    ax.axvline(r["C_opt"], color="0.6", lw=0.8, ls=":")
    ax.set_title(f"spot-check: H = {w['H']:g} m, T = {w['T']:g} s; "
                 f"SPH ranks C_opt best: {'yes' if r['sph_ranks_C_opt_best'] else 'no'}",
                 fontsize=9)
    ax.set_xlabel("PTO damping C (N s/m)")
    ax.set_ylabel("mean power P (W)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
