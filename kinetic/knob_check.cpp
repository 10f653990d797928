// A-priori knob check of a DSMC run (time step, cells, simulators per cell).
#include "kinetic/knob_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "kinetic/collision_sampling.hpp"
#include "kinetic/enskog_chi.hpp"

namespace shaker::kinetic {

namespace {
constexpr double kPi = std::numbers::pi;

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// Mean free time and path of a gas of number density n at temperature T (per degree of freedom).
void kinetic_scales(double n, double T, bool enskog, double& tau, double& lambda) {
  const double chi = enskog ? carnahan_starling_chi(n * kPi / 6.0) : 1.0;
  tau = 1.0 / (4.0 * std::sqrt(kPi) * n * chi * std::sqrt(T));
  lambda = 1.0 / (std::sqrt(2.0) * kPi * n * chi);
}
}  // namespace

KnobReport check_knobs(const DsmcParams& p, double grains) {
  KnobReport r;
  r.simulators = grains / p.weight;
  const bool enskog = p.model == CollisionModel::enskog;
  const double dt = p.time_step;
  const double area = p.width_x * p.width_y;
  // cell_width = 0: whole layers (one column); their width is not a resolution limit in a
  // laterally homogeneous state, so only the height is checked against the mean free path then.
  const bool columns = p.cell_width > 0.0;
  const double nx = columns ? std::max(1.0, std::round(p.width_x / p.cell_width)) : 1.0;
  const double ny = columns ? std::max(1.0, std::round(p.width_y / p.cell_width)) : 1.0;
  const double cw = std::max(p.width_x / nx, p.width_y / ny);
  if (p.geometry == Geometry::periodic_cube) {
    const double n = grains / (area * p.height);
    kinetic_scales(n, 1.0, enskog, r.collision_time, r.mean_free_path);
    const double nz = std::max(1.0, std::round(p.height / p.cell_height));
    const double ch = p.height / nz;
    r.dt_over_collision_time = dt / r.collision_time;
    r.simulators_per_cell = r.simulators / (nx * ny * nz);
    if (r.dt_over_collision_time > kCoarseStepFraction)
      r.warnings.push_back(fmt("dsmc.time_step is %.3g initial mean free times (> %.2g): the step is "
                               "coarse for the collision time; decrease dsmc.time_step",
                               r.dt_over_collision_time, kCoarseStepFraction));
    if ((columns ? std::max(cw, ch) : ch) > kCoarseCellFraction * r.mean_free_path)
      r.warnings.push_back(fmt("cells are %.3g x %.3g sigma but the mean free path is %.3g sigma: "
                               "decrease dsmc.cell_width / dsmc.cell_height",
                               cw, ch, r.mean_free_path));
  } else {
    const double period = p.plate.omega > 0.0 ? 2.0 * kPi / p.plate.omega : 0.0;
    const double vmax = p.plate.amplitude * p.plate.omega;
    const double g = p.gravity > 0.0 ? p.gravity : 1.0;
    const double n_bottom = kBedBottomVolumeFraction * 6.0 / kPi;
    const double T_bottom = std::max(kBedBottomTemperature * vmax * vmax, 1e-300);
    kinetic_scales(n_bottom, T_bottom, enskog, r.collision_time, r.mean_free_path);
    r.scale_height = kBedSteadyTemperature * vmax * vmax / g;
    r.dt_over_collision_time = vmax > 0.0 ? dt / r.collision_time : 0.0;
    r.dt_over_period = period > 0.0 ? dt / period : 0.0;
    r.simulators_per_cell = n_bottom * (p.width_x / nx) * (p.width_y / ny) * p.cell_height / p.weight;
    if (period > 0.0 && r.dt_over_period > 0.02)
      r.warnings.push_back(fmt("dsmc.time_step is %.3g plate periods (> 0.02): the plate's motion is "
                               "not resolved; decrease dsmc.time_step", r.dt_over_period));
    if (vmax > 0.0 && r.dt_over_collision_time > kCoarseStepFraction)
      r.warnings.push_back(fmt("dsmc.time_step is %.3g mean free times of the fluidised bottom layer "
                               "(estimated, > %.2g): collisions near the plate are under-resolved; "
                               "decrease dsmc.time_step", r.dt_over_collision_time, kCoarseStepFraction));
    if (vmax > 0.0 && p.cell_height > 0.1 * r.scale_height)
      r.warnings.push_back(fmt("dsmc.cell_height %.3g sigma exceeds a tenth of the estimated "
                               "gravitational scale height %.3g sigma; decrease dsmc.cell_height",
                               p.cell_height, r.scale_height));
    if (enskog && p.cell_height > 0.5)
      r.warnings.push_back(fmt("dsmc.cell_height %.3g sigma > 0.5 sigma: Enskog's partner one diameter "
                               "away is not resolved in height; decrease dsmc.cell_height",
                               p.cell_height));
  }
  if (r.simulators_per_cell < 2.0)
    // (dsmc.weight, the other remedy, is fixed at 1 in scenes for now: scene_check.cpp)
    r.warnings.push_back(fmt("about %.3g simulators per cell (in the densest region): collision "
                             "sampling is noisy and pairs repeat; use larger cells (dsmc.cell_height, "
                             "dsmc.cell_width)", r.simulators_per_cell));
  return r;
}

}  // namespace shaker::kinetic
