#!/usr/bin/python3
"""Fig. VDF_e: f(c_x) for the e sweep on linear (top) and logarithmic (bottom) scales against
f_MB = exp(-c^2)/sqrt(pi); f averaged over the paper's height ranges (30-45, 40-55, 45-60 sigma for
e = 0.95, 0.9, 0.85) and over all sampled phases (the steady region is time invariant; the paper
does not say which phases it used). Error bars: Poisson. Usage: plot_VDF_e.py [OUTDIR [FIGDIR]]"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402
import numpy as np  # noqa: E402

WINDOWS = [(30, 45), (40, 55), (45, 60)]


def main(argv):
    out, figdir = C.dirs(argv)
    fig, (a1, a2) = C.plt.subplots(2, 1, figsize=(6.5, 8))
    cc = np.linspace(-5, 5, 400)
    for k, ((case, lab), (z0, z1)) in enumerate(zip(C.E_SWEEP, WINDOWS)):
        d = C.load(out, case)
        c, f, fe, n = C.vdf(d, z0, z1)
        m = f > 0
        for ax in (a1, a2):
            ax.errorbar(c[m], f[m], yerr=fe[m], fmt="o", ms=3, mfc="none", color=f"C{k}", elinewidth=0.6,
                        label=f"{lab}, z = {z0}-{z1}σ")
    for ax in (a1, a2):
        ax.plot(cc, C.fmb(cc), "k-", lw=1.2, label="f$_{MB}$")
        ax.set_xlabel("c$_x$")
        ax.set_ylabel("f(c$_x$)")
    a1.set_xlim(-2.5, 2.5)
    a1.set_ylim(0, 0.7)
    a2.set_yscale("log")
    a2.set_xlim(-5, 5)
    a2.set_ylim(1e-6, 1.5)
    a1.legend(fontsize=7)
    a1.set_title("VDF_e: f(c$_x$) in the steady region for three e (μ = 0.5), all phases pooled\n"
                 + C.caption_note(d), fontsize=9)
    fig.tight_layout()
    C.save(fig, figdir, "VDF_e")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
