// Builds DSMC parameters and an initial state from a scene and its [dsmc] section.
#include "coupling/dsmc_setup.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "core/units.hpp"
#include "coupling/hybrid_setup.hpp"
#include "coupling/md_setup.hpp"
#include "kinetic/knob_check.hpp"

namespace shaker {

namespace {

kinetic::CollisionModel collision_model(const DsmcSection& d) {
  return d.collision == DsmcSection::Collision::enskog ? kinetic::CollisionModel::enskog
                                                       : kinetic::CollisionModel::boltzmann;
}

}  // namespace

double dsmc_cube_collision_frequency(const Scene& s) {
  const double w = s.box.width;
  const double n = static_cast<double>(s.grains.count) / (w * w * w);
  const double g0 = collision_model(s.dsmc) == kinetic::CollisionModel::enskog
                        ? carnahan_starling_g0(n * std::numbers::pi / 6.0)
                        : 1.0;
  return 4.0 * std::sqrt(std::numbers::pi) * g0 * n;
}

std::vector<std::string> knob_warnings(const Scene& s) {
  if (s.scene.mode == Mode::hybrid && s.scene.geometry == GeometryKind::vibrated_bed) return hybrid_warnings(s);
  if (s.scene.mode != Mode::dsmc) return {};
  return kinetic::check_knobs(dsmc_params(s), static_cast<double>(s.grains.count)).warnings;
}

kinetic::DsmcParams dsmc_params(const Scene& s) {
  const DsmcSection& k = s.dsmc;
  kinetic::DsmcParams p;
  p.collision = s.collision();
  p.width_x = p.width_y = s.box.width;
  p.seed = s.scene.seed;
  p.rest_speed = s.md.rest_speed;
  p.model = collision_model(k);
  p.enskog_density = k.enskog_density == DsmcSection::EnskogDensity::cell ? kinetic::EnskogDensity::cell
                                                                          : kinetic::EnskogDensity::layer;
  p.weight = k.weight;
  p.subcell_simulators = k.subcell_simulators;
  p.cell_width = k.cell_width;
  if (s.scene.geometry == GeometryKind::vibrated_bed) {
    const Units u(s.grains.diameter, s.scene.gravity);
    p.geometry = kinetic::Geometry::vibrated_bed;
    p.height = s.box.height;
    p.gravity = 1.0;
    p.plate.amplitude = s.plate.amplitude;
    p.plate.omega = u.omega_from_hz(s.plate.frequency);
    const double period = 2.0 * std::numbers::pi / p.plate.omega;
    p.time_step = (k.time_step > 0.0 ? k.time_step : kDefaultBedStepPeriods) * period;
    p.cell_height = k.cell_height > 0.0 ? k.cell_height : kDefaultBedCellHeight;
  } else {
    p.geometry = kinetic::Geometry::periodic_cube;
    p.height = s.box.width;
    p.gravity = 0.0;
    const double omega0 = dsmc_cube_collision_frequency(s);
    p.time_step = (k.time_step > 0.0 ? k.time_step : kDefaultCubeStepTau0) / omega0;
    const double w = s.box.width;
    const double n = static_cast<double>(s.grains.count) / (w * w * w);
    const double g0 = p.model == kinetic::CollisionModel::enskog
                          ? carnahan_starling_g0(n * std::numbers::pi / 6.0)
                          : 1.0;
    const double lambda0 = 1.0 / (std::sqrt(2.0) * std::numbers::pi * n * g0);
    p.cell_height = k.cell_height > 0.0 ? k.cell_height : kDefaultCubeCellMeanFreePaths * lambda0;
  }
  return p;
}

kinetic::DsmcState dsmc_initial_state(const Scene& s, const kinetic::DsmcParams& p) {
  kinetic::DsmcState st;
  if (p.weight == 1.0) {
    const md::MDParams mp = md_params(s);
    md::MDState ms = md_initial_state(s, mp);
    st.time = ms.time;
    st.grains = std::move(ms.grains);
    return st;
  }
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(s.scene.seed));
  const auto n = static_cast<std::size_t>(std::llround(static_cast<double>(s.grains.count) / p.weight));
  st.grains.resize(n);
  const bool bed = p.geometry == kinetic::Geometry::vibrated_bed;
  // Vibrated bed: the grains' layers at random close packing above the plate's top position.
  const double z0 = p.plate.amplitude + 0.5;
  const double depth = static_cast<double>(s.grains.count) * (std::numbers::pi / 6.0) / 0.64 /
                       (p.width_x * p.width_y);
  Vec3 mean = Vec3::Zero();
  for (auto& g : st.grains) {
    const double u = gsl_rng_uniform(rng.get());
    g.r = Vec3(gsl_rng_uniform(rng.get()) * p.width_x, gsl_rng_uniform(rng.get()) * p.width_y,
               bed ? z0 + u * std::max(depth, 1.0) : u * p.height);
    for (int c = 0; c < 3; ++c) g.v[c] = gsl_ran_gaussian_ziggurat(rng.get(), bed ? std::sqrt(0.1) : 1.0);
    mean += g.v;
  }
  if (!bed) {
    mean /= static_cast<double>(n);
    double t = 0.0;
    for (auto& g : st.grains) {
      g.v -= mean;
      t += g.v.squaredNorm();
    }
    const double scale = 1.0 / std::sqrt(t / (3.0 * static_cast<double>(n)));
    for (auto& g : st.grains) g.v *= scale;
    if (p.collision.rough() && s.grains.temperature_ratio > 0) {
      const double sd = std::sqrt(s.grains.temperature_ratio / (p.collision.K / 4.0));
      for (auto& g : st.grains)
        for (int c = 0; c < 3; ++c) g.w[c] = gsl_ran_gaussian_ziggurat(rng.get(), sd);
    }
  }
  return st;
}

}  // namespace shaker
