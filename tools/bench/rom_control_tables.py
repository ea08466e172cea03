#!/usr/bin/env python3
"""docs/RESULTS.md tables of issue 21: the seed's P-T and P-C studies with damping+stiffness
control beside damping only, within a pitch limit (the end stops), for one device file.

Runs `wec optimise` (the device file's fidelity) for every point and prints markdown:
  P-T: at each T, H = 0.25 m: the best C alone (K_pto = the file's), and the best (C, K_pto);
  P-C: at each C, H = 0.25 m, T = 2.8 s: P with the damper alone, and with the best K_pto at that
       C (--control damping+stiffness with the C bracket [C, 1.01 C]: C is free within 1%; a
       narrower bracket stops NLopt's COBYLA at once, its tolerance on log10 C being 1e-5).
Usage: /usr/bin/python3 tools/bench/rom_control_tables.py DEVICE [--max-pitch RAD]
           [--fidelity LEVEL] [--wec build/tools/wec]
"""
import argparse
import json
import os
import subprocess
import tempfile


def optimise(wec, device, args, tmp):
    out = os.path.join(tmp, "r")
    subprocess.run([wec, "optimise", device, "--out", out, "-q"] + args, check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "optimum.json")) as f:
        return json.load(f)


def fmt(x):
    return f"{x:.4g}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("device")
    ap.add_argument("--max-pitch", type=float, default=0.15)
    ap.add_argument("--wec", default="build/tools/wec")
    ap.add_argument("--fidelity", help="model level (default: the device file's)")
    a = ap.parse_args()
    lim = ["--max-pitch", str(a.max_pitch)]
    if a.fidelity:
        lim += ["--fidelity", a.fidelity]
    with tempfile.TemporaryDirectory() as tmp:
        print(f"Device `{a.device}`, pitch excursion limited to ±{a.max_pitch} rad about θ_eq "
              f"(`--max-pitch {a.max_pitch}`), H = 0.25 m. Regenerate: `/usr/bin/python3 "
              f"tools/bench/rom_control_tables.py {a.device} --max-pitch {a.max_pitch}"
              f"{' --fidelity ' + a.fidelity if a.fidelity else ''}`\n")
        print("| T (s) | C alone (N·s/m) | P (W) | limit | C (N·s/m) | K_pto (N·m/rad) | P (W) "
              "| supplied (W) | limit | gain |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for T in [1.5, 2.0, 2.4, 2.8, 3.2, 3.6]:
            w = ["--H", "0.25", "--T", str(T)] + lim
            try:
                d = optimise(a.wec, a.device, w, tmp)
                k = optimise(a.wec, a.device, w + ["--control", "damping+stiffness"], tmp)
            except subprocess.CalledProcessError:
                print(f"| {T} | refused (see `wec optimise`) | | | | | | | | |")
                continue
            act = lambda r: ("NO FEASIBLE CONTROL" if not r["feasible"]
                             else "pitch" if r["active_limits"] else "–")
            print(f"| {T} | {fmt(d['C_opt'])} | {d['P_opt']:.2f} | {act(d)} | {fmt(k['C_opt'])} "
                  f"| {fmt(k['K_pto'])} | {k['P_opt']:.2f} | {k['supplied_power']:.2f} | "
                  f"{act(k)} | ×{k['P_opt'] / d['P_opt']:.2f} |")
        print(f"\nfidelity {d['fidelity']} ({d['domain']} domain)\n")
        print("| C (N·s/m) | P, damper alone (W) | pitch (rad) | C used (N·s/m) | P, best K_pto (W) "
              "| K_pto (N·m/rad) | supplied (W) | limit |")
        print("|---|---|---|---|---|---|---|---|")
        for C in [2000, 5000, 1e4, 2e4, 3e4, 5e4, 8e4]:
            w = ["--H", "0.25", "--T", "2.8", "--C-min", str(C), "--C-max", str(C * 1.01)]
            d = optimise(a.wec, a.device, w + lim[2:] + ["--ignore-device-limits"], tmp)
            k = optimise(a.wec, a.device, w + lim + ["--control", "damping+stiffness"], tmp)
            print(f"| {C:g} | {d['P_opt']:.2f} | {max(d['pitch_up'], d['pitch_down']):.3f} | "
                  f"{fmt(k['C_opt'])} | {k['P_opt']:.2f} | {fmt(k['K_pto'])} | {k['supplied_power']:.2f} | "
                  f"{'NO FEASIBLE CONTROL' if not k['feasible'] else 'pitch' if k['active_limits'] else '–'} |")


if __name__ == "__main__":
    main()
