#!/usr/bin/python3
"""Count SPH neighbour pairs in one snapshot of a wecsph run.h5 (numpy cell list, no scipy).

Used by bench_sph.py when `wec run` does not report its own pair count: pairs per force
evaluation = number of ordered (i, j), i != j, with |x_i - x_j| < 2h and at least one of the two a
fluid particle (kind 0), i.e. what wecsph's gather loop over every particle evaluates
(sph/core/pair_loop.cpp: boundary particles interact with fluid only).

usage: count_pairs.py RUN.h5 [SNAPSHOT]   (default: every snapshot; prints JSON)
"""
import json
import sys

import h5py
import numpy as np


def count_ordered_pairs(x, radius, fluid=None):
    """Ordered pairs (i != j) closer than radius; x is n x dim. With `fluid` (bool per particle)
    only pairs with at least one fluid particle count."""
    n, dim = x.shape
    cell = np.floor((x - x.min(axis=0)) / radius).astype(np.int64)
    extent = cell.max(axis=0) + 3
    cell += 1  # room for the -1 offset

    def key(c):
        k = c[:, 0]
        for d in range(1, dim):
            k = k * extent[d] + c[:, d]
        return k

    keys = key(cell)
    order = np.argsort(keys, kind='stable')
    sorted_keys = keys[order]
    xs = x[order]
    fs = fluid[order] if fluid is not None else None
    offsets = np.array(np.meshgrid(*[[-1, 0, 1]] * dim, indexing='ij')).reshape(dim, -1).T
    total = 0
    r2 = radius * radius
    for off in offsets:
        target = key(cell[order] + off)
        start = np.searchsorted(sorted_keys, target, side='left')
        stop = np.searchsorted(sorted_keys, target, side='right')
        counts = stop - start
        i = np.repeat(np.arange(n), counts)
        j = np.repeat(start - np.cumsum(np.r_[0, counts[:-1]]), counts) + np.arange(counts.sum())
        d2 = np.sum((xs[i] - xs[j]) ** 2, axis=1)
        hit = (d2 < r2) & (i != j)
        if fs is not None:
            hit &= fs[i] | fs[j]
        total += int(np.count_nonzero(hit))
    return total


def main():
    path = sys.argv[1]
    with h5py.File(path, 'r') as f:
        h = float(f.attrs['h'])
        names = sorted(f['snapshots'].keys())
        if len(sys.argv) > 2:
            names = [sys.argv[2]]
        result = []
        for name in names:
            x = f['snapshots'][name]['position'][...]
            fluid = f['snapshots'][name]['kind'][...] == 0
            pairs = count_ordered_pairs(x, 2.0 * h, fluid)
            result.append(dict(snapshot=name, time=float(f['snapshots'][name].attrs['time']),
                               particles=len(x), pairs=pairs, per_particle=pairs / len(x)))
    print(json.dumps(result))


if __name__ == '__main__':
    main()
