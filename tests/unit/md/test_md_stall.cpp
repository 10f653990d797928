// A run that cannot progress says why: a constructed stall (a grain on a still plate with the
// resting mode off) throws Stalled within the stated bound, names the grain and the models, and
// leaves state() at the last stop.
#include <gtest/gtest.h>

#include <string>

#include "core/stall.hpp"
#include "md/engine.hpp"
#include "md_test_util.hpp"

namespace shaker::md {
namespace {

// One grain dropped on a still plate with md.rest_speed = 0: its bounces shrink geometrically
// until their flight times reach the clock's resolution, then plate impacts repeat for ever with
// the clock creeping by ulps (docs/physics.md §5: the resting mode is what ends such a sequence).
MDState dropped_grain() {
  MDState s;
  GrainState g;
  g.r = Vec3(2.5, 2.5, 0.75);
  s.grains.push_back(g);
  return s;
}

MDParams still_plate_no_rest() {
  MDParams p = test::bed_params(5.0, 20.0, 0.0, 0.0, 0.5, 0.0);
  p.collision.law = RestitutionLaw::constant;
  p.rest_speed = 0.0;
  return p;
}

TEST(MdStall, RepeatingInstantIsReportedWithinTheBound) {
  auto eng = make_engine(still_plate_no_rest(), dropped_grain());
  EngineProbe& probe = eng->probe();
  // The bound for one grain is 10000 + 100 events while the clock moves by less than 1e-9 (t is
  // of order 1), plus 1000 recorded for the message; the bounces before flight times fall below
  // 1e-9 number log2(1e9), about 30, for e = 0.5. So the throw comes within 13000 events; the
  // loop without the bound runs to the 1e6 cap.
  std::uint64_t events = 0;
  std::string what;
  try {
    while (events < 1'000'000 && probe.step()) ++events;
  } catch (const Stalled& e) {
    what = e.what();
  }
  ASSERT_FALSE(what.empty()) << "no stall after " << events << " events";
  EXPECT_LT(events, 13'000u);
  EXPECT_NE(what.find("no progress at t = "), std::string::npos) << what;
  EXPECT_NE(what.find("grain 0 "), std::string::npos) << what;
  EXPECT_NE(what.find("(plate)"), std::string::npos) << what;
  EXPECT_NE(what.find("md.rest_speed"), std::string::npos) << what;
  EXPECT_NE(what.find("plate still"), std::string::npos) << what;
}

TEST(MdStall, AdvanceLeavesTheLastStopsState) {
  auto eng = make_engine(still_plate_no_rest(), dropped_grain());
  eng->advance_to(0.1);  // a stop before the grain lands
  const MDState before = eng->state();
  EXPECT_THROW(eng->advance_to(10.0), Stalled);
  const MDState& after = eng->state();
  EXPECT_EQ(after.time, before.time);
  EXPECT_EQ(after.grains[0].r, before.grains[0].r);
  EXPECT_EQ(after.grains[0].v, before.grains[0].v);
  EXPECT_EQ(after.counters.events, before.counters.events);
  EXPECT_EQ(after.counters.plate_collisions, before.counters.plate_collisions);
  EXPECT_EQ(after.budget.dissipated_plate, before.budget.dissipated_plate);
}

TEST(MdStall, RestingModeEndsTheSameSequence) {
  MDParams p = still_plate_no_rest();
  p.rest_speed = 1e-3;  // the default: the grain comes to rest and the advance finishes
  auto eng = make_engine(p, dropped_grain());
  eng->advance_to(10.0);
  EXPECT_EQ(eng->state().resting[0], 1);
}

}  // namespace
}  // namespace shaker::md
