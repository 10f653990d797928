// Conservation laws: elastic smooth grains keep their energy (closed box under gravity with a
// still plate) and, in the periodic cube, their energy and momentum, to round-off.
#include <gtest/gtest.h>

#include <cmath>

#include "md/simulation.hpp"
#include "md_test_util.hpp"

namespace shaker::md {
namespace {

TEST(MdEnergy, ElasticGrainsUnderGravityConserveEnergy) {
  MDParams p = test::bed_params(12.0, 30.0, 0.0, 0.0, 1.0, 0.0);
  p.collision.law = RestitutionLaw::constant;
  p.tc = 0.0;  // nothing to guard against with e = 1
  const MDState s = test::lattice_state(600, 12.0, 12.0, 0.6, 29.0, 1.1, 2.0, 0.0, 11);
  Simulation sim(p, s);
  const double e0 = test::total_energy(sim);
  // A fixed amount of work (about 4e6 events), checked every 20 time units.
  double t = 0.0;
  double worst = 0.0;
  while (t < 1000.0) {
    t += 20.0;
    sim.advance_to(t);
    worst = std::max(worst, std::fabs(test::total_energy(sim) - e0) / e0);
    // Round-off: a few ulps (1e-16) per event over 4e6 events, summed as a random walk or worse.
    ASSERT_LT(worst, 1e-9) << "t = " << t;
  }
  const Counters& c = sim.counters();
  EXPECT_GT(c.events, 1'000'000u);
  // A still plate does no work; what is booked is the round-off of putting grains found a hair
  // (< 1e-12) below the surface back onto it.
  EXPECT_LT(std::fabs(sim.budget().injected), 1e-10 * e0);
  EXPECT_EQ(sim.budget().dissipated_grain, 0.0);
  EXPECT_EQ(c.repairs, 0u);
  std::printf("elastic bed: %llu events, %llu collisions, %llu plate, t = %g, rel. drift %.2e\n",
              static_cast<unsigned long long>(c.events),
              static_cast<unsigned long long>(c.grain_collisions),
              static_cast<unsigned long long>(c.plate_collisions), t, worst);
}

TEST(MdEnergy, ElasticPeriodicGasConservesEnergyAndMomentum) {
  const double L = 14.0;
  const MDParams p = test::cube_params(L);
  MDState s = test::lattice_state(1000, L, L, 0.5, L - 0.5, 1.4, 1.0, 0.0, 3);
  Simulation sim(p, s);
  Vec3 p0 = Vec3::Zero();
  for (const GrainState& g : sim.grains()) p0 += g.v;
  const double e0 = sim.kinetic_energy();
  sim.advance_to(200.0);
  Vec3 p1 = Vec3::Zero();
  for (const GrainState& g : sim.grains()) p1 += g.v;
  EXPECT_GT(sim.counters().grain_collisions, 300'000u);
  EXPECT_NEAR(sim.kinetic_energy(), e0, 1e-10 * e0);
  EXPECT_LT((p1 - p0).norm(), 1e-10 * std::sqrt(2.0 * e0));
  for (const GrainState& g : sim.grains()) {
    EXPECT_GE(g.r.minCoeff(), 0.0);
    EXPECT_LT(g.r.maxCoeff(), L);
  }
}

// Rough elastic grains (e = 1, beta0 = 1, mu huge) conserve translational plus rotational energy
// and linear momentum.
TEST(MdEnergy, PerfectlyRoughElasticGasConservesEnergy) {
  const double L = 10.0;
  MDParams p = test::cube_params(L, 1.0, 1e6);
  p.collision.beta0 = 1.0;
  p.tc = 0.0;
  MDState s = test::lattice_state(400, L, L, 0.5, L - 0.5, 1.3, 1.0, 2.0, 5);
  Simulation sim(p, s);
  const double e0 = sim.kinetic_energy() + sim.rotational_energy();
  sim.advance_to(100.0);
  EXPECT_GT(sim.counters().grain_collisions, 50'000u);
  EXPECT_NEAR(sim.kinetic_energy() + sim.rotational_energy(), e0, 1e-10 * e0);
  EXPECT_LT(sim.budget().dissipated_grain, 1e-10 * e0);
}

}  // namespace
}  // namespace shaker::md
