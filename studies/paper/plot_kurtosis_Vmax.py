#!/usr/bin/python3
"""Not a paper figure: the paper's text statement that gamma4 in the steady region changes by less
than 10% for 0.35 < V_max < 0.75 m/s (e = 0.9, mu = 0.5). Left: gamma4(z) at ft = -0.2 per V_max;
right: gamma4 averaged over the uniform phases and over 20 sigma above each case's steady height
z_s, against V_max, with a +-10% band around the V_max = 0.55 value. Error bars: one standard
error (shaker_io.stats.window_mean: the jackknife of the window average, slabs and phases correlated). Usage: plot_kurtosis_Vmax.py [OUTDIR [FIGDIR]]"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402
import numpy as np  # noqa: E402


def main(argv):
    out, figdir = C.dirs(argv)
    fig, (a1, a2) = C.plt.subplots(1, 2, figsize=(11, 4.5))
    vs, gm, ge = [], [], []
    for k, (case, v) in enumerate(C.V_SWEEP):
        d = C.load(out, case)
        i = C.iphase(d, C.PAPER_FT_M02)
        z, g, e = d["z"], d["gamma4"][i], d["gamma4_err"][i]
        m = np.isfinite(g) & np.isfinite(e) & (e < 0.3) & (z > 0) & (d["vdf"][i].sum(axis=1) >= C.MIN_SAMPLES)
        a1.errorbar(z[m], g[m], yerr=e[m], color=f"C{k}", lw=1, elinewidth=0.5, label=f"V$_{{max}}$ = {v} m/s")
        zs, _ = C.steady_height(d)
        mm, me = C.window_mean(d, "gamma4", zs, zs + 20)
        vs.append(v), gm.append(mm), ge.append(me)
    a1.set_xlabel("z/σ"), a1.set_ylabel("γ$_4$"), a1.set_ylim(-0.5, 2.5)
    a1.legend(fontsize=7)
    a1.set_title("γ$_4$ at ft = -0.2, e = 0.9, μ = 0.5", fontsize=9)
    a2.errorbar(vs, gm, yerr=ge, fmt="ko")
    ref = gm[vs.index(0.55)]
    a2.axhspan(0.9 * ref, 1.1 * ref, color="C2", alpha=0.2, label="±10% of V$_{max}$ = 0.55")
    a2.set_xlabel("V$_{max}$ (m/s)"), a2.set_ylabel("γ$_4$ (steady region, z$_s$ to z$_s$+20σ)")
    a2.legend(fontsize=7)
    a2.set_title("kurtosis statement: γ$_4$ within 10% over V$_{max}$\n" + C.caption_note(d), fontsize=9)
    fig.tight_layout()
    C.save(fig, figdir, "kurtosis_Vmax")
    for v, m, e in zip(vs, gm, ge):
        print(f"kurtosis_Vmax: V_max = {v}: gamma4 = {m:.3f} +- {e:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
