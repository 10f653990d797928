// Units: the paper's units against sigma = m = g = 1, and the drive figures of the paper's cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/units.hpp"

using shaker::Units;

TEST(Units, ScalesFromSigmaAndG) {
  const Units u(165e-6, 9.81);
  EXPECT_NEAR(u.velocity_unit(), std::sqrt(9.81 * 165e-6), 1e-15);
  EXPECT_NEAR(u.time_unit(), std::sqrt(165e-6 / 9.81), 1e-15);
  // docs/physics.md §1: sqrt(g sigma) = 0.0402 m/s for sigma = 165 um.
  EXPECT_NEAR(u.velocity_unit(), 0.0402, 5e-5);
  EXPECT_DOUBLE_EQ(u.seconds_from_time(u.time_from_seconds(0.37)), 0.37);
  EXPECT_DOUBLE_EQ(u.velocity_from_ms(u.velocity_to_ms(3.5)), 3.5);
}

TEST(Units, PaperReferenceDrive) {
  // A = 3 sigma, f = 169 Hz: V_max = 0.55 m/s... the paper quotes 0.55 m/s and a_max = 60 g.
  const Units u(165e-6, 9.81);
  const auto d = shaker::drive_figures(u, 3.0, 169.0);
  EXPECT_NEAR(d.v_max_ms, 2 * std::numbers::pi * 169.0 * 3 * 165e-6, 1e-12);
  EXPECT_NEAR(d.v_max_ms, 0.525, 0.03);  // the paper rounds to 0.55
  EXPECT_NEAR(d.a_max_over_g, 56.9, 4.0);  // the paper rounds to 60 g
  // omega in internal units times the time unit is 2 pi f.
  EXPECT_NEAR(d.omega / u.time_unit(), 2 * std::numbers::pi * 169.0, 1e-9);
  // a_max/g is A omega^2 in internal units (g = 1).
  EXPECT_NEAR(d.a_max_over_g, 3.0 * d.omega * d.omega, 1e-9);
  EXPECT_NEAR(d.period * d.omega, 2 * std::numbers::pi, 1e-12);
}

TEST(Units, RejectsNonPositive) {
  EXPECT_THROW(Units(0.0, 9.81), std::invalid_argument);
  EXPECT_THROW(Units(1e-4, -1.0), std::invalid_argument);
  EXPECT_THROW(Units(NAN, 9.81), std::invalid_argument);
}
