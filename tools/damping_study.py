#!/usr/bin/python3
"""Where the SPH float's damping comes from (issue 18 part 3): the half-tank free decay of the 3D
float (cases/wavestar_decay_half_3d.toml, theta0 = 0.1 rad, 6 s) at several dp with three
viscosity settings, and the natural period and damping ratio fitted to each.

  /usr/bin/python3 tools/damping_study.py --runs DIR [--dp 0.2 0.14] [--wec build/tools/wec]
                                          [--fit-only] [--t1 3.7] [--plot out.png]

Settings: `alpha0.01` the shipped artificial viscosity (Monaghan, alpha = 0.01), `alpha0.002` a
fifth of it, `laminar` the laminar viscosity of water (Lo & Shao 2002, nu = 1e-6 m^2/s) with the
same density diffusion. Runs are `wec run cases/wavestar_decay_half_3d.toml --set
effects.viscosity={...} --set domain.dp=DP --out DIR/dpDP_SETTING --threads 1` (one at a time; an interrupted run is resumed, a finished one
kept). Fit: the damped sinusoid of tools/plot_validation.py over [0, --t1] s (default 3.7 s,
the first two periods, before the damping zones' imperfect absorption returns), and over the
whole record for comparison. The damping that does not change with the viscosity setting is
the wave radiation plus what the resolution itself dissipates; the part that falls with alpha
is the artificial viscosity's.
"""
import argparse
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import plot_validation  # noqa: E402  (series, damped_fit)

CASE = os.path.join(ROOT, 'cases', 'wavestar_decay_half_3d.toml')
# each setting as a `wec run --set` of the case's [effects.viscosity] table (wec's edit engine:
# the case runs where it lies, so its float finds its device file)
SETTINGS = {
    'alpha0.01': 'effects.viscosity={model="monaghan1992", alpha=0.01}',
    'alpha0.002': 'effects.viscosity={model="monaghan1992", alpha=0.002}',
    'laminar': 'effects.viscosity={model="lo_shao2002", nu=1.0e-6}',
}


def run(args, dp, setting):
    out = os.path.join(args.runs, 'dp%g_%s' % (dp, setting))
    if os.path.exists(os.path.join(out, 'done')):
        return out
    if args.fit_only:
        return out if os.path.exists(os.path.join(out, 'run.h5')) else None
    cmd = [args.wec, 'run', CASE, '--threads', '1', '--quiet', '--set', SETTINGS[setting],
           '--set', 'domain.dp=%g' % dp]
    if os.path.exists(os.path.join(out, 'checkpoint.h5')):
        cmd += ['--resume', out]  # the same --set as the run's own (wec run checks)
    else:
        cmd += ['--out', out]
    print(' '.join(cmd), flush=True)
    with open(out + '.log', 'a') as log:
        subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, check=True)
    open(os.path.join(out, 'done'), 'w').close()
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--runs', required=True, help='folder of the runs (outside the repository)')
    ap.add_argument('--dp', type=float, nargs='+', default=[0.2, 0.14])
    ap.add_argument('--wec', default=os.path.join(ROOT, 'build', 'tools', 'wec'))
    ap.add_argument('--fit-only', action='store_true', help='fit the runs there, run nothing')
    ap.add_argument('--t1', type=float, default=3.7)
    ap.add_argument('--plot')
    args = ap.parse_args()
    os.makedirs(args.runs, exist_ok=True)
    rows = []
    for dp in args.dp:
        for setting in SETTINGS:
            out = run(args, dp, setting)
            if out is None:
                continue
            s = plot_validation.series(out)
            t, th = s['time'], s['float.theta']
            early = (t > 0.0) & (t <= args.t1)
            whole = t > 0.0
            if early.sum() < 50:
                continue
            td, zeta, _, res = plot_validation.damped_fit(t[early], th[early])
            td_all, zeta_all, _, _ = plot_validation.damped_fit(t[whole], th[whole])
            rows.append(dict(dp=dp, setting=setting, end=t[-1], period=td, zeta=zeta, rms=res,
                             period_all=td_all, zeta_all=zeta_all))
    print('\n%-5s %-11s %7s | %9s %7s %9s | %9s %7s' % (
        'dp', 'viscosity', 'end s', 'T_d (s)', 'zeta', 'rms rad', 'T_d all', 'z all'))
    for r in rows:
        print('%-5g %-11s %7.2f | %9.3f %7.3f %9.1e | %9.3f %7.3f' % (
            r['dp'], r['setting'], r['end'], r['period'], r['zeta'], r['rms'], r['period_all'],
            r['zeta_all']))
    for dp in args.dp:
        ref = [r for r in rows if r['dp'] == dp and r['setting'] == 'alpha0.01']
        for r in rows:
            if ref and r['dp'] == dp and r['setting'] != 'alpha0.01':
                print('dp %g: %s zeta %.3f = %.0f%% of the shipped alpha\'s %.3f' % (
                    dp, r['setting'], r['zeta'], 100 * r['zeta'] / ref[0]['zeta'], ref[0]['zeta']))
    if args.plot and rows:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(9, 3.2))
        for setting in SETTINGS:
            rs = [r for r in rows if r['setting'] == setting]
            ax[0].plot([r['dp'] for r in rs], [r['zeta'] for r in rs], 'o-', label=setting)
            ax[1].plot([r['dp'] for r in rs], [r['period'] for r in rs], 'o-', label=setting)
        ax[0].set_xlabel('dp (m)')
        ax[0].set_ylabel('damping ratio (first 2 periods)')
        ax[1].set_xlabel('dp (m)')
        ax[1].set_ylabel('natural period (s)')
        ax[1].axhline(1.9, color='k', lw=0.8, ls='--', label='seed 1.9 s')
        ax[1].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)


if __name__ == '__main__':
    main()
