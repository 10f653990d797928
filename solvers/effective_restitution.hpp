// Friction in the smooth-sphere closures through an effective normal restitution e_eff
// (docs/hydro.md §3).

// walton_effective_restitution: the Walton rule (core/collision.hpp, with its velocity-dependent
// e and Coulomb/sticking beta) averaged over Maxwellian collisions at translational temperature
// T, with the rotational temperature in collisional balance (the collisions neither feed nor
// drain the rotational energy on average, as in a steady state where only translation is
// driven). e_eff is then defined by equal translational dissipation:
//   (1 - e_eff^2) <g_n^2> / 4 = <-dE_tr>     (collision-weighted averages, g_n the approach speed).
// For constant beta it reduces to the closed form of Huthmann & Zippelius / Luding et al.:
//   1 - e_eff^2 = 4 (A - B^2/C)   (docs/physics.md §8).
//
// restitution_from_cooling_run: calibration from an MD cooling run (periodic_cube output of
// `shaker run`): the late-time translational temperature is fitted with Haff's law,
// 1/sqrt(T) = 1/sqrt(T(t1)) + (t - t1)/t0 in units of tau0, and e_eff solves
//   (1 - e^2)(1 + 3 a2(e)/16) = 6 / t0.
// The rough gas's homogeneous cooling state has its own T_rot/T_tr, not the balance value of the
// first law: the two calibrations differ, and docs/hydro.md §3 says when to use which.
#pragma once
#include <string>

#include "core/collision.hpp"

namespace shaker::hydro {

struct WaltonAverage {
  double restitution = 1.0;       // e_eff
  double rotational_ratio = 0.0;  // T_rot / T_tr in collisional balance (0 for smooth grains)
};
WaltonAverage walton_effective_restitution(const CollisionParams& walton, double temperature);

// (1 - e^2)(1 + 3 a2(e)/16): Haff's cooling factor, t0 = 6 / haff_factor(e) in tau0.
double haff_factor(double e);
// Inverse of haff_factor on [0, 1]; throws std::invalid_argument when out of its range.
double restitution_from_haff_factor(double factor);

struct CoolingCalibration {
  double restitution = 1.0;
  double t0 = 0;         // fitted Haff time, tau0 units
  double fit_from = 0;   // start of the fitted window (tau0)
  int points = 0;
};
// Throws InputError (file, key "hydro.cooling_file") when the file is not a usable cooling run.
CoolingCalibration restitution_from_cooling_run(const std::string& path);

}  // namespace shaker::hydro
