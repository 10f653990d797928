#!/usr/bin/python3
"""Fig. CPP: grain-grain collisions per grain per cycle N_coll(z) (solid), time-averaged volume
fraction nu_avg x 100 (dot-dashed) and temperature T_avg x 100 (dashed) of the reference case;
inset: the same without factors on a log scale. Error bars: one standard error.
Usage: plot_CPP.py [OUTDIR [FIGDIR]]"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402
import numpy as np  # noqa: E402


def main(argv):
    out, figdir = C.dirs(argv)
    d = C.load(out, "ref")
    z = d["z"]
    # The paper averages over 60 phases; we average over the 10 sampled phases ft = 0, 0.1, ..., 0.9.
    nu, nue = C.time_avg(d, "nu")
    T, Te = C.time_avg(d, "T")
    # T_avg in m^2/s^2, our reading of the paper's unit: in it the x100 curves are of the size of
    # N_coll (1 g sigma = 1.62e-3 m^2/s^2).
    T, Te = T * C.GSIGMA, Te * C.GSIGMA
    T = np.where(Te < 0.1 * T, T, np.nan)   # drop the sparse top where T is not known to 10%
    nc = d["ncoll"]
    cnt = d["ncoll_counts"].astype(float)  # N_coll's error: Poisson error of the collision count
    nce = np.where(cnt > 0, nc / np.sqrt(np.maximum(cnt, 1)), np.nan)
    fig, ax = C.plt.subplots(figsize=(7, 5))
    ax.plot(z, nc, "k-", lw=1.5, label="N$_{coll}$")
    ax.fill_between(z, nc - nce, nc + nce, color="k", alpha=0.3)
    ax.plot(z, 100 * nu, "C0-.", lw=1.5, label="100 ν$_{avg}$")
    ax.fill_between(z, 100 * (nu - nue), 100 * (nu + nue), color="C0", alpha=0.3)
    ax.plot(z, 100 * T, "C3--", lw=1.5, label="100 T$_{avg}$ (m²/s²)")
    ax.fill_between(z, 100 * (T - Te), 100 * (T + Te), color="C3", alpha=0.3)
    ax.axvline(35, color="0.5", ls=":", lw=1)
    ax.axhline(1, color="0.5", lw=0.5)
    ax.set_xlim(0, 120)
    ax.set_ylim(0, max(np.nanmax(nc[z > 5]), np.nanmax(100 * nu)) * 1.1)
    ax.set_xlabel("z/σ")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title("CPP: collisions per grain per cycle and time averages (reference case)\n" + C.caption_note(d), fontsize=9)
    ins = ax.inset_axes([0.42, 0.3, 0.33, 0.38])
    ins.semilogy(z, nc, "k-", lw=1)
    ins.semilogy(z, nu, "C0-.", lw=1)
    ins.semilogy(z, T, "C3--", lw=1)
    ins.set_xlim(0, 120)
    ins.set_ylim(1e-4, 1e2)
    ins.axhline(1, color="0.5", lw=0.5)
    ins.tick_params(labelsize=7)
    fig.tight_layout()
    C.save(fig, figdir, "CPP")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
