// A-priori check of the DSMC knobs against the scene (for `shaker check`): time step against the
// collision time and the plate period, cells against the mean free path and the gravitational
// scale height, simulators per cell. The run itself measures the same criteria cell by cell
// (Counters::coarse_*); this check uses the scene's own figures only.
#pragma once
#include <string>
#include <vector>

#include "kinetic/dsmc_params.hpp"

namespace shaker::kinetic {

struct KnobReport {
  double simulators = 0.0;           // grains / weight
  double collision_time = 0.0;       // reference mean free time 1/omega (internal units)
  double mean_free_path = 0.0;       // reference mean free path (sigma)
  double scale_height = 0.0;         // vibrated_bed: estimated T/g of the steady region (sigma)
  double dt_over_collision_time = 0.0;
  double dt_over_period = 0.0;       // vibrated_bed
  double simulators_per_cell = 0.0;  // periodic_cube: mean; vibrated_bed: in the bottom layers
  std::vector<std::string> warnings; // one sentence each, naming the [dsmc] key and a remedy
};

// grains: physical grain count (scene grains.count). periodic_cube figures are for the initial
// state (T0 = 1); vibrated_bed figures for the fluidised bottom layers (volume fraction
// kBedBottomVolumeFraction at the plate's temperature scale) and for the steady region (scale
// height), as explained in docs/dsmc.md.
KnobReport check_knobs(const DsmcParams& p, double grains);

// Reference states of the vibrated bed used by check_knobs, measured in the reference case (MD,
// docs/dsmc_results.md §4): the dense layer (nu ~ 0.1 at T ~ 6, V_max = 13.7 sqrt(g sigma)) and the steady
// region above it (T ~ 9 at 40 sigma), temperatures in units of V_max^2 = (A omega)^2.
inline constexpr double kBedBottomVolumeFraction = 0.1;
inline constexpr double kBedBottomTemperature = 0.03;   // T / V_max^2 in the dense layer
inline constexpr double kBedSteadyTemperature = 0.05;   // T / V_max^2 above the dense layer

}  // namespace shaker::kinetic
