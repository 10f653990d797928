// The automatic band (hybrid.band = "auto"): place_band on synthetic collision profiles, and a
// hybrid run whose pilot places the band: deterministic, consistent with its own counts, and
// resumed mid-pilot to the same events as an uninterrupted run.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "core/scene.hpp"
#include "coupling/hybrid.hpp"
#include "coupling/hybrid_setup.hpp"

using namespace shaker;

namespace {

hybrid::AutoBand band_rule() {
  hybrid::AutoBand a;
  a.enabled = true;
  a.threshold = 0.25;
  a.width = 10.0;
  a.lowest = 4.0;
  a.highest = 199.0;
  a.slab = 1.0;
  return a;
}

// A profile with rate[k] collisions per grain per cycle in slab k and `grains` grains in every
// slab, counted over `snapshots` snapshots of `cycles` cycles: the counts place_band reads.
struct Profile {
  std::vector<double> collisions, occupancy;
  std::int64_t snapshots = 50;
  double cycles = 5.0;
  Profile(const std::vector<double>& rate, double grains) {
    for (double r : rate) {
      collisions.push_back(r * grains * cycles / 2.0);  // 2 grains per collision
      occupancy.push_back(grains * static_cast<double>(snapshots));
    }
  }
};

// The window's pooled rate, written out independently of place_band's scan: with equal grains
// per slab it is the mean of the slabs' rates.
double window_mean(const std::vector<double>& rate, int b, int w) {
  double s = 0.0;
  for (int k = b; k < b + w; ++k) s += rate[static_cast<std::size_t>(k)];
  return s / w;
}

}  // namespace

TEST(PlaceBand, LowestWindowBelowTheThresholdOnAFallingProfile) {
  const hybrid::AutoBand a = band_rule();
  std::vector<double> rate(200);
  for (std::size_t k = 0; k < rate.size(); ++k) rate[k] = 6.0 * std::exp(-(static_cast<double>(k) + 0.5) / 8.0);
  const Profile p(rate, 40.0);
  int expected = -1;
  for (int b = 4; b + 10 <= 199 && expected < 0; ++b)
    if (window_mean(rate, b, 10) < a.threshold) expected = b;
  ASSERT_GT(expected, 4);
  const hybrid::BandPlacement got = hybrid::place_band(a, p.collisions, p.occupancy, p.snapshots, p.cycles);
  EXPECT_TRUE(got.found);
  EXPECT_DOUBLE_EQ(got.bottom, expected);
  EXPECT_DOUBLE_EQ(got.top, expected + 10.0);
  // The window just below is at or above the threshold (the placement is the lowest).
  EXPECT_GE(window_mean(rate, expected - 1, 10), a.threshold);
}

TEST(PlaceBand, GoesAboveACollisionalRegionHigherUp) {
  const hybrid::AutoBand a = band_rule();
  std::vector<double> rate(200, 0.05);
  for (int k = 0; k < 20; ++k) rate[static_cast<std::size_t>(k)] = 2.0;   // the dense layer
  for (int k = 60; k < 70; ++k) rate[static_cast<std::size_t>(k)] = 1.0;  // a cloud above a dilute gap
  const Profile p(rate, 10.0);
  const hybrid::BandPlacement got = hybrid::place_band(a, p.collisions, p.occupancy, p.snapshots, p.cycles);
  // Scanning down from the top, windows stay clear until they take in too much of the cloud:
  // b = 68 holds 2 of its slabs, (2 + 8 x 0.05) / 10 = 0.24 < 0.25; b = 67 holds 3, 0.335. The
  // dilute gap below the cloud does not count: the band must be clear of everything above it.
  EXPECT_TRUE(got.found);
  EXPECT_DOUBLE_EQ(got.bottom, 68.0);
}

TEST(PlaceBand, NowhereDiluteGoesToTheTopAndEmptyWindowsAreDilute) {
  const hybrid::AutoBand a = band_rule();
  const Profile dense(std::vector<double>(200, 0.4), 10.0);
  hybrid::BandPlacement got = hybrid::place_band(a, dense.collisions, dense.occupancy, dense.snapshots, dense.cycles);
  EXPECT_FALSE(got.found);
  EXPECT_DOUBLE_EQ(got.top, a.highest);
  EXPECT_DOUBLE_EQ(got.bottom, a.highest - a.width);
  // Grains only up to 30 sigma, all collisional: the band starts where the grains end.
  std::vector<double> rate(200, 0.0);
  Profile layer(rate, 0.0);
  for (int k = 0; k < 30; ++k) {
    layer.collisions[static_cast<std::size_t>(k)] = 1.0 * 20.0 * layer.cycles / 2.0;
    layer.occupancy[static_cast<std::size_t>(k)] = 20.0 * static_cast<double>(layer.snapshots);
  }
  got = hybrid::place_band(a, layer.collisions, layer.occupancy, layer.snapshots, layer.cycles);
  EXPECT_TRUE(got.found);
  // b = 29 pools the one slab with grains, rate 1 >= 0.25; from b = 30 up there are no grains.
  EXPECT_DOUBLE_EQ(got.bottom, 30.0);
  // Nothing counted (a pilot shorter than an exchange interval): nothing is known to be dilute.
  got = hybrid::place_band(a, layer.collisions, layer.occupancy, 0, 0.0);
  EXPECT_FALSE(got.found);
  EXPECT_DOUBLE_EQ(got.top, a.highest);
  // A dilute column everywhere: the lowest band allowed.
  const Profile thin(std::vector<double>(200, 0.01), 5.0);
  got = hybrid::place_band(a, thin.collisions, thin.occupancy, thin.snapshots, thin.cycles);
  EXPECT_DOUBLE_EQ(got.bottom, 4.0);
}

namespace {

// A tiny bed in hybrid mode with an automatic band: 4 pilot cycles, then the hybrid.
const char* kAutoScene = R"(
[scene]
mode = "hybrid"
seed = 7
[grains]
count = 333
[box]
width = 10.0
height = 120.0
[run]
transient_cycles = 6
sample_cycles = 2
[hybrid]
pilot_cycles = 4
band_ncoll = 0.5
exchange_interval = 0.05
)";

struct AutoCase {
  Scene scene = parse_scene(kAutoScene, "auto_band_test.toml");
  hybrid::HybridParams p = hybrid_params(scene);
  double period = 2.0 * std::numbers::pi / p.md.plate.omega;
};

void expect_same(const hybrid::HybridState& a, const hybrid::HybridState& b) {
  ASSERT_EQ(a.md.grains.size(), b.md.grains.size());
  ASSERT_EQ(a.dsmc.grains.size(), b.dsmc.grains.size());
  for (std::size_t k = 0; k < a.md.grains.size(); ++k) {
    EXPECT_EQ(a.md.grains[k].r, b.md.grains[k].r);
    EXPECT_EQ(a.md.grains[k].v, b.md.grains[k].v);
  }
  for (std::size_t k = 0; k < a.dsmc.grains.size(); ++k) EXPECT_EQ(a.dsmc.grains[k].v, b.dsmc.grains[k].v);
  EXPECT_EQ(a.md_ids, b.md_ids);
  EXPECT_EQ(a.band_bottom, b.band_bottom);
  EXPECT_EQ(a.band_top, b.band_top);
  EXPECT_EQ(a.pilot.md_events, b.pilot.md_events);
  EXPECT_EQ(a.md.counters.events, b.md.counters.events);
}

}  // namespace

TEST(AutoBand, PilotRunsPureMdThenPlacesTheBandFromItsOwnCounts) {
  AutoCase u;
  ASSERT_TRUE(u.p.auto_band.enabled);
  hybrid::Simulation sim(u.p, hybrid_initial_state(u.scene, u.p));
  EXPECT_EQ(sim.dsmc_grains(), 0u);  // every grain starts in the MD
  EXPECT_FALSE(sim.pilot().done);
  sim.advance_to(3.5 * u.period);
  EXPECT_FALSE(sim.pilot().done);
  EXPECT_EQ(sim.dsmc_grains(), 0u);
  EXPECT_EQ(sim.counters().band.exchanges, 0u);
  sim.advance_to(80 * u.p.exchange_interval);  // the 80th exchange: 4 periods up to round-off
  const hybrid::PilotRecord& pl = sim.pilot();
  ASSERT_TRUE(pl.done);
  // Counted over the last half: cycles 2-4, one snapshot per exchange (20 per cycle).
  EXPECT_EQ(pl.snapshots, 40);
  EXPECT_GT(pl.md_events, 0u);
  const double cycles = static_cast<double>(pl.snapshots) * u.p.exchange_interval / u.period;
  const hybrid::BandPlacement b = hybrid::place_band(u.p.auto_band, pl.collisions, pl.occupancy, pl.snapshots, cycles);
  EXPECT_EQ(sim.band_bottom(), b.bottom);
  EXPECT_EQ(sim.band_top(), b.top);
  EXPECT_GE(sim.band_bottom(), u.scene.plate.amplitude + 1.0);
  EXPECT_LE(sim.band_top(), u.scene.box.height - 1.0);
  // The exchange that placed the band handed the grains above it to the DSMC.
  for (const GrainState& g : sim.export_state().md.grains) EXPECT_LE(g.r.z(), sim.band_top() + 1e-9);
  sim.advance_to(6.0 * u.period);
  EXPECT_GT(sim.counters().band.exchanges, 0u);
}

TEST(AutoBand, DeterministicAndResumedMidPilotEqualsUninterrupted) {
  AutoCase u;
  hybrid::Simulation whole(u.p, hybrid_initial_state(u.scene, u.p));
  hybrid::Simulation again(u.p, hybrid_initial_state(u.scene, u.p));
  hybrid::Simulation first(u.p, hybrid_initial_state(u.scene, u.p));
  // Stops as a run makes them: the resumed one restarts from its state at 2.4 periods, inside
  // the counted half of the pilot.
  const std::vector<double> stops = {1.0, 2.0, 2.4, 3.0, 4.0, 4.6, 6.0};
  std::unique_ptr<hybrid::Simulation> resumed;
  for (double c : stops) {
    whole.advance_to(c * u.period);
    again.advance_to(c * u.period);
    if (!resumed) {
      first.advance_to(c * u.period);
      if (c == 2.4) resumed = std::make_unique<hybrid::Simulation>(u.p, first.export_state());
    } else {
      resumed->advance_to(c * u.period);
    }
  }
  ASSERT_TRUE(resumed);
  expect_same(whole.export_state(), again.export_state());
  expect_same(whole.export_state(), resumed->export_state());
  EXPECT_EQ(whole.pilot().collisions, resumed->pilot().collisions);
  EXPECT_EQ(whole.pilot().occupancy, resumed->pilot().occupancy);
}
