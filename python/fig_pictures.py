"""Pictures: Figs. 10 and 13 (vertical x–z sections coloured by layer and by displacement),
Fig. 15 (rose diagrams of contact normals)."""
import numpy as np

from fig_common import col, e0_label, group, read


def section(plt, d, fig_no):
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    rows = read(d, f"fig{fig_no}_section.csv")
    runs = group(rows, "run")
    band = read(d, "fig13_band.csv") if fig_no == 13 else []
    fig, axes = plt.subplots(1, 2 * len(runs), figsize=(4.2 * 2 * len(runs), 7), squeeze=False)
    axes = axes[0]
    for i, ((run,), rr) in enumerate(runs.items()):
        x = np.array(col(rr, "x_m")) * 1000
        z = np.array(col(rr, "z_m")) * 1000
        r = np.array(col(rr, "r_m")) * 1000
        for j, (key, cmap, name) in enumerate((("layer", "tab10", "layer"),
                                               ("nonaffine_displacement_m", "viridis",
                                                "non-affine |u| [mm]"))):
            ax = axes[2 * i + j]
            vals = np.array(col(rr, key)) * (1000 if key != "layer" else 1)
            pc = PatchCollection([Circle((a, b), c) for a, b, c in zip(x, z, r)], cmap=cmap,
                                 edgecolor="k", linewidth=0.2)
            pc.set_array(vals)
            ax.add_collection(pc)
            ax.set_xlim(x.min() - r.max(), x.max() + r.max())
            ax.set_ylim(z.min() - r.max(), z.max() + r.max())
            ax.set_aspect("equal")
            ax.set_xlabel("x [mm]")
            ax.set_ylabel("z [mm]")
            ax.set_title(f"{rr[0]['test']} ε1={rr[0]['eps_1'] * 100:.1f}%: {name}", fontsize=9)
            fig.colorbar(pc, ax=ax, shrink=0.6)
            for b in band:
                if b["run"] == run and b["localisation"] > 0:
                    t = np.radians(b["inclination_deg"])
                    s = np.linspace(-10, 10, 2)
                    ax.plot(b["centre_x_m"] * 1000 + s * np.cos(t), b["centre_z_m"] * 1000 + s * np.sin(t),
                            "r--", lw=1, label=f"detected band (loc. {b['localisation']:.1f})")
                    ax.legend(fontsize=7, loc="lower left")
    what = "prepared assembly" if fig_no == 10 else "deformed assembly at the end"
    fig.suptitle(f"Fig. {fig_no} — {what}, vertical section y = centre")
    fig.tight_layout()
    return {f"fig{fig_no}_section.png": fig}


def fig10(plt, d):
    return section(plt, d, 10)


def fig13(plt, d):
    return section(plt, d, 13)


def fig15(plt, d):
    rows = read(d, "fig15_fabric.csv")
    fig, axes = plt.subplots(2, 4, figsize=(15, 8), subplot_kw={"projection": "polar"})
    width = np.radians(5.0)
    for i, plane in enumerate(("xz", "xy")):
        for j, s in enumerate(("all", "sliding", "rolling", "twisting")):
            rr = [r for r in rows if r["plane"] == plane and r["set"] == s]
            ax = axes[i][j]
            if rr:
                theta = np.radians(np.array(col(rr, "angle_lo_deg")) + 2.5)
                ax.bar(theta, np.array(col(rr, "fraction")) * 100, width=width, edgecolor="k",
                       linewidth=0.3)
            ax.set_title(f"{plane}: {s} [% of contacts]", fontsize=9)
    r0 = rows[0]
    fig.suptitle(f"Fig. 15 — contact-normal roses, {r0['test']} {r0['sample']} {e0_label(r0)} "
                 f"β={r0['beta']:g} "
                 f"σ3={r0['sigma3_Pa'] / 1000:g} kPa at ε1 = {r0['eps_1'] * 100:.2f}% "
                 f"(x–z: 0° = +x, 90° = +z; x–y: 90° = +y)")
    fig.tight_layout()
    return {"fig15_fabric.png": fig}
