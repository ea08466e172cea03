#!/usr/bin/python3
"""Cost of the declared pair-loop effects (issue 2): the 2D dam break with and without
delta-SPH density diffusion and artificial viscosity, each variant run REPEATS times
interleaved, median particle-steps/s (the run's own wall_seconds, not scene set-up).

An effect a scene does not declare is compiled out of the pair loop, so the variants without
it should be faster by what the effect costs, and never slower.

Usage: /usr/bin/python3 tools/bench/bench_effects.py [--repeats 3] [--end-time 0.001]
       [--threads 1] [--dp 0.000386] [--wec build/tools/wec]
"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile

import h5py

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def strip_section(text, name):
    """The scene text without the table [name] (up to the next table header)."""
    out, skipping = [], False
    for line in text.splitlines(keepends=True):
        header = re.match(r"\s*\[\[?([^\]]+)\]\]?", line)
        if header:
            skipping = header.group(1).strip() == name
        if not skipping:
            out.append(line)
    return "".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--end-time", type=float, default=0.001)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--dp", type=float, default=0.000386)
    ap.add_argument("--wec", default=os.path.join(ROOT, "build/tools/wec"))
    args = ap.parse_args()
    base = open(os.path.join(ROOT, "cases/dam_break_2d.toml")).read()
    variants = {
        "diffusion fourtakas2019 + viscosity monaghan1992 (the case)": base,
        "viscosity only": strip_section(base, "effects.density_diffusion"),
        "diffusion only": strip_section(base, "effects.viscosity"),
        "neither": strip_section(strip_section(base, "effects.density_diffusion"),
                                 "effects.viscosity"),
    }
    rates = {k: [] for k in variants}
    particles = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, text in variants.items():
            with open(os.path.join(tmp, f"{len(text)}.toml"), "w") as f:
                f.write(text)
        for r in range(args.repeats):
            for name, text in variants.items():
                scene = os.path.join(tmp, f"{len(text)}.toml")
                out = os.path.join(tmp, f"run{len(text)}_{r}")
                subprocess.run([args.wec, "run", scene, "--out", out, "--quiet",
                                "--threads", str(args.threads), "--end-time", str(args.end_time),
                                "--set", f"domain.dp={args.dp}"], check=True,
                               stdout=subprocess.DEVNULL)
                with h5py.File(os.path.join(out, "run.h5")) as h:
                    rate = float(h.attrs["particle_steps_per_second"])
                    n = len(h["snapshots"][sorted(h["snapshots"])[0]]["kind"])
                particles[name] = n
                rates[name].append(rate)
    ref = statistics.median(rates["neither"])
    print(f"2D dam break, dp = {args.dp} m, {args.threads} thread(s), end time {args.end_time} s, "
          f"median of {args.repeats}")
    print("| pair-loop effects | particles | particle-steps/s | relative to neither |")
    print("|---|---|---|---|")
    for name in variants:
        med = statistics.median(rates[name])
        print(f"| {name} | {particles[name]} | {med:.3g} | {med / ref:.2f} |")


if __name__ == "__main__":
    main()
