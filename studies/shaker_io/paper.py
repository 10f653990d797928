"""The paper study's loading and plotting helpers (studies/paper/plot_*.py, table.py, ...); the
statistics and the figure preamble are re-exported from shaker_io.stats and shaker_io.figures, so
a script needs only `from shaker_io import paper as C`.

Every plot script is called as  plot_LABEL.py [OUTDIR [FIGDIR]]  (defaults: studies/out/paper_w50,
OUTDIR/figures: the workflow's paper target) and reads OUTDIR/CASE.h5 as written by `shaker run` (docs/output.md).
A missing result file or missing data is an error: exit status 2 and a message naming it."""
import os
import tomllib
import warnings

import h5py
import numpy as np

from shaker_io import load_result
from shaker_io.figures import caption_note, plt, save  # noqa: F401
from shaker_io.stats import *  # noqa: F401,F403
from shaker_io.stats import fail, steady_height
from shaker_io.ensemble import load as load_ensemble

warnings.filterwarnings("ignore", category=RuntimeWarning)  # NaN in empty slabs is expected
DEFAULT_OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "out", "paper_w50")  # the workflow's
HERE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "paper")  # studies/paper
# Phase ft = 0 at the plate's mean position moving up.
PAPER_FT_M02 = 0.8          # the paper's ft = -0.2
SIGMA, G = 165e-6, 9.81
GSIGMA = G * SIGMA          # 1 g sigma in m^2/s^2
MIN_SAMPLES = 400           # fewest c_x samples in a slab (one phase) for a plotted gamma4

E_SWEEP = [("e0.95_mu0.5_V0.40", "e = 0.95, V$_{max}$ = 0.40 m/s"),
           ("e0.90_mu0.5_V0.55", "e = 0.90, V$_{max}$ = 0.55 m/s"),
           ("e0.85_mu0.5_V0.66", "e = 0.85, V$_{max}$ = 0.66 m/s")]
MU_SWEEP = [("e0.90_mu0.1_V0.55", "μ = 0.1"), ("e0.90_mu0.3_V0.55", "μ = 0.3"),
            ("e0.90_mu0.5_V0.55", "μ = 0.5")]
NF_SWEEP = [("e0.95_mu0_V0.40", "e = 0.95, V$_{max}$ = 0.40 m/s"),
            ("e0.90_mu0_V0.55", "e = 0.90, V$_{max}$ = 0.55 m/s"),
            ("e0.85_mu0_V0.66", "e = 0.85, V$_{max}$ = 0.66 m/s")]
V_SWEEP = [("e0.90_mu0.5_V0.35", 0.35), ("e0.90_mu0.5_V0.45", 0.45), ("e0.90_mu0.5_V0.55", 0.55),
           ("e0.90_mu0.5_V0.65", 0.65), ("e0.90_mu0.5_V0.75", 0.75)]


def dirs(argv):
    out = argv[1] if len(argv) > 1 else DEFAULT_OUT
    fig = argv[2] if len(argv) > 2 else os.path.join(out, "figures")
    os.makedirs(fig, exist_ok=True)
    return out, fig


ORIGIN = "mean"   # heights from the plate's mean position (z = 0), as the runs write them


def set_origin(origin):
    """Heights of every later load() from the plate's mean position ("mean", the runs' z) or
    from its lowest point ("lowest": z + A, the convention of the paper's code family)."""
    global ORIGIN
    if origin not in ("mean", "lowest"):
        fail(f"--origin {origin}: allowed are mean, lowest")
    ORIGIN = origin


def load(outdir, case):
    path = os.path.join(outdir, case + ".h5")
    if not os.path.exists(path):
        fail(f"missing result {path} (snakemake -s studies/Snakefile -c2 paper)")
    # (an ensemble file, with the seeds' mean and seed-to-seed error, stands in for one run)
    with h5py.File(path, "r") as h:
        merged = "ensemble" in h
    if merged:   # N seeds merged (shaker_io.ensemble): means, seed-to-seed errors as the errors
        d = load_ensemble(path)
        d.update(case=case, run={}, file=None)
        return d
    f = load_result(path)
    d = f.group("/profiles")
    d["c_edges"] = f["/vdf/c_edges"]
    d["vdf"] = f["/vdf/counts"].astype(float)
    d["run"] = dict(f.attrs["/run"])
    d["scene"] = tomllib.loads(f.attrs["/scene"]["toml"])
    d["file"] = f  # every dataset, for the figures that need more than the profiles
    d["case"] = case
    if ORIGIN == "lowest":
        d["z"] = d["z"] + float(d["scene"]["plate"]["amplitude"])
    d["dz"] = d["z"][1] - d["z"][0]
    d["width"] = d["scene"]["box"]["width"]
    return d


def iphase(d, ph):
    """Index of sampled phase ph (mod 1); exit 2 if it was not sampled."""
    diff = np.abs(((d["phase"] - ph) + 0.5) % 1.0 - 0.5)
    i = int(np.argmin(diff))
    if diff[i] > 1e-6:
        fail(f"{d['case']}: phase ft = {ph} not sampled (have {list(d['phase'])})")
    return i


def vdf(d, z0, z1, phases=None):
    """f(c_x) pooled over slabs z0 <= z < z1 and the given phase indices (default all), the
    histogram /vdf/counts normalised to unit area.
    Returns bin centres, f, standard error of f, total count.

    Counts are not independent samples: a grain is seen at every sampled phase of a cycle and, in
    the nearly collisionless region, with the same velocity for several cycles. The error is the
    Poisson error inflated, per slab and phase, by g = (Tx_err / naive error of Tx)^2, where Tx_err
    is the batch-means error over blocks of cycles and the naive error of the mean of the n pooled
    c_x samples is Tx sqrt((2 + gamma4) / n); g is at least 1, and the median g of the slab's phases
    stands in where the batch error is missing. Phases of one slab are added as fully correlated
    (the errors add), slabs as independent: an upper bound for the phases, which share grains."""
    sel = np.flatnonzero(zrange(d, z0, z1))
    ph = list(range(len(d["phase"]))) if phases is None else list(phases)
    edges = d["c_edges"]
    w = np.diff(edges)
    counts = d["vdf"][ph][:, sel]                      # [phase, slab, c]
    n = counts.sum(axis=(0, 1))
    tot = n.sum()
    if tot == 0:
        fail(f"{d['case']}: no grains in {z0} <= z < {z1}")
    nps = counts.sum(axis=2)                           # samples per phase and slab
    tx, txe, g4 = (d[k][ph][:, sel] for k in ("Tx", "Tx_err", "gamma4"))
    naive = tx * np.sqrt(np.clip(2.0 + g4, 0.5, None) / np.where(nps > 0, nps, np.nan))
    g = (txe / naive) ** 2
    var = np.zeros_like(n, dtype=float)
    for j in range(len(sel)):
        gj = g[:, j]
        fill = np.nanmedian(gj) if np.any(np.isfinite(gj)) else 1.0
        gj = np.maximum(np.where(np.isfinite(gj), gj, fill), 1.0)
        var += np.sum(np.sqrt(gj[:, None] * counts[:, j, :]), axis=0) ** 2
    c = 0.5 * (edges[1:] + edges[:-1])
    return c, n / (tot * w), np.sqrt(var) / (tot * w), tot


def share_above(d, h):
    """Percentage of the grains above height h: time-averaged nu summed over the slabs above h
    over its sum over all slabs."""
    nu, _ = time_avg(d, "nu")
    nu = np.nan_to_num(nu)
    return 100 * nu[d["z"] > h].sum() / nu.sum()


def fmb(c):
    return np.exp(-c ** 2) / np.sqrt(np.pi)


def lnln(d, z0, z1, phases=None, fit_c0=0.5):
    """ln(-ln(f/f0)) against ln|c_x| (x and -x folded). f0 = f(0) from a fit ln f = ln f0 - B c^2
    over |c| < fit_c0. Returns ln c, y, dy (only finite points with f < f0)."""
    c, f, fe, _ = vdf(d, z0, z1, phases)
    m = (np.abs(c) < fit_c0) & (f > 0)
    p = np.polyfit(c[m] ** 2, np.log(f[m]), 1, w=f[m] / np.maximum(fe[m], 1e-300))
    f0 = np.exp(p[1])
    # fold: average f(c) and f(-c)
    half = len(c) // 2
    cp = c[half:]
    fp = 0.5 * (f[half:] + f[:half][::-1])
    fpe = 0.5 * np.hypot(fe[half:], fe[:half][::-1])
    r = fp / f0
    ok = (fp > 0) & (r < 1) & (cp > 0)
    x = np.log(cp[ok])
    y = np.log(-np.log(r[ok]))
    dy = fpe[ok] / (fp[ok] * np.abs(np.log(r[ok])))
    return x, y, dy, f0


def plot_kurtosis(argv, cases, label, title, note=""):
    """gamma4(z) at ft = -0.2 (0.8) for the given (case, legend) list, with error bars; the range
    shown per case is where gamma4 is known to 0.3 (one s.e.) from at least MIN_SAMPLES c_x samples
    (sparser slabs: batch errors unreliable)."""
    out, figdir = dirs(argv)
    ds = [(load(out, c), lab) for c, lab in cases]
    fig, ax = plt.subplots(figsize=(7, 4.8))
    zmax = 0
    for k, (d, lab) in enumerate(ds):
        i = iphase(d, PAPER_FT_M02)
        g, ge, z = d["gamma4"][i], d["gamma4_err"][i], d["z"]
        nsamp = d["vdf"][i].sum(axis=1)
        m = np.isfinite(g) & np.isfinite(ge) & (ge < 0.3) & (z > 0) & (nsamp >= MIN_SAMPLES)
        zs, _ = steady_height(d)
        ax.errorbar(z[m], g[m], yerr=ge[m], color=f"C{k}", lw=1.2, elinewidth=0.5, label=f"{lab} (z$_s$ = {zs:.0f}σ)")
        ax.axvline(zs, color=f"C{k}", ls=":", lw=0.8)
        zmax = max(zmax, z[m].max() if m.any() else 0)
    ax.axhline(0, color="0.6", lw=0.5)
    ax.set_xlim(0, zmax + 2)
    ax.set_ylim(-0.5, 2.5)
    ax.set_xlabel("z/σ")
    ax.set_ylabel("γ$_4$")
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(f"{label}: {title}, ft = -0.2 (dotted: shaker steady height z$_s$){note}\n" + caption_note(ds[0][0]), fontsize=9)
    fig.tight_layout()
    save(fig, figdir, label)
    return 0


def plot_lnln(argv, cases, windows, label, title, small=(0.3, 1.0), tail=(1.5, 3.5), paper=""):
    """ln(-ln(f/f0)) against ln c_x per case, f pooled over the height window and all sampled phases
    (the steady region is time invariant), with stretched-exponential fits of slope alpha over
    `small` and `tail` ranges of c. Curves are shifted by 0.5 per case for clarity."""
    out, figdir = dirs(argv)
    fig, ax = plt.subplots(figsize=(7, 5))
    rows = []
    for k, ((case, lab), win) in enumerate(zip(cases, windows)):
        d = load(out, case)
        if win is None:
            zs, _ = steady_height(d)
            win = (zs, zs + 20)
        x, y, dy, f0 = lnln(d, *win)
        sh = 0.5 * k
        ok = dy < 1
        ax.errorbar(x[ok], y[ok] + sh, yerr=dy[ok], fmt="o", ms=3, mfc="none", color=f"C{k}", elinewidth=0.6,
                    label=f"{lab}, z = {win[0]:.0f}-{win[1]:.0f}σ")
        for (c0, c1), ls in ((small, "--"), (tail, "-")):
            a, ae, lb = fit_alpha(x, y, dy, c0, c1)
            if np.isfinite(a):
                xx = np.log(np.array([c0, c1]))
                ax.plot(xx, lb + a * xx + sh, color=f"C{k}", ls=ls, lw=1)
                ax.text(xx[1], lb + a * xx[1] + sh, f" α={a:.2f}±{ae:.2f}", color=f"C{k}", fontsize=7, va="center")
            rows.append((case, c0, c1, a, ae))
    ax.set_xlabel("ln c$_x$")
    ax.set_ylabel("ln(-ln(f/f$_0$)) (+0.5 per case)")
    ax.set_xlim(np.log(0.1), np.log(5))
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(f"{label}: {title}\nfits: dashed {small[0]}≤c<{small[1]}, solid {tail[0]}≤c<{tail[1]}; {paper}", fontsize=8.5)
    fig.tight_layout()
    save(fig, figdir, label)
    for r in rows:
        print(f"{label}: {r[0]} alpha({r[1]}<=c<{r[2]}) = {r[3]:.3f} +- {r[4]:.3f}")
    return 0
