"""The studies' statistics, one convention each: phase averages and their error, the steady
height, window means with their jackknife errors, ensembles over seeds (mean, seed-to-seed
standard error, Welch's t), line fits. Pure functions of a result's /profiles group as
shaker_io.paper.load gives it (docs/output.md); bad data ends the script (fail: exit 2)."""
import functools
import os
import sys
import warnings

import numpy as np

warnings.filterwarnings("ignore", category=RuntimeWarning)  # NaN in empty slabs is expected

def fail(msg):
    print(f"{os.path.basename(sys.argv[0])}: {msg}", file=sys.stderr)
    sys.exit(2)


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
def time_avg(d, key, phases=None):
    """(mean, error) over the uniform phases (or the phase indices `phases`) of field `key`."""
    idx = uniform_phases(d) if phases is None else list(phases)
    v = d[key][idx]
    m = np.nanmean(v, axis=0)
    e = np.nanmean(d[key + "_err"][idx], axis=0) if key + "_err" in d else None  # correlated phases
    return m, e


def zrange(d, z0, z1):
    return (d["z"] >= z0) & (d["z"] < z1)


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


def _steady_slabs(d, idx, spread_limit, range_from_peak):
    """(peak, top, ok) for the phases idx: the density peak's slab, the highest slab below which T
    is measured to 25% (one s.e.) at every phase, and per slab whether the phase-to-phase spread
    of nu and of T is below spread_limit of the mean or within noise_spread of the phases'
    deviation errors (the layer's slow fluctuations move all phases alike and cancel there).
    Slabs are tested from the peak up, or from the bottom with range_from_peak False."""
    nu, T, T_err = d["nu"][idx], d["T"][idx], d["T_err"][idx]
    good = np.all(np.isfinite(T_err) & (T_err < 0.25 * np.abs(T)), axis=0)
    peak = int(np.nanargmax(np.nanmean(nu, axis=0)))
    bad = np.where(~good[peak:])[0]
    top = peak + (bad[0] - 1 if len(bad) else len(good) - 1 - peak)
    errs = ((nu, phase_err(d, "nu")[idx]), (T, phase_err(d, "T")[idx]))
    ok = np.zeros(len(d["z"]), bool)
    for k in range(peak if range_from_peak else 0, top + 1):
        g = True
        for f, fe in errs:
            col, err = f[:, k], fe[:, k]
            if np.any(~np.isfinite(col)):
                g = False
                break
            spread = col.max() - col.min()
            if not (spread < spread_limit * abs(col.mean()) or spread < noise_spread(err)):
                g = False
        ok[k] = g
    return peak, top, ok


def steady_height(d, spread_limit=0.10, window=10):
    """The steady region (z_s, top). A slab is steady when, over the uniform phases, the
    phase-to-phase spread (max - min) of nu and of T is below spread_limit of the mean or within
    what noise gives (noise_spread of the phases' deviation errors, phase_err). top is the highest
    slab below which T is measured to 25% (one s.e.) at every phase, as in studies/reference/analyze.py; z_s is the lowest height above the
    density peak from which `window` consecutive slabs are steady (the oscillation decays with
    height; an isolated noisy slab high up, where few grains are, does not move z_s, which with
    analyze.py's "every slab up to the top" rule it does at full width)."""
    idx = uniform_phases(d)
    z = d["z"]
    peak, top, ok = _steady_slabs(d, idx, spread_limit, range_from_peak=True)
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




def steady_height_from_top(d, spread_limit=0.10):
    """The reference study's steady region, as slab indices (k_s, top): the lowest k_s such that
    every slab from k_s up to the top of the measured range (as in steady_height) is steady by the
    same test over all sampled phases. Stricter than steady_height: one noisy slab high up moves
    it (docs/reference_case.md states its numbers with this rule)."""
    _, top, ok = _steady_slabs(d, slice(None), spread_limit, range_from_peak=False)
    ks = top
    while ks > 0 and ok[ks - 1]:
        ks -= 1
    return ks, top


# ------------------------------------------------------------------------- ensembles over seeds
# The seeds of one scene are independent replicas: their scatter is the error that includes every
# correlation between heights, phases and cycles, which one run's batches cannot fully resolve in
# the dense layer (docs/validation.md §3.1).

def ensemble(values):
    """Mean over the first axis (one row per seed) and the seed-to-seed standard error of that
    mean, s / sqrt(n) with the n - 1 sample variance (NaN where fewer than two seeds are finite)."""
    v = np.asarray(values, float)
    n = np.sum(np.isfinite(v), axis=0)
    m = np.nanmean(v, axis=0)
    s = np.nanstd(v, axis=0, ddof=1) if v.shape[0] > 1 else np.full(m.shape, np.nan)
    return m, np.where(n > 1, s / np.sqrt(np.maximum(n, 1)), np.nan)


def welch(x, y):
    """Welch's comparison of samples x and y (one row per run, one column per quantity): the
    difference of the means (y - x), its standard error sqrt(s_x^2/n_x + s_y^2/n_y) and t."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    diff = y.mean(axis=0) - x.mean(axis=0)
    se = np.sqrt(x.var(axis=0, ddof=1) / len(x) + y.var(axis=0, ddof=1) / len(y))
    return diff, se, diff / se
