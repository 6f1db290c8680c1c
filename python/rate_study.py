"""The rate study (docs/rate-study.md): one dense CTC sample sheared at several rates.

    /usr/bin/python3 python/rate_study.py OUT_DIR LABEL=RUN_DIR [LABEL=RUN_DIR ...]

Writes OUT_DIR/rate_study.csv (one row per run, every number taken from the run's
summary.json, which granlab computed) and OUT_DIR/rate_study.png (mobilised friction angle,
void ratio, inertial number and lateral servo error against the axial strain, from each run's
history.csv). Plotting and tabulating only."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KEYS = ["strain_rate", "peak_phi_deg", "residual_phi_deg", "e_before_shear", "e_cs", "CN_cs",
        "p_cs", "share_D_s", "share_D_r", "share_D_t", "share_D_damp", "share_elastic",
        "inertial_number_max", "max_servo_error", "steps", "wall_clock_s"]


def shear_rows(run):
    with open(os.path.join(run, "history.csv"), newline="") as f:
        return [r for r in csv.DictReader(f) if r["stage"] == "shear"]


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out = argv[1]
    runs = [a.split("=", 1) for a in argv[2:]]
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "rate_study.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run"] + KEYS)
        for label, run in runs:
            with open(os.path.join(run, "summary.json")) as s:
                d = json.load(s)
            shear = d["stages"]["shear"]
            row = [label]
            for k in KEYS:
                v = shear[k] if k in ("steps", "wall_clock_s") else d.get(k)
                row.append(v)
            w.writerow(row)
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    for label, run in runs:
        rows = shear_rows(run)
        e1 = [100 * float(r["eps_1"]) for r in rows]
        for a, col in zip(ax.flat, ["phi_m_deg", "e", "inertial_number", "servo_error"]):
            a.plot(e1, [float(r[col]) for r in rows], label=label)
    for a, name in zip(ax.flat, ["mobilised friction angle φ_m [°]", "void ratio e [-]",
                                 "inertial number I [-]", "lateral servo stress error [-]"]):
        a.set_xlabel("axial strain ε1 [%]")
        a.set_ylabel(name)
        a.grid(alpha=0.3)
    ax[1][0].set_yscale("log")
    ax[1][1].set_yscale("log")
    ax[0][0].legend(title="rate (× 0.1 %/min)")
    fig.suptitle("Rate study: dense CTC, β = 0.3, σ3 = 100 kPa, 10,000 spheres, one sample")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "rate_study.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv)
