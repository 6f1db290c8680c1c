#!/usr/bin/python3
"""Figures of one virtual-lab run (triaxial shearing) from its history.csv.

usage: run_figures.py RUN_DIR  — reads RUN_DIR/history.csv (written by the lab driver; columns
in docs/outputs.md) and writes into RUN_DIR:

  fig_shear.png       deviator q, stress ratio, void ratio e, coordination number CN vs eps_1;
                      its title gives the void ratio before shearing and its target
                      (summary.json, when present)
  fig_energy.png      energy densities vs eps_1, and each dissipation / the elastic energy
                      as a share of the boundary work W
  fig_volumetric.png  volumetric strain eps_v vs eps_1

Only rows with stage == "shear" are plotted. Needs only numpy and matplotlib (Agg backend).
Exit status: 0 on success, 1 if history.csv is missing, empty, lacks a column or has no shear
rows (the message says which), 2 on a usage error.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ELASTIC = [("E_n", "normal"), ("E_s", "sliding"), ("E_r", "rolling"), ("E_t", "twisting")]
DISSIPATION = [("D_s", "sliding"), ("D_r", "rolling"), ("D_t", "twisting"),
               ("D_damp", "local damping"), ("D_visc", "viscous dashpots")]
NEEDED = (["stage", "eps_1", "eps_v", "q", "stress_ratio", "e", "CN", "W", "E_k"]
          + [c for c, _ in ELASTIC] + [c for c, _ in DISSIPATION])


class HistoryError(Exception):
    pass


def sym(column):
    """Mathtext (without the $) for a column name: D_damp -> D_{\\mathrm{damp}}, E_n -> E_{n}."""
    head, _, sub = column.partition("_")
    if len(sub) > 1:
        sub = r"\mathrm{" + sub + "}"
    return f"{head}_{{{sub}}}" if sub else head


def to_float(text):
    try:
        return float(text)
    except ValueError:
        return float("nan")


def load_shear_rows(path):
    """The shear-stage rows of history.csv as {column: numpy array} (stage left out)."""
    if not os.path.isfile(path):
        raise HistoryError(f"{path}: no such file")
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if not header:
            raise HistoryError(f"{path}: empty file (no header row)")
        header = [h.strip() for h in header]
        missing = [c for c in NEEDED if c not in header]
        if missing:
            raise HistoryError(f"{path}: missing column(s) {', '.join(missing)}")
        stage = header.index("stage")
        rows = [r for r in reader if r]
    if not rows:
        raise HistoryError(f"{path}: no data rows after the header")
    shear = [r for r in rows if len(r) == len(header) and r[stage].strip() == "shear"]
    if not shear:
        raise HistoryError(f"{path}: no rows with stage == shear ({len(rows)} rows in all)")
    return {name: np.array([to_float(r[k]) for r in shear])
            for k, name in enumerate(header) if k != stage}


def void_ratio_title(run_dir):
    """The title suffix ', e0 = 0.672 (target 0.65)': the void ratio before shearing and its
    target from RUN_DIR/summary.json (e_before_shear, e_ini_target); '' when either is missing."""
    try:
        with open(os.path.join(run_dir, "summary.json"), encoding="utf-8") as f:
            s = json.load(f)
        e0, target = float(s["e_before_shear"]), float(s["e_ini_target"])
    except (OSError, ValueError, KeyError, TypeError):
        return ""
    return f", e0 = {e0:.3f} (target {target:g})"


def fig_shear(h, out, title=""):
    x = 100.0 * h["eps_1"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True)
    (a, b), (c, d) = axes
    a.plot(x, h["q"] / 1e3, color="C0")
    a.set_ylabel(r"deviator stress $q = \sigma_1 - \sigma_3$ [kPa]")
    b.plot(x, h["stress_ratio"], color="C1")
    b.set_ylabel(r"stress ratio $(\sigma_1-\sigma_3)/(\sigma_1+\sigma_3)$")
    if np.any(np.isfinite(h["stress_ratio"])):
        k = int(np.nanargmax(h["stress_ratio"]))
        ratio = float(np.clip(h["stress_ratio"][k], -1.0, 1.0))
        phi = np.degrees(np.arcsin(ratio))
        b.plot([x[k]], [h["stress_ratio"][k]], "o", color="C1")
        b.annotate(rf"peak $\varphi_m$ = {phi:.1f}$^\circ$ at $\varepsilon_1$ = {x[k]:.2f} %",
                   (x[k], h["stress_ratio"][k]), textcoords="offset points", xytext=(12, -30),
                   bbox=dict(boxstyle="round", fc="white", ec="0.7", alpha=0.9))
    c.plot(x, h["e"], color="C2")
    c.set_ylabel("void ratio $e$")
    d.plot(x, h["CN"], color="C3")
    d.set_ylabel("coordination number CN")
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel(r"axial strain $\varepsilon_1$ [%]")
    fig.suptitle("Triaxial shearing" + title)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def fig_energy(h, out):
    x = 100.0 * h["eps_1"]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 10), sharex=True)
    for k, (col, label) in enumerate(ELASTIC):
        top.plot(x, h[col] / 1e3, ls="--", color=f"C{k}", label=f"elastic, {label} ${sym(col)}$")
    for k, (col, label) in enumerate(DISSIPATION):
        top.plot(x, h[col] / 1e3, ls="-", color=f"C{k + 4}",
                 label=f"dissipated, {label} ${sym(col)}$")
    top.plot(x, h["E_k"] / 1e3, ls=":", color="0.4", label="kinetic $E_k$")
    top.plot(x, h["W"] / 1e3, ls="-", lw=2.2, color="k", label="boundary work $W$")
    top.set_ylabel(r"energy per unit volume [kJ/m$^3$]")
    top.set_title("Energy per unit volume of the sample at the start of shearing")
    top.legend(fontsize=8, ncol=2, loc="upper left")

    w = h["W"]
    wmax = np.nanmax(np.abs(w)) if np.any(np.isfinite(w)) else 0.0
    # Shares only where W is a meaningful fraction of its largest value (no 0/0 at the start).
    ok = np.isfinite(w) & (np.abs(w) > 0.02 * wmax) if wmax > 0 else np.zeros(w.shape, bool)
    safe_w = np.where(ok, w, 1.0)
    shares = []
    for k, (col, label) in enumerate(DISSIPATION):
        style = dict(color=f"C{k + 4}", label=f"{label} ${sym(col)}/W$")
        shares.append((100.0 * h[col] / safe_w, style))
    # The stored elastic energy is a current value (not zero at the start of shearing): its
    # change since then is what W pays for (W = dE_e + D + dE_k).
    elastic = sum(h[c] for c, _ in ELASTIC)
    d_elastic = elastic - elastic[0]
    shares.append((100.0 * d_elastic / safe_w,
                   dict(ls="--", color="k", label=r"elastic, all directions $\Delta E_e/W$")))
    shown = []
    for y, style in shares:
        y = np.where(ok, y, np.nan)
        shown.append(y)
        bottom.plot(x, y, **style)
    finite = np.concatenate(shown)
    finite = finite[np.isfinite(finite)]
    if finite.size:
        lo = min(-5.0, float(finite.min()) - 5.0)
        hi = max(105.0, min(float(finite.max()) + 5.0, 200.0))
        bottom.set_ylim(lo, hi)
    bottom.set_ylabel("share of the boundary work $W$ [%]")
    bottom.set_xlabel(r"axial strain $\varepsilon_1$ [%]")
    bottom.legend(fontsize=8, ncol=2)
    for ax in (top, bottom):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def fig_volumetric(h, out):
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.plot(100.0 * h["eps_1"], 100.0 * h["eps_v"], color="C0")
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel(r"axial strain $\varepsilon_1$ [%]")
    ax.set_ylabel(r"volumetric strain $\varepsilon_v$ [%] (compression +, dilation $-$)")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def main(argv):
    if len(argv) != 2:
        print("usage: run_figures.py RUN_DIR", file=sys.stderr)
        return 2
    run_dir = argv[1]
    try:
        h = load_shear_rows(os.path.join(run_dir, "history.csv"))
    except HistoryError as err:
        print(f"run_figures.py: {err}", file=sys.stderr)
        return 1
    fig_shear(h, os.path.join(run_dir, "fig_shear.png"), void_ratio_title(run_dir))
    fig_energy(h, os.path.join(run_dir, "fig_energy.png"))
    fig_volumetric(h, os.path.join(run_dir, "fig_volumetric.png"))
    print(f"wrote fig_shear.png, fig_energy.png, fig_volumetric.png in {run_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
