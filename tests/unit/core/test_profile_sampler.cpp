// Unit tests of ProfileSampler (slab/phase profiles, block error bars, c_x VDF) and cube_moments.
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/profile_sampler.hpp"

namespace shaker {
namespace {

using RngPtr = std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)>;

RngPtr make_rng(unsigned long seed) {
  RngPtr r(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(r.get(), seed);
  return r;
}

// Mean over replicas and its standard error, for the ratios the error-bar tests average.
struct ReplicaMean {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  void add(double x) { sum += x, sum2 += x * x, ++n; }
  double mean() const { return sum / n; }
  double se() const { return std::sqrt((sum2 / n - mean() * mean()) / n); }
};

// Delete-one-batch jackknife error of leave-one-out estimates theta_(-b): sqrt((n-1)/n sum (theta - mean)^2).
double jackknife_error(const std::vector<double>& theta) {
  const double n = static_cast<double>(theta.size());
  double m = 0.0, ss = 0.0;
  for (const double t : theta) m += t / n;
  for (const double t : theta) ss += (t - m) * (t - m);
  return std::sqrt((n - 1.0) / n * ss);
}

GrainState grain(double z, double vx, double vy, double vz) {
  GrainState g;
  g.r = Vec3(0.3, 0.7, z);
  g.v = Vec3(vx, vy, vz);
  return g;
}

// Gaussian grain in slab [zlo, zlo + h): per-component variances Tx (x and y) and Tz, mean flow u.
GrainState maxwellian(gsl_rng* r, double zlo, double h, double Tx, double Tz, const Vec3& u) {
  const double z = zlo + h * gsl_rng_uniform(r);
  const double vx = u.x() + gsl_ran_gaussian(r, std::sqrt(Tx));
  const double vy = u.y() + gsl_ran_gaussian(r, std::sqrt(Tx));
  const double vz = u.z() + gsl_ran_gaussian(r, std::sqrt(Tz));
  return grain(z, vx, vy, vz);
}

std::size_t at(const ProfileGrid& g, int phase, int slab) {
  return static_cast<std::size_t>(phase * g.nz + slab);
}

// Both NaN, or equal within rel * max(1, |b|).
void expect_close_or_both_nan(const std::vector<double>& a, const std::vector<double>& b,
                              double rel, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(b[i])) {
      EXPECT_TRUE(std::isnan(a[i])) << what << "[" << i << "]";
    } else {
      EXPECT_NEAR(a[i], b[i], rel * std::max(1.0, std::abs(b[i]))) << what << "[" << i << "]";
    }
  }
}

std::vector<std::vector<double>*> all_fields(Profiles& p) {
  return {&p.nu,     &p.T,      &p.Tx,     &p.Tz,     &p.gamma3,     &p.gamma4,
          &p.nu_err, &p.T_err,  &p.Tx_err, &p.Tz_err, &p.gamma3_err, &p.gamma4_err};
}

// --- nu, slab assignment, grains outside ----------------------------------------------------

TEST(ProfileSampler, VolumeFractionIsExactAndGrainsOutsideAreIgnored) {
  ProfileGrid g;
  g.z_min = 2.0;
  g.bin_height = 1.5;
  g.nz = 4;
  g.nphases = 2;
  g.area = 50.0;
  ProfileSampler s(g);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> expected_count(4, 0.0);
  const int nsnap = 6;
  for (int sn = 0; sn < nsnap; ++sn) {
    GrainList gl;
    for (int k = 0; k < 4; ++k) {
      const int n = (k + sn) % 3;
      expected_count[static_cast<std::size_t>(k)] += n;
      for (int i = 0; i < n; ++i)
        gl.push_back(grain(g.z_min + g.bin_height * (k + 0.25 + 0.1 * i), 1.0 + i, -i, 0.5 * k));
    }
    // Exactly on slab edges: z_min is in slab 0, an interior edge belongs to the upper slab.
    gl.push_back(grain(2.0, 0.1, 0.2, 0.3));
    gl.push_back(grain(3.5, 0.1, 0.2, 0.3));
    expected_count[0] += 1;
    expected_count[1] += 1;
    // Outside or broken: below, the top edge itself, above, NaN position, infinite velocity.
    gl.push_back(grain(1.999, 5.0, 5.0, 5.0));
    gl.push_back(grain(8.0, 5.0, 5.0, 5.0));
    gl.push_back(grain(100.0, 5.0, 5.0, 5.0));
    gl.push_back(grain(nan, 5.0, 5.0, 5.0));
    gl.push_back(grain(3.0, inf, 0.0, 0.0));
    gl.push_back(grain(3.0, 0.0, 2.0 * ProfileSampler::kMaxSpeed, 0.0));
    s.add_snapshot(1, 0, gl);
  }
  EXPECT_EQ(s.skipped(), 3u * nsnap);
  const Profiles p = s.finish();
  const double unit = std::numbers::pi / 6.0 / (g.area * g.bin_height);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(p.nu[at(g, 1, k)], expected_count[static_cast<std::size_t>(k)] / nsnap * unit);
    EXPECT_TRUE(std::isnan(p.nu[at(g, 0, k)])) << "phase 0 was never sampled";
    // One block only: no error bar.
    EXPECT_TRUE(std::isnan(p.nu_err[at(g, 1, k)]));
    EXPECT_TRUE(std::isnan(p.Tx_err[at(g, 1, k)]));
    EXPECT_DOUBLE_EQ(p.z[static_cast<std::size_t>(k)], 2.0 + 1.5 * (k + 0.5));
  }
  ASSERT_EQ(p.c_edges.size(), static_cast<std::size_t>(g.nc + 1));
  EXPECT_DOUBLE_EQ(p.c_edges.front(), -g.c_max);
  EXPECT_NEAR(p.c_edges.back(), g.c_max, 1e-14);
  EXPECT_EQ(p.vdf_counts.size(), static_cast<std::size_t>(2 * 4 * g.nc));
}

TEST(ProfileSampler, RejectsBadArguments) {
  ProfileGrid g;
  g.nz = 3;
  g.nphases = 2;
  ProfileSampler s(g);
  EXPECT_THROW(s.add_snapshot(2, 0, {}), std::out_of_range);
  EXPECT_THROW(s.add_snapshot(-1, 0, {}), std::out_of_range);
  EXPECT_THROW(s.add_snapshot(0, -1, {}), std::out_of_range);
  ProfileGrid bad = g;
  bad.bin_height = 0.0;
  EXPECT_THROW(ProfileSampler{bad}, std::invalid_argument);
  bad = g;
  bad.nc = 0;
  EXPECT_THROW(ProfileSampler{bad}, std::invalid_argument);
}

// --- Maxwellian: temperatures, shape, errors, empty fields -----------------------------------

TEST(ProfileSampler, RecoversMaxwellianTemperaturesAndShape) {
  ProfileGrid g;
  g.nz = 3;
  g.nphases = 2;
  g.area = 100.0;
  ProfileSampler s(g);
  auto rng = make_rng(12345);
  const double Tx = 2.0, Tz = 5.0;
  const Vec3 u(0.7, -1.3, 3.0);
  const int nblocks = 20, nsnap = 10, ngr = 500;
  for (int b = 0; b < nblocks; ++b) {
    for (int sn = 0; sn < nsnap; ++sn) {
      GrainList gl;
      for (int i = 0; i < ngr; ++i) gl.push_back(maxwellian(rng.get(), 1.0, 1.0, Tx, Tz, u));
      for (int i = 0; i < 50; ++i)  // a colder, still gas in slab 0 that must not leak into slab 1
        gl.push_back(maxwellian(rng.get(), 0.0, 1.0, 0.1, 0.1, Vec3::Zero()));
      s.add_snapshot(1, b, gl);
    }
  }
  const Profiles p = s.finish();
  const double n = double(nblocks) * nsnap * ngr;  // grains in slab 1 at phase 1
  const std::size_t i = at(g, 1, 1);
  EXPECT_DOUBLE_EQ(p.nu[i], ngr * std::numbers::pi / 6.0 / (g.area * g.bin_height));
  EXPECT_NEAR(p.nu_err[i], 0.0, 1e-12 * p.nu[i]) << "constant count per snapshot";
  // Analytic standard errors of the Gaussian estimators (N = 2n pooled x, y samples):
  // SE(Tx) = Tx/sqrt(n), SE(Tz) = Tz sqrt(2/n), SE(T) = sqrt(4 Tx^2 + 2 Tz^2)/(3 sqrt(n)),
  // SE(gamma3) = sqrt(6/N), SE(gamma4) = sqrt(24/N). Tolerance: 5 standard errors.
  const double se_Tx = Tx / std::sqrt(n), se_Tz = Tz * std::sqrt(2.0 / n);
  const double se_T = std::sqrt(4.0 * Tx * Tx + 2.0 * Tz * Tz) / (3.0 * std::sqrt(n));
  const double se_g3 = std::sqrt(6.0 / (2.0 * n)), se_g4 = std::sqrt(24.0 / (2.0 * n));
  EXPECT_NEAR(p.Tx[i], Tx, 5.0 * se_Tx);
  EXPECT_NEAR(p.Tz[i], Tz, 5.0 * se_Tz);
  EXPECT_NEAR(p.T[i], (2.0 * Tx + Tz) / 3.0, 5.0 * se_T);
  EXPECT_NEAR(p.gamma3[i], 0.0, 5.0 * se_g3);
  EXPECT_NEAR(p.gamma4[i], 0.0, 5.0 * se_g4);
  // The block error bars estimate those standard errors. With 20 blocks an error bar has a
  // relative scatter of 1/sqrt(2*19) = 16%: accept [0.5, 1.7] (3 or more of those).
  const std::vector<std::pair<double, double>> errs = {
      {p.Tx_err[i], se_Tx}, {p.Tz_err[i], se_Tz}, {p.T_err[i], se_T},
      {p.gamma3_err[i], se_g3}, {p.gamma4_err[i], se_g4}};
  for (const auto& [err, se] : errs) {
    EXPECT_GT(err / se, 0.5);
    EXPECT_LT(err / se, 1.7);
  }
  // Slab 0 is the cold gas, unaffected by slab 1's flow.
  EXPECT_NEAR(p.Tx[at(g, 1, 0)], 0.1, 5.0 * 0.1 / std::sqrt(nblocks * nsnap * 50.0));
  // Slab 2 is empty: nu = 0, everything else NaN; phase 0 has no snapshots at all.
  EXPECT_EQ(p.nu[at(g, 1, 2)], 0.0);
  EXPECT_EQ(p.nu_err[at(g, 1, 2)], 0.0);
  for (const auto* f : {&p.T, &p.Tx, &p.Tz, &p.gamma3, &p.gamma4, &p.T_err, &p.gamma4_err}) {
    EXPECT_TRUE(std::isnan((*f)[at(g, 1, 2)]));
    EXPECT_TRUE(std::isnan((*f)[at(g, 0, 1)]));
  }
  EXPECT_TRUE(std::isnan(p.nu[at(g, 0, 1)]));
  for (int m = 0; m < g.nc; ++m) EXPECT_EQ(p.vdf_counts[at(g, 1, 2) * g.nc + m], 0u);
}

TEST(ProfileSampler, RecoversLaplaceKurtosis) {
  // Laplace (density exp(-|v|/a)/(2a)): gamma3 = 0, gamma4 = 3, Tx = 2a^2. Asymptotic variances
  // of the sample estimators from the standardised moments beta_k = mu_k/mu_2^(k/2), which for a
  // Laplace law are beta_4 = 6, beta_6 = 90, beta_8 = 2520:
  //   Var(gamma4) = (beta8 - beta4^2 - 4 beta4 beta6 + 4 beta4^3)/N = 1188/N,
  //   Var(gamma3) = (beta6 - 6 beta4 + 9)/N = 63/N,  Var(Tx) = (mu4 - mu2^2)/N = 20 a^4/N.
  ProfileGrid g;
  g.nz = 2;
  g.nphases = 1;
  ProfileSampler s(g);
  auto rng = make_rng(777);
  const double a = 1.5;
  const int nblocks = 10, nsnap = 10, ngr = 10000;
  for (int b = 0; b < nblocks; ++b) {
    for (int sn = 0; sn < nsnap; ++sn) {
      GrainList gl;
      for (int i = 0; i < ngr; ++i) {
        gl.push_back(grain(0.5, 0.4 + gsl_ran_laplace(rng.get(), a),
                           -0.2 + gsl_ran_laplace(rng.get(), a), gsl_ran_gaussian(rng.get(), 1.0)));
      }
      s.add_snapshot(0, b, gl);
    }
  }
  const Profiles p = s.finish();
  const double N = 2.0 * nblocks * nsnap * ngr;
  EXPECT_NEAR(p.gamma4[0], 3.0, 5.0 * std::sqrt(1188.0 / N));
  EXPECT_NEAR(p.gamma3[0], 0.0, 5.0 * std::sqrt(63.0 / N));
  EXPECT_NEAR(p.Tx[0], 2.0 * a * a, 5.0 * a * a * std::sqrt(20.0 / N));
  // 10 blocks: the error bar's relative scatter is >= 1/sqrt(18) = 24% (more for the heavy-tailed
  // kurtosis estimator); accept [0.4, 2].
  EXPECT_GT(p.gamma4_err[0] / std::sqrt(1188.0 / N), 0.4);
  EXPECT_LT(p.gamma4_err[0] / std::sqrt(1188.0 / N), 2.0);
}

// --- VDF histogram ---------------------------------------------------------------------------

struct VdfCase {
  std::vector<double> vx, vy;
  Profiles p;
  ProfileGrid g;
  std::vector<double> resolution;
};

VdfCase run_vdf_case(int fine_bins, unsigned long seed) {
  VdfCase c;
  c.g.nz = 1;
  c.g.nphases = 1;
  c.g.vdf_fine_bins = fine_bins;
  ProfileSampler s(c.g);
  auto rng = make_rng(seed);
  const double Tx = 3.0;
  const Vec3 u(1.1, -0.6, 0.0);
  for (int b = 0; b < 4; ++b) {
    for (int sn = 0; sn < 5; ++sn) {
      GrainList gl;
      for (int i = 0; i < 5000; ++i) {
        gl.push_back(maxwellian(rng.get(), 0.0, 1.0, Tx, 1.0, u));
        c.vx.push_back(gl.back().v.x());
        c.vy.push_back(gl.back().v.y());
      }
      s.add_snapshot(0, b, gl);
    }
  }
  c.p = s.finish();
  c.resolution = s.vdf_resolution();
  return c;
}

double mean_of(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  return m / static_cast<double>(v.size());
}

TEST(ProfileSampler, VdfIntegratesToSampleCountAndMatchesGaussian) {
  const VdfCase c = run_vdf_case(1024, 4242);
  const auto nc = static_cast<std::size_t>(c.g.nc);
  std::uint64_t total = 0;
  for (std::size_t m = 0; m < nc; ++m) total += c.p.vdf_counts[m];
  // No sample lies beyond |c| = 5 (7 standard deviations of c): the sum is exactly 2n.
  EXPECT_EQ(total, c.vx.size() + c.vy.size());
  // Shape: chi-square against f_MB(c) = exp(-c^2)/sqrt(pi), bins with >= 5 expected counts;
  // two parameters (mean, Tx) were estimated. Accept chi2 < dof + 5 sqrt(2 dof).
  double chi2 = 0.0;
  int dof = -3;
  for (std::size_t m = 0; m < nc; ++m) {
    const double e = 0.5 * static_cast<double>(total) *
                     (std::erf(c.p.c_edges[m + 1]) - std::erf(c.p.c_edges[m]));
    if (e < 5.0) continue;
    const double d = static_cast<double>(c.p.vdf_counts[m]) - e;
    chi2 += d * d / e;
    ++dof;
  }
  EXPECT_GT(dof, 20);
  EXPECT_LT(chi2, dof + 5.0 * std::sqrt(2.0 * dof)) << "dof " << dof;
  // Stated resolution: fine width 2^k < 2 (v_max - v_min)/(fine_bins - 1), so at least
  // dc sqrt(2 Tx) (fine_bins - 1)/(2 range) fine bins per c bin (about 9.5 here).
  double range = 0.0;
  for (const auto* comp : {&c.vx, &c.vy}) {
    const auto [lo, hi] = std::minmax_element(comp->begin(), comp->end());
    range = std::max(range, *hi - *lo);
  }
  const double dc = 2.0 * c.g.c_max / c.g.nc;
  EXPECT_GT(c.resolution[0], dc * std::sqrt(2.0 * c.p.Tx[0]) * (c.g.vdf_fine_bins - 1) / (2.0 * range));
  EXPECT_GT(c.resolution[0], 8.0);
}

// The re-binned counts against a brute-force histogram of c from the stored samples, with the
// sampler's own pooled mean and Tx: each c bin is within the stated bound (the fine-bin counts at
// its two edges, for x and y). The test bounds a fine bin's count by the samples within one fine
// width delta < 2 (v_max - v_min)/(fine_bins - 1) of the edge.
void check_rebinning_bound(int fine_bins, double max_l1_fraction) {
  const VdfCase c = run_vdf_case(fine_bins, 99);
  const double Tx = c.p.Tx[0];
  const double s = std::sqrt(2.0 * Tx);
  const auto nc = static_cast<std::size_t>(c.g.nc);
  std::vector<double> exact(nc, 0.0), bound(nc, 1.0);  // +1 for the rounding of F
  for (const auto* comp : {&c.vx, &c.vy}) {
    const double m = mean_of(*comp);
    const auto [lo, hi] = std::minmax_element(comp->begin(), comp->end());
    const double delta = 2.0 * (*hi - *lo) / (fine_bins - 1);
    for (double v : *comp) {
      const double cc = (v - m) / s;
      const double pos = (cc + c.g.c_max) / (2.0 * c.g.c_max) * static_cast<double>(nc);
      if (pos >= 0.0 && pos < static_cast<double>(nc)) exact[static_cast<std::size_t>(pos)] += 1.0;
      for (std::size_t e = 0; e <= nc; ++e) {  // samples within delta of edge e
        if (std::abs(v - (m + s * c.p.c_edges[e])) <= delta) {
          if (e < nc) bound[e] += 1.0;
          if (e > 0) bound[e - 1] += 1.0;
        }
      }
    }
  }
  double l1 = 0.0, n = 0.0;
  for (std::size_t m = 0; m < nc; ++m) {
    const double d = std::abs(static_cast<double>(c.p.vdf_counts[m]) - exact[m]);
    EXPECT_LE(d, bound[m]) << "c bin " << m;
    l1 += d;
    n += exact[m];
  }
  EXPECT_LT(l1 / n, max_l1_fraction) << "fine bins " << fine_bins;
}

TEST(ProfileSampler, VdfRebinningErrorWithinStatedBound) {
  // With 1024 fine bins the summed |error| is about 0.15% of the samples (seeds 0..7: 0.12% to
  // 0.17%), mostly the unknown position of the samples inside the fine bins straddling the c
  // edges; with 32 fine bins (under one per c bin) it is 1% to 5%, still inside the bound.
  check_rebinning_bound(1024, 4e-3);
  check_rebinning_bound(32, 0.2);
}

// --- error bars against the scatter of independent replicas ----------------------------------

TEST(ProfileSampler, ErrorBarsMatchScatterAcrossReplicas) {
  // 200 replicas of 20 blocks x 5 snapshots, Poisson(200) grains per snapshot. The empirical std
  // over 200 replicas has a relative standard error 1/sqrt(2*199) = 5%; the mean of 200 error
  // bars (each from 20 blocks, relative scatter 16%) is known to about 1.1%, with a bias from
  // E[s] < sigma of about 1.3%. The ratio is therefore within 1 +- 0.055 (one sigma): a 20%
  // tolerance is about 4 sigma.
  ProfileGrid g;
  g.nz = 1;
  g.nphases = 1;
  g.area = 30.0;
  const int nrep = 200, nblocks = 20, nsnap = 5;
  auto rng = make_rng(2024);
  const std::vector<const char*> names = {"nu", "T", "Tx", "Tz", "gamma3", "gamma4"};
  std::vector<std::vector<double>> value(names.size()), error(names.size());
  for (int rep = 0; rep < nrep; ++rep) {
    ProfileSampler s(g);
    for (int b = 0; b < nblocks; ++b) {
      for (int sn = 0; sn < nsnap; ++sn) {
        GrainList gl;
        const unsigned n = gsl_ran_poisson(rng.get(), 200.0);
        for (unsigned i = 0; i < n; ++i)
          gl.push_back(maxwellian(rng.get(), 0.0, 1.0, 1.0, 3.0, Vec3(0.0, 0.0, 0.5)));
        s.add_snapshot(0, b, gl);
      }
    }
    Profiles p = s.finish();
    const std::vector<double> v = {p.nu[0], p.T[0], p.Tx[0], p.Tz[0], p.gamma3[0], p.gamma4[0]};
    const std::vector<double> e = {p.nu_err[0], p.T_err[0],      p.Tx_err[0],
                                   p.Tz_err[0], p.gamma3_err[0], p.gamma4_err[0]};
    for (std::size_t f = 0; f < names.size(); ++f) {
      value[f].push_back(v[f]);
      error[f].push_back(e[f]);
    }
  }
  for (std::size_t f = 0; f < names.size(); ++f) {
    const double m = mean_of(value[f]);
    double var = 0.0;
    for (double x : value[f]) var += (x - m) * (x - m);
    const double sd = std::sqrt(var / (nrep - 1));
    const double ratio = mean_of(error[f]) / sd;
    EXPECT_NEAR(ratio, 1.0, 0.2) << names[f];
  }
}

// --- merge, restore ----------------------------------------------------------------------------

struct Snapshot {
  int phase, block;
  GrainList grains;
};

std::vector<Snapshot> mixed_snapshots(unsigned long seed) {
  // Three phases, five slabs with different temperatures and flows, some slabs sparse.
  auto rng = make_rng(seed);
  std::vector<Snapshot> out;
  for (int cyc = 0; cyc < 12; ++cyc) {
    for (int ph = 0; ph < 3; ++ph) {
      Snapshot sn{ph, cyc / 3, {}};
      for (int k = 0; k < 5; ++k) {
        const int n = k == 4 ? static_cast<int>(gsl_rng_uniform_int(rng.get(), 3)) : 80 + 20 * k;
        const double T = 0.5 + k + ph;
        for (int i = 0; i < n; ++i)
          sn.grains.push_back(maxwellian(rng.get(), 1.0 + 2.0 * k, 2.0, T, 2.0 * T,
                                         Vec3(0.3 * k, -0.1 * ph, 1.0 - k)));
      }
      out.push_back(std::move(sn));
    }
  }
  return out;
}

ProfileGrid mixed_grid() {
  ProfileGrid g;
  g.z_min = 1.0;
  g.bin_height = 2.0;
  g.nz = 5;
  g.nphases = 3;
  g.nc = 40;
  g.c_max = 4.0;
  g.vdf_fine_bins = 64;  // small, so the histograms coarsen often
  return g;
}

TEST(ProfileSampler, MergeEqualsSingleSamplerFedEverything) {
  const auto snaps = mixed_snapshots(5);
  const ProfileGrid g = mixed_grid();
  ProfileSampler a(g), b(g), all(g), reversed(g), empty(g);
  for (std::size_t i = 0; i < snaps.size(); ++i) {
    // Replica a gets the even snapshots, b the odd ones: the same block labels in both.
    (i % 2 == 0 ? a : b).add_snapshot(snaps[i].phase, snaps[i].block, snaps[i].grains);
    all.add_snapshot(snaps[i].phase, snaps[i].block, snaps[i].grains);
    const Snapshot& r = snaps[snaps.size() - 1 - i];
    reversed.add_snapshot(r.phase, r.block, r.grains);
  }
  a.merge(b);
  a.merge(empty);
  Profiles pm = a.finish(), ps = all.finish(), pr = reversed.finish();
  const auto fm = all_fields(pm), fs = all_fields(ps), fr = all_fields(pr);
  for (std::size_t f = 0; f < fm.size(); ++f) {
    expect_close_or_both_nan(*fm[f], *fs[f], 1e-10, "merged");
    expect_close_or_both_nan(*fr[f], *fs[f], 1e-10, "reversed");
  }
  // The histograms are a function of the set of samples: exactly equal.
  EXPECT_EQ(pm.vdf_counts, ps.vdf_counts);
  EXPECT_EQ(pr.vdf_counts, ps.vdf_counts);
  std::uint64_t total = 0;
  for (auto n : ps.vdf_counts) total += n;
  EXPECT_GT(total, 10000u);
  // Same raw layout, same numbers up to round-off.
  const auto rm = a.raw(), rs = all.raw();
  ASSERT_EQ(rm.size(), rs.size());
  for (std::size_t i = 0; i < rm.size(); ++i)
    EXPECT_NEAR(rm[i], rs[i], 1e-9 * std::max(1.0, std::abs(rs[i]))) << i;
  // Merging with itself equals a sampler fed every snapshot twice.
  ProfileSampler twice = all, doubled(g);
  twice.merge(twice);
  for (const Snapshot& sn : snaps)
    for (int rep = 0; rep < 2; ++rep) doubled.add_snapshot(sn.phase, sn.block, sn.grains);
  Profiles pt = twice.finish(), pd = doubled.finish();
  EXPECT_EQ(pt.vdf_counts, pd.vdf_counts);
  const auto ft = all_fields(pt), fd = all_fields(pd);
  for (std::size_t f = 0; f < ft.size(); ++f) expect_close_or_both_nan(*ft[f], *fd[f], 1e-10, "self");
  ProfileGrid other = g;
  other.nz = 6;
  EXPECT_THROW(a.merge(ProfileSampler(other)), std::invalid_argument);
}

bool bit_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// A moments-only sampler (vdf = false, the hybrid's per-solver samplers) gives every field and
// error bit for bit as the full one, and no VDF counts.
TEST(ProfileSampler, MomentsOnlyEqualsFullButTheVdf) {
  const auto snaps = mixed_snapshots(7);
  ProfileGrid g = mixed_grid();
  ProfileSampler full(g);
  g.vdf = false;
  ProfileSampler moments(g);
  for (const Snapshot& sn : snaps) {
    full.add_snapshot(sn.phase, sn.block, sn.grains);
    moments.add_snapshot(sn.phase, sn.block, sn.grains);
  }
  Profiles pf = full.finish(), pm = moments.finish();
  const auto ff = all_fields(pf), fm = all_fields(pm);
  for (std::size_t f = 0; f < ff.size(); ++f) EXPECT_TRUE(bit_equal(*ff[f], *fm[f])) << f;
  std::uint64_t full_total = 0, moments_total = 0;
  for (auto n : pf.vdf_counts) full_total += n;
  for (auto n : pm.vdf_counts) moments_total += n;
  EXPECT_GT(full_total, 0u);
  EXPECT_EQ(moments_total, 0u);
  // Its raw state restores into a sampler of the same grid.
  ProfileSampler again(g);
  again.restore(moments.raw());
  EXPECT_TRUE(bit_equal(again.raw(), moments.raw()));
}

TEST(ProfileSampler, RawRestoreRoundTrip) {
  const auto snaps = mixed_snapshots(11);
  const ProfileGrid g = mixed_grid();
  ProfileSampler a(g);
  a.add_snapshot(0, 0, {grain(3.0, std::nan(""), 0.0, 0.0)});  // one skipped grain
  for (std::size_t i = 0; i < snaps.size() / 2; ++i)
    a.add_snapshot(snaps[i].phase, snaps[i].block, snaps[i].grains);
  ProfileSampler b(g);
  b.restore(a.raw());
  EXPECT_TRUE(bit_equal(b.raw(), a.raw()));
  EXPECT_EQ(b.skipped(), 1u);
  // Both continue identically, bit for bit.
  for (std::size_t i = snaps.size() / 2; i < snaps.size(); ++i) {
    a.add_snapshot(snaps[i].phase, snaps[i].block, snaps[i].grains);
    b.add_snapshot(snaps[i].phase, snaps[i].block, snaps[i].grains);
  }
  EXPECT_TRUE(bit_equal(b.raw(), a.raw()));
  Profiles pa = a.finish(), pb = b.finish();
  const auto fa = all_fields(pa), fb = all_fields(pb);
  for (std::size_t f = 0; f < fa.size(); ++f) EXPECT_TRUE(bit_equal(*fa[f], *fb[f]));
  EXPECT_EQ(pa.vdf_counts, pb.vdf_counts);
  // Malformed or foreign states are refused and leave the sampler untouched.
  const auto good = a.raw();
  ProfileSampler c(g);
  auto truncated = good;
  truncated.pop_back();
  EXPECT_THROW(c.restore(truncated), std::invalid_argument);
  auto longer = good;
  longer.push_back(0.0);
  EXPECT_THROW(c.restore(longer), std::invalid_argument);
  EXPECT_THROW(c.restore({1.0, 2.0, 3.0}), std::invalid_argument);
  ProfileGrid other = g;
  other.bin_height = 1.0;
  ProfileSampler d(other);
  EXPECT_THROW(d.restore(good), std::invalid_argument);
  EXPECT_TRUE(bit_equal(c.raw(), ProfileSampler(g).raw()));
}

// --- periodic cube -------------------------------------------------------------------------------

// Error bars of a correlated series. Each cycle (one block) puts n_t = 100 + round(10 x_t) grains
// in each of 5 slabs at each of 5 phases, every (phase, slab) with its own AR(1) process x_t
// (x_t = phi x_{t-1} + sqrt(1 - phi^2) e_t, unit variance, started stationary). The true
// variance of the C-cycle mean of n is
//   100 V_C,  V_C = [(1 + phi)/(1 - phi) - 2 phi (1 - phi^C) / (C (1 - phi)^2)] / C
// (plus 1/12 / C from the rounding, included). With C = 40 cycles the sampler makes 10 batches of
// 4 cycles; for phi = 0.7 their plain batch-means variance has the expectation
// (V_4 - V_40) / (9 V_40) = 0.46 of the truth (exact for this process). The batches' lag-1
// autocorrelation is 0.414; pooled over the 25 series and freed of its (1 + 3 rho)/n bias it
// gives the AR(1) factor (1 + rho)/(1 - rho) = 2.41, so the first-order expectation is
// 0.46 x 2.41 = 1.11, raised about 4% by the factor's convexity over the pooled estimate's
// scatter (0.095): 1.15. (It exceeds 1 because block means of an AR(1) process are not AR(1):
// the exact factor at this batch length is 2.17.) Over R = 200 replicas the mean has a standard
// error of 0.063 (measured 1.21, with the replicas' own standard error); asserted within 4 of
// those of 1.15. The plain batch means fail
// it. Uncorrelated counts (phi = 0): each ratio scatters by sqrt(2 / 9), 0.033 for the mean, and
// the significance test keeps the factor at 1 almost always (measured 1.004 +- 0.036); asserted
// within 4 standard errors of 1.
TEST(ProfileSampler, CorrelatedBatchesWidenTheErrorBar) {
  const int C = 40, R = 200, nz = 5, np = 5;
  for (const double phi : {0.7, 0.0}) {
    auto rng = make_rng(phi > 0.0 ? 77 : 78);
    const double var_c = ((1.0 + phi) / (1.0 - phi) - 2.0 * phi * (1.0 - std::pow(phi, C)) / (C * (1.0 - phi) * (1.0 - phi))) / C;
    const double truth = 100.0 * var_c + 1.0 / 12.0 / C;  // variance of the mean count
    ReplicaMean ratio;
    for (int r = 0; r < R; ++r) {
      ProfileGrid g;
      g.nz = nz;
      g.nphases = np;
      g.area = std::numbers::pi / 6.0;  // nu = grains in a unit-height slab
      ProfileSampler s(g);
      std::vector<double> x(static_cast<std::size_t>(nz * np));  // one series per (phase, slab)
      for (double& xk : x) xk = gsl_ran_gaussian(rng.get(), 1.0);
      for (int t = 0; t < C; ++t) {
        for (int ph = 0; ph < np; ++ph) {
          GrainList gl;
          for (int k = 0; k < nz; ++k) {
            double& xk = x[static_cast<std::size_t>(ph * nz + k)];
            xk = phi * xk + std::sqrt(1.0 - phi * phi) * gsl_ran_gaussian(rng.get(), 1.0);
            const int n = 100 + static_cast<int>(std::lround(10.0 * xk));
            for (int i = 0; i < n; ++i) gl.push_back(grain(k + 0.5, 0.0, 0.0, 0.0));
          }
          s.add_snapshot(ph, t, gl);
        }
      }
      const Profiles p = s.finish();
      ASSERT_EQ(p.err_batches, 10);
      ASSERT_EQ(p.err_batch_blocks, 4);
      ratio.add(p.nu_err[2] * p.nu_err[2] / truth);
    }
    const double mean = ratio.mean(), se = ratio.se();
    std::printf("phi %.1f: mean err^2 / true variance %.3f +- %.3f\n", phi, mean, se);
    if (phi > 0.0) {
      EXPECT_NEAR(mean, 1.15, 4.0 * se) << "correlated: mean err^2 / true variance " << mean << " +- " << se;
    } else {
      EXPECT_NEAR(mean, 1.0, 4.0 * std::sqrt(2.0 / 9.0 / R)) << "uncorrelated: " << mean << " +- " << se;
    }
  }
}

// Phases that share a slow fluctuation: every phase's count is 100 + 10 x_t + 3 e_(ph,t), x an
// AR(1) series (phi = 0.7) common to all phases of a cycle, e independent unit Gaussians, rounded
// to whole grains (a uniform rounding error, variance 1/12, independent per phase). The shared x
// dominates each phase's own error, but cancels from a phase's deviation from the phase average,
// whose variance over C cycles is (9 + 1/12) / C * (1 - 1/np) exactly. The deviation's jackknife
// over 10 batches of white batch means is unbiased for it, with a relative scatter of sqrt(2/9)
// per run; over R = 200 replicas the mean of err^2 / variance has a standard error of 0.033.
// Asserted within 4 of them of 1, and the phase's own error at least 3 times larger (expected
// about 8: 100 var_c against 0.18, var_c as in the test above).
TEST(ProfileSampler, PhaseDeviationErrorsCancelTheSharedFluctuation) {
  const int C = 40, R = 200, np = 5;
  const double phi = 0.7;
  auto rng = make_rng(91);
  const double truth = (9.0 + 1.0 / 12.0) / C * (1.0 - 1.0 / np);
  ReplicaMean ratio;
  double own = 0.0;
  for (int r = 0; r < R; ++r) {
    ProfileGrid g;
    g.nz = 1;
    g.nphases = np;
    g.area = std::numbers::pi / 6.0;  // nu = grains in the unit-height slab
    ProfileSampler s(g);
    double x = gsl_ran_gaussian(rng.get(), 1.0);
    for (int t = 0; t < C; ++t) {
      x = phi * x + std::sqrt(1.0 - phi * phi) * gsl_ran_gaussian(rng.get(), 1.0);
      for (int ph = 0; ph < np; ++ph) {
        const int n = 100 + static_cast<int>(std::lround(10.0 * x + 3.0 * gsl_ran_gaussian(rng.get(), 1.0)));
        GrainList gl;
        for (int i = 0; i < n; ++i) gl.push_back(grain(0.5, 0.0, 0.0, 0.0));
        s.add_snapshot(ph, t, gl);
      }
    }
    const Profiles p = s.finish();
    ASSERT_EQ(p.err_batches, 10);
    ratio.add(p.nu_dev_err[2] * p.nu_dev_err[2] / truth);
    own += p.nu_err[2] / p.nu_dev_err[2] / R;
  }
  const double mean = ratio.mean(), se = ratio.se();
  std::printf("deviation err^2 / true variance %.3f +- %.3f; own error / deviation error %.1f\n", mean, se, own);
  EXPECT_NEAR(mean, 1.0, 4.0 * std::sqrt(2.0 / 9.0 / R)) << mean << " +- " << se;
  EXPECT_GT(own, 3.0);
}

// Two slabs sharing a fluctuation, as slabs crossed by the same grains do: slab k of cycle t holds
// 100 + 10 x_t + 3 e_(k,t) grains (x, e independent unit Gaussians, rounded to whole grains), one
// phase. Their mean has the variance (100 + 9/2 + 1/24) / C over C cycles; the errors of the two
// slabs, taken as independent ((e1^2 + e2^2) / 4), give about half of it. The jackknife of the
// mean over the slabs, taken batch by batch on the stored leave-one-out estimates, keeps the shared
// part: over R = 200 replicas, mean err^2 / variance within 4 standard errors (sqrt(2/9/R) from
// 10 batches) of 1, and the independent-slab value below 0.7 (expected 0.53). The stored values
// also reproduce each slab's own error exactly (x is white: no AR(1) factor applies).
TEST(ProfileSampler, StoredJackknifeValuesGiveErrorsOfSlabAverages) {
  const int C = 40, R = 200, nb = 10;
  auto rng = make_rng(2718);
  const double truth = (100.0 + 4.5 + 1.0 / 24.0) / C;
  ReplicaMean ratio;
  double indep = 0.0;
  for (int r = 0; r < R; ++r) {
    ProfileGrid g;
    g.nz = 2;
    g.nphases = 1;
    g.area = std::numbers::pi / 6.0;  // nu = grains in the unit-height slab
    ProfileSampler s(g);
    for (int t = 0; t < C; ++t) {
      const double x = gsl_ran_gaussian(rng.get(), 1.0);
      GrainList gl;
      for (int k = 0; k < 2; ++k) {
        const int n = 100 + static_cast<int>(std::lround(10.0 * x + 3.0 * gsl_ran_gaussian(rng.get(), 1.0)));
        for (int i = 0; i < n; ++i) gl.push_back(grain(k + 0.5, 0.0, 0.0, 0.0));
      }
      s.add_snapshot(0, t, gl);
    }
    const Profiles p = s.finish();
    ASSERT_EQ(p.err_batches, nb);
    ASSERT_EQ(p.jackknife.size(), static_cast<std::size_t>(6 * nb * 2));
    // field nu (the first), one phase: entry [b][k] at b * 2 + k
    std::vector<double> mean_b(nb), slab_b[2] = {std::vector<double>(nb), std::vector<double>(nb)};
    for (int b = 0; b < nb; ++b) {
      for (int k = 0; k < 2; ++k) slab_b[k][static_cast<std::size_t>(b)] = p.jackknife[static_cast<std::size_t>(b * 2 + k)];
      mean_b[static_cast<std::size_t>(b)] = 0.5 * (slab_b[0][static_cast<std::size_t>(b)] + slab_b[1][static_cast<std::size_t>(b)]);
    }
    for (int k = 0; k < 2; ++k) {
      const double own = p.nu_err[static_cast<std::size_t>(k)];
      if (!(p.err_rho[static_cast<std::size_t>(k)] > 3.0 / std::sqrt(2.0 * (nb - 1)))) {  // factor 1 here
        ASSERT_NEAR(jackknife_error(slab_b[k]), own, 1e-12 * own);
      }
    }
    ratio.add(std::pow(jackknife_error(mean_b), 2) / truth);
    indep += (p.nu_err[0] * p.nu_err[0] + p.nu_err[1] * p.nu_err[1]) / 4.0 / truth / R;
  }
  const double mean = ratio.mean(), se = ratio.se();
  std::printf("slab-average err^2 / true variance %.3f +- %.3f; independent slabs %.3f\n", mean, se, indep);
  EXPECT_NEAR(mean, 1.0, 4.0 * std::sqrt(2.0 / 9.0 / R)) << mean << " +- " << se;
  EXPECT_LT(indep, 0.7);
}

// A sparse slab: 4 Maxwellian grains per block, 20 blocks (80 grains, 160 pooled c_x samples).
// Each block alone holds too few grains for its own kurtosis (the sample kurtosis of 8 values is
// bounded and biased), so the error bars are the jackknife of the pooled estimates. Over R = 400
// replicas the reported errors' root mean square is compared with the replicas' own standard
// deviation of the pooled T_x, gamma3 and gamma4: the ratio of the two has a statistical error
// from the replicas' scatter and the errors' own (computed below from their fourth moments), and
// the jackknife variance leans high, by O(1/nblocks) (Efron & Stein 1981,
// doi:10.1214/aos/1176345462). Asserted within 4 standard errors of 1, plus 1/nblocks above.
TEST(ProfileSampler, JackknifeErrorsHoldInSparseSlabs) {
  const int R = 400, nblocks = 20, per_block = 4;
  auto rng = make_rng(4242);
  std::vector<double> tx, g3, g4, etx, eg3, eg4;
  for (int r = 0; r < R; ++r) {
    ProfileGrid g;
    g.nz = 1;
    g.nphases = 1;
    ProfileSampler s(g);
    for (int b = 0; b < nblocks; ++b) {
      GrainList gl;
      for (int i = 0; i < per_block; ++i) gl.push_back(maxwellian(rng.get(), 0.0, 1.0, 2.0, 2.0, Vec3::Zero()));
      s.add_snapshot(0, b, gl);
    }
    const Profiles p = s.finish();
    tx.push_back(p.Tx[0]);
    g3.push_back(p.gamma3[0]);
    g4.push_back(p.gamma4[0]);
    etx.push_back(p.Tx_err[0]);
    eg3.push_back(p.gamma3_err[0]);
    eg4.push_back(p.gamma4_err[0]);
  }
  auto sd = [](const std::vector<double>& v) {
    double m = 0.0, q = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) q += (x - m) * (x - m);
    return std::sqrt(q / static_cast<double>(v.size() - 1));
  };
  auto rms = [](const std::vector<double>& v) {
    double q = 0.0;
    for (double x : v) q += x * x;
    return std::sqrt(q / static_cast<double>(v.size()));
  };
  // Relative standard error of the ratio rms(err) / sd(value) over the R replicas: each of the
  // two is the square root of a mean of R squares, whose relative error is half that of the mean.
  auto rel_se_of_root_mean_square = [R](const std::vector<double>& v, bool centre) {
    double m = 0.0;
    if (centre) {
      for (double x : v) m += x;
      m /= R;
    }
    double s2 = 0.0, s4 = 0.0;
    for (double x : v) {
      s2 += (x - m) * (x - m);
      s4 += std::pow(x - m, 4);
    }
    s2 /= R;
    s4 /= R;
    return 0.5 * std::sqrt((s4 - s2 * s2) / R) / s2;
  };
  const std::vector<double>* vals[] = {&tx, &g3, &g4};
  const std::vector<double>* errs[] = {&etx, &eg3, &eg4};
  const char* names[] = {"Tx", "gamma3", "gamma4"};
  for (int k = 0; k < 3; ++k) {
    const double ratio = rms(*errs[k]) / sd(*vals[k]);
    const double se = ratio * std::hypot(rel_se_of_root_mean_square(*errs[k], false),
                                         rel_se_of_root_mean_square(*vals[k], true));
    std::printf("sparse slab: %s error / scatter %.3f +- %.3f\n", names[k], ratio, se);
    // 1 within 4 standard errors; above it also the jackknife's upward bias, of order 1/nblocks.
    EXPECT_GT(ratio, 1.0 - 4.0 * se) << names[k];
    EXPECT_LT(ratio, 1.0 + 4.0 * se + 1.0 / nblocks) << names[k];
  }
}

// A slab seen in fewer than kMinGrainBatches batches has no T or gamma error (with all its grains
// in one batch the jackknife's leave-one-out estimates would all agree and claim zero error);
// seen in that many, it has one.
TEST(ProfileSampler, SlabSeenInTooFewBatchesHasNoError) {
  auto rng = make_rng(99);
  for (const int seen : {1, ProfileSampler::kMinGrainBatches}) {
    ProfileGrid g;
    g.nz = 1;
    g.nphases = 1;
    ProfileSampler s(g);
    for (int b = 0; b < 10; ++b) {
      GrainList gl;
      if (b < seen)
        for (int i = 0; i < 20; ++i) gl.push_back(maxwellian(rng.get(), 0.0, 1.0, 1.0, 1.0, Vec3::Zero()));
      s.add_snapshot(0, b, gl);
    }
    const Profiles p = s.finish();
    EXPECT_TRUE(std::isfinite(p.Tx[0]));
    EXPECT_TRUE(std::isfinite(p.nu_err[0]) && p.nu_err[0] > 0.0);
    if (seen < ProfileSampler::kMinGrainBatches) {
      EXPECT_TRUE(std::isnan(p.Tx_err[0]));
      EXPECT_TRUE(std::isnan(p.gamma4_err[0]));
    } else {
      EXPECT_TRUE(std::isfinite(p.Tx_err[0]) && p.Tx_err[0] > 0.0);
      EXPECT_TRUE(std::isfinite(p.gamma4_err[0]) && p.gamma4_err[0] > 0.0);
    }
  }
}

TEST(CubeMoments, ExactSmallCase) {
  // Two grains with peculiar velocities +-(1, 0, 0) about a flow (5, 5, 5): C = 1, T = 1/3,
  // <C^4> = 1, a2 = 1/(15/9) - 1 = -0.4; |w|^2 = 9 and 0: T_rot = (0.4/4) (9/2)/3 = 0.15.
  GrainList gl(2);
  gl[0].v = Vec3(6.0, 5.0, 5.0);
  gl[1].v = Vec3(4.0, 5.0, 5.0);
  gl[0].w = Vec3(1.0, 2.0, 2.0);
  const CubeMoments m = cube_moments(gl, 0.4);
  EXPECT_NEAR(m.T_translational, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(m.T_rotational, 0.15, 1e-15);
  EXPECT_NEAR(m.a2, -0.4, 1e-14);
  const CubeMoments e = cube_moments({}, 0.4);
  EXPECT_TRUE(std::isnan(e.T_translational) && std::isnan(e.T_rotational) && std::isnan(e.a2));
}

TEST(CubeMoments, MaxwellianHasZeroA2) {
  // v ~ N(u, T), w ~ N(0, Tw) per component. SE(T_tr) = T sqrt(6/N)/3; SE(T_rot) = I Tw
  // sqrt(6/N)/3 (I = K/4); a2's asymptotic variance for a 3D Maxwellian (C^2/T ~ chi^2_3 with
  // moments 3, 15, 105, 945; delta method on (3/5) m4/m2^2) is 8/(15 N). Tolerance 5 SE.
  auto rng = make_rng(31);
  const double T = 3.0, Tw = 7.0, K = 0.4;
  const int N = 100000;
  GrainList gl(N);
  for (auto& gr : gl) {
    gr.v = Vec3(2.0 + gsl_ran_gaussian(rng.get(), std::sqrt(T)),
                -1.0 + gsl_ran_gaussian(rng.get(), std::sqrt(T)),
                gsl_ran_gaussian(rng.get(), std::sqrt(T)));
    gr.w = Vec3(gsl_ran_gaussian(rng.get(), std::sqrt(Tw)), gsl_ran_gaussian(rng.get(), std::sqrt(Tw)),
                gsl_ran_gaussian(rng.get(), std::sqrt(Tw)));
  }
  const CubeMoments m = cube_moments(gl, K);
  EXPECT_NEAR(m.T_translational, T, 5.0 * T * std::sqrt(6.0 / N) / 3.0);
  EXPECT_NEAR(m.T_rotational, K / 4.0 * Tw, 5.0 * K / 4.0 * Tw * std::sqrt(6.0 / N) / 3.0);
  EXPECT_NEAR(m.a2, 0.0, 5.0 * std::sqrt(8.0 / (15.0 * N)));
}

}  // namespace
}  // namespace shaker
