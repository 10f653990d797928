// Helpers of the DSMC validation tests: cube runs in initial-mean-free-time units, replica
// statistics, and the literature formulas the tests compare with.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "core/collision.hpp"
#include "core/profile_sampler.hpp"
#include "kinetic/enskog_chi.hpp"
#include "kinetic/simulation.hpp"

namespace shaker::kinetic::validation {

inline double mean(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}
// Standard error of the mean of independent samples.
inline double std_error(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
}

// van Noije & Ernst, Granular Matter 1, 57 (1998), doi:10.1007/s100350050009, d = 3.
inline double a2_vne(double e) {
  return 16.0 * (1.0 - e) * (1.0 - 2.0 * e * e) / (81.0 - 17.0 * e + 30.0 * e * e * (1.0 - e));
}

// Luding, Huthmann, McNamara & Zippelius, PRE 58, 3416 (1998), doi:10.1103/PhysRevE.58.3416
// (Huthmann & Zippelius, PRE 56, R6275 (1997)): the asymptotic T_rot/T_tr of the HCS with
// constant e and beta, Maxwellian approximation.
inline double rough_ratio(double e, double beta, double K = 0.4) {
  const double eta = K * (1.0 + beta) / (2.0 * (1.0 + K));
  const double A = (1.0 - e * e) / 4.0 + eta * (1.0 - eta);
  const double B = eta * eta / K;
  const double C = (eta / K) * (1.0 - eta / K);
  const double h = (A - C) / (2.0 * B);
  return h + std::sqrt(1.0 + h * h);
}

struct CubeSetup {
  std::size_t simulators = 20000;
  double nu = 0.01;         // grain volume fraction
  double e = 0.9;
  double mu = 0.0;          // 0 = smooth; 1e300 = constant beta = beta0
  double beta0 = 0.35;
  double t_rot0 = 1.0;      // initial T_rot / T_tr (rough)
  CollisionModel model = CollisionModel::boltzmann;
  double dt_tau0 = 0.05;    // time step in initial mean free times
  double cell_lambda = 0.25;  // layer height in initial mean free paths (Boltzmann)
  double weight = 1.0;
  std::uint64_t seed = 1;
};

inline double cube_g0(const CubeSetup& c) {
  return c.model == CollisionModel::enskog ? carnahan_starling_chi(c.nu) : 1.0;
}
inline double cube_omega0(const CubeSetup& c) {
  const double n = c.nu * 6.0 / std::numbers::pi;
  return 4.0 * std::sqrt(std::numbers::pi) * n * cube_g0(c);
}

inline DsmcParams cube_params(const CubeSetup& c) {
  const double n = c.nu * 6.0 / std::numbers::pi;
  const double L = std::cbrt(static_cast<double>(c.simulators) * c.weight / n);
  DsmcParams p;
  p.geometry = Geometry::periodic_cube;
  p.width_x = p.width_y = p.height = L;
  p.gravity = 0.0;
  p.collision.e0 = c.e;
  p.collision.law = RestitutionLaw::constant;
  p.collision.mu = c.mu;
  p.collision.beta0 = c.beta0;
  p.model = c.model;
  p.weight = c.weight;
  p.time_step = c.dt_tau0 / cube_omega0(c);
  const double lambda = 1.0 / (std::sqrt(2.0) * std::numbers::pi * n * cube_g0(c));
  // Enskog resolves the displacement sigma in height; Boltzmann cells scale with lambda.
  p.cell_height = c.model == CollisionModel::enskog ? 0.5 : c.cell_lambda * lambda;
  p.cell_width = 0.0;
  p.seed = c.seed;
  return p;
}

// Uniform positions, Maxwellian velocities at exactly T0 = 1 with zero mean, spins at t_rot0.
inline DsmcState cube_state(const CubeSetup& c, const DsmcParams& p) {
  std::mt19937_64 rng(c.seed * 7919 + 13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  DsmcState s;
  s.grains.resize(c.simulators);
  Vec3 m = Vec3::Zero();
  for (auto& q : s.grains) {
    q.r = Vec3(u(rng) * p.width_x, u(rng) * p.width_y, u(rng) * p.height);
    q.v = Vec3(g(rng), g(rng), g(rng));
    m += q.v;
  }
  m /= static_cast<double>(c.simulators);
  double t = 0;
  for (auto& q : s.grains) {
    q.v -= m;
    t += q.v.squaredNorm();
  }
  const double scale = 1.0 / std::sqrt(t / (3.0 * static_cast<double>(c.simulators)));
  const double sw = std::sqrt(c.t_rot0 / (p.collision.K / 4.0));
  for (auto& q : s.grains) {
    q.v *= scale;
    if (c.mu > 0) q.w = sw * Vec3(g(rng), g(rng), g(rng));
  }
  return s;
}

struct Series {
  std::vector<double> tau, t_tr, t_rot, a2;
};

// Runs a cube and samples the moments at `points` + 1 times over [0, duration] (tau0 units).
inline Series run_cube(const CubeSetup& c, double duration, int points) {
  const DsmcParams p = cube_params(c);
  Simulation sim(p, cube_state(c, p));
  const double omega0 = cube_omega0(c);
  Series out;
  for (int k = 0; k <= points; ++k) {
    const double tau = duration * k / points;
    sim.advance_to(tau / omega0);
    const CubeMoments m = cube_moments(sim.grains(), p.collision.K);
    out.tau.push_back(tau);
    out.t_tr.push_back(m.T_translational);
    out.t_rot.push_back(m.T_rotational);
    out.a2.push_back(m.a2);
  }
  return out;
}

// The homogeneous cooling state in scaled variables: every `chunk` tau0 the state is exported and
// all velocities and spins are divided by sqrt(T_tr), so the collision time stays tau0 and the
// run can go on for many collisions per grain at a fixed cost per collision. With a constant
// restitution (and constant beta) the dynamics is invariant under this rescaling (it only
// relabels time), so the scaled distribution, a2 and T_rot/T_tr are those of the unscaled run.
// Samples (a2, T_rot/T_tr) at the end of every chunk; chunk tau0 is then one collision per grain.
inline Series run_scaled_cube(const CubeSetup& c, double collisions, double chunk) {
  const DsmcParams p = cube_params(c);
  auto sim = std::make_unique<Simulation>(p, cube_state(c, p));
  const double omega0 = cube_omega0(c);
  Series out;
  const int chunks = static_cast<int>(std::lround(collisions / chunk));
  for (int k = 1; k <= chunks; ++k) {
    sim->advance_to(sim->time() + chunk / omega0);
    const CubeMoments m = cube_moments(sim->grains(), p.collision.K);
    out.tau.push_back(k * chunk);
    out.t_tr.push_back(m.T_translational);
    out.t_rot.push_back(m.T_rotational);
    out.a2.push_back(m.a2);
    DsmcState st = sim->export_state();
    const double f = 1.0 / std::sqrt(m.T_translational);
    for (auto& g : st.grains) {
      g.v *= f;
      g.w *= f;
    }
    st.time = 0.0;  // keep the step grid aligned with the chunks
    sim = std::make_unique<Simulation>(p, std::move(st));
  }
  return out;
}

// Least-squares slope of y against x.
inline double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double mx = mean(x), my = mean(y);
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

// Initial state of the driven bed of the convergence measurement (validate_dsmc_convergence.cpp,
// dsmc_bed_probe.cpp): n simulators spread over the width x width bottom, heights 3.5 sigma plus
// an exponential of mean 9 (capped at 250), Gaussian velocities of temperature 9; seeded.
inline DsmcState driven_bed_state(std::size_t n, double width, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 1000003 + 17);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  std::exponential_distribution<double> ex(1.0 / 9.0);
  DsmcState s;
  s.grains.resize(n);
  for (auto& q : s.grains) {
    q.r = Vec3(u(rng) * width, u(rng) * width, std::min(3.5 + ex(rng), 250.0));
    q.v = 3.0 * Vec3(g(rng), g(rng), g(rng));
  }
  return s;
}

}  // namespace shaker::kinetic::validation
