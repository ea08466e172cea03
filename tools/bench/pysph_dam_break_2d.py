#!/usr/bin/python3
"""PySPH peer for the wecsph SPH benchmark: PySPH's own dam_break_2d example (default WCSPH
scheme, PEC integrator, WendlandQuintic kernel) at a chosen particle spacing, timed over a fixed
simulated time, with its pair interactions counted.

Why a driver and not `pysph_run dam_break_2d --dx ...`: the example sets every particle's mass
m = dx0^2 rho0 and smoothing length h = hdx dx0 from the module-level default dx0 = 0.03, whatever
--dx says. With a smaller --dx the particles are too heavy (so density and pressure are wrong) and
UpdateSmoothingLengthFerrari (h = hdx (m/rho)^(1/2)) then restores h for the default dx, so the
run is both wrong and far more expensive per particle than intended. This driver subclasses the
example and sets m = dx^2 rho0 and h = hdx dx for the chosen dx; nothing else changes.

Counting pair interactions: the default scheme has one neighbour-loop group per force evaluation
(ContinuityEquation + MomentumEquation + XSPHCorrection for fluid<-fluid and fluid<-boundary,
ContinuityEquation for boundary<-fluid) and the PEC integrator evaluates forces once per step. PySPH
evaluates the kernel for every neighbour its NNPS returns (r < 2 max(h_i, h_j), the particle itself
included). Every `--count-every` steps this driver rebuilds a linked-list NNPS on the current
positions and counts those (dest, source) neighbours exactly; pairs per step is their mean over the
run, and the counting time is subtracted from the timed solve.

Prints one JSON line (prefix 'PYSPH_RESULT ') with particles, steps, wall seconds, pairs per step,
particle-steps/s and pairs/s.
"""
import argparse
import json
import sys
import time

import numpy as np

from pysph.base.nnps import LinkedListNNPS
from pysph.examples import dam_break_2d as example
from cyarray.carray import UIntArray


class MassCorrectedDamBreak2D(example.DamBreak2D):
    """The example with m and h set from the chosen dx (see the module docstring)."""

    def __init__(self, *args, count_every=2000, **kw):
        super().__init__(*args, **kw)
        self.count_every = count_every
        self.pair_samples = []   # pairs per force evaluation, sampled during the run
        self.counting_seconds = 0.0

    def create_particles(self):
        particles = super().create_particles()
        for pa in particles:
            pa.m[:] = self.dx * self.dx * example.ro
            pa.h[:] = self.hdx * self.dx
        return particles

    def count_pairs(self):
        start = time.perf_counter()
        arrays = self.particles
        names = [pa.name for pa in arrays]
        fluid, boundary = names.index('fluid'), names.index('boundary')
        nnps = LinkedListNNPS(dim=2, particles=arrays, radius_scale=2.0)
        nbrs = UIntArray()
        total = 0
        for dst, src in ((fluid, fluid), (fluid, boundary), (boundary, fluid)):
            for i in range(arrays[dst].get_number_of_particles()):
                nnps.get_nearest_particles(src, dst, i, nbrs)
                total += nbrs.length
        self.pair_samples.append(total)
        self.counting_seconds += time.perf_counter() - start

    def post_step(self, solver):
        if solver.count % self.count_every == 0:
            self.count_pairs()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--dx', type=float, required=True, help='particle spacing (m)')
    parser.add_argument('--tf', type=float, default=0.6, help='simulated time (s)')
    parser.add_argument('--max-steps', type=int, default=None)
    parser.add_argument('--count-every', type=int, default=2000)
    parser.add_argument('--out', default='/tmp/pysph_bench', help='PySPH output directory')
    args = parser.parse_args()

    app = MassCorrectedDamBreak2D(count_every=args.count_every)
    argv = ['--openmp', '--dx', str(args.dx), '--tf', str(args.tf), '-d', args.out,
            '--disable-output', '-q']
    if args.max_steps:
        argv += ['--max-steps', str(args.max_steps)]
    app.setup(argv)
    n = sum(pa.get_number_of_particles() for pa in app.particles)
    fluid = [pa for pa in app.particles if pa.name == 'fluid'][0]
    assert np.allclose(fluid.m, args.dx**2 * example.ro), 'mass not corrected'
    app.count_pairs()  # initial configuration
    counting_before = app.counting_seconds
    start = time.perf_counter()
    app.solver.solve(False)
    solve = time.perf_counter() - start - (app.counting_seconds - counting_before)
    app.count_pairs()  # final configuration
    steps = app.solver.count
    pairs = float(np.mean(app.pair_samples))
    result = dict(code='pysph', dx=args.dx, particles=n, fluid=fluid.get_number_of_particles(),
                  steps=steps, t_end=app.solver.t, wall_s=solve,
                  pairs_per_step=pairs, neighbours_per_particle=pairs / n,
                  pairs_per_step_without_self=pairs - fluid.get_number_of_particles(),
                  particle_steps_per_s=n * steps / solve, pairs_per_s=pairs * steps / solve)
    print('PYSPH_RESULT ' + json.dumps(result))
    sys.stdout.flush()


if __name__ == '__main__':
    main()
