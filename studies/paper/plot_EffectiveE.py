#!/usr/bin/python3
"""Fig. EffectiveE: volume fraction in the (z, v_z) and (z, v_x) planes at ft = 0.25 for the
frictional case (e = 0.9, mu = 0.5) and the frictionless e = 0.7 case at V_max = 0.55 m/s, from
/phase_space/{vz,vx}_counts.
Usage: plot_EffectiveE.py [OUTDIR [FIGDIR]]"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from shaker_io import paper as C  # noqa: E402

# The density drawn is nu(z, v) = counts (pi/6) / (area h n_cycles), the volume fraction that the
# grains of one velocity bin contribute to the slab, with bins of 2 phase_space_vmax /
# phase_space_bins (0.5 sqrt(g sigma) = 0.02 m/s by default); counts are per phase, slab and
# velocity bin over the sampled cycles. The paper does not state its binning; its contour levels
# (LEVELS) are drawn on this normalisation, so compare shapes and positions, and levels only up to
# that factor.
CASES = [("e0.90_mu0.5_V0.55", "frictional, e = 0.9, μ = 0.5"), ("e0.70_mu0_V0.55", "frictionless, e = 0.7")]
LEVELS = np.array([0.03, 0.3, 0.6, 0.9, 1.2, 1.5]) * 1e-3


def main(argv):
    out, figdir = C.dirs(argv)
    fig, axes = plt.subplots(2, 2, figsize=(10, 8), sharey=True)
    for row, (case, title) in enumerate(CASES):
        d = C.load(out, case)
        i = C.iphase(d, 0.25)
        f = d["file"]
        edges = f["/phase_space/v_edges"]
        hz, hx = f["/phase_space/vz_counts"][i], f["/phase_space/vx_counts"][i]
        cycles = d["scene"]["run"]["sample_cycles"]
        scale = (np.pi / 6) / (d["width"] ** 2 * d["dz"] * cycles)
        v = 0.5 * (edges[1:] + edges[:-1])
        for col, (h, name) in enumerate(((hz, "v_z"), (hx, "v_x"))):
            ax = axes[row, col]
            nu = h * scale
            pc = ax.pcolormesh(v, d["z"], np.ma.masked_less_equal(nu, 0), shading="nearest", cmap="Greys",
                               norm=matplotlib.colors.LogNorm(vmin=1e-6, vmax=max(nu.max(), 2e-6)))
            ax.contour(v, d["z"], nu, levels=LEVELS, colors="tab:red", linewidths=0.8)
            ax.set_xlabel(f"{name} (√(gσ))")
            ax.set_title(f"({'abcd'[2 * row + col]}) {title}, ft = 0.25", fontsize=9)
            ax.set_ylim(d["z"][0], 60)
            fig.colorbar(pc, ax=ax, label="ν per velocity bin")
        axes[row, 0].set_ylabel("z/σ")
    fig.suptitle("EffectiveE: phase-space volume fraction at ft = 0.25; red contours at "
                 "(0.03, 0.3, …, 1.5)×10⁻³\n" + C.caption_note(d), fontsize=9)
    fig.tight_layout()
    C.save(fig, figdir, "EffectiveE")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
