// The steady model against exact solutions, with the observed order of convergence.

// Three problems whose exact solutions are known in closed form (docs/hydro.md §5 derives them):
//  1. conduction only: Boltzmann limit, e = 1 (kappa* = 1, mu_D = 0, Gamma = 0), a heat flux Q
//     through the top: q = Q everywhere and sqrt(T) = sqrt(T0) + Q/(2 c0) ln(xi/xi_b), c0 = 75/(64 sqrt(pi));
//  2. the linear rise: Boltzmann limit, e = 0.8 (GD's kappa*, mu* of e), cooling switched off,
//     q = 0 at the top: q = 0 everywhere, so T = T0 (xi_b/xi)^s and z - z0 = (T - T0)/s with
//     s = mu*/(kappa* - mu*) (Brey, Ruiz-Montero & Moreno, PRE 63, 061305 (2001), in the limit
//     where the cooling has died out);
//  3. the elastic isothermal barometric column with the Carnahan-Starling equation of state:
//     T = T0 and ln nu + mu_ex(nu) = ln nu0 + mu_ex(nu0) - (z - z0)/T0, with the CS excess chemical
//     potential mu_ex = (8 nu - 9 nu^2 + 3 nu^3)/(1 - nu)^3.
// The scheme is second order, so on each refinement by 2 the error falls by 4. The observed order
// p = log2(e_N / e_2N) is asserted in [1.8, 2.2]: on these smooth solutions the asymptotic range is
// reached by N = 40 (docs/hydro_results.md §1), so a wider window would hide a real loss
// of order (1.5 would mean an O(h) error somewhere) and a narrower one would test round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "column_case.hpp"
#include "solvers/closures.hpp"
#include "require_backend.hpp"
#include "solvers/steady_model.hpp"
#include "solvers/steady_solve.hpp"

using namespace shaker::hydro;

namespace {

const double kC0 = 75.0 / (64.0 * std::sqrt(std::numbers::pi));

std::vector<double> solve(const ModelParams& p) {
  StrategySettings s;
  s.backend = BackendKind::kinsol;
  s.newton.tolerance = 1e-13;  // iteration error < 0.2 N^2 tol = 2e-8, far below the discretisation error
  std::vector<double> u;
  solve_column(p, s, u);
  return u;
}

struct Errors {
  double T = 0, z = 0;
};

template <class ExactT, class ExactZ>
Errors errors(const ModelParams& p, ExactT exact_T, ExactZ exact_z) {
  const SteadyModel m(p);
  const Profile pr = m.profile(solve(p));
  Errors e;
  for (std::size_t i = 0; i < pr.z.size(); ++i) {
    e.T = std::max(e.T, std::abs(pr.T[i] / exact_T(pr.xi[i]) - 1.0));
    e.z = std::max(e.z, std::abs(pr.z[i] - exact_z(pr.xi[i], pr.nu[i])));
  }
  return e;
}

// Errors at N = 40, 80, 160, 320 nodes; the observed order of each refinement must be 2.
template <class ExactT, class ExactZ>
void expect_second_order(ModelParams p, ExactT exact_T, ExactZ exact_z, bool check_T, const char* what) {
  std::vector<Errors> e;
  for (int n : {40, 80, 160, 320}) {
    p.points = n;
    e.push_back(errors(p, exact_T, exact_z));
  }
  std::printf("[ order ] %s N=40: |dT/T| = %.3e, |dz| = %.3e\n", what, e[0].T, e[0].z);
  for (std::size_t k = 1; k < e.size(); ++k) {
    const double pT = std::log2(e[k - 1].T / e[k].T), pz = std::log2(e[k - 1].z / e[k].z);
    if (check_T) {
      EXPECT_GE(pT, 1.8) << what << ": T order at N = " << (40 << k) << " (errors " << e[k - 1].T << ", " << e[k].T << ")";
      EXPECT_LE(pT, 2.2) << what << ": T order at N = " << (40 << k);
    }
    EXPECT_GE(pz, 1.8) << what << ": z order at N = " << (40 << k) << " (errors " << e[k - 1].z << ", " << e[k].z << ")";
    EXPECT_LE(pz, 2.2) << what << ": z order at N = " << (40 << k);
    std::printf("[ order ] %s N=%d: |dT/T| = %.3e (p = %.3f), |dz| = %.3e (p = %.3f)\n", what, 40 << k, e[k].T, pT, e[k].z, pz);
  }
}

}  // namespace

TEST(SteadyModelExact, ConductionOnly) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol);
  ModelParams p;
  p.closure.kind = ClosureKind::garzo_dufty;
  p.closure.theory = KineticTheory::boltzmann;
  p.closure.restitution = 1.0;
  p.mass = 1.0;
  p.top_load = 1e-3;
  p.bottom_temperature = 100.0;
  p.z_bottom = 10.0;
  const double lb = std::log(p.mass + p.top_load), lt = std::log(p.top_load);
  // sqrt(T) halves from bottom to top.
  const double b = 0.5 * std::sqrt(p.bottom_temperature) / (lb - lt);
  p.top_heat_flux = 2.0 * kC0 * b;
  const double a = std::sqrt(p.bottom_temperature) - b * lb;
  auto T = [&](double xi) { return std::pow(a + b * std::log(xi), 2); };
  auto z = [&](double xi, double) { return p.z_bottom + (std::pow(a + b * lb, 3) - std::pow(a + b * std::log(xi), 3)) / (3.0 * b); };
  expect_second_order(p, T, z, true, "conduction");
}

TEST(SteadyModelExact, LinearRiseWithDensityGradientFlux) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol);
  ModelParams p;
  p.closure.kind = ClosureKind::garzo_dufty;
  p.closure.theory = KineticTheory::boltzmann;
  p.closure.restitution = 0.8;
  p.dissipation_scale = 0.0;
  p.mass = 0.5;
  p.top_load = 1e-4;
  p.bottom_temperature = 20.0;
  p.z_bottom = 35.0;
  const ReducedCoefficients r = dilute_coefficients(p.closure);
  const double s = r.mu_star / (r.kappa_star - r.mu_star);
  ASSERT_GT(s, 0.0);
  const double xb = p.mass + p.top_load;
  auto T = [&](double xi) { return p.bottom_temperature * std::pow(xb / xi, s); };
  auto z = [&](double xi, double) { return p.z_bottom + (T(xi) - p.bottom_temperature) / s; };
  expect_second_order(p, T, z, true, "linear rise");
  // The slope dT/dz of the discrete profile tends to s.
  p.points = 320;
  const Profile pr = SteadyModel(p).profile(solve(p));
  const std::size_t k = pr.z.size() - 1;
  const double slope = (pr.T[k] - pr.T[0]) / (pr.z[k] - pr.z[0]);
  // 1e-4: the scheme's second-order error at N = 320 (whose size the order test above prints),
  // with a margin; a first-order error would exceed it.
  EXPECT_NEAR(slope / s, 1.0, 1e-4) << "mean slope " << slope << " against mu*/(kappa*-mu*) = " << s;
}

TEST(SteadyModelExact, ElasticBarometricCarnahanStarling) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol);
  ModelParams p;
  p.closure.kind = ClosureKind::garzo_dufty;
  p.closure.theory = KineticTheory::enskog;
  p.closure.g0 = G0Kind::carnahan_starling;
  p.closure.restitution = 1.0;
  p.mass = 2.0;
  p.top_load = 1e-3;
  p.bottom_temperature = 1.0;
  p.z_bottom = 0.0;
  auto mu_ex = [](double nu) { return (8.0 * nu - 9.0 * nu * nu + 3.0 * nu * nu * nu) / std::pow(1.0 - nu, 3); };
  const double nu0 = volume_fraction(p.closure, p.mass + p.top_load, p.bottom_temperature);
  EXPECT_GT(nu0, 0.25);  // a dense bottom: the Enskog terms matter
  auto T = [&](double) { return p.bottom_temperature; };
  auto z = [&](double, double nu) {
    return p.z_bottom + p.bottom_temperature * (std::log(nu0) + mu_ex(nu0) - std::log(nu) - mu_ex(nu));
  };
  expect_second_order(p, T, z, false, "barometric");
  p.points = 100;
  const Profile pr = SteadyModel(p).profile(solve(p));
  for (std::size_t i = 0; i < pr.T.size(); ++i) EXPECT_NEAR(pr.T[i], 1.0, 1e-12) << "isothermal at node " << i;
  EXPECT_NEAR(pr.bottom_heat_flux, 0.0, 1e-10);
}

TEST(SteadyModel, ColouredJacobianMatchesColumnByColumnDifferences) {
  ModelParams p;
  p.closure.restitution = 0.85;
  p.mass = 0.8;
  p.top_load = 1e-3;
  p.bottom_temperature = 15.0;
  p.points = 17;
  const SteadyModel m(p);
  std::vector<double> u = m.initial_guess();
  for (std::size_t i = 0; i < u.size(); ++i) u[i] += 0.3 * std::sin(1.7 * static_cast<double>(i));
  BandMatrix J(m.size(), 1);
  ASSERT_TRUE(m.jacobian(u.data(), J));
  const int n = m.size();
  std::vector<double> rp(static_cast<std::size_t>(n)), rm(rp.size());
  for (int j = 0; j < n; ++j) {
    std::vector<double> x = u;
    const double h = 1e-6;
    x[static_cast<std::size_t>(j)] += h;
    ASSERT_TRUE(m.residual(x.data(), rp.data()));
    x[static_cast<std::size_t>(j)] -= 2 * h;
    ASSERT_TRUE(m.residual(x.data(), rm.data()));
    for (int i = 0; i < n; ++i) {
      const double d = (rp[static_cast<std::size_t>(i)] - rm[static_cast<std::size_t>(i)]) / (2 * h);
      if (std::abs(i - j) > 1) {
        EXPECT_EQ(d, 0.0) << "outside the band at (" << i << ", " << j << ")";
      } else {
        EXPECT_NEAR(J.at(i, j), d, 1e-6 * (1.0 + std::abs(d))) << "(" << i << ", " << j << ")";
      }
    }
  }
}

TEST(SteadyModel, EnergyBalanceHoldsExactly) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol);
  // The scheme is conservative: the flux entering at z0 equals the dissipation summed over the
  // cells' masses (the top flux is zero).
  ModelParams p;
  p.closure.restitution = 0.7;
  p.mass = 0.6;
  p.top_load = 1e-3;
  p.bottom_temperature = 30.0;
  p.points = 120;
  const std::vector<double> u = solve(p);
  const Profile pr = SteadyModel(p).profile(u);
  // Gamma/n dxi integrated with the same cells as the scheme: recompute from the profile.
  const SteadyModel m(p);
  double dissipated = 0;
  const double h = std::log((p.mass + p.top_load) / p.top_load) / (p.points - 1);
  for (std::size_t k = 0; k < pr.z.size(); ++k) {
    const double xi = pr.xi[k];
    const double lo = k + 1 == pr.z.size() ? xi : xi * std::exp(-0.5 * h);
    const double hi = k == 0 ? xi : xi * std::exp(0.5 * h);
    const double n = 6.0 * pr.nu[k] / std::numbers::pi;
    dissipated += pr.cooling[k] / n * (hi - lo);
  }
  EXPECT_NEAR(pr.bottom_heat_flux / dissipated, 1.0, 1e-9);
  EXPECT_GT(pr.bottom_heat_flux, 0.0);
}

// The scaled residual's round-off floor does not grow with the grid or for a nearly uniform
// column, so the default tolerance is reachable everywhere (before the diagonal scaling, 2000
// nodes already stalled above 1e-10).
TEST(SteadyModel, DefaultToleranceIsReachableOnAnyGrid) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol);
  ModelParams p = test::gas_column(0.6, 400);  // points set per grid below
  StrategySettings s;  // defaults: kinsol, tolerance 1e-12
  for (int n : {8, 400, 5000}) {
    p.points = n;
    const LidSolution sol = solve_to_lid(p, 300.0, s);
    EXPECT_LE(sol.record.residual, 1e-12) << n;
    EXPECT_NEAR(SteadyModel(sol.params).top_height(sol.u), 300.0, 1e-4) << n;
  }
  p.points = 400;
  p.bottom_temperature = 1e6;  // scale height 1e6 sigma: the column is nearly uniform
  p.mass = 1e-3;
  const LidSolution hot = solve_to_lid(p, 300.0, s);
  EXPECT_LE(hot.record.residual, 1e-12);
}

// A loose tolerance on a fine grid once let the lid iteration accept a column ending far from
// z_top and call it converged: the result at the lid must meet its target, within the 1e-3
// relative height error solve_to_lid promises (the iteration aims ten times closer).
TEST(SteadyModel, LooseToleranceStillPlacesTheTopAtTheLid) {
  ModelParams p = test::gas_column(0.6, 600);
  StrategySettings s;
  s.newton.tolerance = 5e-3;  // 2 N^2 tol = 3600: any column height would have been accepted
  const LidSolution sol = solve_to_lid(p, 100.0, s);
  ASSERT_TRUE(sol.at_lid);
  EXPECT_NEAR(SteadyModel(sol.params).top_height(sol.u), 100.0, 1e-3 * (100.0 - 35.0));
}
