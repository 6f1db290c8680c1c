"""Shared helpers of the paper-figure scripts (paper_figures.py): CSV reading and grouping.
numpy + matplotlib (Agg) only; the CSVs are written by `granlab figure` (docs/figures.md)."""
import csv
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


def run_label(r):
    return f"{r['test']} {r['sample']} β={r['beta']:g} σ3={r['sigma3_Pa'] / 1000:g} kPa"
