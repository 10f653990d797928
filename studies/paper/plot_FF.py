#!/usr/bin/python3
"""Fig. FF: nu (thick solid) and T (thick dashed), T_x (thin dashed), T_z (thin solid) against height
at five phases ft = 0, 0.2, 0.4, 0.6, 0.8 of the reference case (e = 0.9, mu = 0.5, A = 3 sigma,
f = 169 Hz). Bands: one standard error. Plate mean position: gray vertical line (z = 0).
Usage: plot_FF.py [OUTDIR [FIGDIR]] -> FIGDIR/FF.png"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402
import numpy as np  # noqa: E402

PHASES = [0.0, 0.2, 0.4, 0.6, 0.8]


def main(argv):
    out, figdir = C.dirs(argv)
    d = C.load(out, "ref")
    z = d["z"]
    fig, axes = C.plt.subplots(len(PHASES), 1, figsize=(7, 11), sharex=True)
    tmax = np.nanpercentile(d["Tz"][:, (z > -3) & (z < 100)], 99.5) * 1.1
    for ax, ph in zip(axes, PHASES):
        i = C.iphase(d, ph)
        ax.plot(z, d["nu"][i], "k-", lw=2, label="ν")
        ax.fill_between(z, d["nu"][i] - d["nu_err"][i], d["nu"][i] + d["nu_err"][i], color="k", alpha=0.25)
        ax.axvline(0, color="0.6", lw=3)
        ax.set_ylabel("ν")
        ax.set_ylim(0, np.nanmax(d["nu"][:, z < 150]) * 1.05)
        ax2 = ax.twinx()
        for key, sty, lw in (("T", "--", 2), ("Tx", "--", 0.8), ("Tz", "-", 0.8)):
            ax2.plot(z, d[key][i], "C3", ls=sty, lw=lw, label={"T": "T", "Tx": "T$_x$", "Tz": "T$_z$"}[key])
            ax2.fill_between(z, d[key][i] - d[key + "_err"][i], d[key][i] + d[key + "_err"][i], color="C3", alpha=0.2)
        ax2.set_ylim(0, tmax)
        ax2.set_ylabel("T (gσ)", color="C3")
        ax.text(0.98, 0.85, f"ft = {ph:.1f}", transform=ax.transAxes, ha="right")
        if ph == PHASES[0]:
            h1, l1 = ax.get_legend_handles_labels()
            h2, l2 = ax2.get_legend_handles_labels()
            ax.legend(h1 + h2, l1 + l2, loc="upper center", ncol=4, fontsize=8)
    axes[-1].set_xlim(-5, 100)
    axes[-1].set_xlabel("z/σ")
    axes[0].set_title("FF: reference case e = 0.9, μ = 0.5, A = 3σ, f = 169 Hz\n" + C.caption_note(d), fontsize=9)
    fig.tight_layout()
    C.save(fig, figdir, "FF")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
