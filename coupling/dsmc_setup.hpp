// From a scene (paper units) to the DSMC's parameters and initial state (internal units), the
// DSMC's twin of md_setup. The [dsmc] keys are read from the scene's DsmcSection (scene units).
#pragma once
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "kinetic/simulation.hpp"

namespace shaker {

// Defaults of the knobs whose default depends on the geometry.
inline constexpr double kDefaultBedStepPeriods = 0.02;  // 50 steps per plate period
inline constexpr double kDefaultCubeStepTau0 = 0.05;
inline constexpr double kDefaultBedCellHeight = 0.5;
inline constexpr double kDefaultCubeCellMeanFreePaths = 0.25;

// The DSMC's parameters from the scene, its [dsmc] section included.
kinetic::DsmcParams dsmc_params(const Scene& s);
// kinetic::check_knobs for the scene's DSMC parameters (mode dsmc), or the hybrid's band check
// (mode hybrid: hybrid_warnings, coupling/hybrid_setup.hpp); empty for other modes. One sentence per warning, for `shaker check`.
std::vector<std::string> knob_warnings(const Scene& s);
// Initial simulators: with weight 1 exactly MD's initial grains (md_initial_state), so both
// solvers start from the same state; otherwise round(count / weight) simulators, vibrated_bed in
// the same layers above the plate, periodic_cube uniform, with Maxwellian velocities at T0 = 1
// (rescaled exactly), rough spins at temperature_ratio. Deterministic in scene.seed.
kinetic::DsmcState dsmc_initial_state(const Scene& s, const kinetic::DsmcParams& p);
// periodic_cube: the initial collision frequency omega0 = 4 sqrt(pi) g0 n sigma^2 sqrt(T0) with
// g0 = 1 (Boltzmann) or Carnahan-Starling (Enskog, dsmc.collision), so that t = tau / omega0.
double dsmc_cube_collision_frequency(const Scene& s);

}  // namespace shaker
