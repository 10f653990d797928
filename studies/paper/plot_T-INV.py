#!/usr/bin/python3
"""Fig. T-INV: nu and T of the reference case at the five phases of Fig. FF superposed, showing
the time-independent (steady) region; our steady height z_s (shaker_io.stats.steady_height) is marked.
Bands: one standard error. Usage: plot_T-INV.py [OUTDIR [FIGDIR]] -> FIGDIR/T-INV.png"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402
import numpy as np  # noqa: E402

PHASES = [0.0, 0.2, 0.4, 0.6, 0.8]


def main(argv):
    out, figdir = C.dirs(argv)
    d = C.load(out, "ref")
    z = d["z"]
    zs, top = C.steady_height(d)
    fig, ax = C.plt.subplots(figsize=(7, 4.5))
    ax2 = ax.twinx()
    for k, ph in enumerate(PHASES):
        i = C.iphase(d, ph)
        ax.plot(z, d["nu"][i], color=f"C{k}", lw=1.8, label=f"ν, ft = {ph:.1f}")
        ax.fill_between(z, d["nu"][i] - d["nu_err"][i], d["nu"][i] + d["nu_err"][i], color=f"C{k}", alpha=0.25)
        ax2.plot(z, d["T"][i], color=f"C{k}", ls="--", lw=1.2, label=f"T, ft = {ph:.1f}")
        ax2.fill_between(z, d["T"][i] - d["T_err"][i], d["T"][i] + d["T_err"][i], color=f"C{k}", alpha=0.15)
    ax.axvline(0, color="0.6", lw=3)
    ax.axvline(35, color="k", ls=":", lw=1)
    ax.text(35.5, 0.95, "paper: 35σ", transform=ax.get_xaxis_transform(), fontsize=8)
    ax.axvline(zs, color="C7", ls="-.", lw=1)
    ax.text(zs + 0.5, 0.88, f"shaker z$_s$ = {zs:.0f}σ", transform=ax.get_xaxis_transform(), fontsize=8, color="C7")
    ax.set_xlim(-5, 150)
    ax.set_ylim(0, np.nanmax(d["nu"][:, z < 150]) * 1.05)
    ax2.set_ylim(0, np.nanmax(d["T"][:, z < 150]) * 1.05)
    ax.set_xlabel("z/σ")
    ax.set_ylabel("ν (solid)")
    ax2.set_ylabel("T (gσ, dashed)")
    ax.legend(fontsize=7, loc="center right")
    ax.set_title("T-INV: ν and T at five phases superposed (reference case)\n" + C.caption_note(d), fontsize=9)
    fig.tight_layout()
    C.save(fig, figdir, "T-INV")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
