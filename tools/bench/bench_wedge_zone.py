#!/usr/bin/python3
"""Cost of the Zhao et al. (1996) wedge drop with a fine zone around the keel against the uniform
run at the zone's spacing, and the force the two give (issue 17: slamming is where a zone pays).

Runs `wec run cases/wedge_drop_zhao1996_2d.toml` (a) at the uniform --dp and (b) at 2 x --dp with
the zone of VariableResolution.WedgeDropWithAKeelZoneHasTheUniformFineForce (x in [-0.5, 0.5] m,
z > -0.35 m: the wedge, its jets and the water it displaces) at --dp, each to --end-ms after the
keel meets the water, interleaved over --repeats rounds on each of --threads, and prints medians
of particles, steps, wall time (run.h5 wall_seconds), particle-steps/s, the uniform/zone wall
ratio, and the section force (0.2 m of the 2D force, as the seed's figure) of each at 2.5, 5,
7.5 and 10 ms after contact with the zone's difference from the uniform run.

The figures in docs/PERFORMANCE.md:
  /usr/bin/python3 tools/bench/bench_wedge_zone.py --dp 0.01 --end-ms 10 --repeats 3
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import bench_sph  # noqa: E402  (machine)

SCENE = os.path.join(ROOT, 'cases', 'wedge_drop_zhao1996_2d.toml')
DROP = 0.02    # m: the keel starts this far above the still water
SPEED = 6.15   # m/s: the drop speed at contact (the scene's)
SECTION = 0.2  # m: the 2D force per metre times the seed's section width
ZONE = '\n[[resolution.zones]]\nlower = [-0.5, -0.35]\nupper = [0.5, 0.6]\ndp = %r\n'


def force_after_contact(h5, ms):
    """The section force at each of `ms` milliseconds after the keel reaches z = 0."""
    with h5py.File(h5, 'r') as f:
        t = f['series/time'][:]
        depth = -(DROP + f['series/wedge.position'][:])
        force = f['series/wedge.force_fluid'][:]
    t_contact = np.interp(0.0, depth, t)
    return [SECTION * float(np.interp(t_contact + 1e-3 * m, t, force)) for m in ms]


def run(wec, scene, dp, threads, end_time, ms):
    work = tempfile.mkdtemp(prefix='wec_bench_wedge_')
    out = os.path.join(work, 'out')
    cmd = [wec, 'run', scene, '--out', out, '--threads', str(threads), '--end-time',
           repr(end_time), '--quiet', '--set', 'domain.dp=%r' % dp,
           '--set', 'output.series_interval=0.0001', '--set', 'output.snapshot_interval=0.0']
    p = subprocess.run(cmd, env=dict(os.environ, OMP_NUM_THREADS=str(threads)),
                       capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError('wec run failed: %s\n%s%s' % (' '.join(cmd), p.stdout[-2000:],
                                                        p.stderr[-2000:]))
    h5 = os.path.join(out, 'run.h5')
    with h5py.File(h5, 'r') as f:
        attrs = dict(f.attrs)
    steps, wall = float(attrs['steps']), float(attrs['wall_seconds'])
    particles = round(float(attrs['particle_steps_per_second']) * wall / steps)
    return dict(particles=particles, steps=steps, wall_s=wall,
                particle_steps_per_s=particles * steps / wall,
                force=force_after_contact(h5, ms), command=' '.join(cmd))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--wec', default=os.path.join(ROOT, 'build', 'tools', 'wec'))
    ap.add_argument('--dp', type=float, default=0.01, help='the zone\'s (and the uniform run\'s)')
    ap.add_argument('--end-ms', type=float, default=10.0, help='ms after contact')
    ap.add_argument('--threads', default='1,2')
    ap.add_argument('--repeats', type=int, default=3)
    ap.add_argument('--json')
    args = ap.parse_args()
    ms = [m for m in (2.5, 5.0, 7.5, 10.0) if m <= args.end_ms + 1e-9]
    end_time = DROP / SPEED + 1e-3 * (args.end_ms + 0.1)
    zone_scene = os.path.join(tempfile.mkdtemp(prefix='wec_bench_wedge_scene_'),
                              os.path.basename(SCENE))
    with open(SCENE) as f, open(zone_scene, 'w') as g:
        g.write(f.read() + ZONE % args.dp)
    threads = [int(t) for t in args.threads.split(',')]
    runs = {}
    for rep in range(args.repeats):
        for kind, scene, dp in (('uniform', SCENE, args.dp), ('zone', zone_scene, 2 * args.dp)):
            for t in threads:
                r = run(args.wec, scene, dp, t, end_time, ms)
                runs.setdefault((kind, t), []).append(r)
                print('round %d: %-7s %d thread(s): %.0f particles, %.0f steps, %.2f s, '
                      '%.3g particle-steps/s' % (rep + 1, kind, t, r['particles'], r['steps'],
                                                 r['wall_s'], r['particle_steps_per_s']),
                      flush=True)
    print('\nmachine:', bench_sph.machine())
    table = {}
    print('%-8s %3s %9s %6s %9s %12s  %s' % ('run', 'thr', 'particles', 'steps', 'wall s',
                                            'p-steps/s', 'force at ' + ', '.join(
                                                '%g' % m for m in ms) + ' ms (N)'))
    for (kind, t), rs in runs.items():
        row = dict(kind=kind, threads=t, particles=rs[0]['particles'], steps=rs[0]['steps'],
                   wall_s=statistics.median(r['wall_s'] for r in rs),
                   walls=[r['wall_s'] for r in rs],
                   particle_steps_per_s=statistics.median(r['particle_steps_per_s'] for r in rs),
                   force=rs[0]['force'], command=rs[0]['command'])
        table[(kind, t)] = row
        print('%-8s %3d %9.0f %6.0f %9.2f %12.3g  %s' % (
            kind, t, row['particles'], row['steps'], row['wall_s'], row['particle_steps_per_s'],
            ', '.join('%.0f' % v for v in row['force'])))
    ratios = {}
    for t in threads:
        u, z = table[('uniform', t)], table[('zone', t)]
        ratios['uniform/zone wall, %d thread(s)' % t] = u['wall_s'] / z['wall_s']
        ratios['uniform/zone particle-steps, %d thread(s)' % t] = (
            u['particles'] * u['steps'] / (z['particles'] * z['steps']))
    for k, v in sorted(ratios.items()):
        print('%s: x%.2f' % (k, v))
    u, z = table[('uniform', threads[0])], table[('zone', threads[0])]
    print('zone force against uniform: ' + ', '.join(
        '%g ms %+.2f%%' % (m, 100 * (b / a - 1)) for m, a, b in zip(ms, u['force'], z['force'])))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(dict(machine=bench_sph.machine(), args=vars(args),
                           table=list(table.values()), ratios=ratios), f, indent=1)


if __name__ == '__main__':
    main()
