#!/usr/bin/python3
"""What each SPH run of a folder cost: a markdown table from the runs' run.h5 summaries.

Usage: /usr/bin/python3 tools/run_costs.py RUNS_DIR [--rate R] [--out FILE]

One row per run folder (a subfolder with a run.h5): particles (of its first snapshot), simulated
end time, steps, particle-steps (particles x steps), wall time of all its sittings, threads, the
last sitting's particle-steps/s and the code versions that made it. Wall time counts whatever the
machine did meanwhile (other runs, pauses), so with --rate R (particle-steps/s of an idle machine
at the runs' threads) the table also gives the idle-equivalent wall hours, particle-steps / R:
the cost to quote for a run made over several sittings on a shared machine.
"""
import argparse
import os
import sys

import h5py


def run_row(folder):
    path = os.path.join(folder, "run.h5")
    with h5py.File(path, "r") as f:
        a = f.attrs
        snaps = f["snapshots"] if "snapshots" in f else None
        first = snaps[sorted(snaps.keys())[0]] if snaps is not None and len(snaps) else None
        particles = first["position"].shape[0] if first is not None else None

        def num(key):
            return float(a[key]) if key in a else float("nan")
        version = a["version"] if "version" in a else ""
        if isinstance(version, bytes):
            version = version.decode()
        return {
            "run": os.path.basename(folder.rstrip("/")),
            "particles": particles,
            "end": num("end_time"),
            "target": num("target_end_time"),
            "steps": num("steps"),
            "wall": num("wall_seconds"),
            "threads": num("threads"),
            "rate": num("particle_steps_per_second"),
            "version": str(version),
        }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", help="folder of run folders (e.g. a calibration plan's runs)")
    ap.add_argument("--rate", type=float, help="idle particle-steps/s at the runs' threads")
    ap.add_argument("--out", help="write the table here (default: stdout)")
    a = ap.parse_args(argv)
    folders = sorted(os.path.join(a.runs, d) for d in os.listdir(a.runs)
                     if os.path.isfile(os.path.join(a.runs, d, "run.h5")))
    if not folders:
        sys.exit(f"{a.runs}: no run folder (a subfolder with a run.h5)")
    rows = [run_row(d) for d in folders]
    head = ["run", "particles", "t end (s)", "steps", "particle-steps", "wall, all sittings (h)",
            "threads", "last sitting's particle-steps/s", "made by"]
    if a.rate:
        head.insert(6, f"at {a.rate:.3g} particle-steps/s (h)")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    total_ps, summarised = 0.0, 0
    for r in rows:
        ps = r["particles"] * r["steps"] if r["particles"] else float("nan")
        if ps == ps:
            total_ps += ps
            summarised += 1
        if r["end"] != r["end"]:  # no end-of-run summary
            cells = [r["run"], str(r["particles"]), "– (no summary: running, or killed)"] + \
                ["–"] * 5 + [r["version"]]
            if a.rate:
                cells.insert(6, "–")
            lines.append("| " + " | ".join(cells) + " |")
            continue
        done = "" if r["end"] >= r["target"] * (1 - 1e-9) else f" (of {r['target']:g}: unfinished)"
        cells = [r["run"], str(r["particles"]), f"{r['end']:.2f}{done}", f"{r['steps']:.0f}",
                 f"{ps:.3g}", f"{r['wall'] / 3600:.2f}", f"{r['threads']:.0f}",
                 f"{r['rate']:.3g}", r["version"]]
        if a.rate:
            cells.insert(6, f"{ps / a.rate / 3600:.2f}")
        lines.append("| " + " | ".join(cells) + " |")
    total = f"{summarised} of {len(rows)} runs with a summary, {total_ps:.3g} particle-steps"
    if a.rate:
        total += f": {total_ps / a.rate / 3600:.1f} h at {a.rate:.3g} particle-steps/s"
    with open(a.out, "w") if a.out else sys.stdout as out:
        out.write("\n".join(lines) + "\n\n" + total + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
