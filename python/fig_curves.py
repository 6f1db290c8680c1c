"""Stress–strain style figures: 11, 12, 17, 19 (q, stress ratio, e, CN vs ε1), 14 (friction
angles vs β), 16 (e–log p loci and CSLs), 20 (energy partition), 9 (PSD)."""
import math

import numpy as np

from fig_common import col, e0_label, group, read, run_label

QUANTITIES = [("q_Pa", "q [kPa]", 1e-3), ("stress_ratio", "(σ1−σ3)/(σ1+σ3) [-]", 1.0),
              ("e", "void ratio e [-]", 1.0), ("CN", "CN [-]", 1.0)]


def curves_grid(plt, folder, csv_name, panel_key, label_fn, title):
    rows = read(folder, csv_name)
    panels = group(rows, *panel_key) if panel_key else {(): rows}
    ncol = len(panels)
    fig, axes = plt.subplots(4, ncol, figsize=(4.2 * ncol, 11), squeeze=False, sharex=True)
    for c, (pkey, prow) in enumerate(panels.items()):
        for run, rr in group(prow, "run").items():
            eps = np.array(col(rr, "eps_1")) * 100
            for i, (k, lab, s) in enumerate(QUANTITIES):
                axes[i][c].plot(eps, np.array(col(rr, k)) * s, lw=1.2, label=label_fn(rr[0]))
        for i, (k, lab, s) in enumerate(QUANTITIES):
            axes[i][c].set_ylabel(lab)
            axes[i][c].grid(alpha=0.3)
        axes[-1][c].set_xlabel("axial strain ε1 [%]")
        if panel_key:
            axes[0][c].set_title(", ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                                           for k, v in zip(panel_key, pkey)))
        axes[0][c].legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    return fig, axes


def fig11(plt, d):
    fig, _ = curves_grid(plt, d, "fig11_curves.csv", ("beta",),
                         lambda r: (f"{r['sample']} {e0_label(r)} "
                                    f"σ3={r['sigma3_Pa'] / 1000:g} kPa"),
                         "Fig. 11 — CTC at several β")
    return {"fig11_ctc_beta.png": fig}


def fig12(plt, d):
    fig, axes = curves_grid(plt, d, "fig12_curves.csv", ("sample",),
                            lambda r: (f"{r['test']} {e0_label(r)} "
                                       f"σ3={r['sigma3_Pa'] / 1000:g} kPa"),
                            "Fig. 12 — PSC vs CTC; markers: void ratio in the shear band")
    band = read(d, "fig12_band.csv")
    samples = list(group(read(d, "fig12_curves.csv"), "sample").keys())
    for (run,), rr in group(band, "run").items():
        c = samples.index((rr[0]["sample"],)) if (rr[0]["sample"],) in samples else 0
        axes[2][c].plot(np.array(col(rr, "eps_1")) * 100, col(rr, "e_band"), "o", ms=5,
                        label=f"band: {rr[0]['test']} σ3={rr[0]['sigma3_Pa'] / 1000:g} kPa")
        axes[2][c].legend(fontsize=7)
    return {"fig12_psc_ctc.png": fig}


def fig17(plt, d):
    fig, _ = curves_grid(plt, d, "fig17_curves.csv", None,
                         lambda r: f"β={r['beta']:g}, ζc={r['zeta_c']:g}",
                         "Fig. 17 — (β, ζc) combinations")
    return {"fig17_beta_zeta.png": fig}


def fig19(plt, d):
    fig, _ = curves_grid(plt, d, "fig19_curves.csv", None, lambda r: r["variant"],
                         "Fig. 19 — role of rolling and twisting resistance")
    return {"fig19_variants.png": fig}


def fig14(plt, d):
    rows = read(d, "fig14_strength.csv")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, key, name in ((axes[0], "peak_phi_deg", "peak"), (axes[1], "residual_phi_deg", "residual")):
        ax.axhspan(30, 40, color="0.85", label="typical sands 30–40°")
        for (test, sample, s3), rr in group(rows, "test", "sample", "sigma3_Pa").items():
            rr = sorted(rr, key=lambda r: r["beta"])
            ax.plot(col(rr, "beta"), col(rr, key), "o-" if test == "ctc" else "s--",
                    label=f"{test} {sample} {e0_label(rr)} σ3={s3 / 1000:g} kPa")
        ax.set_xlabel("β [-]")
        ax.set_title(f"{name} friction angle")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("φ [°]")
    axes[1].legend(fontsize=7)
    fig.suptitle("Fig. 14 — friction angles vs β")
    fig.tight_layout()
    return {"fig14_friction_angles.png": fig}


def fig16(plt, d):
    loci, cs, csl = read(d, "fig16_loci.csv"), read(d, "fig16_cs.csv"), read(d, "fig16_csl.csv")
    panels = group(loci, "test", "beta")
    n = len(panels)
    ncol = min(n, 3)
    nrow = math.ceil(n / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.5 * ncol, 4 * nrow), squeeze=False)
    for i, ((test, beta), rr) in enumerate(panels.items()):
        ax = axes[i // ncol][i % ncol]
        for run, lr in group(rr, "run").items():
            ax.plot(np.array(col(lr, "p_Pa")) / 1000, col(lr, "e"), lw=0.8,
                    label=(f"{lr[0]['sample']} {e0_label(lr[0])} "
                           f"σ3={lr[0]['sigma3_Pa'] / 1000:g}"))
        pts = [r for r in cs if r["test"] == test and r["beta"] == beta]
        ax.plot([r["p_cs_Pa"] / 1000 for r in pts], [r["e_cs"] for r in pts], "k*", ms=9,
                label="critical state")
        for f in csl:
            if f["test"] == test and f["beta"] == beta and f["fitted"] == 1:
                p = np.logspace(np.log10(min(r["p_cs_Pa"] for r in pts) / 2000),
                                np.log10(max(r["p_cs_Pa"] for r in pts) * 2 / 1000), 20)
                ax.plot(p, f["gamma"] - f["lambda"] * np.log10(p), "k--",
                        label=f"CSL Γ={f['gamma']:.3f} λ={f['lambda']:.3f}")
        ax.set_xscale("log")
        ax.set_xlabel("p [kPa]")
        ax.set_ylabel("e [-]")
        ax.set_title(f"{test}, β = {beta:g}")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=6)
    for j in range(n, nrow * ncol):
        axes[j // ncol][j % ncol].axis("off")
    fig.suptitle("Fig. 16 — e–log p loading loci and critical state lines")
    fig.tight_layout()
    return {"fig16_csl.png": fig}


def fig20(plt, d):
    rows = read(d, "fig20_energy.csv")
    eps = np.array(col(rows, "eps_1")) * 100
    fig, axes = plt.subplots(3, 1, figsize=(7, 11), sharex=True)
    for k, lab in (("E_n", "E_n normal"), ("E_s", "E_s tangential"), ("E_r", "E_r rolling"),
                   ("E_t", "E_t twisting")):
        axes[0].plot(eps, col(rows, k), label=lab)
    axes[0].set_ylabel("stored elastic energy [J/m³]")
    for k, lab in (("W", "boundary work W"), ("D_s", "D_s sliding"), ("D_r", "D_r rolling"),
                   ("D_t", "D_t twisting"), ("D_damp", "D_damp local damping")):
        axes[1].plot(eps, col(rows, k), label=lab)
    axes[1].set_ylabel("cumulative energy [J/m³]")
    for k, lab in (("share_D_s", "D_s/W"), ("share_D_r", "D_r/W"), ("share_D_t", "D_t/W"),
                   ("share_D_damp", "D_damp/W"), ("share_D_total", "D_total/W"),
                   ("share_dE_n", "ΔE_n/W")):
        axes[2].plot(eps, np.array(col(rows, k)) * 100, label=lab)
    axes[2].set_ylabel("share of W [%]")
    axes[2].set_xlabel("axial strain ε1 [%]")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_title(f"Fig. 20 — energy partition, {run_label(rows[0])}")
    fig.tight_layout()
    return {"fig20_energy.png": fig}


def fig9(plt, d):
    rows = read(d, "fig09_psd.csv")
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    dmm = np.array(col(rows, "diameter_m")) * 1000
    ax.plot(dmm, col(rows, "percent_finer"), "o-", ms=3, label="generated")
    ax.plot(dmm, col(rows, "percent_finer_prescribed"), "--", label="prescribed")
    ax.set_xscale("log")
    ax.set_xlabel("diameter [mm]")
    ax.set_ylabel("% finer by weight")
    ax.set_title(f"Fig. 9 — particle size distribution ({rows[0]['run']})")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    fig.tight_layout()
    return {"fig09_psd.png": fig}
