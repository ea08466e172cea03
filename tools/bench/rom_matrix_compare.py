#!/usr/bin/env python3
"""Cell-by-cell comparison of two `wec power-matrix` results (power_matrix.json), e.g. the
nonlinear 10 x 10 matrix of tools/bench/bench_rom_control.sh step (6) against the same matrix by a
build of an earlier commit. Prints the largest |P_b / P_a - 1| over the cells, and every cell
beyond --tolerance with its C in both. With --sensitivity SENS (a third matrix: the same command
as A with a tighter --rtol), a cell where A and SENS themselves differ by more than the tolerance
is marked 'unresolved': A's own P there changes with the integration tolerance (the
large-excursion cells of the nonlinear model, whose mean power is a rough function of C), and the
largest difference is also given over the resolved cells alone.
Usage: rom_matrix_compare.py A.json B.json [--sensitivity SENS.json] [--tolerance 0.005]
"""
import argparse
import json

ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
ap.add_argument("--sensitivity")
ap.add_argument("--tolerance", type=float, default=0.005)
args = ap.parse_args()
A, B = json.load(open(args.a)), json.load(open(args.b))
S = json.load(open(args.sensitivity)) if args.sensitivity else None
nt = len(A["Tp"])
worst_all = worst_resolved = 0.0
unresolved = 0
lines = []
for k, (pa, pb) in enumerate(zip(A["P"], B["P"])):
    if pa is None or pb is None:
        if pa != pb:
            lines.append(f"cell {k}: empty in one matrix ({pa}, {pb})")
        continue
    d = pb / pa - 1
    sens = S["P"][k] / pa - 1 if S and S["P"][k] is not None else None
    resolved = sens is None or abs(sens) <= args.tolerance
    unresolved += not resolved
    worst_all = max(worst_all, abs(d))
    if resolved:
        worst_resolved = max(worst_resolved, abs(d))
    if abs(d) > args.tolerance:
        extra = "" if sens is None else f"; A at the tighter rtol {100 * sens:+.2f}%"
        lines.append(f"Hs {A['Hs'][k // nt]:.2f} Tp {A['Tp'][k % nt]:.1f}: P {pa:.4g} -> {pb:.4g} W "
                     f"({100 * d:+.2f}%), C {A['C'][k]:.5g} -> {B['C'][k]:.5g}"
                     f"{'' if resolved else ' [unresolved]'}{extra}")
print(f"max |dP/P| over {len(A['P'])} cells {100 * worst_all:.3f}%"
      + (f"; over the {len(A['P']) - unresolved} cells that A resolves to {100 * args.tolerance:g}%"
         f" {100 * worst_resolved:.3f}%" if S else ""))
for l in lines:
    print("  " + l)
