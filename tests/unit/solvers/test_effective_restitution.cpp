// Effective restitution of frictional grains: the closed form for constant beta, the smooth
// limit, a Monte Carlo check against the MD collision rule itself, and the Haff inversion.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/collision.hpp"
#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "solvers/effective_restitution.hpp"

using namespace shaker;
using namespace shaker::hydro;

// With beta = beta0 in every collision (mu huge) and constant e, the balance gives the
// Huthmann-Zippelius ratio R = B/C and 1 - e_eff^2 = 4 (A - B^2/C) (docs/physics.md §8).
TEST(EffectiveRestitution, ConstantBetaClosedForm) {
  for (double beta0 : {-0.5, 0.0, 0.35, 0.9}) {
    CollisionParams c;
    c.e0 = 0.9;
    c.law = RestitutionLaw::constant;
    c.mu = 1e12;
    c.beta0 = beta0;
    const double K = c.K, eta = K * (1 + beta0) / (2 * (1 + K));
    const double A = (1 - c.e0 * c.e0) / 4 + eta * (1 - eta), B = eta * eta / K, C = (eta / K) * (1 - eta / K);
    const WaltonAverage w = walton_effective_restitution(c, 10.0);
    EXPECT_NEAR(w.rotational_ratio, B / C, 1e-6) << beta0;
    EXPECT_NEAR(w.restitution, std::sqrt(1 - 4 * (A - B * B / C)), 1e-6) << beta0;
  }
}

TEST(EffectiveRestitution, SmoothGrains) {
  CollisionParams c;
  c.e0 = 0.8;
  c.law = RestitutionLaw::constant;
  c.mu = 0.0;
  const WaltonAverage w = walton_effective_restitution(c, 3.0);
  EXPECT_NEAR(w.restitution, 0.8, 1e-12);
  EXPECT_EQ(w.rotational_ratio, 0.0);
  // The velocity-dependent law is more elastic at low temperature, e0 at high.
  c.law = RestitutionLaw::walton;
  EXPECT_GT(walton_effective_restitution(c, 0.01).restitution, 0.9);
  EXPECT_NEAR(walton_effective_restitution(c, 1e4).restitution, 0.8, 1e-3);
}

// Monte Carlo with core's collide_grains (the rule MD uses): Maxwellian pairs at T and the
// balance T_rot, weighted by the approach speed. The mean rotational energy change must vanish
// and the translational loss must give e_eff, each within 4 standard errors of its ratio
// estimator (delta method over all samples, the non-approaching ones contributing zeros), plus
// the quadrature's accuracy (1e-6, as in ConstantBetaClosedForm).
TEST(EffectiveRestitution, AgreesWithTheMdCollisionRule) {
  CollisionParams c;  // the paper's reference grains: e0 = 0.9 (walton law), mu = 0.5, beta0 = 0.35
  const double T = 20.0;
  const WaltonAverage w = walton_effective_restitution(c, T);
  const double Tr = w.rotational_ratio * T, I = c.K / 4.0;
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> N(0.0, 1.0);
  const int samples = 1600000;
  // Per-sample sums of a = weight * drot, b = weight, p = weight * dtr, q = weight * vn^2 and
  // their squares and cross products, for the variances of the ratios a/b and p/q.
  double sb = 0, sa = 0, saa = 0, sab = 0, sbb = 0, sp = 0, sq = 0, spp = 0, spq = 0, sqq = 0;
  for (int k = 0; k < samples; ++k) {
    Vec3 v1(N(rng), N(rng), N(rng)), v2(N(rng), N(rng), N(rng));
    v1 *= std::sqrt(T);
    v2 *= std::sqrt(T);
    Vec3 w1(N(rng), N(rng), N(rng)), w2(N(rng), N(rng), N(rng));
    w1 *= std::sqrt(Tr / I);
    w2 *= std::sqrt(Tr / I);
    const Vec3 n(0.0, 0.0, 1.0);
    const double vn = (v1 - v2).dot(n);
    if (!(vn < 0.0)) continue;
    const double weight = -vn;  // collision rate ~ |v_n|
    const double etr = 0.5 * (v1.squaredNorm() + v2.squaredNorm()), erot = 0.5 * I * (w1.squaredNorm() + w2.squaredNorm());
    collide_grains(c, n, v1, v2, &w1, &w2);
    const double dtr = 0.5 * (v1.squaredNorm() + v2.squaredNorm()) - etr;
    const double drot = 0.5 * I * (w1.squaredNorm() + w2.squaredNorm()) - erot;
    const double a = weight * drot, b = weight, p = weight * dtr, q = weight * vn * vn;
    sa += a, sb += b, saa += a * a, sab += a * b, sbb += b * b;
    sp += p, sq += q, spp += p * p, spq += p * q, sqq += q * q;
  }
  // Standard error of the ratio r = sum x / sum y of n iid pairs: sd(x - r y) / (sqrt(n) mean y).
  const auto ratio_se = [n = double(samples)](double sx, double sy, double sxx, double sxy, double syy) {
    const double r = sx / sy;
    const double var = (sxx - 2 * r * sxy + r * r * syy) / n - std::pow((sx - r * sy) / n, 2);
    return std::sqrt(var / n) / (sy / n);
  };
  const double mean_rot = sa / sb;
  const double se_rot = ratio_se(sa, sb, saa, sab, sbb);
  EXPECT_LT(std::abs(mean_rot), 4.0 * se_rot) << "rotational energy is not in balance";
  const double ratio = sp / sq, se_ratio = ratio_se(sp, sq, spp, spq, sqq);
  const double e_mc = std::sqrt(1.0 + 4.0 * ratio);
  const double se_e = 2.0 * se_ratio / e_mc;  // d e / d ratio = 2 / e
  EXPECT_NEAR(e_mc, w.restitution, 4.0 * se_e + 1e-6)
      << "Monte Carlo " << e_mc << " +- " << se_e << ", quadrature " << w.restitution;
  std::printf("e_eff: Monte Carlo %.5f +- %.5f, quadrature %.5f; rotational balance %.2e +- %.2e\n",
              e_mc, se_e, w.restitution, mean_rot, se_rot);
  EXPECT_LT(w.restitution, 0.9);  // friction dissipates: e_eff below e0
  EXPECT_GT(w.restitution, 0.4);
}

TEST(EffectiveRestitution, HaffFactorInverse) {
  for (double e : {0.05, 0.3, 0.6, 0.9, 0.99}) EXPECT_NEAR(restitution_from_haff_factor(haff_factor(e)), e, 1e-12);
  EXPECT_THROW(restitution_from_haff_factor(2.0), std::invalid_argument);
}

TEST(EffectiveRestitution, CoolingRunCalibration) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("shaker_eff_e_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "cool.h5").string();
  // A synthetic Haff cooling curve for e = 0.75: T = 1/(1 + t/t0)^2.
  const double e = 0.75, t0 = 6.0 / haff_factor(e);
  std::vector<double> t, T;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(0.2 * k);
    T.push_back(1.0 / std::pow(1.0 + t.back() / t0, 2));
  }
  {
    H5Writer w(path, true);
    w.write("/timeseries/time", t);
    w.write("/timeseries/T_translational", T);
    w.commit();
  }
  const CoolingCalibration cal = restitution_from_cooling_run(path);
  EXPECT_NEAR(cal.restitution, e, 1e-9);
  EXPECT_NEAR(cal.t0, t0, 1e-9 * t0);
  // A file that is not a cooling run is named with the key.
  {
    H5Writer w(path, true);
    w.write("/profiles/z", std::vector<double>{1.0, 2.0});
    w.commit();
  }
  try {
    restitution_from_cooling_run(path);
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_EQ(err.diagnostics().at(0).key, "hydro.cooling_file");
  }
  fs::remove_all(dir);
}
