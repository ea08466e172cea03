#!/usr/bin/python3
"""Plot probe series of a wecsph run.h5 against time, to a PNG.

  plot_run.py DIR/run.h5 --list                       channels and their units
  plot_run.py DIR/run.h5 front_x p_far_wall -o a.png  chosen channels, one panel per unit
  plot_run.py DIR/run.h5 -o all.png                   every channel

Options: --t0/--t1 restrict the time axis; --title sets the figure title (default: the file).
Works on a run that is still going (the writer does not lock the file): it shows the last flush.
"""
import argparse
import sys

import h5py
import numpy as np


def units_of(ds):
    u = ds.attrs.get('units', '')
    return u.decode() if isinstance(u, bytes) else str(u)


def channels(series):
    """Channel names in creation order (the probe order of the scene), 'time' excluded."""
    names = []
    series.id.links.iterate(lambda n: names.append(n.decode()) or None,
                            idx_type=h5py.h5.INDEX_CRT_ORDER)
    return [n for n in names if n != 'time']


def main(argv=None):
    p = argparse.ArgumentParser(description='Plot series of a wecsph run.h5 to a PNG.')
    p.add_argument('run', help='path of run.h5')
    p.add_argument('channel', nargs='*', help='series names (default: all)')
    p.add_argument('-o', '--output', default='series.png', help='PNG to write')
    p.add_argument('--list', action='store_true', help='list the channels and exit')
    p.add_argument('--t0', type=float, default=None)
    p.add_argument('--t1', type=float, default=None)
    p.add_argument('--title', default=None)
    args = p.parse_args(argv)

    with h5py.File(args.run, 'r') as f:
        series = f['series']
        available = channels(series)
        if args.list:
            for name in available:
                print('%-24s %-8s %d rows' % (name, units_of(series[name]), len(series[name])))
            return 0
        chosen = args.channel or available
        unknown = [c for c in chosen if c not in available]
        if unknown:
            print('plot_run.py: %s: no series %s (have: %s)' % (
                args.run, ', '.join(unknown), ', '.join(available)), file=sys.stderr)
            return 2
        t = series['time'][...]
        keep = np.ones(len(t), bool)
        if args.t0 is not None:
            keep &= t >= args.t0
        if args.t1 is not None:
            keep &= t <= args.t1
        data = {c: (series[c][...][:len(t)][keep], units_of(series[c])) for c in chosen}
        t = t[keep]

    import matplotlib  # only when plotting: --list and errors stay fast
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    units = list(dict.fromkeys(u for _, u in data.values()))
    fig, axes = plt.subplots(len(units), 1, sharex=True, squeeze=False,
                             figsize=(8, 2.6 * len(units) + 0.6))
    for ax, unit in zip(axes[:, 0], units):
        for name, (values, u) in data.items():
            if u == unit:
                ax.plot(t, values, label=name)
        ax.set_ylabel(unit or '(no units)')
        ax.grid(True, alpha=0.3)
        ax.legend(loc='best', fontsize='small')
    axes[-1, 0].set_xlabel('time (s)')
    fig.suptitle(args.title or args.run, fontsize='medium')
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print('wrote %s (%d rows, %s)' % (args.output, len(t), ', '.join(chosen)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
