#!/usr/bin/python3
"""Cost of the 3D float's free decay: the whole tank against the half tank with a symmetry plane
and the half tank with a fine zone around the float, on 1 and 2 threads, optionally against a
second `wec` build (e.g. the commit before a change).

Runs `wec run` on cases/wavestar_decay_3d.toml (whole tank, y in [-2, 2] m),
cases/wavestar_decay_half_3d.toml (half tank, symmetry = "y") and
cases/wavestar_decay_half_zone_3d.toml (half tank, dp 2 x --dp outside a zone of --dp around the
float: the float's resolution is the same in all three) at the float resolution --dp, each
for --end simulated seconds, interleaved over --repeats rounds so all runs see the same machine
load, and prints medians: particles, steps, wall time, particle-steps/s, the wall time scaled to
the 6 s decay (wall x 6 / end: the still-water time step hardly changes), where a step's time
goes (run.h5 step_seconds_*), and the ratios whole/half and 1/2 threads, and new/old build.

The figures in docs/PERFORMANCE.md:
  /usr/bin/python3 tools/bench/bench_float_3d.py --dp 0.1 --end 0.04 --repeats 3 \\
      --old-wec /path/to/old/build/tools/wec --json /tmp/bench_float_3d.json
"""
import argparse
import json
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import bench_sph  # noqa: E402  (run_wec, machine)

SCENES = {'whole': 'cases/wavestar_decay_3d.toml', 'half': 'cases/wavestar_decay_half_3d.toml',
          'zone': 'cases/wavestar_decay_half_zone_3d.toml'}


DECAY_SECONDS = 6.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--wec', default=os.path.join(ROOT, 'build', 'tools', 'wec'))
    ap.add_argument('--old-wec', help='a second build to compare with (on --old-tanks)')
    ap.add_argument('--old-tanks', default='whole',
                    help='the tanks the old build runs (default whole: a build before the symmetry '
                         'plane does not know half or zone)')
    ap.add_argument('--old-cases', default=os.path.join(ROOT, 'cases'),
                    help='the cases folder of the old build\'s commit (e.g. `git archive COMMIT '
                         'cases | tar -x -C DIR`, then DIR/cases): a build before cc34672 reads '
                         'the float keys of its own time')
    ap.add_argument('--dp', type=float, default=0.1)
    ap.add_argument('--end', type=float, default=0.04, help='simulated seconds per run')
    ap.add_argument('--threads', default='1,2')
    ap.add_argument('--repeats', type=int, default=3)
    ap.add_argument('--tanks', default='whole,half,zone')
    ap.add_argument('--json')
    args = ap.parse_args()
    tanks = args.tanks.split(',')
    threads = [int(t) for t in args.threads.split(',')]
    old_tanks = args.old_tanks.split(',')
    builds = [('new', args.wec)] + ([('old', args.old_wec)] if args.old_wec else [])
    runs = {}
    for rep in range(args.repeats):
        for build, exe in builds:
            for tank in tanks:
                if build == 'old' and tank not in old_tanks:
                    continue
                scene, dp, sets = os.path.join(ROOT, SCENES[tank]), args.dp, ()
                if build == 'old':
                    scene = os.path.join(args.old_cases, os.path.basename(SCENES[tank]))
                if tank == 'zone':  # the zone at --dp, the tank around it at 2 --dp
                    dp, sets = 2.0 * args.dp, ('resolution.zones.0.dp=%r' % args.dp,)
                for t in threads:
                    ns = argparse.Namespace(wec=exe, wec_evaluations_per_step=2)
                    r = bench_sph.run_wec(ns, scene, dp, t, args.end, sets)
                    runs.setdefault((build, tank, t), []).append(r)
                    print('round %d: %s %s %d thread(s): %.0f particles, %.0f steps, %.2f s, '
                          '%.3g particle-steps/s' % (rep + 1, build, tank, t, r['particles'],
                                                     r['steps'], r['wall_s'],
                                                     r['particle_steps_per_s']), flush=True)
    table = []
    for (build, tank, t), rs in runs.items():
        wall = statistics.median(r['wall_s'] for r in rs)
        phases = {}
        for name in rs[0]['phases']:
            phases[name] = statistics.median(r['phases'][name] for r in rs) / wall
        table.append(dict(build=build, tank=tank, threads=t, particles=rs[0]['particles'],
                          steps=rs[0]['steps'], wall_s=wall, walls=[r['wall_s'] for r in rs],
                          particle_steps_per_s=statistics.median(
                              r['particle_steps_per_s'] for r in rs),
                          decay_wall_s=wall * DECAY_SECONDS / args.end, phase_fraction=phases))
    print('\nmachine:', bench_sph.machine())
    print('%-5s %-6s %3s %9s %6s %9s %12s %12s  %s' % ('build', 'tank', 'thr', 'particles',
                                                      'steps', 'wall s', 'p-steps/s',
                                                      '6 s decay', 'step time'))
    for row in table:
        split = ', '.join('%s %.0f%%' % (k, 100 * v) for k, v in row['phase_fraction'].items())
        print('%-5s %-6s %3d %9.0f %6.0f %9.2f %12.3g %10.0f s  %s' % (
            row['build'], row['tank'], row['threads'], row['particles'], row['steps'],
            row['wall_s'], row['particle_steps_per_s'], row['decay_wall_s'], split))
    by = {(r['build'], r['tank'], r['threads']): r for r in table}
    ratios = {}
    for t in threads:
        if ('new', 'whole', t) in by and ('new', 'half', t) in by:
            ratios['whole/half wall, %d thread(s)' % t] = (
                by[('new', 'whole', t)]['wall_s'] / by[('new', 'half', t)]['wall_s'])
        for peer in ('whole', 'half'):
            if ('new', peer, t) in by and ('new', 'zone', t) in by:
                ratios['%s/zone wall, %d thread(s)' % (peer, t)] = (
                    by[('new', peer, t)]['wall_s'] / by[('new', 'zone', t)]['wall_s'])
        for tank in old_tanks:
            if ('old', tank, t) in by and ('new', tank, t) in by:
                ratios['old/new wall, %s, %d thread(s)' % (tank, t)] = (
                    by[('old', tank, t)]['wall_s'] / by[('new', tank, t)]['wall_s'])
    if len(threads) == 2:
        for build, tank in {(b, k) for (b, k, _) in by}:
            one, two = by.get((build, tank, threads[0])), by.get((build, tank, threads[1]))
            if one and two:
                ratios['%s %s: %d/%d threads speed-up' % (build, tank, threads[1], threads[0])] = (
                    one['wall_s'] / two['wall_s'])
    for k, v in sorted(ratios.items()):
        print('%s: x%.2f' % (k, v))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(dict(machine=bench_sph.machine(), args=vars(args), table=table,
                           ratios=ratios), f, indent=1)


if __name__ == '__main__':
    main()
