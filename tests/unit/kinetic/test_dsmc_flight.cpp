// Free flight of single simulators against closed forms: parabolas, elastic bounces on a still
// plate and on the lid, the oscillating plate (no contact missed, exact energy bookkeeping), the
// resting mode and its departure phase.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "kinetic/free_flight.hpp"
#include "dsmc_test_util.hpp"

namespace shaker::kinetic {
namespace {

FlightContext context(double A, double omega, double e0, double mu = 0.0) {
  FlightContext c;
  c.width_x = c.width_y = 10.0;
  c.height = 100.0;
  c.gravity = 1.0;
  c.plate.amplitude = A;
  c.plate.omega = omega;
  c.collision.e0 = e0;
  c.collision.law = RestitutionLaw::constant;
  c.collision.mu = mu;
  return c;
}

Particle particle(double x, double y, double z, double vx, double vy, double vz) {
  Particle p;
  p.r = Vec3(x, y, z);
  p.v = Vec3(vx, vy, vz);
  return p;
}

double energy(const Particle& p) { return 0.5 * p.v.squaredNorm() + p.r.z(); }

TEST(DsmcFlight, ParabolaAndPeriodicWrap) {
  const FlightContext c = context(0.0, 0.0, 1.0);
  Particle p = particle(9.5, 0.25, 50.0, 2.0, -1.0, 3.0);
  FlightTally t;
  fly_bed(c, p, nullptr, 0.0, 1.0, t);
  EXPECT_NEAR(p.r.x(), 1.5, 1e-14);   // 11.5 wrapped
  EXPECT_NEAR(p.r.y(), 9.25, 1e-14);  // -0.75 wrapped
  EXPECT_NEAR(p.r.z(), 52.5, 1e-13);
  EXPECT_NEAR(p.v.z(), 2.0, 1e-14);
  EXPECT_EQ(t.plate_collisions, 0u);
}

// Dropped from rest at height h above contact on a still elastic plate: contact after sqrt(2h),
// back at the top after 2 sqrt(2h), with the speed reversed at the plate.
TEST(DsmcFlight, ElasticBounceOnAStillPlate) {
  const FlightContext c = context(0.0, 0.0, 1.0);
  const double h = 2.0;
  Particle p = particle(1, 1, 0.5 + h, 0, 0, 0);
  FlightTally t;
  const double T = 2.0 * std::sqrt(2.0 * h);
  fly_bed(c, p, nullptr, 0.0, T, t);
  EXPECT_EQ(t.plate_collisions, 1u);
  EXPECT_NEAR(p.r.z(), 0.5 + h, 1e-12);
  EXPECT_NEAR(p.v.z(), 0.0, 1e-12);
  EXPECT_NEAR(t.injected.value(), 0.0, 1e-15);
  EXPECT_NEAR(t.dissipated_plate.value(), 0.0, 1e-15);
}

// The lid at height 100 (centre at 99.5): a grain rising at 10 from 98 reaches it at
// t = (10 - sqrt(100 - 3)) and comes back down symmetric about the reflection.
TEST(DsmcFlight, ElasticLid) {
  const FlightContext c = context(0.0, 0.0, 1.0);
  Particle p = particle(1, 1, 98.0, 0, 0, 10.0);
  FlightTally t;
  const double tl = 10.0 - std::sqrt(97.0);
  fly_bed(c, p, nullptr, 0.0, 2.0 * tl, t);
  EXPECT_EQ(t.lid_collisions, 1u);
  EXPECT_NEAR(p.r.z(), 98.0, 1e-12);
  EXPECT_NEAR(p.v.z(), -10.0, 1e-12);
}

// Inelastic plate (constant e): the bounce heights fall by e^2; the energy lost is the plate-frame
// loss (1 - e^2) v^2 / 2 per impact and the budget closes exactly.
TEST(DsmcFlight, InelasticStillPlateBudget) {
  const FlightContext c = context(0.0, 0.0, 0.8);
  Particle p = particle(1, 1, 3.5, 0, 0, 0);
  FlightTally t;
  const double e0 = energy(p);
  fly_bed(c, p, nullptr, 0.0, 3.0 * std::sqrt(6.0), t);
  EXPECT_GE(t.plate_collisions, 2u);
  EXPECT_NEAR(energy(p) - e0, t.injected.value() - t.dissipated_plate.value(), 1e-13);
  EXPECT_NEAR(t.injected.value(), 0.0, 1e-15);
}

// Oscillating plate (the paper's forcing): thousands of bounces of a rough grain. Checks that the
// grain never ends a step inside the plate (no contact missed), and that the energy bookkeeping
// (plate work minus plate-frame losses) equals the change of mechanical energy to round-off.
TEST(DsmcFlight, OscillatingPlateNeverMissesAContact) {
  const double omega = test::reference_omega();
  FlightContext c = context(3.0, omega, 0.9, 0.5);
  c.collision.law = RestitutionLaw::walton;
  Particle p = particle(5, 5, 4.0, 0.3, -0.2, 0.0);
  Vec3 w(1.0, -2.0, 0.5);
  FlightTally t;
  const double inertia = c.collision.K / 4.0;
  const double e0 = energy(p) + 0.5 * inertia * w.squaredNorm();
  const double dt = 2.0 * std::numbers::pi / omega / 200.0;
  for (int k = 0; k < 20000; ++k) {
    fly_bed(c, p, &w, k * dt, (k + 1) * dt, t);
    const double gap = p.r.z() - 0.5 - c.plate.z((k + 1) * dt);
    ASSERT_GE(gap, -1e-9) << "step " << k;
  }
  EXPECT_GT(t.plate_collisions, 20u);
  const double e1 = energy(p) + 0.5 * inertia * w.squaredNorm();
  EXPECT_NEAR(e1 - e0, t.injected.value() - t.dissipated_plate.value(), 1e-10 * (1.0 + t.injected.value()));
}

// The step splitting of the flight is exact: one flight over [0, T] equals many short ones.
TEST(DsmcFlight, SplitFlightsAgree) {
  const double omega = test::reference_omega();
  const FlightContext c = context(3.0, omega, 1.0);
  Particle a = particle(5, 5, 10.0, 0.1, 0.0, 0.0), b = a;
  FlightTally ta, tb;
  const double T = 10.0;
  fly_bed(c, a, nullptr, 0.0, T, ta);
  for (int k = 0; k < 1000; ++k) fly_bed(c, b, nullptr, k * T / 1000, (k + 1) * T / 1000, tb);
  EXPECT_EQ(ta.plate_collisions, tb.plate_collisions);
  EXPECT_NEAR(a.r.z(), b.r.z(), 1e-9);
  EXPECT_NEAR(a.v.z(), b.v.z(), 1e-9);
}

// A grain with a tiny upward speed on a still, inelastic plate settles into the resting mode
// (rather than an endless sequence of ever smaller bounces) and then rides still.
TEST(DsmcFlight, SettlesIntoRestOnAStillPlate) {
  FlightContext c = context(0.0, 0.0, 0.5);
  c.rest_speed = 1e-6;
  Particle p = particle(1, 1, 0.5, 0, 0, 1e-3);
  FlightTally t;
  fly_bed(c, p, nullptr, 0.0, 1.0, t);
  EXPECT_EQ(p.resting, 1);
  EXPECT_EQ(t.rest_starts, 1u);
  EXPECT_EQ(p.r.z(), 0.5);
  EXPECT_EQ(p.v.z(), 0.0);
  fly_bed(c, p, nullptr, 1.0, 2.0, t);
  EXPECT_EQ(p.resting, 1);
  EXPECT_EQ(p.r.z(), 0.5);
}

// On a plate with Gamma = A omega^2 / g > 1 a resting grain leaves when the plate's acceleration
// falls below -g: sin(omega t) = 1/Gamma on the rising branch, with the plate's velocity then.
TEST(DsmcFlight, RestingGrainDepartsAtTheRightPhase) {
  const double omega = 2.0, A = 1.0;  // Gamma = 4
  const FlightContext c = context(A, omega, 0.5);
  const double t_dep = std::asin(0.25) / omega;
  EXPECT_NEAR(plate_departure_time(c.plate, 1.0, 0.0), t_dep, 1e-12);
  EXPECT_GE(plate_gap_curvature(c.plate, 1.0, plate_departure_time(c.plate, 1.0, 0.0)), 0.0);
  Particle p = particle(1, 1, c.plate.z(0.0) + 0.5, 0, 0, c.plate.vz(0.0));
  p.resting = 1;
  FlightTally t;
  const double e0 = energy(p);
  fly_bed(c, p, nullptr, 0.0, t_dep * 0.999, t);
  EXPECT_EQ(p.resting, 1);
  EXPECT_NEAR(energy(p) - e0, t.injected.value(), 1e-13);
  fly_bed(c, p, nullptr, t_dep * 0.999, t_dep + 1e-3, t);
  EXPECT_EQ(p.resting, 0);
  // Free since t_dep with v = A omega cos(omega t_dep).
  // (Tolerances: the departure time is found to 1e-12, above; times the plate's acceleration and
  // velocity, well below 1e-8.)
  const double v0 = A * omega * std::cos(omega * t_dep), tau = 1e-3;
  EXPECT_NEAR(p.v.z(), v0 - tau, 1e-8);
  EXPECT_NEAR(p.r.z(), c.plate.z(t_dep) + 0.5 + v0 * tau - 0.5 * tau * tau, 1e-8);
}

// A resting grain kicked downwards by a collision (v_z below the plate's) hits the plate at once.
TEST(DsmcFlight, RestingGrainPushedIntoThePlateRebounds) {
  const FlightContext c = context(0.0, 0.0, 1.0);
  Particle p = particle(1, 1, 0.5, 0, 0, 0);
  p.resting = 1;
  p.v.z() = -2.0;
  FlightTally t;
  fly_bed(c, p, nullptr, 0.0, 0.1, t);
  EXPECT_EQ(t.plate_collisions, 1u);
  EXPECT_EQ(p.resting, 0);
  EXPECT_NEAR(p.v.z(), 2.0 - 0.1, 1e-12);
}

TEST(DsmcFlight, CubeFlightWraps) {
  Particle p = particle(0.5, 9.9, 5.0, -1.0, 0.2, 0.0);
  fly_cube(p, 1.0, 10.0, 10.0, 10.0);
  EXPECT_NEAR(p.r.x(), 9.5, 1e-14);
  EXPECT_NEAR(p.r.y(), 0.1, 1e-13);
  EXPECT_DOUBLE_EQ(wrap_periodic(-1e-18, 10.0), 0.0);
  EXPECT_LT(wrap_periodic(10.0, 10.0), 10.0);
}

}  // namespace
}  // namespace shaker::kinetic
