#!/usr/bin/python3
"""Fig. TK: horizontal temperature T_x (dashed) and kurtosis gamma4 of c_x (solid, with error bars)
against height at the five phases of Fig. FF (reference case). The paper's line at z = 42 sigma
(gamma4 time invariant above it) is drawn dashed. Error bars: one standard error (batch means).
Usage: plot_TK.py [OUTDIR [FIGDIR]] -> FIGDIR/TK.png"""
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
    fig, ax = C.plt.subplots(figsize=(7, 4.8))
    ax2 = ax.twinx()
    m = (z > 0) & (z < top)
    for k, ph in enumerate(PHASES):
        i = C.iphase(d, ph)
        ax.errorbar(z[m], d["gamma4"][i][m], yerr=d["gamma4_err"][i][m], color=f"C{k}", lw=1.2,
                    elinewidth=0.5, capsize=0, label=f"γ$_4$, ft = {ph:.1f}")
        ax2.plot(z[m], d["Tx"][i][m], color=f"C{k}", ls="--", lw=1)
    ax.axvline(42, color="k", ls="--", lw=0.8)
    ax.axhline(0, color="0.6", lw=0.5)
    ax.set_ylim(-0.5, 3.0)
    ax.set_xlim(0, top)
    ax.set_xlabel("z/σ")
    ax.set_ylabel("γ$_4$ (solid)")
    ax2.set_ylabel("T$_x$ (gσ, dashed)")
    ax2.set_ylim(0, np.nanmax(d["Tx"][:, m]) * 1.05)
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(f"TK: T$_x$ and γ$_4$ at five phases (reference case); data to z = {top:.0f}σ "
                 "(T known to 25%)\n" + C.caption_note(d), fontsize=9)
    fig.tight_layout()
    C.save(fig, figdir, "TK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
