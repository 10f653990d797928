#!/usr/bin/python3
"""Fig. M4: f(c_x) at four heights at ft = -0.2 (ft = 0.8 here) of the reference case, against
f_MB = exp(-c^2)/sqrt(pi), log scale. Each height pools the slabs within +-2.5 sigma (our choice:
at width 50 sigma a 1 sigma slab holds too few grains per phase). Heights: 20 sigma (oscillatory
region) and 40, 60, 80 sigma (the paper's steady region 40 < z < 80). Error bars: Poisson.
Usage: plot_M4.py [OUTDIR [FIGDIR]] -> FIGDIR/M4.png"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402
import numpy as np  # noqa: E402

HEIGHTS = [20, 40, 60, 80]
HALF = 2.5


def main(argv):
    out, figdir = C.dirs(argv)
    d = C.load(out, "ref")
    i = C.iphase(d, C.PAPER_FT_M02)
    fig, ax = C.plt.subplots(figsize=(6.5, 5))
    for k, h in enumerate(HEIGHTS):
        c, f, fe, n = C.vdf(d, h - HALF, h + HALF, [i])
        m = f > 0
        ax.errorbar(c[m], f[m], yerr=fe[m], fmt="o", ms=3, mfc="none", color=f"C{k}", elinewidth=0.6,
                    label=f"z = {h - HALF:.0f}-{h + HALF:.0f}σ ({int(n)} samples)")
    cc = np.linspace(-5, 5, 400)
    ax.semilogy(cc, C.fmb(cc), "k-", lw=1.2, label="f$_{MB}$")
    ax.set_ylim(1e-5, 1.5)
    ax.set_xlim(-4.5, 4.5)
    ax.set_xlabel("c$_x$")
    ax.set_ylabel("f(c$_x$)")
    ax.legend(fontsize=7, loc="lower center")
    ax.set_title("M4: f(c$_x$) at four heights, ft = -0.2 (reference case)\n" + C.caption_note(d), fontsize=9)
    fig.tight_layout()
    C.save(fig, figdir, "M4")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
