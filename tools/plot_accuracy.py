#!/usr/bin/python3
"""Plot `wec study accuracy` results: error against resolution and cost, ROM fidelity.

Usage: /usr/bin/python3 tools/plot_accuracy.py OUT [--out OUT/accuracy.png]
Reads OUT/resolution.csv and OUT/fidelity.csv (either may be absent). SPH errors are taken
against the Richardson limit dp -> 0 where the study could extrapolate (error_vs_extrapolated),
else against theory.
"""
import argparse
import csv
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def sph_error(r):
    """|error| in % and what it is measured against."""
    e = float(r.get("error_vs_extrapolated") or "nan")
    if math.isfinite(e):
        return abs(e) * 100, "dp → 0"
    return abs(float(r["error_vs_theory"])) * 100, "theory"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--out")
    a = ap.parse_args(argv)
    res = rows(os.path.join(a.dir, "resolution.csv"))
    fid = rows(os.path.join(a.dir, "fidelity.csv"))
    if fid:
        fig, (by_dp, by_cost, right) = plt.subplots(1, 3, figsize=(14, 4))
    else:  # a resolution study alone: no empty ROM panel
        fig, (by_dp, by_cost) = plt.subplots(1, 2, figsize=(10, 4))
        right = None
    by_q = defaultdict(list)
    for r in res:
        by_q[r["quantity"]].append(r)
    for i, (q, rs) in enumerate(by_q.items()):
        dp = [float(r["dp"]) for r in rs]
        err = [sph_error(r) for r in rs]
        e = [max(x[0], 1e-4) for x in err]  # the finest run of a two-point limit is ~0
        label = f"{q}: |error| vs {err[0][1]}"
        cpu = [float(r.get("cpu_hours") or "nan") for r in rs]
        cost = cpu if all(math.isfinite(c) and c > 0 for c in cpu) else [
            float(r["wall_seconds"]) / 3600 for r in rs]
        by_dp.loglog(dp, e, "o-", color=f"C{i}", label=label)
        by_cost.loglog(cost, e, "o-", color=f"C{i}", label=label)
        for r, c, y in zip(rs, cost, e):
            by_cost.annotate(f"dp {float(r['dp']):g}", (c, y), fontsize=7)
    by_dp.set_xlabel("particle spacing dp (m)")
    by_dp.set_ylabel("error (%)")
    by_dp.set_title("SPH resolution", fontsize=9)
    by_cost.set_xlabel("CPU hours per run")
    by_cost.set_ylabel("error (%)")
    by_cost.set_title("SPH error against cost", fontsize=9)
    for ax in (by_dp, by_cost):
        ax.grid(True, which="both", alpha=0.3)
        if by_q:
            ax.legend(fontsize=7)
    by_level = defaultdict(list)
    for r in fid if right is not None else []:
        by_level[r["level"]].append(r)
    for i, (lvl, rs) in enumerate(by_level.items()):
        t = sum(float(r["seconds_per_evaluation"]) for r in rs) / len(rs) * 1e3
        e = sum(abs(float(r["rel_error"])) for r in rs) / len(rs) * 100
        right.loglog([t], [e], "s", color=f"C{i}", label=lvl)
    if right is not None:
        right.set_xlabel("ROM time per evaluation (ms)")
        right.set_ylabel("mean |P_rom - P_sph| / P_sph (%)")
        right.set_title("ROM fidelity vs SPH spot-checks", fontsize=9)
        right.grid(True, which="both", alpha=0.3)
        if by_level:
            right.legend(fontsize=7)
    fig.tight_layout()
    out = a.out or os.path.join(a.dir, "accuracy.png")
    fig.savefig(out, dpi=120)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
