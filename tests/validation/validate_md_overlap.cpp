// No overlap, ever: 10^7 events in a dense vibrated layer (the paper's reference grains and
// forcing, 3.33 grains per sigma^2 on a 10 x 10 bottom), every pair checked through the cells
// after every event, and the energy budget closed at the end.
#include <gtest/gtest.h>

#include <cmath>

#include "md/engine.hpp"
#include "md_test_util.hpp"

namespace shaker::md {

TEST(MdOverlapLong, TenMillionEventsDenseRoughLayer) {
  const double width = 10.0;
  const auto n = static_cast<std::size_t>(3.33 * width * width);
  MDParams p = test::bed_params(width, 60.0, 3.0, test::reference_omega(), 0.9, 0.5);
  p.collision.beta0 = 0.35;
  MDState s = test::lattice_state(n, width, width, 3.55, 59.0, 1.02, 1.0, 1.0, 11);
  auto eng_owner = make_engine(p, s);
  EngineProbe* eng = &eng_owner->probe();
  const double e_start = eng->total_energy_now();
  double worst_pair = -1.0, worst_plate = -1.0;
  const std::uint64_t events = 10'000'000;
  for (std::uint64_t k = 0; k < events; ++k) {
    ASSERT_TRUE(eng->step()) << "ran out of events at " << k;
    const OverlapReport r = eng->overlaps();
    worst_pair = std::max(worst_pair, r.pair);
    worst_plate = std::max(worst_plate, r.plate);
    // 1e-9 sigma: far above round-off of a contact (~1e-13 observed), far below any real overlap.
    ASSERT_LT(r.pair, 1e-9) << "grains " << r.i << ", " << r.j << " overlap after event " << k;
    ASSERT_LT(r.plate, 1e-9) << "grain " << r.k << " below the plate after event " << k;
  }
  const double drift = eng->total_energy_now() - e_start - test::budget_balance(eng->live_budget());
  const Counters& c = eng->live_counters();
  std::printf("t = %.2f (%.0f cycles), collisions %llu, plate %llu, tc %llu, rest %llu, repairs %llu, "
              "worst overlap %.2e, below plate %.2e, budget drift %.2e\n",
              eng->now(), eng->now() * p.plate.omega / (2 * M_PI),
              static_cast<unsigned long long>(c.grain_collisions), static_cast<unsigned long long>(c.plate_collisions),
              static_cast<unsigned long long>(c.tc_elastic), static_cast<unsigned long long>(c.rest_starts),
              static_cast<unsigned long long>(c.repairs), worst_pair, worst_plate, drift);
  EXPECT_LT(std::fabs(drift), 1e-9 * (std::fabs(e_start) + eng->live_budget().injected));
}

}  // namespace shaker::md
