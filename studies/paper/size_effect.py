#!/usr/bin/python3
"""The horizontal size effect: every case at the reduced width (the workflow's paper target, 50 sigma) against
the paper's width (paper_full, 200 sigma), field by field. Prints two markdown tables (all slabs;
the steady range only) and writes FIGDIR/size_effect.png (the reference case at both widths).
Usage: size_effect.py [OUT_W50 [OUT_W200 [FIGDIR]]]
  defaults: studies/paper/out, studies/paper/out_w200, docs/figures/paper"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
import numpy as np  # noqa: E402

from shaker_io import paper as C  # noqa: E402

FIELDS = [("nu", "ν"), ("T", "T"), ("Tx", "T_x"), ("Tz", "T_z"), ("gamma4", "γ4")]


# For a case and field (time averages over the uniform phases, shaker_io.stats.time_avg), over the slabs
# 1 <= z/sigma < z_top (first table) or z_s <= z/sigma < z_top (second), z_s and z_top being the
# wide run's steady range (shaker_io.stats.steady_height), where both errors are finite: the mean relative
# difference (w50 - w200)/w200 weighted by the slabs' inverse variances, chi^2/dof of
# (w50 - w200)/sqrt(err50^2 + err200^2), and the largest |difference| in standard errors.
# chi^2/dof near 1 means the two widths agree within their error bars; a larger value with a small
# relative difference is a real but small size effect.
def compare(d50, d200, key, steady_only):
    zs, top = C.steady_height(d200)
    z0 = zs if steady_only else 1.0
    a, ae = C.time_avg(d50, key)
    b, be = C.time_avg(d200, key)
    n = min(len(a), len(b))
    z = d200["z"][:n]
    a, ae, b, be = a[:n], ae[:n], b[:n], be[:n]
    m = (z >= z0) & (z < top) & np.isfinite(a) & np.isfinite(b) & np.isfinite(ae) & np.isfinite(be) & (ae > 0) & (be > 0)
    if not m.any():  # an empty steady range (short runs)
        return np.nan, np.nan, np.nan, 0, z0, top
    s = np.hypot(ae[m], be[m])
    r = (a[m] - b[m]) / s
    if key == "gamma4":  # relative differences of a quantity near 0 mean little: absolute instead
        w = 1 / s ** 2
        rel = np.sum(w * (a[m] - b[m])) / w.sum()
    else:
        w = (b[m] / s) ** 2
        rel = np.sum(w * (a[m] - b[m]) / b[m]) / w.sum()
    return rel, np.mean(r ** 2), np.max(np.abs(r)), m.sum(), z0, top


def main(argv):
    o50 = argv[1] if len(argv) > 1 else C.DEFAULT_OUT
    o200 = argv[2] if len(argv) > 2 else os.path.join(os.path.dirname(C.DEFAULT_OUT), "paper_w200")
    figdir = argv[3] if len(argv) > 3 else os.path.join(C.HERE, "..", "..", "docs", "figures", "paper")
    os.makedirs(figdir, exist_ok=True)
    cases = sorted(f[:-3] for f in os.listdir(o200) if f.endswith(".h5") and not f.endswith("checkpoint.h5"))
    if not cases:
        C.fail(f"no results in {o200} (snakemake -s studies/Snakefile -c2 paper_full)")
    for steady_only in (False, True):
        where = "the steady range z_s to top (of the wide run)" if steady_only else "all slabs from 1σ to the top of the wide run's steady range"
        print(f"\nOver {where}; per field: weighted mean difference (w50 - w200; relative, γ4 absolute), χ²/dof, largest |difference|/s.e.\n")
        print("| case | slabs | " + " | ".join(lab for _, lab in FIELDS) + " |")
        print("| --- | --- | " + " | ".join("---" for _ in FIELDS) + " |")
        for case in cases:
            d50, d200 = C.load(o50, case), C.load(o200, case)
            cells = []
            for key, _ in FIELDS:
                rel, chi, mx, n, z0, top = compare(d50, d200, key, steady_only)
                if n == 0:
                    cells.append("no slabs")
                    continue
                diff = f"{rel:+.3f}" if key == "gamma4" else f"{100 * rel:+.1f}%"
                cells.append(f"{diff}, {chi:.1f}, {mx:.1f}")
            print(f"| {case} | {n} ({z0:.0f}–{top:.0f}σ) | " + " | ".join(cells) + " |")
    # Figure: the reference case at both widths.
    d50, d200 = C.load(o50, "ref"), C.load(o200, "ref")
    fig, ax = C.plt.subplots(1, 3, figsize=(12, 4.2), sharey=True)
    for d, lab, col in ((d50, "width 50σ", "C0"), (d200, "width 200σ", "C3")):
        z = d["z"]
        for a, key in zip(ax, ("nu", "T", "gamma4")):
            v, e = C.time_avg(d, key)
            a.fill_betweenx(z, v - e, v + e, color=col, alpha=0.3, lw=0)
            a.plot(v, z, color=col, lw=1, label=lab)
    ax[0].set_xscale("log")
    ax[0].set_xlim(1e-5, 0.3)
    ax[1].set_xlim(0, 60)
    ax[2].set_xlim(-0.5, 2.0)
    for a, lab in zip(ax, ("ν (time average)", "T (gσ)", "γ4")):
        a.set_xlabel(lab)
        a.legend(fontsize=8)
    ax[0].set_ylabel("z/σ")
    ax[0].set_ylim(-3, 120)
    fig.suptitle("Horizontal size effect, reference case: time averages ± one standard error", fontsize=10)
    fig.tight_layout()
    C.save(fig, figdir, "size_effect")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
