#!/usr/bin/python3
"""Fig. 7 of Jiang, Shen & Wang (2015): the four simplified contact responses.

usage: contact_figures.py DIR  — reads DIR/fig07_<direction>.csv and fig07_<direction>_path.csv
written by `granlab contact --figure DIR`, writes DIR/fig07_contact_responses.png.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def main(folder):
    panels = [
        ("normal", "du_n", "F_n", "overlap $u_n$ [m]", "normal force $F_n$ [N]"),
        ("tangential", "du_sx", "F_sx", "tangential displacement $u_s$ [m]",
         "tangential resistance $-F_s$ [N]"),
        ("rolling", "dtheta_rx", "M_rx", r"rolling rotation $\theta_r$ [rad]",
         "rolling resistance $-M_r$ [N m]"),
        ("twisting", "dtheta_t", "M_t", r"twisting rotation $\theta_t$ [rad]",
         "twisting resistance $-M_t$ [N m]"),
    ]
    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    drawn = 0
    for ax, (name, inc, out, xl, yl) in zip(axes.flat, panels):
        resp_file = os.path.join(folder, f"fig07_{name}.csv")
        if not os.path.exists(resp_file):
            ax.set_visible(False)
            continue
        path = load(os.path.join(folder, f"fig07_{name}_path.csv"))
        resp = load(resp_file)
        x = np.cumsum(path[inc])
        y = resp[out]
        if name != "normal":
            # The preload steps are not part of the cycle; the law gives the force ON i, which
            # opposes i's relative motion: plot the resistance −F against the motion.
            start = np.argmax(path["du_n"] == 0)
            x, y = x[start:], -y[start:]
        ax.plot(x, y, "-", lw=1.5)
        ax.axhline(0, color="grey", lw=0.5)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.set_title(name)
        ax.ticklabel_format(style="sci", scilimits=(-3, 3))
        drawn += 1
    fig.suptitle("Fig. 7 — simplified contact responses with unloading (granlab contact probe)")
    fig.tight_layout()
    out = os.path.join(folder, "fig07_contact_responses.png")
    fig.savefig(out, dpi=120)
    print(f"wrote {out} ({drawn} panels)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
