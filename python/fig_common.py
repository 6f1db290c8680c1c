"""Shared helpers of the paper-figure scripts (paper_figures.py): CSV reading and grouping.
numpy + matplotlib (Agg) only; the CSVs are written by `granlab figure` (docs/figures.md)."""
import csv
import math
import os


def read(folder, name):
    """Rows of folder/name as a list of dicts; numbers converted to float where possible."""
    rows = []
    with open(os.path.join(folder, name), newline="") as f:
        for r in csv.DictReader(f):
            out = {}
            for k, v in r.items():
                try:
                    out[k] = float(v)
                except ValueError:
                    out[k] = v
            rows.append(out)
    return rows


def group(rows, *keys):
    """Ordered dict: tuple of key values -> rows (in file order)."""
    out = {}
    for r in rows:
        out.setdefault(tuple(r[k] for k in keys), []).append(r)
    return out


def col(rows, key):
    return [r[key] for r in rows]


def e0_label(rows):
    """The void ratio reached before shearing next to its target, e.g. "e0 = 0.672 (target 0.65)";
    for rows of several runs the range of the reached values, "e0 = 0.664–0.672 (target 0.65)".
    Columns e_before_shear and e_ini of the figure CSVs."""
    if isinstance(rows, dict):
        rows = [rows]
    def finite(key):
        return sorted({r[key] for r in rows
                       if isinstance(r.get(key), float) and math.isfinite(r[key])})
    reached, targets = finite("e_before_shear"), finite("e_ini")
    target = "/".join(f"{t:g}" for t in targets)
    if not reached:
        return f"e_ini target {target}" if target else "e0 unknown"
    lo, hi = f"{reached[0]:.3f}", f"{reached[-1]:.3f}"
    e0 = lo if lo == hi else f"{lo}–{hi}"
    return f"e0 = {e0} (target {target})" if target else f"e0 = {e0}"


def run_label(r):
    return (f"{r['test']} {r['sample']} {e0_label(r)} β={r['beta']:g} "
            f"σ3={r['sigma3_Pa'] / 1000:g} kPa")
