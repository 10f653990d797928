"""Hybrid against pure MD on one scene, for several band positions and the speed-for-accuracy knobs.

Reads the runs of the scene in mode "md" and in mode "hybrid" per configuration, seeds 1..S, from
OUT (the workflow's hybrid_map target runs them: studies/Snakefile, configs()); writes OUT/hybrid_vs_md.png (profiles and relative deviations, bands shaded) and OUT/hybrid_vs_md.md
(deviation tables by region, Welch's t, wall times and the band's handover counts)."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from shaker_io import load_result, shaker_output  # noqa: E402
from shaker_io.stats import ensemble, time_avg, welch  # noqa: E402,F401

from shaker_io.catalog import BANDS, DEFAULT_BAND, KNOBS, Z_MAX  # noqa: E402


def profiles(path):
    """nu(z), T(z), T_x, T_z and T_z/T_x averaged over the sampled phases, with errors; /run attributes."""
    f = load_result(path)
    d = f.group("/profiles")
    z = d["z"]
    p = {q: time_avg(d, q, phases=range(len(d["phase"]))) for q in ("nu", "T", "Tx", "Tz")}
    tx, ex = p["Tx"]
    tz, ez = p["Tz"]
    p["anis"] = (tz / tx, tz / tx * np.sqrt((ez / tz) ** 2 + (ex / tx) ** 2))
    attrs = dict(f.attrs["/run"])
    return z, p, attrs


# Per region (below the band, in it, above it up to Z_MAX): the mean relative deviation of the
# hybrid from MD and chi^2/dof of the deviations in units of the combined error bar (about 1 when
# they agree within the statistics).
def region_stats(z, ref, hyb, lo, hi):
    m = (z >= lo) & (z < hi)
    (a, ea), (b, eb) = ref, hyb
    ok = m & np.isfinite(a) & np.isfinite(b) & (ea > 0) & (eb > 0) & (a != 0)
    if not ok.any():
        return float("nan"), float("nan"), 0
    rel = (b[ok] - a[ok]) / a[ok]
    chi = ((b[ok] - a[ok]) ** 2 / (ea[ok] ** 2 + eb[ok] ** 2)).mean()
    return rel.mean(), chi, int(ok.sum())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--scene", default="default.toml", help="the scene's name, for the captions")
    ap.add_argument("--sample-cycles", type=int, default=40, help="for the captions")
    ap.add_argument("--seeds", type=int, default=4, help="seeds 1..S for every configuration")
    ap.add_argument("--update-docs", action="store_true", help="copy the figure and table into docs/")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    seeds = list(range(1, a.seeds + 1))
    jobs = {}
    for seed in seeds:
        jobs[("md", seed)] = (os.path.join(a.out, f"md_s{seed}.h5"),)
        for lo, hi in BANDS:
            jobs[((lo, hi), seed)] = (os.path.join(a.out, f"hybrid_{lo:g}_{hi:g}_s{seed}.h5"),)
        for label, _ in KNOBS:
            jobs[(label, seed)] = (os.path.join(a.out, f"hybrid_{label.replace(' ', '_')}_s{seed}.h5"),)

    # Per configuration the mean over the seeds, with the seed-to-seed standard error as the error
    # bar. The runs' own error bars are not used: in the dense layer they fall short of the
    # seed-to-seed scatter (docs/validation.md §3.1), because the layer's fluctuations outlive what
    # a run of 40-80 cycles can resolve.
    def combined(key):
        runs = [profiles(jobs[(key, seed)][0]) for seed in seeds]
        z = runs[0][0]
        out = {}
        for q in ("nu", "T", "anis"):
            out[q] = ensemble([r[1][q][0] for r in runs])
        attrs = {k: np.mean([r[2][k] for r in runs]) for k in runs[0][2] if np.isscalar(runs[0][2][k])
                 and not isinstance(runs[0][2][k], (bytes, str))}
        return z, out, attrs

    z, ref, ref_attrs = combined("md")
    fig, ax = plt.subplots(2, 3, figsize=(15, 8), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    names = {"nu": r"$\nu$", "T": r"$T$ ($g\sigma$)", "anis": r"$T_z/T_x$"}
    rows = []
    colors = ["tab:orange", "tab:green", "tab:red"]
    for c, q in enumerate(("nu", "T", "anis")):
        v, e = ref[q]
        ax[0, c].errorbar(z, v, e, fmt="k-", lw=1, label="pure MD")
        ax[0, c].set_ylabel(names[q])
    for (lo, hi), col in zip(BANDS, colors):
        _, hyb, attrs = combined((lo, hi))
        for c, q in enumerate(("nu", "T", "anis")):
            v, e = hyb[q]
            ax[0, c].plot(z, v, "-", color=col, lw=1, label=f"hybrid, band {lo:g}–{hi:g}σ")
            rv, re = ref[q]
            rel = (v - rv) / rv
            err = np.sqrt(e**2 + re**2) / np.abs(rv)
            ax[1, c].errorbar(z + 0.25 * colors.index(col), rel, err, fmt=".", ms=2, color=col, elinewidth=0.5)
            for k in (0, 1):
                ax[k, c].axvspan(lo, hi, color=col, alpha=0.08)
        stats = {q: [region_stats(z, ref[q], hyb[q], r0, r1) for r0, r1 in ((0, lo), (lo, hi), (hi, Z_MAX))]
                 for q in ("nu", "T", "anis")}
        rows.append(((lo, hi), attrs, stats))
    for c in range(3):
        ax[1, c].axhline(0, color="k", lw=0.5)
        ax[1, c].set_xlabel(r"$z$ ($\sigma$)")
        ax[1, c].set_ylim(-0.4, 0.4)
        ax[1, c].set_xlim(0, Z_MAX)
    ax[1, 0].set_ylabel("(hybrid − MD) / MD")
    ax[0, 0].set_yscale("log")
    ax[0, 2].set_ylim(0.5, 3.0)
    ax[0, 0].legend(fontsize=8)
    fig.suptitle(f"hybrid against pure MD: {os.path.basename(a.scene)}, {a.sample_cycles} sampled cycles, "
                 f"means of seeds 1-{a.seeds} (time averages over the sampled phases; shaded: the bands)")
    fig.tight_layout()
    png = os.path.join(a.out, "hybrid_vs_md.png")
    fig.savefig(png, dpi=110)
    lines = [f"Scene `{os.path.basename(a.scene)}`, {a.sample_cycles} sampled cycles, means of seeds 1-{a.seeds} "
             f"(error bars: seed-to-seed standard errors; wall times and counts: means per run). "
             f"Pure MD: {ref_attrs['wall_seconds']:.1f} s wall, {ref_attrs['events']:.3g} events.", "",
             "| band (σ) | wall (s) | events MD / DSMC | handed up / down (shifted, refused) | region | "
             "ν: rel. dev., χ²/dof | T: rel. dev., χ²/dof | T_z/T_x: rel. dev., χ²/dof | bins |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for (lo, hi), at, st in rows:
        for r, label in enumerate((f"z < {lo:g}", f"{lo:g} ≤ z < {hi:g}", f"{hi:g} ≤ z < {Z_MAX:g}")):
            head = (f"| {lo:g}–{hi:g} | {at['wall_seconds']:.1f} | {at['md_events']:.3g} / {at['dsmc_events']:.3g} | "
                    f"{at['band_to_dsmc']:.0f} / {at['band_to_md']:.0f} ({at['band_displaced']:.0f}, {at['band_refused']:.0f}) |"
                    if r == 0 else "| | | | |")
            cells = " | ".join(f"{st[q][r][0]:+.3f}, {st[q][r][1]:.2f}" for q in ("nu", "T", "anis"))
            lines.append(f"{head} {label} | {cells} | {st['nu'][r][2]} |")
    lo, hi = DEFAULT_BAND
    lines += ["", f"Knobs at the default band ({lo:g}–{hi:g}σ; defaults: exchange_interval 0.1, dsmc.time_step 0.02 "
              "plate periods):", "",
              "| knob | wall (s) | events MD / DSMC | region | ν: rel. dev., χ²/dof | T: rel. dev., χ²/dof | "
              "T_z/T_x: rel. dev., χ²/dof |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for label, _ in KNOBS:
        _, hyb, at = combined(label)
        for r, (r0, r1, name) in enumerate(((0, lo, f"z < {lo:g}"), (lo, hi, f"{lo:g} ≤ z < {hi:g}"),
                                            (hi, Z_MAX, f"{hi:g} ≤ z < {Z_MAX:g}"))):
            head = (f"| {label} | {at['wall_seconds']:.1f} | {at['md_events']:.3g} / {at['dsmc_events']:.3g} |"
                    if r == 0 else "| | | |")
            cells = " | ".join("{:+.3f}, {:.2f}".format(*region_stats(z, ref[q], hyb[q], r0, r1)[:2])
                               for q in ("nu", "T", "anis"))
            lines.append(f"{head} {name} | {cells} |")
    # Welch's t of region averages: one number per run and region (the phase- and height-averaged
    # field), compared between the modes with the seed-to-seed scatter (every correlation between
    # heights and cycles included; about 2 (S - 1) degrees of freedom).
    def region_values(key, lo_, hi_):
        vals = []
        for seed in seeds:
            zz, pr, _ = profiles(jobs[(key, seed)][0])
            m = (zz >= lo_) & (zz < hi_)
            vals.append([np.nanmean(pr[q][0][m]) for q in ("nu", "T", "anis")])
        return np.array(vals)

    lines += ["", f"Welch's t of the region averages (hybrid against MD, {len(seeds)} seeds each; "
              "relative deviation, its standard error, t):", "",
              "| configuration | region | ν | T | T_z/T_x |", "| --- | --- | --- | --- | --- |"]
    configs = [(f"band {lo_:g}–{hi_:g}", (lo_, hi_), (lo_, hi_)) for lo_, hi_ in BANDS]
    configs += [(label, label, DEFAULT_BAND) for label, _ in KNOBS]
    for name, key, (lo_, hi_) in configs:
        for r, (r0, r1, rname) in enumerate(((5.0, lo_, f"5 ≤ z < {lo_:g}"), (lo_, hi_, f"{lo_:g} ≤ z < {hi_:g}"),
                                             (hi_, Z_MAX, f"{hi_:g} ≤ z < {Z_MAX:g}"))):
            x, y = region_values("md", r0, r1), region_values(key, r0, r1)
            diff, se, t = welch(x, y)
            mx = x.mean(axis=0)
            cells = " | ".join(f"{diff[i] / mx[i]:+.3f} ± {se[i] / abs(mx[i]):.3f}, "
                               f"t = {t[i]:+.1f}" for i in range(3))
            lines.append(f"| {name if r == 0 else ''} | {rname} | {cells} |")
    # The band's fields from each solver (/band): the two populations in the band, their
    # temperature ratio (each run's nu-weighted band average) and the MD's share of the grains.
    lines += ["", "The band's fields from each solver (mean over seeds ± standard error):", "",
              "| band | T_dsmc / T_md | MD share of the band's grains |", "| --- | --- | --- |"]
    for lo_, hi_ in BANDS:
        ratio, share = [], []
        for seed in seeds:
            f = load_result(jobs[((lo_, hi_), seed)][0])
            zz = f["/profiles/z"]
            m = (zz >= lo_) & (zz < hi_)
            t = {o: f[f"/band/T_{o}"][:, m] for o in ("md", "dsmc")}
            w = {o: f[f"/band/nu_{o}"][:, m] for o in ("md", "dsmc")}
            mean_t = {o: np.nansum(t[o] * w[o]) / np.nansum(np.where(np.isfinite(t[o]), w[o], 0.0)) for o in t}
            ratio.append(mean_t["dsmc"] / mean_t["md"])
            share.append(np.nansum(w["md"]) / (np.nansum(w["md"]) + np.nansum(w["dsmc"])))
        se = np.std(ratio, ddof=1) / np.sqrt(len(ratio))
        lines.append(f"| {lo_:g}–{hi_:g} | {np.mean(ratio):.3f} ± {se:.3f} | {np.mean(share):.2f} |")
    md = os.path.join(a.out, "hybrid_vs_md.md")
    with open(md, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"wrote {png} and {md}")
    if a.update_docs:
        root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
        import shutil
        shutil.copy(png, os.path.join(root, "docs", "figures", "hybrid_vs_md.png"))
        shutil.copy(md, os.path.join(root, "docs", "hybrid_vs_md_table.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
