// Benchmark of the DSMC on one core: particle moves (simulator free flights) and collisions per
// second, by default for a dilute gas of 10^6 simulators in a periodic cube.
// Usage: bench_dsmc [N [STEPS [MODEL [GEOMETRY]]]]  (defaults 1000000 40 boltzmann cube): N
//   simulators, STEPS timed after 5 warm-up steps, MODEL boltzmann | enskog, GEOMETRY cube | bed
//   (the paper's vibrated bed).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>

#include "kinetic/simulation.hpp"

using namespace shaker;
using namespace shaker::kinetic;

namespace {

DsmcState random_gas(std::size_t n, double lx, double ly, double z0, double z1, double T,
                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, std::sqrt(T));
  DsmcState s;
  s.grains.resize(n);
  for (auto& q : s.grains) {
    q.r = Vec3(u(rng) * lx, u(rng) * ly, z0 + u(rng) * (z1 - z0));
    q.v = Vec3(g(rng), g(rng), g(rng));
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 40;
  const std::string model = argc > 3 ? argv[3] : "boltzmann";
  const std::string geometry = argc > 4 ? argv[4] : "cube";
  if (n < 2 || steps < 1 || (model != "boltzmann" && model != "enskog") ||
      (geometry != "cube" && geometry != "bed")) {
    std::fprintf(stderr, "usage: bench_dsmc [N [STEPS [boltzmann|enskog [cube|bed]]]]\n");
    return 2;
  }
  DsmcParams p;
  p.model = model == "enskog" ? CollisionModel::enskog : CollisionModel::boltzmann;
  DsmcState s;
  double warm = 0.0;
  if (geometry == "cube") {
    // Volume fraction 0.0025 (mean free path 47 sigma), elastic smooth grains at T = 1, cells of
    // about a third of the mean free path (about 20 simulators per cell), time step a fifth of
    // the mean free time.
    const double nu = 0.0025, dens = nu * 6.0 / std::numbers::pi;
    const double L = std::cbrt(static_cast<double>(n) / dens);
    const double lambda = 1.0 / (std::sqrt(2.0) * std::numbers::pi * dens);
    const double tau = 1.0 / (4.0 * std::sqrt(std::numbers::pi) * dens);
    p.geometry = Geometry::periodic_cube;
    p.width_x = p.width_y = p.height = L;
    p.gravity = 0.0;
    p.collision.e0 = 1.0;
    p.collision.law = RestitutionLaw::constant;
    p.collision.mu = 0.0;
    p.cell_width = p.cell_height = lambda / 3.0;
    p.time_step = tau / 5.0;
    s = random_gas(n, L, L, 0.0, L, 1.0, 1);
    std::printf("periodic cube: N = %zu, L = %.1f, nu = %.4f, lambda = %.1f, cells %.1f, dt = %.3f tau\n", n,
                L, nu, lambda, p.cell_width, 0.2);
  } else {
    // The paper's forcing (e = 0.9, walton, mu = 0.5, beta0 = 0.35, A = 3, 169 Hz) on a square
    // bottom holding N grains at the paper's 3.33 per sigma^2, default [dsmc] knobs, after 20
    // cycles of warm-up.
    const double w = std::sqrt(static_cast<double>(n) / 3.333);
    p.geometry = Geometry::vibrated_bed;
    p.width_x = p.width_y = w;
    p.height = 300.0;
    p.plate.amplitude = 3.0;
    p.plate.omega = 2.0 * std::numbers::pi * 169.0 * std::sqrt(165e-6 / 9.81);
    s = random_gas(n, w, w, 4.0, 14.0, 4.0, 1);
    warm = 20.0 * 2.0 * std::numbers::pi / p.plate.omega;
    std::printf("vibrated bed: N = %zu, width %.1f, default knobs (dt = %.4g, cells %g x %g)\n", n, w,
                p.time_step, p.cell_width, p.cell_height);
  }
  Simulation sim(p, std::move(s));
  sim.advance_to(warm + 5.0 * p.time_step);
  const Counters c0 = sim.counters();
  const PhaseTimes p0 = sim.phase_times();
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance_to(warm + (5.0 + steps) * p.time_step);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Counters& c1 = sim.counters();
  const double moves = static_cast<double>(c1.moves - c0.moves);
  const double coll = static_cast<double>(c1.grain_collisions - c0.grain_collisions);
  const double cand = static_cast<double>(c1.candidates - c0.candidates);
  std::printf("model %s, %d steps in %.3f s (one core)\n", model.c_str(), steps, wall);
  std::printf("particle moves per second: %.3g\n", moves / wall);
  std::printf("collisions per second:     %.3g  (%.3g candidates/s, acceptance %.2f)\n", coll / wall,
              cand / wall, cand > 0 ? coll / cand : 0.0);
  const PhaseTimes& p1 = sim.phase_times();
  std::printf("phases: flight %.3f s, sort %.3f s, collide %.3f s\n", p1.flight - p0.flight,
              p1.sort - p0.sort, p1.collide - p0.collide);
  std::printf("plate collisions per second: %.3g\n",
              static_cast<double>(c1.plate_collisions - c0.plate_collisions) / wall);
  return 0;
}
