"""Shared loading and plotting helpers for the paper-figure scripts (studies/paper/plot_*.py).

Every plot script is called as  plot_LABEL.py [OUTDIR [FIGDIR]]  (defaults: studies/paper/out,
studies/paper/figures) and reads OUTDIR/CASE.h5 as written by `shaker run` (docs/output.md).
A missing result file or missing data is an error: exit status 2 and a message naming it."""
import functools
import os
import sys
import tomllib
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))  # studies/: shaker_output
import shaker_output  # noqa: E402

warnings.filterwarnings("ignore", category=RuntimeWarning)  # NaN in empty slabs is expected
HERE = os.path.dirname(os.path.abspath(__file__))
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


def fail(msg):
    print(f"{os.path.basename(sys.argv[0])}: {msg}", file=sys.stderr)
    sys.exit(2)


def dirs(argv):
    out = argv[1] if len(argv) > 1 else os.path.join(HERE, "out")
    fig = argv[2] if len(argv) > 2 else os.path.join(HERE, "figures")
    os.makedirs(fig, exist_ok=True)
    return out, fig


def load(outdir, case):
    path = os.path.join(outdir, case + ".h5")
    if not os.path.exists(path):
        fail(f"missing result {path} (run studies/paper/run.sh)")
    try:
        f = shaker_output.load(path)
    except ValueError as e:  # a file of an older shaker, or not a vibrated-bed result
        fail(str(e))
    d = f.group("/profiles")
    d["c_edges"] = f["/vdf/c_edges"]
    d["vdf"] = f["/vdf/counts"].astype(float)
    d["run"] = dict(f.attrs["/run"])
    d["scene"] = tomllib.loads(f.attrs["/scene"]["toml"])
    d["file"] = f  # every dataset, for the figures that need more than the profiles
    d["case"] = case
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


def uniform_phases(d):
    """Indices of the phases on the grid k/10 (the time-average set)."""
    idx = [i for i, p in enumerate(d["phase"]) if abs(p * 10 - round(p * 10)) < 1e-6]
    if len(idx) < 2:
        fail(f"{d['case']}: fewer than 2 uniformly spaced phases for time averages")
    return idx


# Time averages are plain means over the uniformly spaced phases ft = 0, 0.1, ..., 0.9 (the paper:
# 60 phases); ft = 0.25 (also sampled, for EffectiveE) is left out of them. Error bars are one
# standard error (jackknife over batches of cycles with an AR(1) factor, docs/physics.md §7;
# calibrated in docs/validation.md §3). The error of a mean over phases is the mean of the
# phases' errors, the bound for fully correlated phases: the same grains are seen at every phase
# of a cycle, and in the nearly collisionless region with nearly the same velocities (treating
# them as independent would shrink the bars by up to sqrt(number of phases)).
def time_avg(d, key):
    idx = uniform_phases(d)
    v = d[key][idx]
    m = np.nanmean(v, axis=0)
    e = np.nanmean(d[key + "_err"][idx], axis=0) if key + "_err" in d else None  # correlated phases
    return m, e


def zrange(d, z0, z1):
    return (d["z"] >= z0) & (d["z"] < z1)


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


def phase_err(d, field):
    """Error for comparing phases: the error of each phase's deviation from the phase average
    (/profiles/<field>_dev_err, which the layer's slow fluctuations, shared by all phases, do not
    inflate), or the phase's own error in results written before it existed (2026-12-14)."""
    return d.get(field + "_dev_err", d[field + "_err"])


def noise_spread(dev_err, p=0.999):
    """The phase-to-phase spread (max - min over the phases) that noise alone stays below with
    probability p: the p-quantile of the range of n independent normal deviates (studentized range,
    infinite degrees of freedom) times the phases' noise, the largest deviation error divided by
    sqrt(1 - 1/n) (a deviation from the n-phase mean has the variance of one phase times 1 - 1/n).
    At p = 0.999 a slab of pure noise fails one time in a thousand; a fixed 3 sqrt(2) errors would
    fail one slab in 50 with 5 phases and one in 7 with 10."""
    n = len(dev_err)
    return range_quantile(p, n) * np.nanmax(dev_err) / np.sqrt(1.0 - 1.0 / n)


@functools.lru_cache(maxsize=None)
def range_quantile(p, n):
    """p-quantile of the range of n standard normal deviates (slow to compute: cached)."""
    from scipy.stats import studentized_range
    return float(studentized_range.ppf(p, n, 1e4))


def steady_height(d, spread_limit=0.10, window=10):
    """The steady region (z_s, top). A slab is steady when, over the uniform phases, the
    phase-to-phase spread (max - min) of nu and of T is below spread_limit of the mean or within
    what noise gives (noise_spread of the phases' deviation errors, phase_err). top is the highest
    slab below which T is measured to 25% (one s.e.) at every phase, as in studies/reference/analyze.py; z_s is the lowest height above the
    density peak from which `window` consecutive slabs are steady (the oscillation decays with
    height; an isolated noisy slab high up, where few grains are, does not move z_s, which with
    analyze.py's "every slab up to the top" rule it does at full width)."""
    idx = uniform_phases(d)
    z, nu, T = d["z"], d["nu"][idx], d["T"][idx]
    good = np.all(np.isfinite(d["T_err"][idx]) & (d["T_err"][idx] < 0.25 * np.abs(T)), axis=0)
    peak = int(np.nanargmax(np.nanmean(nu, axis=0)))
    bad = np.where(~good[peak:])[0]
    top = peak + (bad[0] - 1 if len(bad) else len(good) - 1 - peak)
    ok = np.zeros(len(z), bool)
    for k in range(peak, top + 1):
        g = True
        for f, fe in ((nu, phase_err(d, "nu")[idx]), (T, phase_err(d, "T")[idx])):
            col, err = f[:, k], fe[:, k]
            if np.any(~np.isfinite(col)):
                g = False
                break
            spread = col.max() - col.min()
            if not (spread < spread_limit * abs(col.mean()) or spread < noise_spread(err)):
                g = False
        ok[k] = g
    w = min(window, top - peak + 1)
    for k in range(peak, top - w + 2):
        if ok[k:k + w].all():
            return z[k] - 0.5 * d["dz"], z[top] + 0.5 * d["dz"]
    return z[top] + 0.5 * d["dz"], z[top] + 0.5 * d["dz"]  # none: an empty steady region


JK_FIELDS = ("nu", "T", "Tx", "Tz", "gamma3", "gamma4")  # the order of /profiles/jackknife


def window_mean(d, key, z0, z1, phases=None):
    """(mean, error) of field `key` averaged over the uniform phases (or the phase indices
    `phases`) and the slabs z0 <= z < z1.
    The error is the delete-one-batch jackknife of that average, taken batch by batch on the
    stored leave-one-out estimates (/profiles/jackknife): slabs crossed by the same grains and the
    phases of one cycle fluctuate together, which treating them as independent would hide. It
    gets the AR(1) factor sqrt((1 + rho) / (1 - rho)) with rho the lag-1 autocorrelation of the
    average's own consecutive batches (clipped to [0, 0.9]), always: averaging over slabs and
    phases removes their independent noise and leaves the layer's slow fluctuations, which span
    batches, and one run's ~10 batches can neither show that correlation significantly nor
    afford the sampler's small-sample bias correction (which, applied, overshoots). Calibrated on
    16 seeds of the default scene (docs/validation.md §3.2). Files without
    /profiles/jackknife get the mean of the slabs' errors instead, the error for fully
    correlated slabs, an upper bound when the correlations are positive. Only (phase, slab)
    cells with an estimate in every batch are averaged."""
    idx = uniform_phases(d) if phases is None else list(phases)
    sel = zrange(d, z0, z1)
    v = d[key][idx][:, sel]
    if "jackknife" not in d or d["jackknife"].shape[1] < 2:
        e = d[key + "_err"][idx][:, sel]
        m = np.isfinite(v) & np.isfinite(e)
        return (np.mean(v[m]), np.mean(e[m])) if m.any() else (np.nan, np.nan)
    jk = d["jackknife"][JK_FIELDS.index(key)][:, idx][:, :, sel]  # [batch, phase, slab]
    m = np.isfinite(v) & np.all(np.isfinite(jk), axis=0)
    if not m.any():
        return np.nan, np.nan
    theta = jk[:, m].mean(axis=1)
    n = len(theta)
    dev = theta - theta.mean()
    c0, c1 = np.sum(dev ** 2), np.sum(dev[:-1] * dev[1:])
    rho = float(np.clip(c1 / c0, 0.0, 0.9)) if c0 > 0 else 0.0
    return np.mean(v[m]), np.sqrt((n - 1) / n * c0) * np.sqrt((1 + rho) / (1 - rho))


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


def fit_alpha(x, y, dy, c0, c1):
    """Weighted line fit of y = ln B + alpha ln c over c0 <= c < c1: (alpha, err, lnB)."""
    m = (x >= np.log(c0)) & (x < np.log(c1)) & np.isfinite(y) & (dy > 0) & (dy < 1)
    if m.sum() < 3:
        return np.nan, np.nan, np.nan
    w = 1 / dy[m] ** 2
    A = np.vstack([x[m], np.ones(m.sum())]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    p = cov @ (A.T @ (w * y[m]))
    chi2 = np.sum(w * (y[m] - A @ p) ** 2) / max(m.sum() - 2, 1)
    return p[0], np.sqrt(cov[0, 0] * max(chi2, 1.0)), p[1]


def save(fig, figdir, label):
    """Writes FIGDIR/LABEL.png as a palette image (line plots need few colours: about a third of
    the bytes of a full-colour PNG, with no visible change)."""
    from PIL import Image
    path = os.path.join(figdir, label + ".png")
    fig.savefig(path, dpi=100)
    with Image.open(path) as im:
        pal = im.convert("RGB").quantize(colors=96, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    pal.save(path, optimize=True)
    print(f"wrote {path} ({os.path.getsize(path) // 1024} kB)")


def caption_note(d):
    s = d["scene"]
    return (f"shaker, width {s['box']['width']:g}σ, N = {s['grains']['count']}, "
            f"{s['run']['sample_cycles']} sampled cycles")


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
