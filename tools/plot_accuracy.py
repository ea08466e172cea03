#!/usr/bin/python3
"""Plot `wec study accuracy` results: error against cost (SPH resolution, ROM fidelity).

Usage: /usr/bin/python3 tools/plot_accuracy.py OUT [--out OUT/accuracy.png]
Reads OUT/resolution.csv and OUT/fidelity.csv (either may be absent).
"""
import argparse
import csv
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


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--out")
    a = ap.parse_args(argv)
    res = rows(os.path.join(a.dir, "resolution.csv"))
    fid = rows(os.path.join(a.dir, "fidelity.csv"))
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    by_q = defaultdict(list)
    for r in res:
        by_q[r["quantity"]].append(r)
    for i, (q, rs) in enumerate(by_q.items()):
        wall = [float(r["wall_seconds"]) for r in rs]
        et = [abs(float(r["error_vs_theory"])) * 100 for r in rs]
        left.loglog(wall, et, "o-", color=f"C{i}", label=f"{q}: |error| vs theory")
        for r, w, e in zip(rs, wall, et):
            left.annotate(f"dp {float(r['dp']):g}", (w, e), fontsize=7)
    left.set_xlabel("SPH wall time per run (s)")
    left.set_ylabel("error (%)")
    left.set_title("SPH resolution", fontsize=9)
    left.grid(True, which="both", alpha=0.3)
    if by_q:
        left.legend(fontsize=7)
    by_level = defaultdict(list)
    for r in fid:
        by_level[r["level"]].append(r)
    for i, (lvl, rs) in enumerate(by_level.items()):
        t = sum(float(r["seconds_per_evaluation"]) for r in rs) / len(rs) * 1e3
        e = sum(abs(float(r["rel_error"])) for r in rs) / len(rs) * 100
        right.loglog([t], [e], "s", color=f"C{i}", label=lvl)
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
