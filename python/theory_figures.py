#!/usr/bin/python3
"""Figs. 4 and 6 of Jiang, Shen & Wang (2015): the rolling (Eq. 18) and twisting (Eq. 30)
reference curves and their equal-work elastic-perfectly-plastic (EPP) simplifications.

usage: theory_figures.py DIR  — reads DIR/rolling_curve.csv, DIR/twisting_curve.csv
(columns theta_ratio,reference,epp) and DIR/plateau_vs_upper.csv (the row with selected = 1 is
the upper limit the EPP curves were built with), all written by `granlab theory --out DIR`;
writes DIR/fig04_rolling.png and DIR/fig06_twisting.png. Dimensionless throughout.
"""
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as e:  # one clear line for granlab to pass on
    print(f"theory_figures.py: {e} (install python3-matplotlib and python3-numpy)",
          file=sys.stderr)
    sys.exit(1)


def load(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def selected_row(folder):
    table = np.atleast_1d(load(os.path.join(folder, "plateau_vs_upper.csv")))
    rows = table[table["selected"] == 1]
    if len(rows) != 1:
        raise ValueError("plateau_vs_upper.csv: expected exactly one row with selected = 1")
    return rows[0]


def draw(folder, csv_name, png_name, plateau, upper, title, xlabel, ylabel, unit, limit):
    curve = load(os.path.join(folder, csv_name))
    theta = curve["theta_ratio"]
    x_max = max(5.0, upper)
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    ax.plot(theta, curve["reference"], "k-", lw=1.8, label="reference curve")
    ax.plot(theta, curve["epp"], "r--", lw=1.6,
            label=f"EPP, equal work on [0, {upper:g}]: plateau {plateau:.4f} {unit}")
    ax.axhline(limit, color="0.6", lw=0.8, ls=":")
    ax.text(0.02 * x_max, limit, f"limit {limit:.4g}", va="bottom", color="0.4", fontsize=8)
    ax.axvline(upper, color="0.6", lw=0.8, ls="-.")
    ax.annotate(f"b = {plateau:.4f}", xy=(plateau, plateau), xytext=(plateau + 0.08 * x_max, plateau - 0.15 * limit),
                arrowprops=dict(arrowstyle="->", color="r"), color="r")
    ax.set_xlim(0.0, x_max)
    ax.set_ylim(0.0, 1.15 * limit)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, lw=0.3)
    ax.legend(loc="lower right", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, png_name), dpi=150)
    plt.close(fig)


def main(folder):
    row = selected_row(folder)
    upper = float(row["upper"])
    draw(folder, "rolling_curve.csv", "fig04_rolling.png", float(row["rolling_plateau"]), upper,
         "Fig. 4 — rolling resistance (Eq. 18) and its EPP simplification",
         r"$\theta_r / \theta_{r0}$", r"$M_r / M_{r0}$,  $M_{r0} = F_n R / 4$",
         r"$M_{r0}$", 4.0)
    draw(folder, "twisting_curve.csv", "fig06_twisting.png", float(row["twisting_plateau"]), upper,
         "Fig. 6 — twisting resistance (Eq. 30) and its EPP simplification",
         r"$\theta_t / \theta_{t0}$", r"$M_t / M_{t0}$,  $M_{t0} = \mu F_n R / 2$",
         r"$M_{t0}$", 4.0 / 3.0)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: theory_figures.py DIR", file=sys.stderr)
        sys.exit(2)
    try:
        sys.exit(main(sys.argv[1]))
    except (OSError, ValueError) as e:
        print(f"theory_figures.py: {e}", file=sys.stderr)
        sys.exit(1)
