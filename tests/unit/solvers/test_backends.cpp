// The two backends behind one interface: the same problems, the same converged profiles (to the
// solver tolerance), and clear failures with the residual history when settings are bad.

// Agreement bound: both stop when max|F| <= tol on the same scaled residual F, whose rows are
// the energy balances divided by (an upper bound of) the Jacobian's diagonal. Near the root
// u_a - u_b = J^-1 (F(u_a) - F(u_b)), so |u_a - u_b| <= 2 tol ||J^-1||; for this diagonally
// scaled diffusion operator the smallest eigenvalue is of order (pi/N)^2 / 2, so ||J^-1|| < N^2
// and we require max |ln T_a - ln T_b| <= 2 N^2 tol (2e-7 for N = 300, tol = 1e-12), far below
// the discretisation error. In practice both converge quadratically far beyond the tolerance,
// and the observed differences are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "column_case.hpp"
#include "require_backend.hpp"
#include "solvers/steady_model.hpp"
#include "solvers/steady_solve.hpp"

using namespace shaker::hydro;

namespace {

struct Case {
  const char* name;
  ModelParams p;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  {
    ModelParams p;  // dilute GD with cooling: the temperature minimum and the rise above it
    p.closure.theory = KineticTheory::boltzmann;
    p.closure.restitution = 0.9;
    p.mass = 0.3;
    p.top_load = 1e-4;
    p.bottom_temperature = 40.0;
    p.points = 200;
    out.push_back({"dilute_gd", p});
  }
  {
    ModelParams p;  // Enskog GD, Carnahan-Starling, a moderately dense bottom (nu0 = 0.2)
    p.closure.restitution = 0.8;
    p.mass = 1.0;
    p.top_load = 1e-3;
    p.bottom_temperature = 1.0;
    p.points = 300;
    out.push_back({"enskog_gd_cs", p});
  }
  {
    ModelParams p;  // Jenkins-Richman, diverging g0, a dense bed (nu0 = 0.5)
    p.closure.kind = ClosureKind::jenkins_richman;
    p.closure.g0 = G0Kind::diverging;
    p.closure.restitution = 0.7;
    p.mass = 3.0;
    p.top_load = 1e-3;
    p.bottom_temperature = 0.5;
    p.points = 300;
    out.push_back({"dense_jr_diverging", p});
  }
  return out;
}

StrategySettings settings(BackendKind b, LinearSolverKind l = LinearSolverKind::direct) {
  StrategySettings s;
  s.backend = b;
  s.newton.tolerance = 1e-12;
  s.newton.linear = l;
  return s;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

// What the build was configured with (tests/unit/solvers/CMakeLists.txt) is what is available;
// a backend left out is refused with a message naming it and the option.
TEST(Backends, AvailableAsConfigured) {
  EXPECT_EQ(backend_available(BackendKind::kinsol), SHAKER_BUILT_KINSOL != 0);
  EXPECT_EQ(backend_available(BackendKind::snes), SHAKER_BUILT_SNES != 0);
  for (BackendKind b : {BackendKind::kinsol, BackendKind::snes}) {
    if (backend_available(b)) continue;
    try {
      make_backend(b);
      ADD_FAILURE() << to_string(b) << " made though not built";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(to_string(b)), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("SHAKER_WITH_"), std::string::npos) << e.what();
    }
  }
}

TEST(Backends, AgreeOnEveryTestProblem) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol, BackendKind::snes);
  for (const Case& c : cases()) {
    std::vector<double> uk, us, ug;
    const SolveRecord rk = solve_column(c.p, settings(BackendKind::kinsol), uk);
    const SolveRecord rs = solve_column(c.p, settings(BackendKind::snes), us);
    const SolveRecord rg = solve_column(c.p, settings(BackendKind::snes, LinearSolverKind::krylov), ug);
    EXPECT_TRUE(rk.converged && rs.converged && rg.converged) << c.name;
    EXPECT_LE(rk.residual, 1e-12);
    EXPECT_LE(rs.residual, 1e-12);
    EXPECT_LE(rg.residual, 1e-12);
    const double bound = 2.0 * c.p.points * c.p.points * 1e-12;
    const double d_ks = max_diff(uk, us), d_kg = max_diff(uk, ug);
    const Profile pr = SteadyModel(c.p).profile(uk);
    const double nu_max = *std::max_element(pr.nu.begin(), pr.nu.end());
    std::printf("[ agree ] %s: nu from %.3g to %.3g (max %.3g), T from %.3g to %.3g\n", c.name, pr.nu.front(), pr.nu.back(),
                nu_max, pr.T.front(), pr.T.back());
    std::printf("[ agree ] %s: stages %s / %s / %s, residuals %.1e / %.1e / %.1e, max|dlnT| kinsol-snes %.1e, "
                "kinsol-snes(gmres) %.1e\n",
                c.name, rk.stage.c_str(), rs.stage.c_str(), rg.stage.c_str(), rk.residual, rs.residual, rg.residual, d_ks, d_kg);
    EXPECT_LE(d_ks, bound) << c.name;
    EXPECT_LE(d_kg, bound) << c.name;
  }
}

TEST(Backends, AgreeWithTheTopAtTheLid) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol, BackendKind::snes);
  ModelParams p = test::gas_column(0.75, 200);
  const LidSolution a = solve_to_lid(p, 300.0, settings(BackendKind::kinsol));
  const LidSolution b = solve_to_lid(p, 300.0, settings(BackendKind::snes));
  EXPECT_TRUE(a.at_lid && b.at_lid);
  EXPECT_NEAR(SteadyModel(a.params).top_height(a.u), 300.0, 1e-6);
  EXPECT_NEAR(std::log(a.params.top_load / b.params.top_load), 0.0, 1e-6);
  const Profile pa = SteadyModel(a.params).profile(a.u), pb = SteadyModel(b.params).profile(b.u);
  double dT = 0, dnu = 0;
  for (std::size_t i = 0; i < pa.T.size(); ++i) {
    dT = std::max(dT, std::abs(pa.T[i] / pb.T[i] - 1));
    dnu = std::max(dnu, std::abs(pa.nu[i] / pb.nu[i] - 1));
  }
  std::printf("[ agree ] lid problem: top loads %.10e / %.10e, max rel dT %.1e, dnu %.1e\n", a.params.top_load,
              b.params.top_load, dT, dnu);
  EXPECT_LT(dT, 1e-6);
  EXPECT_LT(dnu, 1e-6);
}

TEST(Backends, BadSettingsGiveAClearErrorWithTheHistory) {
  ModelParams p = cases()[1].p;
  StrategySettings s = settings(BackendKind::kinsol);
  s.newton.max_iterations = 1;
  s.continuation = ContinuationKind::none;
  s.pseudo_transient = false;
  for (BackendKind b : {BackendKind::kinsol, BackendKind::snes}) {
    if (!backend_available(b)) continue;  // a build without it (AvailableAsConfigured)
    s.backend = b;
    std::vector<double> u;
    try {
      solve_column(p, s, u);
      FAIL() << "converged in one iteration?";
    } catch (const SolverError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("did not converge"), std::string::npos) << m;
      EXPECT_NE(m.find(std::string("backend ") + to_string(b)), std::string::npos) << m;
      EXPECT_NE(m.find("newton"), std::string::npos) << m;
      EXPECT_FALSE(e.record().residuals.empty());
      EXPECT_FALSE(e.record().converged);
    }
  }
}

TEST(Backends, UnreachableToleranceFailsInsteadOfHanging) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::snes);
  ModelParams p = cases()[0].p;
  StrategySettings s = settings(BackendKind::snes);
  s.newton.tolerance = 1e-300;  // below round-off
  s.newton.max_iterations = 20;
  s.continuation = ContinuationKind::none;
  s.pseudo_transient = false;
  std::vector<double> u;
  EXPECT_THROW(solve_column(p, s, u), SolverError);
}

TEST(Backends, ContinuationAndPseudoTransientReachTheSameSolution) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol, BackendKind::snes);
  // A dense, strongly inelastic bed: each strategy alone must find the Newton solution.
  ModelParams p = cases()[2].p;
  p.closure.restitution = 0.5;
  std::vector<double> ref;
  const SolveRecord r0 = solve_column(p, settings(BackendKind::kinsol), ref);
  ASSERT_TRUE(r0.converged);
  for (ContinuationKind k : {ContinuationKind::restitution, ContinuationKind::mass}) {
    StrategySettings s = settings(BackendKind::kinsol);
    s.newton.max_iterations = 3;  // too few for plain Newton from the isothermal guess
    s.continuation = k;
    s.pseudo_transient = false;
    std::vector<double> u;
    const SolveRecord r = solve_column(p, s, u);
    EXPECT_NE(r.stage, "newton");
    EXPECT_LE(max_diff(u, ref), 1e-7) << r.stage;
  }
  StrategySettings s = settings(BackendKind::snes);
  s.newton.max_iterations = 3;
  s.continuation = ContinuationKind::none;
  std::vector<double> u;
  const SolveRecord r = solve_column(p, s, u);
  EXPECT_EQ(r.stage, "pseudo-transient");
  EXPECT_LE(max_diff(u, ref), 1e-7);
}

// ---- the strategy's failure branches: each stage that gives up says how, and the lid search ----

namespace {

// The dense, strongly inelastic bed with Newton limited to one iteration per solve: every stage
// fails; the settings decide where each gives up (a tolerance below round-off fails every solve).
std::string every_stage_fails(double tolerance, int continuation_solves, int pseudo_steps) {
  ModelParams p = cases()[2].p;
  p.closure.restitution = 0.5;
  StrategySettings s = settings(BackendKind::kinsol);
  s.newton.max_iterations = 1;
  s.newton.tolerance = tolerance;
  s.max_continuation_solves = continuation_solves;
  s.max_pseudo_steps = pseudo_steps;
  std::vector<double> u;
  try {
    solve_column(p, s, u);
  } catch (const SolverError& e) {
    EXPECT_FALSE(e.record().converged);
    EXPECT_EQ(e.record().stage_names.front(), "newton");
    return e.what();
  }
  ADD_FAILURE() << "converged with one Newton iteration per solve";
  return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(Strategy, EveryStageReportsItsLimit) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol);
  // No solve converges: the restitution steps halve 5 times, the light column fails at once,
  // and the pseudo-transient stage runs out of its 5 steps.
  std::string m = every_stage_fails(1e-300, 5, 5);
  EXPECT_TRUE(has(m, "continuation in restitution: failed: solve limit reached at e = 1.0")) << m;
  EXPECT_TRUE(has(m, "continuation in mass: failed: even the light column does not converge")) << m;
  EXPECT_TRUE(has(m, "pseudo-transient: failed: 5 pseudo time steps (hydro.max_pseudo_steps)")) << m;
  // Enough solves for the restitution step to halve below 1e-4 (1 - e) (14 halvings).
  m = every_stage_fails(1e-300, 80, 5);
  EXPECT_TRUE(has(m, "continuation in restitution: failed at e = ")) << m;
  EXPECT_TRUE(has(m, "(step too small; ")) << m;
  // A reachable tolerance: the light columns converge, the heavier ones do not within 10 solves.
  m = every_stage_fails(1e-12, 10, 5);
  EXPECT_TRUE(has(m, "continuation in mass: failed: solve limit reached at mass ")) << m;
}

TEST(Strategy, LidSearchFailuresAndTheOpenTop) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol);
  ModelParams p = test::gas_column(0.75, 200);
  const StrategySettings ok = settings(BackendKind::kinsol);
  EXPECT_THROW(solve_to_lid(p, 35.0, ok), std::invalid_argument);  // top not above the bottom
  // An inner failure names the lid search it happened in.
  StrategySettings bad = ok;
  bad.newton.max_iterations = 1;
  bad.continuation = ContinuationKind::none;
  bad.pseudo_transient = false;
  try {
    solve_to_lid(p, 300.0, bad);
    ADD_FAILURE() << "converged with one Newton iteration";
  } catch (const SolverError& e) {
    EXPECT_TRUE(has(e.what(), "(while placing the top at z_top = 300")) << e.what();
    EXPECT_GE(e.record().lid_iterations, 1);
  }
  // A lid far above anything the column reaches: the top stays at the smallest load, not at the lid.
  const LidSolution open = solve_to_lid(p, 1e7, ok);
  EXPECT_FALSE(open.at_lid);
  EXPECT_LT(SteadyModel(open.params).top_height(open.u), 1e7);
  EXPECT_NEAR(open.params.top_load, 1e-12 * p.mass, 1e-12 * 1e-12 * p.mass);
  // A lid a hair above the bottom of a hot column: no load can hold the column down.
  try {
    solve_to_lid(p, 35.001, ok);
    ADD_FAILURE() << "placed the top 0.001 above the bottom";
  } catch (const SolverError& e) {
    EXPECT_TRUE(has(e.what(), "cannot place the top at z_top")) << e.what();
  }
}
