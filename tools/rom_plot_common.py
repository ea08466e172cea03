"""Shared pieces of the ROM plotting scripts (plot_power_curve, plot_sweep, plot_power_matrix)."""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")


def parse_args(doc, what):
    """DIR (a `wec ... --out DIR`) and an optional --output PNG."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("dir", help="output directory of `wec {} --out DIR`".format(what))
    ap.add_argument("--output", help="PNG file (default in DIR)")
    return ap.parse_args()


def read_csv(path):
    """Rows of a CSV with '#' comment lines and one header line, as dicts of strings."""
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def save(fig, args, default_name):
    fig.tight_layout()
    out = args.output or os.path.join(args.dir, default_name)
    fig.savefig(out, dpi=120)
    print("wrote", out)
