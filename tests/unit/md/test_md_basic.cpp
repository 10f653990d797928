// Basic MD behaviour against closed-form answers: contact times, bounces, input validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "md/simulation.hpp"
#include "md_test_util.hpp"

namespace shaker::md {
namespace {

using test::bed_params;
using test::cube_params;

GrainState grain(double x, double y, double z, double vx, double vy, double vz) {
  GrainState g;
  g.r = Vec3(x, y, z);
  g.v = Vec3(vx, vy, vz);
  return g;
}

// Two grains 3 sigma apart (centres), closing at relative speed 2: contact after (3 - 1)/2 = 1.
TEST(MdBasic, HeadOnCollisionAtTheRightTime) {
  const MDParams p = cube_params(10.0);
  MDState s;
  s.grains = {grain(3.5, 5.0, 5.0, 1.0, 0.0, 0.0), grain(6.5, 5.0, 5.0, -1.0, 0.0, 0.0)};
  Simulation sim(p, s);
  double t_hit = -1.0;
  sim.set_collision_observer([&](double z) { EXPECT_NEAR(z, 5.0, 1e-14); });
  sim.advance_to(1.0 - 1e-9);
  EXPECT_EQ(sim.counters().grain_collisions, 0u);
  sim.advance_to(1.0 + 1e-9);
  EXPECT_EQ(sim.counters().grain_collisions, 1u);
  (void)t_hit;
  // Elastic head-on exchange: velocities swapped.
  EXPECT_NEAR(sim.grains()[0].v.x(), -1.0, 1e-14);
  EXPECT_NEAR(sim.grains()[1].v.x(), 1.0, 1e-14);
  EXPECT_NEAR(sim.grains()[1].r.x() - sim.grains()[0].r.x(), 1.0 + 2e-9, 1e-12);
}

// The same across the periodic boundary: grains at 1 and 9 in a box of 10 move apart, meeting
// through the boundary after (10 - 8 - 1)/2 = 0.5.
TEST(MdBasic, CollisionThroughThePeriodicBoundary) {
  const MDParams p = cube_params(10.0);
  MDState s;
  s.grains = {grain(1.0, 5.0, 5.0, -1.0, 0.0, 0.0), grain(9.0, 5.0, 5.0, 1.0, 0.0, 0.0)};
  Simulation sim(p, s);
  sim.advance_to(0.5 - 1e-9);
  EXPECT_EQ(sim.counters().grain_collisions, 0u);
  sim.advance_to(0.5 + 1e-9);
  EXPECT_EQ(sim.counters().grain_collisions, 1u);
  EXPECT_NEAR(sim.grains()[0].v.x(), 1.0, 1e-14);
}

// Oblique impact under gravity (relative motion is linear): grains side by side horizontally
// falling together keep their vertical motion and collide at the time of the horizontal closure.
TEST(MdBasic, GravityCancelsInPairPrediction) {
  MDParams p = bed_params(20.0, 100.0, 0.0, 0.0, 1.0, 0.0);
  p.collision.law = RestitutionLaw::constant;
  MDState s;
  s.grains = {grain(5.0, 10.0, 50.0, 0.5, 0.0, 3.0), grain(8.0, 10.0, 50.0, -0.5, 0.0, 3.0)};
  Simulation sim(p, s);
  sim.advance_to(2.0 - 1e-9);
  EXPECT_EQ(sim.counters().grain_collisions, 0u);
  sim.advance_to(2.0 + 1e-9);
  EXPECT_EQ(sim.counters().grain_collisions, 1u);
  // The stop lies 1e-9 after the impact at v_z = 1: the height is off by 1e-9 (tolerance 10 times).
  EXPECT_NEAR(sim.grains()[0].r.z(), 50.0 + 3.0 * 2.0 - 2.0, 1e-8);
}

// A grain dropped from rest at height h on a still plate with e = 1 comes back to h, bouncing
// with period 2 sqrt(2 (h - 1/2)).
TEST(MdBasic, ElasticBounceOnStillPlateReturnsToHeight) {
  MDParams p = bed_params(10.0, 100.0, 0.0, 0.0, 1.0, 0.0);
  p.collision.law = RestitutionLaw::constant;
  const double h = 10.5;
  MDState s;
  s.grains = {grain(5.0, 5.0, h, 0.0, 0.0, 0.0)};
  Simulation sim(p, s);
  const double period = 2.0 * std::sqrt(2.0 * (h - 0.5));
  for (int k = 1; k <= 20; ++k) {
    sim.advance_to(k * period);
    EXPECT_NEAR(sim.grains()[0].r.z(), h, 1e-9) << "bounce " << k;
    EXPECT_NEAR(sim.grains()[0].v.z(), 0.0, 1e-9);
  }
  EXPECT_EQ(sim.counters().plate_collisions, 20u);
  EXPECT_NEAR(test::total_energy(sim), h, 1e-12);
}

// Constant e: the height above the contact level falls as e^(2k) after k bounces.
TEST(MdBasic, InelasticBounceLosesEnergyGeometrically) {
  MDParams p = bed_params(10.0, 100.0, 0.0, 0.0, 0.8, 0.0);
  p.collision.law = RestitutionLaw::constant;
  const double h0 = 10.0;  // above the contact level z = 1/2
  MDState s;
  s.grains = {grain(5.0, 5.0, h0 + 0.5, 0.0, 0.0, 0.0)};
  Simulation sim(p, s);
  // Apex times: t_k = T0/2 + sum of full flights; flight k has duration 2 e^k sqrt(2 h0).
  const double v0 = std::sqrt(2.0 * h0);
  double t = v0;  // first impact
  for (int k = 1; k <= 10; ++k) {
    const double vk = std::pow(0.8, k) * v0;
    sim.advance_to(t + vk);  // apex after impact k
    EXPECT_NEAR(sim.grains()[0].r.z() - 0.5, h0 * std::pow(0.8, 2 * k), 1e-9) << k;
    t += 2.0 * vk;
  }
  EXPECT_NEAR(test::total_energy(sim) - (h0 + 0.5),
              test::budget_balance(sim.budget()), 1e-12);
}

TEST(MdBasic, RejectsOverlapAndGrainsOutsideTheBox) {
  const MDParams p = cube_params(10.0);
  MDState s;
  s.grains = {grain(3.0, 5.0, 5.0, 0, 0, 0), grain(3.9, 5.0, 5.0, 0, 0, 0)};
  EXPECT_THROW(Simulation(p, s), std::invalid_argument);
  s.grains = {grain(3.0, 5.0, 5.0, 0, 0, 0), grain(10.0, 5.0, 5.0, 0, 0, 0)};
  EXPECT_THROW(Simulation(p, s), std::invalid_argument);
  MDParams b = bed_params(10.0, 20.0, 1.0, 2.0, 0.9, 0.0);
  s.grains = {grain(3.0, 5.0, 0.2, 0, 0, 0)};  // below the plate surface (plate at 0 at t = 0)
  EXPECT_THROW(Simulation(b, s), std::invalid_argument);
  s.grains = {grain(3.0, 5.0, 19.7, 0, 0, 0)};  // above the lid
  EXPECT_THROW(Simulation(b, s), std::invalid_argument);
  s.grains = {grain(3.0, 5.0, 5.0, 0, 0, 0)};
  s.grains[0].w = Vec3(1, 0, 0);  // spin with mu = 0
  EXPECT_THROW(Simulation(b, s), std::invalid_argument);
  // A round-off overlap is accepted.
  s.grains = {grain(3.0, 5.0, 5.0, 0, 0, 0), grain(4.0 - 1e-12, 5.0, 5.0, 0, 0, 0)};
  EXPECT_NO_THROW(Simulation(p, s));
  try {
    s.grains = {grain(3.0, 5.0, 5.0, 0, 0, 0), grain(3.5, 5.0, 5.0, 0, 0, 0)};
    Simulation sim(p, s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
}

// A grain reaching the lid is reflected elastically (smooth): energy conserved.
TEST(MdBasic, LidReflects) {
  MDParams p = bed_params(10.0, 10.0, 0.0, 0.0, 1.0, 0.0);
  p.collision.law = RestitutionLaw::constant;
  MDState s;
  s.grains = {grain(5.0, 5.0, 5.0, 0.3, 0.1, 5.0)};
  Simulation sim(p, s);
  const double e0 = test::total_energy(sim);
  sim.advance_to(50.0);
  EXPECT_GT(sim.counters().lid_collisions, 5u);
  EXPECT_NEAR(test::total_energy(sim), e0, 1e-11);
  EXPECT_LE(sim.grains()[0].r.z(), 9.5 + 1e-9);
}

// The TC collapse guard: a collision within tc of either grain's previous one is elastic (and
// counted); the same collision without a recent one loses (1 - e^2)/4 of v_n^2 (unit masses).
TEST(MdBasic, TcGuardMakesRecentCollidersElastic) {
  for (const bool recent : {true, false}) {
    MDParams p = test::cube_params(10.0, 0.5);
    p.tc = 1.0;
    MDState s;
    // Head-on at unit speed, a gap of one diameter: they meet at t = 0.5.
    s.grains = {grain(4.0, 5.0, 5.0, 1.0, 0.0, 0.0), grain(6.0, 5.0, 5.0, -1.0, 0.0, 0.0)};
    s.last_collision = {recent ? 0.0 : -std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
    Simulation sim(p, s);
    sim.advance_to(1.0);  // well before they meet again through the periodic sides
    ASSERT_EQ(sim.counters().grain_collisions, 1u) << recent;
    EXPECT_EQ(sim.counters().tc_elastic, recent ? 1u : 0u);
    const double ke = recent ? 1.0 : 1.0 - 0.25 * (1.0 - 0.25) * 4.0;  // v_n = 2: loss (1 - e^2) v_n^2 / 4
    EXPECT_NEAR(sim.kinetic_energy(), ke, 1e-14) << recent;
    EXPECT_NEAR(sim.budget().dissipated_grain, 1.0 - ke, 1e-14) << recent;
    EXPECT_NEAR(sim.grains()[0].v.x(), recent ? -1.0 : -0.5, 1e-14) << recent;
  }
}

}  // namespace
}  // namespace shaker::md
