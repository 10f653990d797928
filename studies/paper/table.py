#!/usr/bin/python3
"""The paper's numbers (docs/physics.md §9) beside ours, computed from a results folder of
the workflow's paper runs (studies/Snakefile), as a markdown table for docs/validation.md; every row is computed from the
HDF5 outputs, with our definitions where the paper gives none (in the comments).
Usage: table.py [--origin mean|lowest] [OUTDIR ...] [> table.md]   (default OUTDIR: studies/paper/out); one column of
ours per OUTDIR (e.g. out_w200 out: the paper's width beside the reduced one)"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
import numpy as np  # noqa: E402

from shaker_io import load_result  # noqa: E402
from shaker_io import paper as C  # noqa: E402
from plot_mfpKn import piece_fit  # noqa: E402

YF_WINDOWS = [(30, 45), (40, 55), (45, 60)]   # as plot_lnlnYF.py
NF_WINDOWS = [None, None, None]               # as plot_lnlnNF.py: z_s to z_s + 20


def pm(v, e, f="{:.2f}"):
    return (f + " ± " + f).format(v, e)


# E_rot/E_tr: mean of the /energy series over its second half (the sampled cycles).
def energy_ratio(out, case):
    f = load_result(os.path.join(out, case + ".h5"))
    k, r = f["/energy/kinetic"], f["/energy/rotational"]
    h = len(k) // 2
    x = r[h:] / k[h:]
    b = np.array([s.mean() for s in np.array_split(x, 8)])
    return x.mean(), b.std(ddof=1) / np.sqrt(len(b))


def gamma4_invariant_from(d, top, window=10):
    """Lowest height above the density peak from which `window` consecutive slabs have a
    phase-to-phase spread of gamma4 below what noise gives (shaker_io.stats.noise_spread, as
    steady_height)."""
    idx = C.uniform_phases(d)
    g, ge, z = d["gamma4"][idx], C.phase_err(d, "gamma4")[idx], d["z"]
    peak = int(np.nanargmax(np.nanmean(d["nu"][idx], axis=0)))
    ktop = int(np.argmin(np.abs(z - (top - 0.5 * d["dz"]))))
    ok = np.zeros(len(z), bool)
    for k in range(peak, ktop + 1):
        col, err = g[:, k], ge[:, k]
        ok[k] = bool(np.all(np.isfinite(col)) and np.all(np.isfinite(err)) and
                     col.max() - col.min() < C.noise_spread(err))
    for k in range(peak, ktop - window + 2):
        if ok[k:k + window].all():
            return z[k] - 0.5 * d["dz"]
    return np.nan


# Steady-region gamma4: time average over z_s to z_s + 20 sigma (plot_kurtosis_Vmax.py), with the
# jackknife error of that mean (shaker_io.stats.window_mean).
def steady_gamma4(d):
    zs, _ = C.steady_height(d)
    return C.window_mean(d, "gamma4", zs, zs + 20)


# alpha: stretched-exponential slopes of plot_lnlnYF.py / plot_lnlnNF.py (same windows).
def alphas(out, cases, windows):
    res = []
    for (case, _), win in zip(cases, windows):
        d = C.load(out, case)
        if win is None:
            zs, _ = C.steady_height(d)
            win = (zs, zs + 20)
        x, y, dy, _ = C.lnln(d, *win)
        res.append((C.fit_alpha(x, y, dy, 0.3, 1.0)[:2], C.fit_alpha(x, y, dy, 1.5, 3.5)[:2]))
    return res


# Error bars: one standard error (jackknife over batches of cycles with an AR(1) factor,
# docs/output.md).
def rows_for(out):
    """(statement, our value) for every row, from the results in `out`, and a column title."""
    d = C.load(out, "ref")
    z, dz = d["z"], d["dz"]
    # z_s: shaker_io.stats.steady_height (phase-to-phase spread of nu and T below 10% or below what noise
    # gives in 999 slabs of 1000, from the errors of the phases' deviations from their average,
    # over the uniform phases; shaker_io.stats.noise_spread).
    zs, top = C.steady_height(d)
    nu, nue = C.time_avg(d, "nu")
    # Shares: sums of the time-averaged nu over slabs above a height / over all slabs.
    share = lambda h: C.share_above(d, h)  # noqa: E731
    steady = C.zrange(d, zs, top)
    tz, tze = C.time_avg(d, "Tz")
    tx, txe = C.time_avg(d, "Tx")
    ok = steady & np.isfinite(tz) & np.isfinite(tx)
    # T_z > T_x: share of steady slabs where the time averages differ by more than 2 s.e.
    above = np.mean((tz[ok] - tx[ok]) > 2 * np.hypot(tze[ok], txe[ok]))
    nc = d["ncoll"]
    # lowest height from which N_coll < 1 in every slab up to the top of the steady range
    k = int(np.argmin(np.abs(z - (top - 0.5 * dz))))
    while k > 0 and nc[k - 1] < 1:
        k -= 1
    lowest_nc = z[k] - 0.5 * dz
    # gamma3: mean over the uniform phases and the slabs of the steady range, with the jackknife
    # error of that mean (shaker_io.stats.window_mean; gamma4 at a height likewise for its slab).
    g3m, g3s = C.window_mean(d, "gamma3", zs, top)
    # lambda = sqrt(pi)/(12 sqrt(2) nu_avg) (the paper's formula), l_nu from 10-sigma exponential
    # pieces (plot_mfpKn.py), Kn = lambda/l_nu.
    sel = C.zrange(d, 40, 100)
    lam = np.sqrt(np.pi) / (12 * np.sqrt(2) * nu[sel])
    pieces = [piece_fit(z[C.zrange(d, a, a + 10)], nu[C.zrange(d, a, a + 10)], nue[C.zrange(d, a, a + 10)])
              for a in range(40, 100, 10)]
    ls = [p[0] for p in pieces if np.isfinite(p[0]) and p[0] > 0]
    kn = [lam[(z[sel] >= a) & (z[sel] < a + 10)] / p[0] for a, p in zip(range(40, 100, 10), pieces)
          if np.isfinite(p[0]) and p[0] > 0]
    kn = np.concatenate(kn) if kn else np.array([np.nan])
    g4_at = {h: C.window_mean(d, "gamma4", h, h + dz) for h in (40, 60, 80, 100)}  # the slab [h, h + dz)
    g4inv = gamma4_invariant_from(d, top)  # as z_s, for gamma4 (10 consecutive slabs)
    # T_x levelling off: slopes of the time-averaged T_x over 60-100 and 120-160 sigma
    slopes = []
    for a, b in ((60, 100), (120, 160)):
        mm = C.zrange(d, a, b) & np.isfinite(tx) & np.isfinite(txe) & (txe > 0) & (txe < 0.1 * tx)
        if mm.sum() >= 5:
            p, cov = np.polyfit(z[mm], tx[mm], 1, w=1 / txe[mm], cov="unscaled")
            slopes.append((p[0], np.sqrt(cov[0, 0])))
        else:
            slopes.append((np.nan, np.nan))
    # A folder with only some cases (the caption-drive variant: ref and the e sweep) gets
    # "not run" in the rows of the others.
    def has(*cases):
        return all(os.path.exists(os.path.join(out, c + ".h5")) for c in cases)

    if has(*(c for c, _ in C.V_SWEEP)):
        vs = [(v, *steady_gamma4(C.load(out, c))) for c, v in C.V_SWEEP]
        g055 = [g for v, g, _ in vs if v == 0.55][0]
        dev = max(abs(g / g055 - 1) for _, g, _ in vs)
    yf = alphas(out, C.E_SWEEP, YF_WINDOWS) if has(*(c for c, _ in C.E_SWEEP)) else None
    nf = alphas(out, C.NF_SWEEP, NF_WINDOWS) if has(*(c for c, _ in C.NF_SWEEP)) else None
    if has("e0.90_mu0_V0.55"):
        zs_nf, _ = C.steady_height(C.load(out, "e0.90_mu0_V0.55"))
    if has("e0.70_mu0_V0.55", "e0.90_mu0.5_V0.55"):
        g_e07 = steady_gamma4(C.load(out, "e0.70_mu0_V0.55"))
        g_e09 = steady_gamma4(C.load(out, "e0.90_mu0.5_V0.55"))
    rot = energy_ratio(out, "ref")
    rot_nf = energy_ratio(out, "e0.90_mu0.1_V0.55") if has("e0.90_mu0.1_V0.55") else None
    nr = "not run"

    rows = [
        ("fields time-invariant above z ≈ 35σ", f"z_s = {zs:.0f}σ"),
        ("about 20% of the grains in the steady region", f"{share(35):.1f}% above 35σ; {share(zs):.1f}% above z_s"),
        ("T_z > T_x in the steady region", f"in {100 * above:.0f}% of its slabs (by > 2 s.e.)"),
        ("N_coll < 1 per grain per cycle above 35σ", f"below 1 above {lowest_nc:.0f}σ; max above 35σ {np.nanmax(nc[z > 35]):.2f}"),
        ("|γ3| < 0.01", f"{g3m:+.4f} ± {g3s:.4f} (mean over the slabs from z_s to the top and the phases; jackknife error of the mean)"),
        ("γ4 time-invariant above z ≈ 42σ", f"above {g4inv:.0f}σ (phase spread within noise in 10 slabs on)"),
        ("λ from 5σ to 280σ for 40 < z < 100", f"{np.nanmin(lam):.0f}σ to {np.nanmax(lam):.0f}σ"),
        ("l_ν from 12σ to 15σ for 40 < z < 100", f"{min(ls):.1f}σ to {max(ls):.1f}σ (10σ pieces)" if ls else "no fit"),
        ("Kn from 0.5 to 20", f"{np.nanmin(kn):.1f} to {np.nanmax(kn):.1f}"),
        ("γ4 nearly independent of height in the steady region",
         ", ".join(f"{pm(*g4_at[h])} at {h}σ" for h in (40, 60, 80, 100))),
        ("T_x levels off above 120σ", "slabs with T_x known to 10%: dT_x/dz = " + pm(*slopes[0], "{:.3f}") + " over 60–100σ, "
         + pm(*slopes[1], "{:.3f}") + " over 120–160σ"),
        ("γ4 (steady region) within 10% over 0.35 < V_max < 0.75 m/s",
         ", ".join(f"{pm(g, e)} at {v}" for v, g, e in vs) + f" (largest deviation from 0.55: {100 * dev:.0f}%)"
         if has(*(c for c, _ in C.V_SWEEP)) else nr),
        ("α ≈ 1.9 at small c (e sweep)", ", ".join(pm(*a[0]) for a in yf) if yf else nr),
        ("tails α = 1.2, 1.4, 1.6 for e = 0.95, 0.9, 0.85", ", ".join(pm(*a[1]) for a in yf) if yf else nr),
        ("frictionless: α = 2.0 at small c", ", ".join(pm(*a[0]) for a in nf) if nf else nr),
        ("frictionless tails α = 1.65, 1.85, 1.9", ", ".join(pm(*a[1]) for a in nf) if nf else nr),
        ("frictionless: steady region above 100σ",
         f"z_s = {zs_nf:.0f}σ (e = 0.9, V_max = 0.55)" if has("e0.90_mu0_V0.55") else nr),
        ("frictionless e = 0.7: γ4 ≈ 0.5 in the steady region, like frictional e = 0.9",
         f"{pm(*g_e07)} against {pm(*g_e09)} (z_s to z_s + 20σ)" if has("e0.70_mu0_V0.55", "e0.90_mu0.5_V0.55") else nr),
        ("rotational kinetic energy two orders of magnitude below the translational",
         f"E_rot/E_tr = {pm(*rot, '{:.3f}')} (μ = 0.5)"
         + (f"; {pm(*rot_nf, '{:.3f}')} at μ = 0.1" if rot_nf else "")),
    ]
    s = d["scene"]
    title = f"shaker, width {s['box']['width']:g}σ (N = {s['grains']['count']})"
    if C.ORIGIN == "lowest":
        title += f", heights from the plate's lowest point (z + {s['plate']['amplitude']:g}σ)"
    return rows, title


def main(argv):
    argv = list(argv)
    if "--origin" in argv:   # heights from the plate's mean (default) or its lowest point, z + A
        i = argv.index("--origin")
        C.set_origin(argv[i + 1])
        del argv[i:i + 2]
    outs = argv[1:] or [C.DEFAULT_OUT]
    cols = [rows_for(o) for o in outs]
    print("| the paper says | " + " | ".join(t for _, t in cols) + " |")
    print("| --- | " + " | ".join("---" for _ in cols) + " |")
    for k, (statement, _) in enumerate(cols[0][0]):
        print(f"| {statement} | " + " | ".join(c[0][k][1] for c in cols) + " |")
    print("\nResults: " + ", ".join(f"{o} ({t})" for o, (_, t) in zip(outs, cols)) + "; made by "
          "the workflow (snakemake -s studies/Snakefile, 50 transient + 40 sampled cycles); computed by "
          "studies/paper/table.py.")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
