// Builds MD parameters and a valid (overlap-free) initial state from a scene.
#include "coupling/md_setup.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "core/units.hpp"

namespace shaker {

namespace {
constexpr double kLatticeSpacing = 1.1;
constexpr double kLatticeJitter = 0.5 * (kLatticeSpacing - 1.0) * 0.999;
}  // namespace

BedLattice bed_lattice(const Scene& s) {
  BedLattice l;
  const double a = kLatticeSpacing;
  l.per_side = static_cast<std::int64_t>(std::floor(s.box.width / a));
  const double per_layer = static_cast<double>(l.per_side) * static_cast<double>(l.per_side);
  const double z0 = s.plate.amplitude + 0.5 + a;
  l.ceiling = s.box.height - 0.5;
  l.layers = per_layer > 0 ? static_cast<std::int64_t>(std::ceil(static_cast<double>(s.grains.count) / per_layer)) : 0;
  l.top = z0 + static_cast<double>(std::max<std::int64_t>(l.layers - 1, 0)) * a + kLatticeJitter;
  const double fit = std::floor((l.ceiling - kLatticeJitter - z0) / a) + 1.0;
  l.most = fit > 0 ? static_cast<std::int64_t>(std::min(fit * per_layer, 9e18)) : 0;
  return l;
}

double cube_collision_frequency(const Scene& s) {
  const double w = s.box.width;
  const double n = static_cast<double>(s.grains.count) / (w * w * w);
  const double nu = n * std::numbers::pi / 6.0;
  return 4.0 * std::sqrt(std::numbers::pi) * carnahan_starling_g0(nu) * n;
}

md::MDParams md_params(const Scene& s) {
  md::MDParams p;
  p.collision = s.collision();
  p.width_x = p.width_y = s.box.width;
  p.seed = s.scene.seed;
  p.tc = s.md.collapse_time;
  p.rest_speed = s.md.rest_speed;
  if (s.scene.geometry == GeometryKind::vibrated_bed) {
    const Units u(s.grains.diameter, s.scene.gravity);
    p.geometry = md::Geometry::vibrated_bed;
    p.height = s.box.height;
    p.gravity = 1.0;
    p.plate.amplitude = s.plate.amplitude;
    p.plate.omega = u.omega_from_hz(s.plate.frequency);
  } else {
    p.geometry = md::Geometry::periodic_cube;
    p.height = s.box.width;
    p.gravity = 0.0;
  }
  return p;
}

md::MDState md_initial_state(const Scene& s, const md::MDParams& p) {
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(s.scene.seed));
  md::MDState st;
  const auto n = static_cast<std::size_t>(s.grains.count);
  st.grains.resize(n);
  st.last_collision.assign(n, -INFINITY);
  st.resting.assign(n, 0);
  const bool rough = p.collision.rough();
  if (p.geometry == md::Geometry::vibrated_bed) {
    // Simple cubic lattice of spacing a > 1 with jitter (a - 1)/2 per axis: never overlapping.
    const double a = kLatticeSpacing;
    const auto per_row = static_cast<std::size_t>(std::floor(p.width_x / a));
    const double jitter = kLatticeJitter;
    const double z0 = p.plate.amplitude + 0.5 + a;  // above the plate's highest point
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t layer = i / (per_row * per_row), in = i % (per_row * per_row);
      GrainState& g = st.grains[i];
      g.r = Vec3((static_cast<double>(in % per_row) + 0.5) * a, (static_cast<double>(in / per_row) + 0.5) * a,
                 z0 + static_cast<double>(layer) * a);
      for (int k = 0; k < 3; ++k) g.r[k] += jitter * (2.0 * gsl_rng_uniform(rng.get()) - 1.0);
      // Small random velocities (T = 0.1 g sigma): the plate heats the layer within a few cycles.
      for (int k = 0; k < 3; ++k) g.v[k] = gsl_ran_gaussian_ziggurat(rng.get(), std::sqrt(0.1));
      if (g.r.z() > p.height - 0.5) throw std::invalid_argument("initial layer reaches the lid");
    }
  } else {
    // Lattice filling the cube; Maxwellian velocities at T0 = 1 per degree of freedom, zero mean.
    const double w = p.width_x;
    const auto side = static_cast<std::size_t>(std::ceil(std::cbrt(static_cast<double>(n)) - 1e-9));
    const double a = w / static_cast<double>(side);
    if (a < 1.0) throw std::invalid_argument("cube too small for a lattice of the grains");
    const double jitter = 0.5 * (a - 1.0) * 0.999;
    Vec3 mean = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      GrainState& g = st.grains[i];
      const std::size_t ix = i % side, iy = (i / side) % side, iz = i / (side * side);
      g.r = Vec3((static_cast<double>(ix) + 0.5) * a, (static_cast<double>(iy) + 0.5) * a,
                 (static_cast<double>(iz) + 0.5) * a);
      for (int k = 0; k < 3; ++k) g.r[k] += jitter * (2.0 * gsl_rng_uniform(rng.get()) - 1.0);
      for (int k = 0; k < 3; ++k) g.v[k] = gsl_ran_gaussian_ziggurat(rng.get(), 1.0);
      mean += g.v;
    }
    mean /= static_cast<double>(n);
    double t_tr = 0;
    for (auto& g : st.grains) {
      g.v -= mean;
      t_tr += g.v.squaredNorm();
    }
    t_tr /= 3.0 * static_cast<double>(n);
    const double scale = 1.0 / std::sqrt(t_tr);  // exactly T0 = 1
    for (auto& g : st.grains) g.v *= scale;
    if (rough && s.grains.temperature_ratio > 0) {
      // T_rot = I <w^2>/3 with I = K/4 (m = sigma = 1): per-component variance T_rot / I.
      const double inertia = p.collision.K / 4.0;
      const double sd = std::sqrt(s.grains.temperature_ratio / inertia);
      for (auto& g : st.grains)
        for (int k = 0; k < 3; ++k) g.w[k] = gsl_ran_gaussian_ziggurat(rng.get(), sd);
    }
  }
  return st;
}

}  // namespace shaker
