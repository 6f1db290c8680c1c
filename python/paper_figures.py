#!/usr/bin/python3
"""The paper's run-based figures (Jiang, Shen & Wang 2015; docs/figures.md).

usage: paper_figures.py FIG DIR — FIG one of 9 10 11 12 13 14 15 16 17 19 20; reads the CSVs
that `granlab figure FIG --runs RUNS --out DIR` wrote into DIR (docs/figures.md) and writes the
PNG(s) figNN_*.png there. numpy + matplotlib (Agg) only.
"""
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy  # noqa: F401
except ImportError as e:  # one clear line for granlab to pass on
    print(f"paper_figures.py: {e} (install python3-matplotlib and python3-numpy)", file=sys.stderr)
    sys.exit(1)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fig_curves  # noqa: E402
import fig_pictures  # noqa: E402

FIGURES = {9: fig_curves.fig9, 10: fig_pictures.fig10, 11: fig_curves.fig11,
           12: fig_curves.fig12, 13: fig_pictures.fig13, 14: fig_curves.fig14,
           15: fig_pictures.fig15, 16: fig_curves.fig16, 17: fig_curves.fig17,
           19: fig_curves.fig19, 20: fig_curves.fig20}


def main(argv):
    if len(argv) != 3 or not argv[1].isdigit() or int(argv[1]) not in FIGURES:
        print(__doc__, file=sys.stderr)
        return 2
    folder = argv[2]
    try:
        figs = FIGURES[int(argv[1])](plt, folder)
    except (OSError, KeyError, ValueError, IndexError) as e:
        print(f"paper_figures.py: figure {argv[1]}: {type(e).__name__}: {e}", file=sys.stderr)
        return 1
    for name, fig in figs.items():
        fig.savefig(os.path.join(folder, name), dpi=110)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
