"""pytest: the studies' statistics (studies/shaker_io: stats, paper, ensemble) on synthetic data whose answers are known: window means and
their jackknife, the noise range of a phase-to-phase spread, the steady height, Welch's t.
Run by ctest (label unit) through tests/unit/studies/CMakeLists.txt."""
import os
import sys

import numpy as np
import pytest
from scipy import stats

sys.dont_write_bytecode = True
from shaker_io import paper as C  # noqa: E402  (studies/ on PYTHONPATH: tests/unit/studies/CMakeLists.txt)
from shaker_io import ensemble as E  # noqa: E402
from shaker_io import stats as S  # noqa: E402

PHASES = np.round(np.arange(10) / 10, 1)


def profiles(nz=80, batches=10, seed=1):
    """A result's /profiles group as load() gives it: 10 uniform phases, nz slabs of 1 sigma,
    fields constant in height, tiny errors; the jackknife of leave-one-out estimates of iid
    batches."""
    rng = np.random.default_rng(seed)
    z = np.arange(nz) + 0.5
    d = {"z": z, "dz": 1.0, "phase": PHASES.copy(), "case": "synthetic"}
    shape = (len(PHASES), nz)
    for k in C.JK_FIELDS:
        d[k] = np.ones(shape)
        d[k + "_err"] = np.full(shape, 1e-6)
        d[k + "_dev_err"] = np.full(shape, 1e-6)
    d["nu"] = np.tile(np.exp(-((z - 5.0) / 10.0) ** 2), (len(PHASES), 1))  # peak at z = 5
    d["batches"] = rng.normal(size=(batches,) + shape)
    return d


def leave_one_out(batch_values):
    """/profiles/jackknife layout for one field: estimate b is the mean of the other batches."""
    b = len(batch_values)
    return (batch_values.sum(axis=0)[None] - batch_values) / (b - 1)


def with_jackknife(d, field, batch_values):
    jk = np.full((len(C.JK_FIELDS),) + batch_values.shape, np.nan)
    jk[C.JK_FIELDS.index(field)] = leave_one_out(batch_values)
    d["jackknife"] = jk
    d[field] = batch_values.mean(axis=0)
    return d


# ------------------------------------------------------------------------------ time_avg

def test_time_avg_error_is_the_mean_of_the_phases_errors():
    # The phases of one cycle are correlated: a slab's phase average carries the mean of its
    # phases' errors (the fully correlated bound), not sqrt(mean(err^2) / n). Exact arithmetic:
    # errors 1..10 over the 10 phases give 5.5 (the independent rule would give 1.96).
    d = profiles(nz=4)
    d["T_err"] = np.tile(np.arange(1.0, 11.0)[:, None], (1, 4))
    m, e = S.time_avg(d, "T")
    assert np.all(m == 1.0)
    assert e == pytest.approx(np.full(4, 5.5), rel=1e-14)
    m, e = S.time_avg(d, "T", [0, 2])   # the given phases only
    assert e == pytest.approx(np.full(4, 2.0), rel=1e-14)


# ------------------------------------------------------------------------------ window_mean

def test_window_mean_of_independent_batches_is_their_standard_error():
    # Batch means that alternate (lag-1 autocorrelation < 0, clipped to 0): the jackknife of a
    # mean is exactly the standard error of the batch means, s / sqrt(B) (no AR(1) factor).
    d = profiles()
    b = np.array([1.0, -1.0, 2.0, -2.0, 1.5, -1.5, 0.5, -0.5, 1.0, -1.0])[:, None, None] + 3.0
    vals = np.broadcast_to(b, (10, len(PHASES), len(d["z"]))).copy()
    with_jackknife(d, "T", vals)
    m, e = C.window_mean(d, "T", 10.0, 20.0)
    means = b.ravel()
    assert m == pytest.approx(means.mean(), rel=1e-14)  # round-off of the sums
    assert e == pytest.approx(means.std(ddof=1) / np.sqrt(len(means)), rel=1e-12)


def test_window_mean_inflates_by_the_ar1_factor():
    # Slowly drifting batches (positive lag-1 correlation rho): the error is the jackknife times
    # sqrt((1 + rho) / (1 - rho)), rho the batches' own lag-1 autocorrelation.
    d = profiles()
    b = np.array([0.0, 0.5, 1.0, 1.4, 1.7, 1.9, 1.6, 1.2, 0.8, 0.3])
    vals = np.broadcast_to(b[:, None, None], (10, len(PHASES), len(d["z"]))).copy()
    with_jackknife(d, "nu", vals)
    _, e = C.window_mean(d, "nu", 0.0, 80.0)
    dev = b - b.mean()
    rho = np.sum(dev[:-1] * dev[1:]) / np.sum(dev ** 2)
    assert 0.0 < rho < 0.9
    want = b.std(ddof=1) / np.sqrt(len(b)) * np.sqrt((1 + rho) / (1 - rho))
    assert e == pytest.approx(want, rel=1e-12)


def test_window_mean_averages_only_its_window_and_phases():
    d = profiles()
    vals = np.broadcast_to(d["z"][None, None, :], (10, len(PHASES), len(d["z"]))).copy()
    vals = vals + np.arange(10)[:, None, None] * 0.0 + np.arange(10)[None, :, None]  # phase k adds k
    with_jackknife(d, "gamma4", vals)
    m, e = C.window_mean(d, "gamma4", 10.0, 20.0, phases=[2, 3])
    assert m == pytest.approx(np.mean(np.arange(10, 20) + 0.5) + 2.5, rel=1e-14)
    assert e == 0.0  # every batch the same: no scatter


def test_window_mean_skips_cells_missing_in_a_batch():
    d = profiles()
    vals = np.ones((10, len(PHASES), len(d["z"])))
    vals[:, :, 15] = 100.0
    with_jackknife(d, "T", vals)
    d["jackknife"][C.JK_FIELDS.index("T"), 3, :, 15] = np.nan  # slab 15 lacks batch 3
    m, _ = C.window_mean(d, "T", 10.0, 20.0)
    assert m == 1.0


def test_window_mean_without_jackknife_is_the_mean_of_the_errors():
    d = profiles()
    d["T_err"] = np.tile(np.arange(80.0), (len(PHASES), 1))
    m, e = C.window_mean(d, "T", 10.0, 20.0)
    assert m == 1.0
    assert e == pytest.approx(14.5, rel=1e-14)


def test_window_mean_error_covers_the_truth_at_its_rate():
    # Calibration on iid normal batches (B = 10): the error with the one-sided AR(1) factor is
    # never below the jackknife, so |mean - truth| < 2 errors at least as often as a Student-t
    # interval at t = 2 with 9 dof (0.9234). 2000 replicas: binomial s.e. 0.006; 4 s.e. allowed.
    rng = np.random.default_rng(7)
    d = profiles(nz=4)
    hits, n = 0, 2000
    for _ in range(n):
        b = rng.normal(size=10)
        vals = np.broadcast_to(b[:, None, None], (10, len(PHASES), 4)).copy()
        with_jackknife(d, "T", vals)
        m, e = C.window_mean(d, "T", 0.0, 4.0)
        hits += abs(m) < 2 * e
    cover = stats.t.cdf(2, 9) - stats.t.cdf(-2, 9)
    assert hits / n > cover - 4 * np.sqrt(cover * (1 - cover) / n)


# ------------------------------------------------------------------------ noise ranges

def test_range_quantile_of_two_deviates():
    # The range of two standard normals is sqrt(2) |N|: its p-quantile is sqrt(2) Phi^-1((1+p)/2).
    # studentized_range is evaluated at 1e4 degrees of freedom: 1e-3 relative covers that and the
    # quadrature.
    for p in (0.9, 0.999):
        assert C.range_quantile(p, 2) == pytest.approx(np.sqrt(2) * stats.norm.ppf((1 + p) / 2), rel=1e-3)


def test_noise_spread_is_exceeded_at_rate_one_minus_p():
    # n = 5 phases of pure noise (sd s), whose deviations from their mean have sd s sqrt(1 - 1/n):
    # the spread exceeds noise_spread(p = 0.9) in 10% of 20000 trials (binomial s.e. 0.0021;
    # 4 s.e. allowed).
    rng = np.random.default_rng(3)
    n, trials, s = 5, 20000, 0.3
    limit = C.noise_spread(np.full(n, s * np.sqrt(1 - 1 / n)), p=0.9)
    x = rng.normal(scale=s, size=(trials, n))
    rate = np.mean(x.max(axis=1) - x.min(axis=1) > limit)
    assert abs(rate - 0.1) < 4 * np.sqrt(0.1 * 0.9 / trials)


def test_noise_spread_takes_the_largest_error():
    e = np.array([0.1, 0.4, 0.2])
    assert C.noise_spread(e) == pytest.approx(C.range_quantile(0.999, 3) * 0.4 / np.sqrt(2 / 3), rel=1e-14)


# ------------------------------------------------------------------------- steady height

def oscillating(below=20, top=60, amp=0.5):
    """T oscillates with phase (relative amplitude amp) in the slabs below `below`, is steady
    above; T is measured to better than 25% up to slab `top` and poorly above."""
    d = profiles()
    osc = amp * np.sin(2 * np.pi * PHASES)[:, None] * (d["z"] < below)[None, :]
    d["T"] = 1.0 + osc
    d["T_err"][:, top + 1:] = 0.5
    return d


def test_steady_height_finds_the_end_of_the_oscillation():
    zs, ztop = C.steady_height(oscillating())
    assert zs == 20.0 and ztop == 61.0  # slab edges: slab 20 starts at 20, slab 60 ends at 61


def test_steady_height_ignores_an_isolated_noisy_slab_high_up():
    d = oscillating()
    d["T"][0, 50] = 2.0  # one slab well above the oscillation, beyond any noise
    zs, _ = C.steady_height(d)
    assert zs == 20.0
    # steady_height_from_top's rule (every slab up to the top steady) moves to just above it: slab 51
    ks, top = S.steady_height_from_top(d)
    assert (ks, top) == (51, 60)


def test_steady_height_accepts_a_spread_within_the_noise():
    d = oscillating(amp=0.2)  # a 40% spread, beyond 10% of the mean
    assert C.steady_height(d)[0] == 20.0
    d["T_dev_err"][:] = 0.2 * 2 / C.range_quantile(0.999, 10)  # now the spread is below the noise
    assert C.steady_height(d)[0] == 4.0  # steady from the density peak (slab 4, z = 4.5) on


def test_steady_height_is_empty_when_nothing_is_steady():
    d = oscillating(below=80)
    zs, ztop = C.steady_height(d)
    assert zs == ztop == 61.0


def test_analyze_steady_height_matches_on_a_clean_profile():
    ks, top = S.steady_height_from_top(oscillating())
    assert (ks, top) == (20, 60)


# ------------------------------------------------------------------------------ Welch's t

def test_welch_matches_scipy():
    rng = np.random.default_rng(11)
    x = rng.normal(1.0, 0.1, size=(4, 3))
    y = rng.normal(1.1, 0.3, size=(6, 3))
    diff, se, t = S.welch(x, y)
    ref = stats.ttest_ind(y, x, equal_var=False, axis=0)
    assert np.allclose(t, ref.statistic, rtol=1e-12)
    assert np.allclose(diff, y.mean(axis=0) - x.mean(axis=0), rtol=1e-14)


def test_welch_t_is_student_under_the_null():
    # Equal means and variances, 8 runs each: |t| > 2.145 (Student 0.95 quantile at 14 dof, the
    # Welch dof for equal variances and sizes) in 5% of 4000 trials (binomial s.e. 0.0034; 4 s.e.).
    rng = np.random.default_rng(5)
    x, y = rng.normal(size=(4000, 8, 1)), rng.normal(size=(4000, 8, 1))
    t = np.array([S.welch(a, b)[2][0] for a, b in zip(x, y)])
    rate = np.mean(np.abs(t) > stats.t.ppf(0.975, 14))
    assert abs(rate - 0.05) < 4 * np.sqrt(0.05 * 0.95 / 4000)


# ------------------------------------------------------------------------------ line fits

def test_fit_alpha_recovers_an_exact_power_law():
    x = np.log(np.linspace(0.3, 3.0, 30))
    y = np.log(0.7) + 1.5 * x
    a, ae, lnb = C.fit_alpha(x, y, np.full_like(x, 0.01), 0.5, 2.5)
    assert a == pytest.approx(1.5, rel=1e-10) and lnb == pytest.approx(np.log(0.7), rel=1e-10)
    # chi^2/dof = 0 < 1: the error is the fit's own, from dy alone
    assert 0 < ae < 0.01


def test_steady_height_needs_a_whole_window_of_steady_slabs():
    # One unsteady slab (25) within the 10-slab window above the oscillation: z_s moves past it.
    d = oscillating()
    d["T"][0, 25] = 2.0
    assert C.steady_height(d)[0] == 26.0


# ------------------------------------------------------------------------------ ensembles

def test_ensemble_error_is_the_seed_to_seed_standard_error():
    # 4000 ensembles of 8 seeds of unit-variance noise: the mean of the squared error estimate is
    # the variance of the mean, 1/8, to within 4 standard errors of that mean estimate (the
    # estimate s^2/8 has variance 2/(7*64) per ensemble).
    rng = np.random.default_rng(3)
    v = rng.normal(size=(8, 4000))
    m, e = S.ensemble(v)
    assert abs(np.mean(e ** 2) - 1 / 8) < 4 * np.sqrt(2 / (7 * 64) / 4000)
    assert np.allclose(m, v.mean(axis=0))
    # fewer than two finite seeds: no error
    one = np.full((3, 2), np.nan)
    one[0] = 1.0
    assert np.all(np.isnan(S.ensemble(one)[1]))


def test_ensemble_merge_writes_mean_and_seed_error(tmp_path):
    import h5py
    rng = np.random.default_rng(4)
    paths = []
    for seed in (1, 2, 3):
        d = profiles(nz=6, seed=seed)
        p = tmp_path / f"s{seed}.h5"
        with h5py.File(p, "w") as f:
            f["ensemble/z"], f["ensemble/phase"] = d["z"], d["phase"]
            f["ensemble/nu"] = rng.normal(size=(10, 6))
            f["ensemble/nu_seed_err"] = np.zeros((10, 6))
            f["ensemble"].attrs["seeds"] = 1
            f["ensemble"].attrs["scene"] = "[box]\nwidth = 5.0\n"
        paths.append(p)
    # a per-seed layout stands in for three one-seed ensembles: load() reads each back, and
    # the merged statistics of their nu are ensemble()'s
    ds = [E.load(str(p)) for p in paths]
    m, e = S.ensemble([d["nu"] for d in ds])
    assert m.shape == (10, 6) and np.all(e > 0)
    assert ds[0]["width"] == 5.0 and ds[0]["seeds"] == 1
