#!/usr/bin/python3
"""Write the linear-theory device files of the 1:10 Wavestar-like float (before any SPH calibration).

    /usr/bin/python3 tools/make_linear_theory_device.py            # both files
    /usr/bin/python3 tools/make_linear_theory_device.py --dim 3    # cases/wavestar_1to10.linear-theory.toml
    /usr/bin/python3 tools/make_linear_theory_device.py --dim 2    # cases/wavestar_2d.linear-theory.toml
    /usr/bin/python3 tools/make_linear_theory_device.py --check    # formula self-checks (run by ctest)

3D (from data/validation/hemisphere_hulme1982_added_mass_damping.csv, Hulme 1982):
  All wetted normals of a sphere pass through its centre, so the radiation and excitation forces act
  through the sphere centre and have no moment about it. (At the reference pose the water line of our
  float lies on the sphere, 0.1 m below the centre, so this holds for our float too.) A pitch rate θ'
  about the hinge moves the centre with velocity θ' (u1, u3), u1 = dx_c/dθ = -(z_c - z_h) (surge per
  radian, > 0: lifting swings the hanging float down-wave), u3 = dz_c/dθ = x_c - x_h (heave per radian).
  By virtual work the pitch moment of a centre force F is u·F, and surge-heave coupling of a body of
  revolution vanishes by symmetry, so
      I_a(ω) = a11 u1² + a33 u3²,   B(ω) = b11 u1² + b33 u3²,   X(ω) = u1 X1 + u3 X3.
  Hulme's normalisation (CSV header): K = ω² a/g, A = a_jj/(ρ (2/3) π a³), B = b_jj/(ρ (2/3) π a³ ω).
  Excitation magnitude by the Haskind relation in deep water (Newman 1962, J. Ship Res. 6(3):10-17):
      b_jj = k/(8π ρ g c_g) ∫_0^{2π} |X_j(β)|² dβ = ω³/(4π ρ g³) ∫ |X_j(β)|² dβ   (deep: c_g = g/(2ω)).
  For a body of revolution |X3(β)| is the same for every heading, |X1(β)| = |X1| |cos β|, so
      |X3|² = 2 ρ g³ b33 / ω³,    |X1|² = 4 ρ g³ b11 / ω³   (the surge factor is 2: ∫cos² = π, not 2π).
  (The CSV's derived Xn = sqrt(4B/(3πK)) is the heave form; it tends to 1, the hydrostatic limit.)
  Phase: a body symmetric about its vertical axis has heave excitation from the even part of the
  incident wave and surge excitation from the odd part, so they are exactly 90° apart; their absolute
  phase is not in Hulme's tables and is taken at its long-wave (Froude-Krylov) value: for η = a cos ωt
  at the sphere centre, F3 ∝ cos ωt (phase 0) and F1 ∝ cos(ωt + π/2) (in phase with the horizontal
  fluid acceleration). Hence X = u3|X3| + i u1|X1|, M = |X| a cos(ωt + arg X).
  I_∞: surge A(K = ∞) = 0.2732 from the table; heave A(∞) = 0.5 exactly (as ω → ∞ the free surface is
  φ = 0, the odd image makes hemisphere + image a rigid sphere heaving in unbounded fluid, whose
  added mass is ρ (2/3) π a³; the lower half carries half of it: 0.5 in Hulme's units; the table's
  0.4740, 0.4771 at K = 9, 10 extrapolate in 1/K to 0.505, consistent).
  Frequencies: the union of Hulme's heave and surge K in [0.05, 10]; each coefficient interpolated
  linearly in K; surge below K = 0.1 interpolated towards its exact K → 0 limit A = 0.5, B = 0
  (φ_z = 0 on the surface: hemisphere + even image = a sphere surging in unbounded fluid).

2D (per metre of width): no 2D coefficients are shipped. Simple documented estimate:
  * added mass constant, a11 = a33 = ρ π R²/2 (exact limits of a half-immersed circle: sway as ω → 0,
    heave as ω → ∞, by the same image arguments; the true heave value grows at low frequency);
  * excitation = Froude-Krylov force of the incident wave on the wetted section at the reference pose
    (η = a cos ωt at x_c; deep-water pressure ρ g a e^{kz}; diffraction neglected), complex, so its
    phase is included: F_j = -ρ g a ∮ e^{kz} e^{ik(x - x_c)} n_j dl;
  * damping from the 2D Haskind relation for a symmetric section in deep water (waves radiate both
    ways, c_g = g/(2ω)): b_jj = |X_j|² / (2 ρ g c_g) = ω |X_j|² / (ρ g²).
  The 2D mass is chosen so that the still-water equilibrium is the reference pose (moment balance
  about the hinge with the CoG at the 3D position relative to the hinge); the 2D inertia keeps the 3D
  float's radius of gyration about the CoG (k² = 124.26/220 m²).
"""
import argparse
import math
import os
import sys

import numpy as np

RHO, G, DEPTH = 1000.0, 9.81, 3.0
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CSV = os.path.join(ROOT, "data", "validation", "hemisphere_hulme1982_added_mass_damping.csv")

# Device geometry: DeviceGeometry::wavestar_1to10() in common/geometry/device_geometry.cpp.
R = 0.5
CYL_H = 0.72 - 0.5
CENTRE = np.array([5.0, 0.0, 0.1])
HINGE = np.array([5.0 - 1.598, 0.0, 1.694])
MASS_3D = 220.0
COG = HINGE + np.array([1.4, 0.0, -1.3])
INERTIA_3D = 124.26
PTO_FIXED = HINGE + np.array([0.0, 0.0, 0.824])
PTO_ARM = HINGE - 0.4 * (CENTRE - HINGE) / np.linalg.norm(CENTRE - HINGE)

U1 = -(CENTRE[2] - HINGE[2])  # dx_c/dθ, m/rad
U3 = CENTRE[0] - HINGE[0]  # dz_c/dθ, m/rad


def read_hulme(path):
    heave, surge = [], []
    with open(path) as f:
        header = None
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            cells = line.strip().split(",")
            if header is None:
                header = cells
                continue
            row = dict(zip(header, cells))
            K = math.inf if row["K_omega2a_over_g"] == "inf" else float(row["K_omega2a_over_g"])
            item = (K, float(row["A_added_mass"]), float(row["B_damping"]))
            (heave if row["mode"] == "heave" else surge).append(item)
    return np.array(heave), np.array(surge)


def pto_lever(theta=0.0):
    def rot(p, t):
        d = p - HINGE
        c, s = math.cos(t), math.sin(t)
        return HINGE + np.array([c * d[0] - s * d[2], d[1], s * d[0] + c * d[2]])

    h = 1e-6
    length = lambda t: np.linalg.norm(rot(PTO_ARM, t) - PTO_FIXED)
    return (length(theta + h) - length(theta - h)) / (2 * h)


def cap_stiffness(mass, volume, awp):
    """-dM/dθ at the reference pose while the water line is on the sphere (see tests/rom)."""
    return (RHO * G * awp * U3 ** 2 + RHO * G * volume * (CENTRE[2] - HINGE[2])
            - mass * G * (COG[2] - HINGE[2]))


def linear_estimates(omega, Ia, B, I_axis, K_hs, lever):
    """Natural period (iterating I_a(ω_n)) and optimal linear PTO damping at T = 2.8 s."""
    wn = 2 * math.pi / 1.9
    for _ in range(100):
        wn = math.sqrt(K_hs / (I_axis + np.interp(wn, omega, Ia)))
    w = 2 * math.pi / 2.8
    Iaw, Bw = np.interp(w, omega, Ia), np.interp(w, omega, B)
    c_rot = math.sqrt(Bw ** 2 + (K_hs / w - w * (I_axis + Iaw)) ** 2)
    return 2 * math.pi / wn, c_rot, c_rot / lever ** 2


def fmt_list(values):
    return "[" + ", ".join(f"{v:.10g}" for v in values) + "]"


def fmt_vec(v):
    return "[" + ", ".join(f"{x:.10g}" for x in v) + "]"


def write_file(path, shape, mass, inertia, omega, Ia, Iinf, B, Xa, Xp, prov, summary):
    lines = [
        f"# Linear-theory device file, GENERATED by tools/make_linear_theory_device.py: do not edit by hand.",
        f"# Regenerate: /usr/bin/python3 tools/make_linear_theory_device.py --dim {3 if shape == 'hemisphere-cylinder' else 2}",
        f"# Estimates from these numbers (printed by the generator): {summary}",
        "",
        "[device]",
        f'shape = "{shape}"',
        f"radius = {R:.10g}",
        f"cylinder_height = {CYL_H:.10g}",
        f"sphere_centre = {fmt_vec(CENTRE)}",
        f"hinge = {fmt_vec(HINGE)}",
        f"mass = {mass:.10g}",
        f"cog = {fmt_vec(COG)}",
        f"inertia_cog = {inertia:.10g}",
        "# PTO cylinder ends (not published): the 1:20 WECCCOMP Wavestar linkage scaled by 2. Fixed end",
        "# 0.824 m straight above the hinge; arm end 0.4 m from the hinge on the arm line (hinge -> sphere",
        "# centre) extended beyond the hinge, away from the float, so X_c grows as the float rises",
        f"# (seed §3.2.2); lever dX_c/dθ = {pto_lever():.4f} m/rad at θ = 0.",
        f"pto_fixed = {fmt_vec(PTO_FIXED)}",
        f"pto_arm = {fmt_vec(PTO_ARM)}",
        "",
        "[water]",
        f"depth = {DEPTH}",
        f"density = {RHO}",
        f"gravity = {G}",
        "",
        "[pto]",
        'kind = "linear"',
        "stiffness = 0.0",
        "",
        "[hydrodynamics]",
        f"omega = {fmt_list(omega)}",
        f"added_inertia = {fmt_list(Ia)}",
        f"added_inertia_inf = {Iinf:.10g}",
        f"radiation_damping = {fmt_list(B)}",
        f"excitation_amplitude = {fmt_list(Xa)}",
        f"excitation_phase = {fmt_list(Xp)}",
        "quadratic_damping = 0.0",
        "",
        "[provenance]",
    ]
    for key, text in prov.items():
        lines.append(f'{key} = "{text}"')
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def common_provenance(dim):
    return {
        "geometry": "seed paper §3.1 (Zheng et al. 2021): hemisphere D = 1 m + cylinder, total height 0.72 m, "
                    "draught 0.4 m, sphere centre (5, 0, 0.1) m; hinge 1.598 m up-wave of the float axis and "
                    "1.694 m above still water from a public DualSPHysics model of the same experiment"
                    + ("; 2D: the same section per metre of width (half-disc + rectangle)" if dim == 2 else ""),
        "pto_points": "not published: 1:20 WECCCOMP Wavestar linkage scaled by 2 (fixed end 0.824 m above the hinge, "
                      "arm end 0.4 m from the hinge on the arm line beyond the hinge, away from the float)",
        "quadratic_damping": "none: linear potential theory has no viscous damping; to be identified from SPH free decay",
        "generated_by": f"/usr/bin/python3 tools/make_linear_theory_device.py --dim {dim}",
    }


def make_3d(path):
    heave, surge = read_hulme(CSV)
    # surge below K = 0.1: towards the exact K -> 0 limit (A = 0.5, B = 0)
    surge_finite = surge[np.isfinite(surge[:, 0])]
    surge_inf = surge[~np.isfinite(surge[:, 0])]
    surge_ext = np.vstack([[0.0, 0.5, 0.0], surge_finite])
    Ks = np.union1d(heave[:, 0], surge_finite[:, 0])
    Ks = Ks[(Ks >= 0.05) & (Ks <= 10.0)]
    A33 = np.interp(Ks, heave[:, 0], heave[:, 1])
    B33 = np.interp(Ks, heave[:, 0], heave[:, 2])
    A11 = np.interp(Ks, surge_ext[:, 0], surge_ext[:, 1])
    B11 = np.interp(Ks, surge_ext[:, 0], surge_ext[:, 2])
    omega = np.sqrt(Ks * G / R)
    m_ref = RHO * 2.0 / 3.0 * math.pi * R ** 3
    a11, a33 = A11 * m_ref, A33 * m_ref
    b11, b33 = B11 * m_ref * omega, B33 * m_ref * omega
    Ia = a11 * U1 ** 2 + a33 * U3 ** 2
    B = b11 * U1 ** 2 + b33 * U3 ** 2
    X1 = np.sqrt(4 * RHO * G ** 3 * b11 / omega ** 3)
    X3 = np.sqrt(2 * RHO * G ** 3 * b33 / omega ** 3)
    Xc = U3 * X3 + 1j * U1 * X1
    A11_inf = float(surge_inf[0, 1]) if len(surge_inf) else 0.2732
    A33_inf = 0.5
    Iinf = m_ref * (A11_inf * U1 ** 2 + A33_inf * U3 ** 2)

    # linear estimates (reference pose, small-angle cap stiffness)
    d = CENTRE[2]
    volume = math.pi * (R - d) ** 2 * (3 * R - (R - d)) / 3
    K_hs = cap_stiffness(MASS_3D, volume, math.pi * (R * R - d * d))
    I_axis = INERTIA_3D + MASS_3D * ((COG[0] - HINGE[0]) ** 2 + (COG[2] - HINGE[2]) ** 2)
    Tn, c_rot, c_lin = linear_estimates(omega, Ia, B, I_axis, K_hs, pto_lever())
    summary = (f"K_hs(θ=0) = {K_hs:.0f} N·m/rad, I_axis = {I_axis:.2f} kg·m², natural period {Tn:.3f} s "
               f"(seed: about 1.9 s), at T = 2.8 s C_opt = {c_rot:.0f} N·m·s/rad = {c_lin:.3g} N·s/m "
               f"through the PTO lever (seed: about 2e4 N·s/m)")
    prov = common_provenance(3)
    prov.update({
        "mass": "seed §3.1: 220 kg, CoG (1.4, 0, -1.3) m from the pitch axis, 124.26 kg·m² (taken about the CoG; "
                "the paper does not say about which point)",
        "added_inertia": "Hulme (1982) floating hemisphere, surge and heave (data/validation/"
                         "hemisphere_hulme1982_added_mass_damping.csv), combined at the sphere centre: "
                         "I_a = a11 dz² + a33 dx² with (dx, dz) = (1.598, -1.594) m the centre's offset from the "
                         "hinge. CAVEATS: Hulme's hemisphere is centred on the free surface (draught R, wall-sided "
                         "at the water line) whereas ours has draught 0.8 R with its centre 0.1 m above the water; "
                         "Hulme is deep water whereas the tank has h = 3 m (kh = 1.67 at T = 2.8 s). "
                         "added_inertia_inf: surge A(inf) = 0.2732 (table), heave A(inf) = 0.5 (exact image argument)",
        "radiation_damping": "same source and combination: B = b11 dz² + b33 dx²; same caveats (draught 0.8 R vs R, "
                             "deep water vs h = 3 m); surge below K = 0.1 interpolated to its K -> 0 limit B = 0",
        "excitation": "Haskind relation for a body of revolution in deep water (Newman 1962): |X3|² = 2 ρ g³ b33/ω³, "
                      "|X1|² = 4 ρ g³ b11/ω³; X = dx·X3 + i·(-dz)·X1 (heave and surge 90° apart by symmetry, "
                      "absolute phase at its long-wave Froude-Krylov value), referred to the incident crest at the "
                      "sphere centre x = 5 m; same caveats as added_inertia",
    })
    write_file(path, "hemisphere-cylinder", MASS_3D, INERTIA_3D, omega, Ia, Iinf, B, np.abs(Xc),
               np.angle(Xc), prov, summary)
    return summary


def fk_excitation_2d(omega):
    """Froude-Krylov force (per metre, per metre of wave amplitude) on the wetted half-disc arc."""
    d = CENTRE[2]
    phi0 = math.asin(d / R)  # wetted arc: angle from -π + φ0 ... -φ0 (measured from +x, centre frame)
    n = 4000
    phis = np.linspace(-math.pi + phi0, -phi0, n + 1)
    mid = 0.5 * (phis[1:] + phis[:-1])
    dl = R * (phis[1] - phis[0])
    nx, nz = np.cos(mid), np.sin(mid)
    x = R * nx  # relative to x_c
    z = d + R * nz  # absolute (still water z = 0)
    F1, F3 = [], []
    for w in omega:
        k = w * w / G  # deep water, like the 3D coefficients
        p = RHO * G * np.exp(k * z) * np.exp(1j * k * x)
        F1.append(-np.sum(p * nx) * dl)
        F3.append(-np.sum(p * nz) * dl)
    return np.array(F1), np.array(F3)


def make_2d(path):
    heave, surge = read_hulme(CSV)
    Ks = np.union1d(heave[:, 0], surge[np.isfinite(surge[:, 0]), 0])
    Ks = Ks[(Ks >= 0.05) & (Ks <= 10.0)]
    omega = np.sqrt(Ks * G / R)
    d = CENTRE[2]
    area = R * R * math.acos(d / R) - d * math.sqrt(R * R - d * d)  # segment below z = 0
    # mass per metre so that buoyancy and weight moments balance at θ = 0
    mass = RHO * area * (CENTRE[0] - HINGE[0]) / (COG[0] - HINGE[0])
    inertia = mass * INERTIA_3D / MASS_3D
    a_half = RHO * math.pi * R * R / 2
    Ia = np.full_like(omega, a_half * (U1 ** 2 + U3 ** 2))
    Iinf = a_half * (U1 ** 2 + U3 ** 2)
    F1, F3 = fk_excitation_2d(omega)
    b11 = omega * np.abs(F1) ** 2 / (RHO * G * G)
    b33 = omega * np.abs(F3) ** 2 / (RHO * G * G)
    B = b11 * U1 ** 2 + b33 * U3 ** 2
    # F(t) = Re{F e^{-iωt}} = |F| cos(ωt - arg F): phase = -arg F in M = |X| a cos(ωt + phase)
    Xc = np.conj(U1 * F1 + U3 * F3)
    K_hs = cap_stiffness(mass, area, 2 * math.sqrt(R * R - d * d))
    I_axis = inertia + mass * ((COG[0] - HINGE[0]) ** 2 + (COG[2] - HINGE[2]) ** 2)
    Tn, c_rot, c_lin = linear_estimates(omega, Ia, B, I_axis, K_hs, pto_lever())
    summary = (f"K_hs(θ=0) = {K_hs:.0f} N·m/rad/m, I_axis = {I_axis:.2f} kg·m²/m, natural period {Tn:.3f} s, "
               f"at T = 2.8 s C_opt = {c_rot:.0f} N·m·s/rad/m = {c_lin:.3g} N·s/m per metre")
    prov = common_provenance(2)
    prov.update({
        "mass": f"chosen (2D analogue, per metre): mass = ρ A_sub (x_c - x_h)/(x_cog - x_h) = {mass:.4f} kg/m so "
                f"that the still-water equilibrium is the reference pose (A_sub = {area:.6f} m², the circular "
                f"segment below z = 0; CoG at the 3D position); inertia_cog keeps the 3D radius of gyration "
                f"about the CoG (124.26/220 m²)",
        "added_inertia": "SIMPLE ESTIMATE, no 2D coefficients available: constant a11 = a33 = ρ π R²/2 (exact sway "
                         "K -> 0 and heave K -> inf limits of a half-immersed circle), combined at the disc centre "
                         "as I_a = a11 dz² + a33 dx²; the disc is 0.1 m above the water, not half-immersed",
        "radiation_damping": "SIMPLE ESTIMATE: 2D Haskind relation for a symmetric section in deep water, "
                             "b_jj = ω |X_j|²/(ρ g²), with X_j the Froude-Krylov estimate (see excitation)",
        "excitation": "SIMPLE ESTIMATE: Froude-Krylov force of the deep-water incident wave on the wetted arc at "
                      "the reference pose (diffraction neglected), per metre of width, referred to the incident "
                      "crest at x = 5 m; moment = dx F3 + (-dz) F1",
    })
    write_file(path, "cylinder-section-2d", mass, inertia, omega, Ia, Iinf, B, np.abs(Xc),
               np.angle(Xc), prov, summary)
    return summary


def self_check():
    """Consistency checks of the formulas above against limits they must reach (exit 1 on failure)."""
    heave, surge = read_hulme(CSV)
    failures = []
    # 1. Heave Haskind in Hulme's units is the CSV's derived Xn = sqrt(4B/(3πK)).
    m_ref = RHO * 2.0 / 3.0 * math.pi * R ** 3
    with open(CSV) as f:
        rows = [l.strip().split(",") for l in f if l.startswith("heave,")]
    for row in rows:
        K, B, xn = float(row[1]), float(row[3]), float(row[4])
        w = math.sqrt(K * G / R)
        X3 = math.sqrt(2 * RHO * G ** 3 * B * m_ref * w / w ** 3)
        if abs(X3 / (RHO * G * math.pi * R ** 2) / xn - 1) > 1e-4:
            failures.append(f"heave Haskind at K = {K}: {X3 / (RHO * G * math.pi * R ** 2)} vs CSV Xn {xn}")
    # 2. Surge Haskind (factor 4, not 2) against the long-wave limit (ρV + a11) ω² of a small body:
    #    within 12 % at K = 0.1, 0.2 where B is still resolved by the table's digits.
    ratios = []
    for K, A, B in surge[:2]:
        w = math.sqrt(K * G / R)
        X1 = math.sqrt(4 * RHO * G ** 3 * B * m_ref * w / w ** 3)
        ratios.append(X1 / ((1 + A) * m_ref * w * w))
    if not all(abs(r - 1) < 0.12 for r in ratios):
        failures.append(f"surge Haskind vs long-wave limit: ratios {ratios}")
    # 3. Heave added mass tends to the exact A(∞) = 0.5 used for I_∞ (1/K extrapolation of K = 9, 10).
    a9, a10 = heave[-2, 1], heave[-1, 1]
    a_inf = a10 + (a10 - a9) * (1 / 10) / (1 / 9 - 1 / 10)
    if abs(a_inf - 0.5) > 0.01:
        failures.append(f"heave A(inf) extrapolates to {a_inf}, not 0.5")
    print(f"self-check: heave Haskind = CSV Xn ({len(rows)} rows); surge Haskind / long-wave limit "
          f"= {ratios[0]:.3f}, {ratios[1]:.3f}; heave A(inf) extrapolated {a_inf:.4f} (exact 0.5)")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dim", type=int, choices=[2, 3], help="write only the 2D or the 3D file")
    ap.add_argument("--check", action="store_true", help="run the formula self-checks and exit")
    ap.add_argument("--out-dir", default=os.path.join(ROOT, "cases"),
                    help="folder for the files (default: cases/ of this repository)")
    args = ap.parse_args()
    if args.check:
        return self_check()
    if args.dim in (None, 3):
        out = os.path.join(args.out_dir, "wavestar_1to10.linear-theory.toml")
        print(f"{out}: {make_3d(out)}")
    if args.dim in (None, 2):
        out = os.path.join(args.out_dir, "wavestar_2d.linear-theory.toml")
        print(f"{out}: {make_2d(out)}")


if __name__ == "__main__":
    sys.exit(main())
