#!/usr/bin/python3
"""Checks the paper's section III statements on a reference-case result, one by one, and plots
the profiles; our definitions where the paper gives none are in the comments.
Usage: analyze.py RESULT.h5 OUTDIR  -> OUTDIR/reference_profiles.png, OUTDIR/statements.md
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.dont_write_bytecode = True  # no __pycache__ in the study folders
from shaker_io import load_result  # noqa: E402
from shaker_io.stats import steady_height_from_top as steady_height  # noqa: E402,F401
from shaker_io.stats import time_avg, window_mean  # noqa: E402


def load(path):
    f = load_result(path)
    d = f.group("/profiles")
    d["run"] = dict(f.attrs["/run"])
    d["scene"] = f.attrs["/scene"]["toml"]
    return d


# Steady region: shaker_io.stats.steady_height_from_top (every slab from z_s up to the top of the
# measured range steady over the sampled phases).


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    d = load(argv[1])
    out = argv[2]
    z = d["z"]
    ks, top = steady_height(d)
    ks5, _ = steady_height(d, spread_limit=0.05)
    zs = z[ks] - 0.5 * (z[1] - z[0])
    zs5 = z[ks5] - 0.5 * (z[1] - z[0])
    nu_m = np.nanmean(d["nu"], axis=0)
    # share above z_s: sum of time-averaged nu above z_s over the sum over all bins
    share = np.nansum(nu_m[ks:]) / np.nansum(nu_m)
    sl = slice(ks, top + 1)
    # phase averages over every sampled phase and their errors: shaker_io.stats.time_avg (the
    # phases of one cycle are correlated, so the error is the mean of the phases' errors)
    every = range(len(d["phase"]))
    tx, txe = time_avg(d, "Tx", every)
    tz, tze = time_avg(d, "Tz", every)
    # T_z > T_x: fraction of steady-region bins where the phase-averaged T_z exceeds T_x by more
    # than 2 standard errors
    tz_gt = np.mean((tz[sl] - tx[sl]) > 2 * np.hypot(txe[sl], tze[sl]))
    ncoll_max = np.nanmax(d["ncoll"][sl])  # N_coll: max over the steady region
    nc = d["ncoll"]
    above1 = np.where(np.isfinite(nc[: top + 1]) & (nc[: top + 1] >= 1))[0]
    z_nc1 = z[above1.max() + 1] - 0.5 * (z[1] - z[0]) if len(above1) else z[0]
    k35 = np.searchsorted(z, 35.0)
    ncoll_35 = np.nanmax(nc[k35: top + 1])
    g4all, g4eall = time_avg(d, "gamma4", every)
    g4 = g4all[sl]  # for the bins' spread
    fin4 = np.isfinite(g4) & np.isfinite(g4eall[sl])
    # gamma3, gamma4: averages over the steady-region bins and the sampled phases, with the
    # jackknife error of that average (window_mean: batch by batch on /profiles/jackknife, so bins
    # that share grains and the phases of one cycle are not counted as independent); for gamma3
    # also the inverse-variance mean with bins and phases taken as independent, and chi^2/dof.
    # gamma3 per bin and phase against its own error bar: chi^2/dof near 1 means consistent with 0.
    g3all, g3eall = d["gamma3"][:, sl], d["gamma3_err"][:, sl]
    fin = np.isfinite(g3all) & np.isfinite(g3eall) & (g3eall > 0)
    chi2 = np.sum((g3all[fin] / g3eall[fin]) ** 2) / fin.sum()
    w = 1 / g3eall[fin] ** 2
    g3m, g3me = np.sum(w * g3all[fin]) / np.sum(w), 1 / np.sqrt(np.sum(w))
    z_lo, z_hi = z[ks] - 0.5 * (z[1] - z[0]), z[top] + 0.5 * (z[1] - z[0])
    g3j, g3je = window_mean(d, "gamma3", z_lo, z_hi, every)
    g4m, g4me = window_mean(d, "gamma4", z_lo, z_hi, every)
    run = d["run"]
    rows = [
        ("steady region begins at", "z ≈ 35σ", f"z_s = {zs:.0f}σ (phase spread < 10%); {zs5:.0f}σ (< 5%)"),
        ("grains in the steady region", "about 20%", f"{100 * share:.1f}%"),
        ("T_z > T_x in the steady region", "yes", f"in {100 * tz_gt:.0f}% of its bins (by > 2 s.e.)"),
        ("N_coll < 1 per grain per cycle", "above z ≈ 35σ", f"above z = {z_nc1:.0f}σ (max above 35σ: {ncoll_35:.2f}; max above z_s: {ncoll_max:.2f})"),
        ("|γ3| in the steady region", "< 0.01", f"mean over bins and phases {g3j:+.4f} ± {g3je:.4f} (jackknife of the mean); inverse-variance mean {g3m:+.4f} ± {g3me:.4f} if bins and phases were independent; χ²/dof of γ3/s.e. = {chi2:.2f} over {fin.sum()} values"),
        ("γ4 in the steady region", "height independent (Fig. TK)", f"mean over bins and phases {g4m:.3f} ± {g4me:.3f} (jackknife of the mean; bin spread {np.std(g4[fin4]):.3f})"),
    ]
    for zz in (40, 60, 80, 100):
        k = np.searchsorted(z, zz)
        if k <= top:
            h = 0.5 * (z[1] - z[0])
            g4k, g4ke = window_mean(d, "gamma4", z[k] - h, z[k] + h, every)  # its slab, phases averaged
            rows.append((f"γ4 at z = {zz}σ (phase average)", "", f"{g4k:.3f} ± {g4ke:.3f}"))
    share35 = np.nansum(nu_m[np.searchsorted(z, 35.0):]) / np.nansum(nu_m)
    rows.insert(2, ("grains above z = 35σ", "about 20%", f"{100 * share35:.1f}%"))
    with open(f"{out}/statements.md", "w") as f:
        f.write(f"Run: {run.get('grains')} grains, {run.get('collisions')} grain-grain collisions, "
                f"{run.get('events')} events, {run.get('wall_seconds', 0):.0f} s wall, "
                f"TC model acted {run.get('tc_elastic')} times, rest starts {run.get('rest_starts')}, repairs {run.get('repairs')}\n\n")
        f.write("| statement | paper | shaker |\n| --- | --- | --- |\n")
        for r in rows:
            f.write(f"| {r[0]} | {r[1]} | {r[2]} |\n")
    print(open(f"{out}/statements.md").read())

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.5))
    for i, ph in enumerate(d["phase"]):
        l, = axes[0].semilogx(d["nu"][i], z, label=f"ft={ph:.1f}")
        axes[0].fill_betweenx(z, d["nu"][i] - d["nu_err"][i], d["nu"][i] + d["nu_err"][i], color=l.get_color(), alpha=0.3)
        l, = axes[1].plot(d["T"][i], z, label=f"T, ft={ph:.1f}")
        axes[1].fill_betweenx(z, d["T"][i] - d["T_err"][i], d["T"][i] + d["T_err"][i], color=l.get_color(), alpha=0.3)
    axes[1].plot(tx, z, "k--", lw=1, label="T_x (phase avg)")
    axes[1].plot(tz, z, "k-", lw=1, label="T_z (phase avg)")
    axes[2].errorbar(g4all, z, xerr=g4eall, fmt=".", ms=3, label="γ4")
    axes[2].plot(d["ncoll"], z, label="N_coll")
    for a in axes:
        a.axhline(zs, color="gray", lw=0.8)
        a.set_ylim(z[0], z[top] + 2)
        a.set_ylabel("z/σ")
    axes[0].set_xlabel("ν")
    axes[0].set_xlim(1e-5, 0.3)
    axes[1].set_xlabel("T (gσ)")
    axes[2].set_xlabel("γ4, N_coll")
    axes[2].set_xlim(-0.5, 2.0)
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    axes[2].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{out}/reference_profiles.png", dpi=100)
    # a palette PNG: line plots need few colours (a third of the bytes, no visible change)
    from PIL import Image
    with Image.open(f"{out}/reference_profiles.png") as im:
        im.convert("RGB").quantize(colors=96, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(f"{out}/reference_profiles.png", optimize=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
