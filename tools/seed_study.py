#!/usr/bin/python3
"""The seed paper's power study (Zheng et al., issue 5 item 5) with a ROM device file.

Usage: /usr/bin/python3 tools/seed_study.py [--device FILE] [--wec build/tools/wec]
           [--table pc|pt|scale|all] [--out docs/RESULTS_tables.md]
       /usr/bin/python3 tools/seed_study.py --table summary --device A --device B ... [--out F]
Every table comes from `wec sweep` runs made by this script (their command lines are printed in
the output above each table); `--table summary` puts the study's headline numbers of each device
file side by side with the paper's (one column per --device, from the same sweeps and a `wec
optimise` at the seed's design wave). Waves past Miche's breaking limit H/L > 0.142 tanh(kh) are run with
--allow-breaking but FLAGGED and left out of the peaks and fits; so are periods outside the device
file's ω table (`wec sweep` gives no result there).
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile


def wavenumber(omega, depth, g=9.81):
    k = omega * omega / g
    for _ in range(100):
        k = omega * omega / (g * math.tanh(k * depth))
    return k


def breaking(H, T, depth):
    k = wavenumber(2 * math.pi / T, depth)
    return H > 0.142 * (2 * math.pi / k) * math.tanh(k * depth)


def sweep(wec, device, args, tmp):
    out = tempfile.mkdtemp(dir=tmp)
    cmd = [wec, "sweep", device, "--allow-breaking", "-q", "--out", out] + args
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "sweep.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return " ".join(["wec", "sweep", device] + args), rows


def table_pc(wec, device, tmp):
    cmd, rows = sweep(wec, device, ["--over", "C", "--from", "2000", "--to", "80000", "--n", "17",
                                    "--log", "--H", "0.25", "--T", "2.8"], tmp)
    best = max(rows, key=lambda r: float(r["P"]))
    s = ["### P against C (D = 1 m, H = 0.25 m, T = 2.8 s)", "", f"`{cmd}`", "",
         "| C (N·s/m) | P (W) | CWR |", "|---|---|---|"]
    for r in rows:
        mark = " **peak**" if r is best else ""
        s.append(f"| {float(r['C']):.4g} | {float(r['P']):.2f}{mark} | {float(r['cwr_deep']):.3f} |")
    s += ["", f"Peak of the sweep at C = {float(best['C']):.3g} N·s/m, P = {float(best['P']):.1f} W "
          "(paper: peak near C = 2.0e4 N·s/m)."]
    return "\n".join(s), {"C_peak": float(best["C"]), "P_peak": float(best["P"])}


def table_pt(wec, device, tmp, depth):
    Ts = [1.0, 1.5, 2.0, 2.4, 2.8, 3.2, 3.6, 4.0, 5.0, 6.0]
    s = ["### P and CWR against T (D = 1 m)", ""]
    peaks = {}
    for H in (0.25, 2.0):
        s += [f"H = {H} m:", "", "| T (s) | " + " | ".join(
            f"P, C = {c:g}e4 (W) | CWR" for c in (1, 2, 6)) + " |",
            "|---|" + "---|---|" * 3]
        cols, cmds = [], []
        for c in (1e4, 2e4, 6e4):
            cmd, rows = sweep(wec, device, ["--over", "T", "--values", ",".join(map(str, Ts)),
                                            "--H", str(H), "--C", str(c)], tmp)
            cols.append(rows)
            cmds.append(cmd)
        for i, T in enumerate(Ts):
            brk = breaking(H, T, depth)
            cells = []
            for rows in cols:
                r = rows[i]
                if brk:
                    cells += ["BREAKING", "–"]
                elif not math.isfinite(float(r["P"])):
                    cells += ["OUTSIDE the ω table", "–"]
                else:
                    cells += [f"{float(r['P']):.4g}", f"{float(r['cwr_deep']):.3f}"]
            s.append(f"| {T:g} | " + " | ".join(cells) + " |")
        s += ["", "Commands: " + "; ".join(f"`{c}`" for c in cmds), ""]
        for ci, c in enumerate((1, 2, 6)):
            ok = [(Ts[i], float(r["P"])) for i, r in enumerate(cols[ci])
                  if not breaking(H, Ts[i], depth) and math.isfinite(float(r["P"]))]
            if ok:
                T_pk, P_pk = max(ok, key=lambda x: x[1])
                peaks[(H, c)] = (T_pk, P_pk, [t for t, _ in ok])
                s.append(f"- H = {H}, C = {c}e4: power peak at T = {T_pk:g} s ({P_pk:.4g} W)")
        s.append("")
    s.append("Paper: for C = 2e4 N·s/m the power peak is at T = 2.8 s; the peak period grows with C; "
             "P(H = 2.0)/P(H = 0.25) about 24 at the same T and C (linear theory: 64).")
    return "\n".join(s), peaks


def table_scale(wec, device, tmp, depth):
    grids = {1: [1.5, 2.0, 2.4, 2.8, 3.2, 3.6, 4.0, 5.0, 6.0, 7.0, 8.0],
             5: [4, 5, 6, 7, 8, 9, 10, 12], 10: [6, 7, 8, 9, 10, 11, 12, 13, 15, 17, 19]}
    s = ["### Scale study: optimal damping at each T, H = 2 m (depth 3 D)", "",
         "| D (m) | T (s) | C_opt (N·s/m) | P (W) | CWR | note |", "|---|---|---|---|---|---|"]
    opt = []
    cmds = []
    for D, Ts in grids.items():
        best = None
        valid = []
        for T in Ts:
            cmd, rows = sweep(wec, device, ["--over", "D", "--values", str(D), "--H", "2.0",
                                            "--T", str(T)], tmp)
            cmds.append(cmd)
            r = rows[0]
            brk = breaking(2.0, T, depth * D)
            nan = not math.isfinite(float(r["P"]))
            note = "BREAKING, not used" if brk else ("no result (outside the ω table)" if nan else "")
            s.append(f"| {D} | {T:g} | {float(r['C']):.4g} | {float(r['P']):.4g} | "
                     f"{float(r['cwr_deep']):.3f} | {note} |")
            if not brk and not nan:
                valid.append(T)
            if not brk and not nan and (best is None or float(r["P"]) > best[2]):
                best = (T, float(r["C"]), float(r["P"]))
        if best is None:  # every period breaking or outside the device's ω table
            s.append(f"| {D} | – | – | – | – | NO VALID PERIOD at this scale: left out of the fits |")
            continue
        edge = best[0] in (valid[0], valid[-1])
        opt.append((D, *best, edge))
    s += ["", "Commands: `" + cmds[0] + "` and the same for every (D, T) above.", "",
          "| D (m) | T_o (s) | C_o (N·s/m) | P_o (W) |", "|---|---|---|---|"]
    for D, T, C, P, edge in opt:
        s.append(f"| {D} | {T:g}{' (AT THE GRID EDGE: the peak may lie beyond)' if edge else ''} "
                 f"| {C:.4g} | {P:.4g} |")

    def fit(ys):
        xs = [math.log(o[0]) for o in opt]
        ly = [math.log(y) for y in ys]
        n = len(xs)
        mx, my = sum(xs) / n, sum(ly) / n
        b = sum((x - mx) * (y - my) for x, y in zip(xs, ly)) / sum((x - mx) ** 2 for x in xs)
        return math.exp(my - b * mx), b

    if len(opt) < 2:
        s += ["", f"No power-law fit: valid optima at {len(opt)} scale(s) only."]
        return "\n".join(s), {"scales": [o[0] for o in opt]}
    aP, bP = fit([o[3] for o in opt])
    aT, bT = fit([o[1] for o in opt])
    aC, bC = fit([o[2] for o in opt])
    scales = ", ".join(str(o[0]) for o in opt)
    s += ["", f"Power-law fits (least squares in log-log over D = {scales}; T_o on the grid above):", "",
          "| quantity | fit | paper |", "|---|---|---|",
          f"| P_o | {aP:.3g} D^{bP:.2f} | 1.58e3 D^2.4 |",
          f"| T_o | {aT:.3g} D^{bT:.2f} | 2.51 D^0.7 |",
          f"| C_o | {aC:.3g} D^{bC:.2f} | 1.58e4 D^3.3 |"]
    return "\n".join(s), {"scales": [o[0] for o in opt], "P_o": (aP, bP), "T_o": (aT, bT),
                           "C_o": (aC, bC)}


def optimum(wec, device, tmp):
    """`wec optimise` at the seed's design wave (H 0.25 m, T 2.8 s): C_opt and P_opt."""
    out = tempfile.mkdtemp(dir=tmp)
    args = ["--wave", "regular", "--H", "0.25", "--T", "2.8"]
    subprocess.run([wec, "optimise", device, "--out", out] + args, check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "optimum.json")) as f:
        text = f.read()

    def number(key):
        at = text.index(f'"{key}": ') + len(key) + 4
        end = min(i for i in (text.find(",", at), text.find("}", at)) if i >= 0)
        return float(text[at:end])
    return " ".join(["wec", "optimise", device] + args), number("C_opt"), number("P_opt")


def table_summary(wec, devices, tmp, depth):
    """The study's headline numbers for each device file beside the paper's."""
    cols, cmds = [], []
    for d in devices:
        cmd, C_opt, P_opt = optimum(wec, d, tmp)
        cmds.append(cmd)
        pc = table_pc(wec, d, tmp)[1]
        pt = table_pt(wec, d, tmp, depth)[1]
        sc = table_scale(wec, d, tmp, depth)[1]
        cols.append((C_opt, P_opt, pc, pt, sc))

    def fit_cell(sc, key):
        if key not in sc:
            return f"no fit (valid optima at D = {', '.join(map(str, sc['scales'])) or 'none'})"
        a, b = sc[key]
        only = "" if sc["scales"] == [1, 5, 10] else f" (D = {', '.join(map(str, sc['scales']))} only)"
        return f"{a:.3g} D^{b:.2f}{only}"

    def peak_cell(pt):
        if (0.25, 2) not in pt:
            return "no valid period"
        T, P, valid = pt[(0.25, 2)]
        edge = " (at the table's edge)" if T in (valid[0], valid[-1]) else ""
        return f"{T:g} s ({P:.4g} W){edge}"
    rows = [
        ("C_opt at D = 1 m, H = 0.25 m, T = 2.8 s (`wec optimise`)",
         [f"{c[0]:.4g} N·s/m ({c[1]:.3g} W)" for c in cols], "2.0e4 N·s/m"),
        ("C of peak P on the sweep grid (17 C, 2e3-8e4 N·s/m)",
         [f"{c[2]['C_peak']:.3g} N·s/m ({c[2]['P_peak']:.3g} W)" for c in cols], "2.0e4 N·s/m"),
        ("power peak period at C = 2e4 N·s/m, H = 0.25 m", [peak_cell(c[3]) for c in cols],
         "2.8 s"),
        ("P_o scaling (H = 2 m)", [fit_cell(c[4], "P_o") for c in cols], "D^2.4"),
        ("T_o scaling", [fit_cell(c[4], "T_o") for c in cols], "D^0.7"),
        ("C_o scaling", [fit_cell(c[4], "C_o") for c in cols], "D^3.3"),
    ]
    s = ["| quantity | " + " | ".join(f"`{os.path.basename(d)}`" for d in devices) +
         " | paper (3D SPH) |", "|---|" + "---|" * (len(devices) + 1)]
    for name, cells, paper in rows:
        s.append(f"| {name} | " + " | ".join(cells) + f" | {paper} |")
    s += ["", "Commands: " + "; ".join(f"`{c}`" for c in cmds) +
          "; the sweeps of `--table all` for each file."]
    return "\n".join(s)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--device", action="append",
                    help="device file (default cases/wavestar_1to10.linear-theory.toml); "
                    "repeat it for --table summary")
    ap.add_argument("--wec", default="build/tools/wec")
    ap.add_argument("--table", default="all", choices=["pc", "pt", "scale", "all", "summary"])
    ap.add_argument("--depth", type=float, default=3.0, help="water depth of the device file, m")
    ap.add_argument("--out", help="write the markdown here (default: stdout)")
    a = ap.parse_args(argv)
    devices = a.device or ["cases/wavestar_1to10.linear-theory.toml"]
    if a.table != "summary" and len(devices) > 1:
        ap.error("several --device need --table summary")
    with tempfile.TemporaryDirectory() as tmp:
        if a.table == "summary":
            flags = " ".join(f"--device {d}" for d in devices)
            parts = [f"Regenerate: `/usr/bin/python3 tools/seed_study.py --table summary {flags}`",
                     table_summary(a.wec, devices, tmp, a.depth)]
        else:
            device = devices[0]
            parts = [f"Device file: `{device}`. Regenerate: "
                     f"`/usr/bin/python3 tools/seed_study.py --device {device} --table {a.table}`",
                     ""]
            if a.table in ("pc", "all"):
                parts.append(table_pc(a.wec, device, tmp)[0])
            if a.table in ("pt", "all"):
                parts.append(table_pt(a.wec, device, tmp, a.depth)[0])
            if a.table in ("scale", "all"):
                parts.append(table_scale(a.wec, device, tmp, a.depth)[0])
    text = "\n\n".join(parts) + "\n"
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
