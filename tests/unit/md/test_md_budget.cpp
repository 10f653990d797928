// The energy budget closes to round-off in a vibrated run of the paper's reference case:
// E(t) - E(0) = injected - dissipated_grain - dissipated_plate, with the plate's work booked as
// impulse times plate velocity (not as the grain's energy change), so the closure tests the plate
// impulse: a deliberately wrong one (EngineProbe::set_plate_impulse_error) must break it.
#include <gtest/gtest.h>

#include <cmath>

#include "md/engine.hpp"
#include "md_test_util.hpp"

namespace shaker::md {
namespace {

struct BudgetRun {
  double worst = 0.0;  // largest |E - E0 - balance| / scale over the cycles
  EnergyBudget budget;
  Counters counters;
  double e0 = 0.0, e1 = 0.0;
};

// The reference case (e = 0.9 Walton law, mu = 0.5, beta0 = 0.35, A = 3 sigma, f = 169 Hz) for
// 40 cycles, the plate impulse off by the relative error f.
BudgetRun run_reference(double impulse_error) {
  const double width = 12.0;
  MDParams p = test::bed_params(width, 300.0, 3.0, test::reference_omega(), 0.9, 0.5);
  p.collision.beta0 = 0.35;
  const std::size_t n = static_cast<std::size_t>(3.33 * width * width);
  MDState s = test::lattice_state(n, width, width, 3.6, 20.0, 1.05, 0.5, 0.5, 21);
  auto eng = make_engine(p, s);
  EngineProbe& probe = eng->probe();
  probe.set_plate_impulse_error(impulse_error);
  BudgetRun r;
  r.e0 = probe.total_energy_now();
  const double period = 2.0 * std::numbers::pi / p.plate.omega;
  double scale = std::fabs(r.e0);
  for (int k = 1; k <= 40; ++k) {
    eng->advance_to(k * period);
    const double e = probe.total_energy_now();
    scale = std::max({scale, probe.live_budget().injected, std::fabs(e)});
    r.worst = std::max(r.worst, std::fabs(e - r.e0 - test::budget_balance(probe.live_budget())) / scale);
  }
  r.budget = probe.live_budget();
  r.counters = probe.live_counters();
  r.e1 = probe.total_energy_now();
  return r;
}

TEST(MdBudget, ClosesInVibratedRoughRun) {
  const BudgetRun r = run_reference(0.0);
  // Round-off: each of about 1e5 events adds a few ulps of the largest energy (1e-16 relative);
  // 1e-11 leaves room for their random-walk sum and for the plate's phase error.
  EXPECT_LT(r.worst, 1e-11);
  EXPECT_GT(r.budget.injected, 0.0);
  EXPECT_GT(r.budget.dissipated_grain, 0.0);
  EXPECT_GT(r.budget.dissipated_plate, 0.0);
  EXPECT_EQ(r.budget.dissipated_lid, 0.0);
  EXPECT_GT(r.counters.grain_collisions, 10000u);
  EXPECT_GT(r.counters.plate_collisions, 500u);
  std::printf("budget: injected %.6g, grain %.6g, plate %.6g, E %.6g -> %.6g; %llu collisions, "
              "%llu plate, %llu tc, %llu rest, %llu repairs; worst %.2e\n",
              r.budget.injected, r.budget.dissipated_grain, r.budget.dissipated_plate, r.e0, r.e1,
              static_cast<unsigned long long>(r.counters.grain_collisions),
              static_cast<unsigned long long>(r.counters.plate_collisions),
              static_cast<unsigned long long>(r.counters.tc_elastic),
              static_cast<unsigned long long>(r.counters.rest_starts),
              static_cast<unsigned long long>(r.counters.repairs), r.worst);
}

// The check can fail: a plate impulse 1e-6 too large (relative) changes each bounce's energy by
// about 1e-6 of the plate's work, some 1e5 times the round-off bound above.
TEST(MdBudget, WrongPlateImpulseBreaksTheBudget) {
  const BudgetRun r = run_reference(1e-6);
  EXPECT_GT(r.worst, 1e-9) << "the budget does not see a wrong plate impulse";
}

}  // namespace
}  // namespace shaker::md
