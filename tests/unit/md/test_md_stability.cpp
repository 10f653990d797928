// Stability at the extremes: every scene finishes within a fixed number of events, keeps grains
// in the box and closes the energy budget (E - E0 = injected - dissipated to round-off).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "md/engine.hpp"
#include "md_test_util.hpp"

namespace shaker::md {
namespace {

struct Scene {
  std::string name;
  double e0 = 0.9;
  RestitutionLaw law = RestitutionLaw::walton;
  double mu = 0.5;
  double beta0 = 0.35;
  double amplitude = 3.0;
  double accel = 60.0;  // a_max / g
  std::size_t grains = 333;
  double height = 100.0;
  double rest_speed = 1e-6;
  double duration = 40.0;  // plate cycles (or time units for a still plate)
};

struct Outcome {
  Counters counters;
  double kinetic = 0.0;
  int resting = 0;
};

void run(const Scene& sc, Outcome& o) {
  const double width = 10.0;
  MDParams p = test::bed_params(width, sc.height, sc.amplitude, 0.0, sc.e0, sc.mu);
  p.plate.omega = sc.amplitude > 0.0 ? std::sqrt(sc.accel / sc.amplitude) : 0.0;
  p.collision.law = sc.law;
  p.collision.beta0 = sc.beta0;
  p.rest_speed = sc.rest_speed;
  const MDState s = test::lattice_state(sc.grains, width, width, sc.amplitude + 0.55,
                                        sc.height - 1.0, 1.05, 1.0, sc.mu > 0.0 ? 1.0 : 0.0, 7);
  auto eng = make_engine(p, s);
  EngineProbe& probe = eng->probe();
  const double e0 = probe.total_energy_now();
  const double unit = p.plate.omega > 0.0 ? 2.0 * std::numbers::pi / p.plate.omega : 1.0;
  // A hang guard instead of a clock: a Zeno sequence or a stuck event loop exceeds any fixed
  // count; the largest scene here takes under 1e6 events, so 5e7 is far from every honest run.
  const std::uint64_t max_events = 50'000'000;
  std::uint64_t events = 0;
  const int steps = 20;
  for (int k = 1; k <= steps; ++k) {
    const double t = sc.duration * unit * k / steps;
    while (probe.next_event_time() <= t) {
      ASSERT_LT(++events, max_events) << sc.name << " does not finish at step " << k;
      probe.step();
    }
    eng->advance_to(t);  // no events left before t: synchronises the grains
    const EnergyBudget& b = probe.live_budget();
    const double e = probe.total_energy_now();
    const double scale = std::max({std::fabs(e0), b.injected, e});
    // Round-off: a few ulps per event of the largest energy, summed over at most 1e6 events.
    EXPECT_LT(std::fabs(e - e0 - test::budget_balance(b)), 1e-11 * scale)
        << sc.name << " at step " << k;
  }
  o.counters = probe.live_counters();
  const MDState& st = eng->state();
  for (std::size_t i = 0; i < st.grains.size(); ++i) {
    const Vec3& r = st.grains[i].r;
    o.kinetic += 0.5 * st.grains[i].v.squaredNorm();
    EXPECT_GE(r.z(), p.plate.z(st.time) + 0.5 - 1e-9) << sc.name;
    EXPECT_LE(r.z(), sc.height - 0.5 + 1e-9) << sc.name;
    o.resting += st.resting[i];
  }
  std::printf("[%s] events %llu, collisions %llu, plate %llu, lid %llu, tc %llu, rest %llu, "
              "repairs %llu, resting now %d, KE %.3g\n",
              sc.name.c_str(), static_cast<unsigned long long>(o.counters.events),
              static_cast<unsigned long long>(o.counters.grain_collisions),
              static_cast<unsigned long long>(o.counters.plate_collisions),
              static_cast<unsigned long long>(o.counters.lid_collisions),
              static_cast<unsigned long long>(o.counters.tc_elastic),
              static_cast<unsigned long long>(o.counters.rest_starts),
              static_cast<unsigned long long>(o.counters.repairs), o.resting, o.kinetic);
}

Outcome run(const Scene& sc) {
  Outcome o;
  run(sc, o);  // ASSERTs return from the inner function
  return o;
}

TEST(MdStability, ElasticDenseLayer) {
  Scene s;
  s.name = "e=1";
  s.e0 = 1.0;
  s.law = RestitutionLaw::constant;
  s.mu = 0.0;
  s.beta0 = -1.0;
  const Outcome o = run(s);
  EXPECT_GT(o.counters.lid_collisions, 0u);  // the plate heats an elastic layer without bound
}

TEST(MdStability, VeryInelasticDenseLayer) {
  Scene s;
  s.name = "e=0.5 constant";
  s.e0 = 0.5;
  s.law = RestitutionLaw::constant;
  s.mu = 0.0;
  s.beta0 = -1.0;
  run(s);
}

TEST(MdStability, Frictionless) {
  Scene s;
  s.name = "mu=0";
  s.mu = 0.0;
  run(s);
}

TEST(MdStability, HugeFriction) {
  Scene s;
  s.name = "mu=1e6";
  s.mu = 1e6;
  run(s);
}

TEST(MdStability, PerfectlyRoughAndSmoothTangentialRestitution) {
  Scene s;
  s.name = "beta0=+1";
  s.beta0 = 1.0;
  run(s);
  s.name = "beta0=-1";
  s.beta0 = -1.0;
  run(s);
}

TEST(MdStability, StrongForcing150g) {
  Scene s;
  s.name = "a_max=150g";
  s.accel = 150.0;
  run(s);
}

TEST(MdStability, SingleGrain) {
  Scene s;
  s.name = "single grain";
  s.grains = 1;
  run(s);
}

TEST(MdStability, GrainsReachTheLid) {
  Scene s;
  s.name = "low lid";
  s.height = 12.0;
  const Outcome o = run(s);
  EXPECT_GT(o.counters.lid_collisions, 100u);
}

// A still plate: the layer comes to rest (every grain in the resting mode) and then generates no
// events at all. rest_speed 1e-2 sqrt(g sigma): with 1e-6 the settling of a dense layer under the
// Walton law (nearly elastic at low speed) takes billions of events.
TEST(MdStability, StillPlateLayerComesToRest) {
  Scene s;
  s.name = "A=0";
  s.amplitude = 0.0;
  s.rest_speed = 1e-2;
  s.height = 40.0;
  s.duration = 100.0;
  const Outcome o = run(s);
  EXPECT_EQ(o.resting, 333);
  EXPECT_EQ(o.kinetic, 0.0);
  EXPECT_GT(o.counters.rest_starts, 333u);
}

// A still plate and a single grain under the Walton law: v_k ~ k^(-4/3), a Zeno sequence; the
// resting mode ends it after finitely many bounces, at the default rest_speed.
TEST(MdStability, SingleGrainOnStillPlateComesToRest) {
  Scene s;
  s.name = "A=0 single";
  s.amplitude = 0.0;
  s.grains = 1;
  s.duration = 200.0;
  const Outcome o = run(s);
  EXPECT_EQ(o.resting, 1);
  EXPECT_EQ(o.counters.rest_starts, 1u);
  EXPECT_LT(o.counters.events, 2'000'000u);
}

// Weak forcing (A omega^2 = 0.5 g): the layer settles and rides on the plate without ever
// leaving it; resting grains change cells with the plate but generate finitely many events.
TEST(MdStability, WeakForcingLayerRidesThePlate) {
  Scene s;
  s.name = "a_max=0.5g";
  s.amplitude = 0.6;
  s.accel = 0.5;
  s.rest_speed = 1e-2;
  s.height = 40.0;
  s.duration = 30.0;
  const Outcome o = run(s);
  EXPECT_EQ(o.resting, 333);
}

}  // namespace
}  // namespace shaker::md
