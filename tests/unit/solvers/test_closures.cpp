// Closures: limits that are known exactly (elastic Enskog, dilute elastic gas), Haff's cooling
// rate of docs/physics.md §8, the equation of state and its inverse, g0 and its slope.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solvers/closures.hpp"

using namespace shaker::hydro;

namespace {
constexpr double kPi = std::numbers::pi;

ClosureParams params(ClosureKind k, G0Kind g, double e, KineticTheory t = KineticTheory::enskog) {
  ClosureParams c;
  c.kind = k;
  c.g0 = g;
  c.restitution = e;
  c.theory = t;
  return c;
}
}  // namespace

// At e = 1 Garzo-Dufty is the elastic Enskog gas in the first Sonine approximation
// (Chapman & Cowling): kappa/kappa0 = (1 + (12/5) nu g0)^2 / g0 + (512/(25 pi)) nu^2 g0, no mu_D,
// no cooling; Lun et al. reduce to the same conductivity.
TEST(Closures, ElasticEnskogLimit) {
  for (G0Kind g : {G0Kind::carnahan_starling, G0Kind::diverging}) {
    for (double nu : {1e-4, 0.05, 0.2, 0.4, 0.55}) {
      const ClosureParams gd = params(ClosureKind::garzo_dufty, g, 1.0);
      const ClosureParams jr = params(ClosureKind::jenkins_richman, g, 1.0);
      const double chi = contact_value(gd, nu);
      const double expected = std::pow(1.0 + 2.4 * nu * chi, 2) / chi + 512.0 / (25.0 * kPi) * nu * nu * chi;
      const Transport a = transport(gd, nu, 3.0), b = transport(jr, nu, 3.0);
      EXPECT_NEAR(a.kappa_star / expected, 1.0, 1e-14) << nu;
      EXPECT_NEAR(b.kappa_star / expected, 1.0, 1e-14) << nu;
      EXPECT_EQ(a.mu_star, 0.0);
      EXPECT_EQ(a.cooling, 0.0);
      EXPECT_EQ(b.cooling, 0.0);
      EXPECT_NEAR(a.pressure, b.pressure, 1e-14 * a.pressure);
    }
  }
}

TEST(Closures, DiluteElasticGasHasTheChapmanEnskogConductivity) {
  for (ClosureKind k : {ClosureKind::garzo_dufty, ClosureKind::jenkins_richman}) {
    const ClosureParams c = params(k, G0Kind::carnahan_starling, 1.0, KineticTheory::boltzmann);
    const Transport t = transport(c, 1e-3, 4.0);
    EXPECT_NEAR(t.kappa, 75.0 / 64.0 * std::sqrt(4.0 / kPi), 1e-15);
    EXPECT_EQ(t.Z, 1.0);
    EXPECT_EQ(t.g0, 1.0);
  }
}

// The dilute Garzo-Dufty coefficients (Brey, Dufty, Kim & Santos 1998): mu* > 0 for e < 1 and
// small (linear in 1 - e), kappa* > mu*, so that the top of an open column has the positive
// slope mu*/(kappa* - mu*).
TEST(Closures, DiluteDensityGradientCoefficient) {
  double previous = 0.0;
  for (double e : {0.99, 0.95, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3}) {
    const ReducedCoefficients r = dilute_coefficients(params(ClosureKind::garzo_dufty, G0Kind::carnahan_starling, e));
    EXPECT_GT(r.mu_star, previous) << e;
    EXPECT_GT(r.kappa_star - r.mu_star, 0.0) << e;
    EXPECT_NEAR(r.zeta_star, 5.0 / 12.0 * (1 - e * e) * (1 + 3 * sonine_c(e) / 32), 1e-15);
    previous = r.mu_star;
  }
  const ReducedCoefficients near = dilute_coefficients(params(ClosureKind::garzo_dufty, G0Kind::carnahan_starling, 0.999));
  EXPECT_LT(near.mu_star, 0.002);
  const ReducedCoefficients jr = dilute_coefficients(params(ClosureKind::jenkins_richman, G0Kind::carnahan_starling, 0.8));
  EXPECT_EQ(jr.mu_star, 0.0);
  EXPECT_NEAR(jr.kappa_star, 8.0 / (0.9 * (41.0 - 33.0 * 0.9)), 1e-14);
}

// Gamma = (3/2) n T zeta with Haff's zeta = (4/3) sqrt(pi) (1 - e^2) g0 n sqrt(T) (1 + 3 a2/16),
// a2 from van Noije & Ernst (docs/physics.md §8); Lun et al. drop the a2 factor.
TEST(Closures, CoolingRateIsHaffs) {
  for (double nu : {1e-3, 0.1, 0.3}) {
    const double e = 0.8, T = 7.0, n = 6 * nu / kPi;
    const ClosureParams c = params(ClosureKind::garzo_dufty, G0Kind::carnahan_starling, e);
    const double a2 = 16 * (1 - e) * (1 - 2 * e * e) / (81 - 17 * e + 30 * e * e * (1 - e));
    const double g0 = (1 - nu / 2) / std::pow(1 - nu, 3);
    const double zeta = 4.0 / 3.0 * std::sqrt(kPi) * (1 - e * e) * g0 * n * std::sqrt(T) * (1 + 3 * a2 / 16);
    EXPECT_NEAR(transport(c, nu, T).cooling / (1.5 * n * T * zeta), 1.0, 1e-13);
    const ClosureParams l = params(ClosureKind::jenkins_richman, G0Kind::carnahan_starling, e);
    EXPECT_NEAR(transport(l, nu, T).cooling / (1.5 * n * T * zeta / (1 + 3 * a2 / 16)), 1.0, 1e-13);
  }
}

TEST(Closures, ContactValues) {
  const ClosureParams cs = params(ClosureKind::garzo_dufty, G0Kind::carnahan_starling, 0.9);
  ClosureParams dv = params(ClosureKind::garzo_dufty, G0Kind::diverging, 0.9);
  EXPECT_NEAR(contact_value(cs, 0.3), (1 - 0.15) / std::pow(0.7, 3), 1e-15);
  // Same first virial coefficient 5/2 (a forward difference at 1e-6: truncation of order 1e-6
  // times half the second derivative of g0, round-off 1e-16 / 1e-6; 1e-5 covers both).
  EXPECT_NEAR((contact_value(dv, 1e-6) - 1.0) / 1e-6, 2.5, 1e-5);
  EXPECT_NEAR((contact_value(cs, 1e-6) - 1.0) / 1e-6, 2.5, 1e-5);
  EXPECT_GT(contact_value(dv, 0.6399), 1e4);
  EXPECT_TRUE(std::isinf(eos_limit(params(ClosureKind::garzo_dufty, G0Kind::carnahan_starling, 0.9, KineticTheory::boltzmann))));
  EXPECT_EQ(eos_limit(dv), 0.64);
  for (const ClosureParams& c : {cs, dv}) {
    for (double nu : {0.01, 0.2, 0.5, 0.6}) {
      const double h = 1e-6;
      const double num = nu * (std::log(contact_value(c, nu + h)) - std::log(contact_value(c, nu - h))) / (2 * h);
      EXPECT_NEAR(contact_value_log_slope(c, nu), num, 1e-7 * (1 + num)) << nu;
    }
  }
}

TEST(Closures, EquationOfStateInverse) {
  for (G0Kind g : {G0Kind::carnahan_starling, G0Kind::diverging}) {
    for (KineticTheory t : {KineticTheory::enskog, KineticTheory::boltzmann}) {
      const ClosureParams c = params(ClosureKind::garzo_dufty, g, 0.85, t);
      for (double nu : {1e-9, 1e-5, 1e-2, 0.1, 0.3, 0.5, 0.6, 0.635, 0.6399}) {
        const double T = 2.5, p = pressure(c, nu, T);
        EXPECT_NEAR(volume_fraction(c, p, T) / nu, 1.0, 1e-13) << nu;
      }
    }
  }
  const ClosureParams c = params(ClosureKind::garzo_dufty, G0Kind::diverging, 0.85);
  EXPECT_LT(volume_fraction(c, 1e12, 1e-3), 0.64);  // any pressure: below close packing
  EXPECT_TRUE(std::isnan(volume_fraction(c, -1.0, 1.0)));
  EXPECT_TRUE(std::isnan(volume_fraction(c, 1.0, 0.0)));
}

TEST(Closures, MeanFreePathIsThePapers) {
  // lambda = (2 sqrt(2 pi) n)^-1 with n = 6 nu / pi.
  const double nu = 0.01;
  EXPECT_NEAR(mean_free_path(nu), 1.0 / (2.0 * std::sqrt(2.0 * kPi) * 6.0 * nu / kPi), 1e-12);
}
