// No grain overlaps another or sinks into the plate after any event, in dense vibrated layers
// (every pair is checked through the cells after every event, with the engine's test hooks).
#include <gtest/gtest.h>

#include <cmath>

#include "md/engine.hpp"
#include "md_test_util.hpp"

namespace shaker::md {
namespace {

struct Case {
  const char* name;
  double e0;
  RestitutionLaw law;
  double mu;
  double beta0;
  double amplitude;
  double accel;  // a_max / g
};

void run_checked(const Case& c, std::uint64_t events) {
  const double width = 10.0;
  const std::size_t n = static_cast<std::size_t>(3.33 * width * width);  // about a 3 sigma layer
  MDParams p = test::bed_params(width, 60.0, c.amplitude, 0.0, c.e0, c.mu);
  p.plate.omega = c.amplitude > 0.0 ? std::sqrt(c.accel / c.amplitude) : 0.0;
  p.collision.law = c.law;
  p.collision.beta0 = c.beta0;
  MDState s = test::lattice_state(n, width, width, c.amplitude + 0.55, 59.0, 1.02, 1.0,
                                  c.mu > 0.0 ? 1.0 : 0.0, 7);
  auto eng = make_engine(p, s);
  EngineProbe& probe = eng->probe();
  const double e_start = probe.total_energy_now();
  double worst_pair = -1.0, worst_plate = -1.0;
  for (std::uint64_t k = 0; k < events; ++k) {
    ASSERT_TRUE(probe.step()) << c.name << ": ran out of events at " << k;
    const OverlapReport r = probe.overlaps();
    worst_pair = std::max(worst_pair, r.pair);
    worst_plate = std::max(worst_plate, r.plate);
    ASSERT_LT(r.pair, 1e-9) << c.name << ": grains " << r.i << ", " << r.j << " overlap by "
                            << r.pair << " after event " << k << " at t = " << probe.now();
    ASSERT_LT(r.plate, 1e-9) << c.name << ": grain " << r.k << " is " << r.plate
                             << " below the plate after event " << k;
  }
  const double drift = probe.total_energy_now() - e_start - test::budget_balance(probe.live_budget());
  EXPECT_LT(std::fabs(drift), 1e-9 * (std::fabs(e_start) + probe.live_budget().injected))
      << c.name;
  const Counters& cnt = probe.live_counters();
  std::printf("[%s] t = %.3f  coll %llu plate %llu cross %llu tc %llu rest %llu repairs %llu  "
              "worst overlap %.2e plate %.2e\n",
              c.name, probe.now(), static_cast<unsigned long long>(cnt.grain_collisions),
              static_cast<unsigned long long>(cnt.plate_collisions),
              static_cast<unsigned long long>(cnt.cell_crossings),
              static_cast<unsigned long long>(cnt.tc_elastic),
              static_cast<unsigned long long>(cnt.rest_starts),
              static_cast<unsigned long long>(cnt.repairs), worst_pair, worst_plate);
}

TEST(MdOverlap, DenseVibratedRoughLayer) {
  run_checked({"rough e=0.9 mu=0.5 A=3 60g", 0.9, RestitutionLaw::walton, 0.5, 0.35, 3.0, 60.0},
              100000);
}

TEST(MdOverlap, DenseVibratedSmoothInelasticLayer) {
  run_checked({"smooth e=0.5 const A=1 20g", 0.5, RestitutionLaw::constant, 0.0, -1.0, 1.0, 20.0},
              100000);
}

}  // namespace
}  // namespace shaker::md
