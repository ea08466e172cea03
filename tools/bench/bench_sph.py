#!/usr/bin/python3
"""SPH throughput benchmark: wecsph `wec run` against PySPH on the same cores.

Runs, in turn and `--repeats` times each (interleaved, so both see the same machine load):
  * PySPH's dam_break_2d example (default WCSPH scheme, --openmp, 2 threads) through
    pysph_dam_break_2d.py, which corrects the example's hard-coded particle mass for the chosen
    --pysph-dx (about 50 000 particles by default);
  * `wec run cases/dam_break_2d.toml` at about 50 000 particles, 1 and 2 threads;
  * `wec run cases/dam_break_3d.toml` at about 200 000 particles, 1 and 2 threads.
and prints medians of particle-steps/s and pair interactions/s and the ratios wecsph / PySPH.

Pair interactions = (i, j) evaluations per force evaluation, summed over force evaluations
(PySPH's PEC integrator: 1 per step; a predictor-corrector: 2 per step). For wecsph they are
read from run.h5's root attribute `pair_evaluations` when the run writes one; otherwise they are
estimated as (ordered pairs closer than 2h in the run's snapshots, count_pairs.py) x steps x
`--wec-evaluations-per-step`, and the report says so.

The figures in docs/PERFORMANCE.md (a busy machine: 200 PySPH steps instead of 0.6 s):
  /usr/bin/python3 tools/bench/bench_sph.py --only pysph,wec2d --repeats 2 --pysph-steps 200 \
      --pysph-count-every 100 --end-2d 0.001 --json /tmp/b2d.json
  /usr/bin/python3 tools/bench/bench_sph.py --only wec3d --repeats 1 --end-3d 0.00025
The issue's full comparison (PySPH over its first 0.6 s of simulated time, 3 repetitions):
  /usr/bin/python3 tools/bench/bench_sph.py --repeats 3 --json /tmp/bench_sph.json
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def machine():
    model = subprocess.run(['lscpu'], capture_output=True, text=True).stdout
    name = re.search(r'Model name:\s*(.*)', model)
    return dict(cpu=name.group(1).strip() if name else 'unknown', cores=os.cpu_count(),
                load_average=os.getloadavg())


def run_pysph(args, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    cmd = [sys.executable, os.path.join(HERE, 'pysph_dam_break_2d.py'), '--dx', str(args.pysph_dx),
           '--tf', str(args.pysph_tf), '--count-every', str(args.pysph_count_every),
           '--out', tempfile.mkdtemp(prefix='pysph_bench_')]
    if args.pysph_steps:
        cmd += ['--max-steps', str(args.pysph_steps)]
    out = subprocess.run(cmd, env=env, capture_output=True, text=True)
    line = [l for l in out.stdout.splitlines() if l.startswith('PYSPH_RESULT ')]
    if out.returncode != 0 or not line:
        raise RuntimeError('PySPH run failed:\n' + out.stdout[-2000:] + out.stderr[-2000:])
    r = json.loads(line[0][len('PYSPH_RESULT '):])
    r.update(threads=threads, command=' '.join(cmd), pairs_source='counted (NNPS)')
    return r


def read_attrs(h5_path):
    import h5py
    with h5py.File(h5_path, 'r') as f:
        attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
        snapshots = sorted(f['snapshots'].keys()) if 'snapshots' in f else []
        return attrs, snapshots


def first(attrs, names):
    for n in names:
        if n in attrs:
            return float(attrs[n])
    return None


def run_wec(args, scene, dp, threads, end_time, sets=()):
    """`wec run` of the scene where it lies (its device file is found relative to it), at dp
    and with further `--set` edits: wec's own edit engine, not a copy of the text."""
    work = tempfile.mkdtemp(prefix='wec_bench_')
    scene_path = scene if os.path.isabs(scene) else os.path.join(ROOT, scene)
    out_dir = os.path.join(work, 'out')
    cmd = [args.wec, 'run', scene_path, '--out', out_dir, '--threads', str(threads),
           '--end-time', repr(end_time), '--quiet', '--set', 'domain.dp=%r' % dp]
    for edit in sets:
        cmd += ['--set', edit]
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    start = time.perf_counter()
    out = subprocess.run(cmd, env=env, capture_output=True, text=True)
    total_wall = time.perf_counter() - start
    if out.returncode != 0:
        raise RuntimeError('wec run failed:\n' + out.stdout[-2000:] + out.stderr[-2000:])
    attrs, snapshots = read_attrs(os.path.join(out_dir, 'run.h5'))
    summary = out.stdout + out.stderr
    steps = first(attrs, ['steps', 'step_count'])
    if steps is None:
        m = re.search(r'(\d+)\s+steps', summary)
        steps = float(m.group(1)) if m else None
    particles = first(attrs, ['particles', 'n_particles', 'particle_count'])
    if particles is None and snapshots:
        import h5py
        with h5py.File(os.path.join(out_dir, 'run.h5'), 'r') as f:
            particles = float(len(f['snapshots'][snapshots[-1]]['density']))
    if particles is None:
        m = re.search(r'(\d+)\s+particles', summary)
        particles = float(m.group(1)) if m else None
    wall = first(attrs, ['wall_seconds', 'loop_seconds', 'wall_time'])
    wall_source = 'run.h5 attribute' if wall is not None else 'whole process'
    wall = wall if wall is not None else total_wall
    pairs = first(attrs, ['pair_evaluations', 'pairs'])
    pairs_source = 'run.h5 attribute pair_evaluations'
    if pairs is None and snapshots:
        counted = json.loads(subprocess.run(
            [sys.executable, os.path.join(HERE, 'count_pairs.py'),
             os.path.join(out_dir, 'run.h5')], capture_output=True, text=True, check=True).stdout)
        per_eval = statistics.mean(c['pairs'] for c in counted)
        pairs = per_eval * steps * args.wec_evaluations_per_step
        pairs_source = ('estimated: snapshot pairs r<2h x steps x %d evaluations/step'
                        % args.wec_evaluations_per_step)
    if steps is None or particles is None:
        raise RuntimeError('cannot find steps/particles of the wec run:\n' + summary[-2000:])
    return dict(code='wecsph', scene=scene, dp=dp, threads=threads, particles=particles,
                steps=steps, wall_s=wall, wall_source=wall_source, process_wall_s=total_wall,
                particle_steps_per_s=particles * steps / wall,
                pairs_per_s=(pairs / wall) if pairs else None,
                pairs_per_particle_step=(pairs / (particles * steps)) if pairs else None,
                pairs_source=pairs_source, command=' '.join(cmd),
                phases={k[len('step_seconds_'):]: float(v) for k, v in attrs.items()
                        if k.startswith('step_seconds_')})


def median_of(runs, key):
    values = [r[key] for r in runs if r.get(key) is not None]
    return statistics.median(values) if values else None


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--repeats', type=int, default=3)
    p.add_argument('--wec', default=os.path.join(ROOT, 'build', 'tools', 'wec'))
    p.add_argument('--only', default='pysph,wec2d,wec3d',
                   help='comma list of the groups to run: pysph, wec2d, wec3d')
    p.add_argument('--pysph-dx', type=float, default=0.0068, help='50 780 particles')
    p.add_argument('--pysph-tf', type=float, default=0.6, help='simulated time (s)')
    p.add_argument('--pysph-steps', type=int, default=0,
                   help='stop after this many steps (0: run the whole --pysph-tf)')
    p.add_argument('--pysph-count-every', type=int, default=2000)
    p.add_argument('--scene-2d', default='cases/dam_break_2d.toml')
    p.add_argument('--scene-3d', default='cases/dam_break_3d.toml',
                   help='falls back to tools/bench/dam_break_3d_bench.toml when absent')
    p.add_argument('--dp-2d', type=float, default=0.05715 / 148, help='a/148: about 50 000')
    p.add_argument('--end-2d', type=float, default=0.02, help='simulated time of a 2D run (s)')
    p.add_argument('--dp-3d', type=float, default=0.0, help='0: the scene file\'s own dp')
    p.add_argument('--end-3d', type=float, default=0.0005,
                   help='simulated time of a 3D run (s); 0 skips 3D')
    p.add_argument('--threads', default='1,2')
    p.add_argument('--wec-evaluations-per-step', type=int, default=2)
    p.add_argument('--json', help='write every run and the medians here')
    args = p.parse_args()

    threads = [int(t) for t in args.threads.split(',')]
    jobs = []
    groups = set(args.only.split(','))
    if 'pysph' in groups:
        jobs.append(('pysph-2d', lambda: run_pysph(args, 2)))
    if 'wec2d' in groups:
        for t in threads:
            jobs.append(('wec-2d-%dt' % t,
                         lambda t=t: run_wec(args, args.scene_2d, args.dp_2d, t, args.end_2d)))
    if 'wec3d' in groups:
        scene3 = os.path.join(ROOT, args.scene_3d)
        if not os.path.exists(scene3):
            scene3 = os.path.join(HERE, 'dam_break_3d_bench.toml')
            print('%s not found: 3D rows use %s' % (args.scene_3d, scene3), file=sys.stderr)
        dp3 = args.dp_3d or float(re.search(r'(?m)^\s*dp\s*=\s*([0-9.eE+-]+)',
                                            open(scene3).read()).group(1))
        if args.end_3d > 0:
            for t in threads:
                jobs.append(('wec-3d-%dt' % t,
                             lambda t=t: run_wec(args, scene3, dp3, t, args.end_3d)))

    info = dict(machine_before=machine())
    runs = {name: [] for name, _ in jobs}
    for rep in range(args.repeats):
        for name, job in jobs:
            try:
                r = job()
            except (RuntimeError, subprocess.CalledProcessError) as e:
                print('%-10s rep %d failed: %s' % (name, rep, e), file=sys.stderr, flush=True)
                continue
            r['load_average'] = os.getloadavg()
            runs[name].append(r)
            print('%-10s rep %d: %d particles, %d steps, %.2f s, %.3g particle-steps/s, %s pairs/s'
                  % (name, rep, r['particles'], r['steps'], r['wall_s'], r['particle_steps_per_s'],
                     '%.3g' % r['pairs_per_s'] if r.get('pairs_per_s') else '?'), flush=True)
    info['machine_after'] = machine()
    medians = {name: dict(particle_steps_per_s=median_of(rs, 'particle_steps_per_s'),
                          pairs_per_s=median_of(rs, 'pairs_per_s'),
                          wall_s=median_of(rs, 'wall_s'), particles=rs[0]['particles'],
                          steps=rs[0]['steps'], pairs_source=rs[0].get('pairs_source'))
               for name, rs in runs.items() if rs}
    print('\nmachine: %s, %d cores, load average %s -> %s' % (
        info['machine_before']['cpu'], info['machine_before']['cores'],
        '/'.join('%.1f' % x for x in info['machine_before']['load_average']),
        '/'.join('%.1f' % x for x in info['machine_after']['load_average'])))
    print('| run | particles | steps | median wall (s) | particle-steps/s | pairs/s | pairs from |')
    print('|---|---|---|---|---|---|---|')
    for name, m in medians.items():
        print('| %s | %d | %d | %.2f | %.3g | %s | %s |' % (
            name, m['particles'], m['steps'], m['wall_s'], m['particle_steps_per_s'],
            '%.3g' % m['pairs_per_s'] if m['pairs_per_s'] else '?', m['pairs_source']))
    ratios = {}
    if 'pysph-2d' in medians and 'wec-2d-2t' in medians:
        ps, ws = medians['pysph-2d'], medians['wec-2d-2t']
        ratios['particle_steps_2t'] = ws['particle_steps_per_s'] / ps['particle_steps_per_s']
        if ws['pairs_per_s']:
            ratios['pairs_2t'] = ws['pairs_per_s'] / ps['pairs_per_s']
        print('\nwecsph / PySPH, 2D, 2 threads: particle-steps/s x%.2f, pairs/s %s' % (
            ratios['particle_steps_2t'],
            'x%.2f' % ratios['pairs_2t'] if 'pairs_2t' in ratios else '?'))
    if args.json:
        json.dump(dict(info=info, runs=runs, medians=medians, ratios=ratios,
                       argv=sys.argv), open(args.json, 'w'), indent=1)


if __name__ == '__main__':
    main()
