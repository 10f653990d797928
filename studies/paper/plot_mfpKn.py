#!/usr/bin/python3
"""Fig. mfpKn: mean free path lambda/sigma = sqrt(pi)/(12 sqrt(2) nu_avg) and Knudsen number
Kn = lambda/l_nu in the steady region of the reference case (40 < z/sigma < 100, as the paper).
l_nu comes from piecewise exponential fits nu_avg ~ exp(-(z - z0)/l_nu) over consecutive 10 sigma
pieces (weighted least squares on ln nu; the fitted l_nu of each piece is printed in the figure).
Error bars: one standard error (nu_avg from batch means; l_nu from the fit, scaled by
sqrt(chi^2/dof) when that exceeds 1). Usage: plot_mfpKn.py [OUTDIR [FIGDIR]]"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402
import numpy as np  # noqa: E402

Z0, Z1, PIECE = 40.0, 100.0, 10.0


def piece_fit(z, nu, nue):
    m = np.isfinite(nu) & (nu > 0) & np.isfinite(nue) & (nue > 0)
    if m.sum() < 3:
        return np.nan, np.nan
    y, w = np.log(nu[m]), (nu[m] / nue[m]) ** 2
    A = np.vstack([z[m], np.ones(m.sum())]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    p = cov @ (A.T @ (w * y))
    chi2 = np.sum(w * (y - A @ p) ** 2) / max(m.sum() - 2, 1)
    s, se = p[0], np.sqrt(cov[0, 0] * max(chi2, 1))
    return -1 / s, abs(se / s ** 2)


def main(argv):
    out, figdir = C.dirs(argv)
    d = C.load(out, "ref")
    z = d["z"]
    nu, nue = C.time_avg(d, "nu")
    sel = C.zrange(d, Z0, Z1)
    lam = np.sqrt(np.pi) / (12 * np.sqrt(2) * nu)
    lame = lam * nue / nu
    kn, kne = np.full_like(z, np.nan), np.full_like(z, np.nan)
    pieces = []
    for a in np.arange(Z0, Z1, PIECE):
        m = C.zrange(d, a, a + PIECE)
        l, le = piece_fit(z[m], nu[m], nue[m])
        pieces.append((a, l, le))
        kn[m] = lam[m] / l
        kne[m] = np.abs(kn[m]) * np.hypot(lame[m] / lam[m], le / l)
    fig, ax = C.plt.subplots(figsize=(7, 4.5))
    ax.errorbar(z[sel], lam[sel], yerr=lame[sel], fmt="k.", ms=4, label="λ/σ")
    kn[kn <= 0] = np.nan   # a piece with a non-decaying fit has no density length
    ax.errorbar(z[sel], kn[sel], yerr=np.nan_to_num(kne[sel]), fmt="C3s", ms=3, label="Kn = λ/l$_ν$")
    ax.set_yscale("log")
    ax.set_xlabel("z/σ")
    ax.set_ylabel("λ/σ, Kn")
    ax.set_xlim(Z0 - 2, Z1 + 2)
    txt = "l$_ν$/σ per piece: " + ", ".join(f"{a:.0f}-{a + PIECE:.0f}: {l:.1f}±{le:.1f}" for a, l, le in pieces)
    ax.text(0.01, 0.98, txt, transform=ax.transAxes, fontsize=6.5, va="top", wrap=True)
    ax.text(0.01, 0.90, "paper: λ from 5 to 280σ, l$_ν$ 12-15σ, Kn 0.5-20", transform=ax.transAxes, fontsize=7, va="top")
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title("mfpKn: mean free path and Knudsen number (reference case)\n" + C.caption_note(d), fontsize=9)
    fig.tight_layout()
    C.save(fig, figdir, "mfpKn")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
