#!/usr/bin/python3
"""Table and figure of the friction scan (the workflow's reference target, studies/Snakefile): for each mu, the share of grains above
35 sigma, nu and the mean free path at 40 sigma, the ratio of rotational to translational kinetic
energy, and gamma4 at 40 and 60 sigma, beside the paper's numbers for mu = 0.5.
Usage: friction_scan.py OUTDIR -> OUTDIR/friction_scan.md, OUTDIR/friction_scan.png
"""
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from shaker_io import shaker_output  # noqa: E402


# One replica: the share above 35 sigma (sum of the phase-averaged nu over slabs z > 35 sigma / the
# sum over all slabs); nu(40), gamma4(40), gamma4(60): phase averages in the slab centred at 40.5
# (60.5) sigma; E_rot / E_tr: mean of the /energy series over its second half (the sampled cycles).
def row(path):
    import tomllib
    f = shaker_output.load(path)
    p = {k: f["/profiles/" + k] for k in ("z", "nu", "nu_err", "gamma4", "gamma4_err")}
    kin, rot = f["/energy/kinetic"], f["/energy/rotational"]
    scene = tomllib.loads(f.attrs["/scene"]["toml"])
    z, nu = p["z"], np.nan_to_num(p["nu"])
    m = nu.mean(0)
    at = lambda a, h: np.nanmean(a[:, int(np.argmin(np.abs(z - h)))])  # noqa: E731
    half = len(kin) // 2
    return dict(mu=scene["grains"]["friction"], share=m[z > 35.0].sum() / m.sum(),
                nu40=m[int(np.argmin(np.abs(z - 40.5)))], rot=np.mean(rot[half:] / kin[half:]),
                g40=at(p["gamma4"], 40.5), g60=at(p["gamma4"], 60.5))


def combine(rs):
    """Mean and standard error over replicas of every quantity."""
    # The error bars are the replicas' scatter (seeds 1-3 of each mu), which includes every
    # correlation within a run; lambda = sqrt(pi) / (12 sqrt(2) nu) (the paper's formula), from
    # the mean nu(40).
    out = {"mu": rs[0]["mu"], "n": len(rs)}
    for k in ("share", "nu40", "rot", "g40", "g60"):
        v = np.array([r[k] for r in rs])
        out[k] = (v.mean(), v.std(ddof=1) / np.sqrt(len(v)) if len(v) > 1 else np.nan)
    out["lam40"] = np.sqrt(np.pi) / (12 * np.sqrt(2) * out["nu40"][0])
    return out


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "out", "friction")
    files = sorted(glob.glob(os.path.join(out, "mu_*_seed*.h5")))
    if not files:
        print(f"friction_scan.py: no mu_*_seed*.h5 in {out} (snakemake -s studies/Snakefile -c2 reference)", file=sys.stderr)
        sys.exit(2)
    by_mu = {}
    for f in files:
        r = row(f)
        by_mu.setdefault(r["mu"], []).append(r)
    rows = [combine(by_mu[mu]) for mu in sorted(by_mu)]
    lines = ["| μ | grains above 35σ | ν(40σ) | λ(40σ)/σ | E_rot/E_tr | γ4(40σ) | γ4(60σ) |",
             "| --- | --- | --- | --- | --- | --- | --- |",
             "| paper (μ = 0.5) | about 20% | ≈ 0.021 (from λ) | 5 | two orders of magnitude below 1 | "
             "height independent | height independent |"]
    for r in rows:
        lines.append(f"| {r['mu']:g} | {100 * r['share'][0]:.1f} ± {100 * r['share'][1]:.1f}% | "
                     f"{r['nu40'][0]:.4f} ± {r['nu40'][1]:.4f} | {r['lam40']:.1f} | "
                     f"{r['rot'][0]:.3f} ± {r['rot'][1]:.3f} | {r['g40'][0]:.2f} ± {r['g40'][1]:.2f} | "
                     f"{r['g60'][0]:.2f} ± {r['g60'][1]:.2f} |")
    lines.append(f"\n{rows[0]['n']} replicas per μ (width 50σ, N = 8333, 50 + 40 cycles); "
                 "± is the standard error of their mean.")
    md = os.path.join(out, "friction_scan.md")
    with open(md, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    mu = np.array([r["mu"] for r in rows])
    x = np.where(mu > 0, mu, 0.01)  # mu = 0 drawn at the left edge of the log axis
    fig, ax = plt.subplots(1, 3, figsize=(11, 3.4))
    ax[0].errorbar(x, [100 * r["share"][0] for r in rows], [100 * r["share"][1] for r in rows], fmt="o-")
    ax[0].axhline(20, color="gray", ls="--", label="paper, μ = 0.5")
    ax[0].set_ylabel("grains above 35σ (%)")
    ax[1].errorbar(x, [r["rot"][0] for r in rows], [r["rot"][1] for r in rows], fmt="o-")
    ax[1].axhline(0.01, color="gray", ls="--", label="paper: ~0.01")
    ax[1].set_ylabel("E_rot / E_tr")
    for key, lab in (("g40", "z = 40σ"), ("g60", "z = 60σ")):
        ax[2].errorbar(x, [r[key][0] for r in rows], [r[key][1] for r in rows], fmt="o-", label=lab)
    ax[2].set_ylabel("γ4 (phase average)")
    for a in ax:
        a.set_xscale("log")
        a.set_xlabel("μ (μ = 0 at the left edge)")
        a.axvline(0.5, color="C3", lw=0.8, ls=":")
        a.legend(fontsize=8)
    fig.suptitle("Reference case (e = 0.9, β0 = 0.35, A = 3σ, f = 169 Hz, width 50σ) against μ", fontsize=10)
    fig.tight_layout()
    png = os.path.join(out, "friction_scan.png")
    fig.savefig(png, dpi=90)
    # a palette PNG: line plots need few colours (a third of the bytes, no visible change)
    from PIL import Image
    with Image.open(png) as im:
        im.convert("RGB").quantize(colors=96, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(png, optimize=True)
    print(f"wrote {md}, {png}")


if __name__ == "__main__":
    main()
