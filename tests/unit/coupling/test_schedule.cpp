// The run's schedule: stops merged at equal times, phases only after the transient, one
// boundary per cycle, the last stop, and the cube's time-series points.
#include <gtest/gtest.h>

#include <numbers>

#include "core/scene.hpp"
#include "coupling/schedule.hpp"

namespace shaker {
namespace {

Scene bed_scene() {
  Scene s;
  s.scene.geometry = GeometryKind::vibrated_bed;
  s.run.transient_cycles = 2;
  s.run.sample_cycles = 3;
  s.sampling.energy_points_per_cycle = 5;
  s.sampling.phases = {0.0, 0.2, 0.5};
  return s;
}

TEST(Schedule, BedMergesStopsAtEqualTimes) {
  const Scene s = bed_scene();
  const double omega = 2.0, period = 2.0 * std::numbers::pi / omega;
  const auto st = make_schedule(s, omega, 1.0);
  // Per transient cycle: 5 energy points (the first one on the boundary); per sampled cycle the
  // same plus phase 0.5 (0.0 and 0.2 coincide with energy points); then the last stop.
  ASSERT_EQ(st.size(), 2u * 5u + 3u * 6u + 1u);
  for (std::size_t i = 1; i < st.size(); ++i) EXPECT_LT(st[i - 1].time, st[i].time) << i;
  const Stop& first_sampled = st[10];
  EXPECT_EQ(first_sampled.cycle, 2);
  EXPECT_TRUE(first_sampled.boundary);
  EXPECT_TRUE(first_sampled.energy);
  EXPECT_EQ(first_sampled.phase, 0);
  EXPECT_DOUBLE_EQ(first_sampled.time, 2.0 * period);
  const Stop& second = st[11];  // ft = 0.2: an energy point and phase 1 in one stop
  EXPECT_TRUE(second.energy);
  EXPECT_EQ(second.phase, 1);
  EXPECT_FALSE(second.boundary);
}

TEST(Schedule, BedPhasesOnlyAfterTheTransient) {
  const Scene s = bed_scene();
  int sampled = 0;
  for (const Stop& x : make_schedule(s, 2.0, 1.0))
    if (x.phase >= 0) {
      EXPECT_GE(x.cycle, s.run.transient_cycles);
      ++sampled;
    }
  EXPECT_EQ(sampled, 3 * 3);
}

TEST(Schedule, BedOneBoundaryPerCycleAndTheLastStop) {
  const Scene s = bed_scene();
  const double omega = 3.0, period = 2.0 * std::numbers::pi / omega;
  const auto st = make_schedule(s, omega, 1.0);
  std::vector<std::int64_t> boundaries;
  for (const Stop& x : st)
    if (x.boundary) {
      boundaries.push_back(x.cycle);
      EXPECT_DOUBLE_EQ(x.time, static_cast<double>(x.cycle) * period);
    }
  EXPECT_EQ(boundaries, (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5}));
  const Stop& last = st.back();
  EXPECT_EQ(last.cycle, 5);
  EXPECT_TRUE(last.energy);
  EXPECT_TRUE(last.boundary);
  EXPECT_EQ(last.phase, -1);
  EXPECT_DOUBLE_EQ(last.time, 5.0 * period);
}

TEST(Schedule, CubePointsOverTheDuration) {
  Scene s;
  s.scene.geometry = GeometryKind::periodic_cube;
  s.run.duration = 30.0;
  s.sampling.timeseries_points = 21;
  const double omega0 = 4.0;
  const auto st = make_schedule(s, 1.0, omega0);
  ASSERT_EQ(st.size(), 21u);
  int boundaries = 0;
  for (std::size_t k = 0; k < st.size(); ++k) {
    EXPECT_TRUE(st[k].energy);
    EXPECT_EQ(st[k].phase, -1);
    EXPECT_EQ(st[k].cycle, static_cast<std::int64_t>(k));
    EXPECT_DOUBLE_EQ(st[k].time, 30.0 * static_cast<double>(k) / 20.0 / omega0);
    boundaries += st[k].boundary;
  }
  EXPECT_EQ(boundaries, 11);  // every np / 10 = 2nd point
  EXPECT_DOUBLE_EQ(st.back().time, 30.0 / omega0);
}

}  // namespace
}  // namespace shaker
