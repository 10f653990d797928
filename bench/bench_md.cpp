// Benchmark of the event-driven MD (not a test): event and collision rates for the elastic
// periodic gas (N = 1e5, nu = 0.1 and 0.3) and the vibrated reference layer (width 50 sigma,
// mu = 0 and 0.5), with memory per grain and the calendar's behaviour.
// Usage: bench_md [seconds per case, default 10]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>

#include "md/engine.hpp"

using namespace shaker;
using namespace shaker::md;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Simple cubic lattice of m^3 >= n sites filling the box, random Gaussian velocities (T = 1),
// total momentum removed.
MDState lattice_gas(std::size_t n, double L, std::uint64_t seed) {
  MDState s;
  const int m = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  const double a = L / m;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Vec3 p = Vec3::Zero();
  for (int k = 0; k < m && s.grains.size() < n; ++k)
    for (int j = 0; j < m && s.grains.size() < n; ++j)
      for (int i = 0; i < m && s.grains.size() < n; ++i) {
        GrainState g;
        g.r = Vec3((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
        g.v = Vec3(gauss(rng), gauss(rng), gauss(rng));
        p += g.v;
        s.grains.push_back(g);
      }
  for (GrainState& g : s.grains) g.v -= p / static_cast<double>(s.grains.size());
  return s;
}

struct Rates {
  double events_per_s, collisions_per_s, wall, sim_time;
  Counters counters;
  EngineStats stats;
};

// Advances in chunks of `chunk` simulated time until `seconds` of wall time have passed.
Rates measure(FullEngine& e, double chunk, double seconds) {
  const EngineProbe& probe = e.probe();
  const Counters c0 = probe.live_counters();
  const EngineStats s0 = e.stats();
  const double t0 = probe.now();
  const auto w0 = Clock::now();
  double t = t0;
  while (seconds_since(w0) < seconds) {
    t += chunk;
    e.advance_to(t);
  }
  Rates r;
  r.wall = seconds_since(w0);
  r.sim_time = t - t0;
  const Counters& c = probe.live_counters();
  r.counters = c;
  r.counters.events -= c0.events;
  r.counters.grain_collisions -= c0.grain_collisions;
  r.counters.cell_crossings -= c0.cell_crossings;
  r.counters.plate_collisions -= c0.plate_collisions;
  r.counters.tc_elastic -= c0.tc_elastic;
  r.stats = e.stats();
  r.stats.stale_events -= s0.stale_events;
  r.events_per_s = static_cast<double>(r.counters.events) / r.wall;
  r.collisions_per_s = static_cast<double>(r.counters.grain_collisions) / r.wall;
  return r;
}

void report(const char* name, const Rates& r) {
  const double ev = static_cast<double>(r.counters.events);
  std::printf("%-34s %9.3g events/s  %9.3g grain collisions/s  (%.1f s wall, %.3g sim time)\n",
              name, r.events_per_s, r.collisions_per_s, r.wall, r.sim_time);
  std::printf("%-34s   per event: %.2f collisions, %.2f crossings, %.3f plate, %.2f stale pops;"
              " %.0f bytes/grain, %d cells\n",
              "", static_cast<double>(r.counters.grain_collisions) / ev,
              static_cast<double>(r.counters.cell_crossings) / ev,
              static_cast<double>(r.counters.plate_collisions) / ev,
              static_cast<double>(r.stats.stale_events) / ev,
              static_cast<double>(r.stats.bytes) / static_cast<double>(r.stats.grains),
              r.stats.cells);
}

// Cost of the rebuild every advance_to performs (synchronise, re-sort, predict every grain).
void report_rebuild(FullEngine& e) {
  const auto w0 = Clock::now();
  const int reps = 10;
  for (int k = 0; k < reps; ++k) e.advance_to(e.probe().now());
  std::printf("%-34s   advance_to rebuild: %.1f ms (%.0f ns per grain)\n", "",
              1e3 * seconds_since(w0) / reps,
              1e9 * seconds_since(w0) / reps / static_cast<double>(e.stats().grains));
}

void periodic_case(double nu, double seconds) {
  const std::size_t n = 100000;
  const double L = std::cbrt(static_cast<double>(n) * std::numbers::pi / (6.0 * nu));
  MDParams p;
  p.geometry = Geometry::periodic_cube;
  p.width_x = p.width_y = p.height = L;
  p.gravity = 0.0;
  p.collision.e0 = 1.0;
  p.collision.law = RestitutionLaw::constant;
  p.collision.mu = 0.0;
  p.tc = 0.0;
  auto e = make_engine(p, lattice_gas(n, L, 12345));
  // Equilibrate: a few collisions per grain melt the lattice.
  const double t_coll = 1.0 / (4.0 * std::sqrt(std::numbers::pi) * nu * 6.0 / std::numbers::pi *
                               (1.0 - nu / 2.0) / std::pow(1.0 - nu, 3));
  e->advance_to(5.0 * t_coll);
  char name[64];
  std::snprintf(name, sizeof name, "elastic cube N=1e5 nu=%.1f", nu);
  // Chunks of about ten collisions per grain (each advance_to rebuilds the calendar; its cost
  // is printed separately below).
  report(name, measure(*e, 20.0 * t_coll, seconds));
  report_rebuild(*e);
}

void vibrated_case(double mu, double seconds) {
  const double width = 50.0;
  const std::size_t n = static_cast<std::size_t>(133328.0 * (width / 200.0) * (width / 200.0));
  MDParams p;
  p.geometry = Geometry::vibrated_bed;
  p.width_x = p.width_y = width;
  p.height = 300.0;
  p.gravity = 1.0;
  p.plate.amplitude = 3.0;
  p.plate.omega = 2.0 * std::numbers::pi * 169.0 * std::sqrt(165e-6 / 9.81);
  p.collision.e0 = 0.9;
  p.collision.law = RestitutionLaw::walton;
  p.collision.mu = mu;
  p.collision.beta0 = 0.35;
  // A loose lattice above the plate's top, then let the plate fluidise it.
  MDState s;
  std::mt19937_64 rng(777);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int m = static_cast<int>(width / 1.1);
  const double a = width / m;
  for (int k = 0; s.grains.size() < n; ++k)
    for (int j = 0; j < m && s.grains.size() < n; ++j)
      for (int i = 0; i < m && s.grains.size() < n; ++i) {
        GrainState g;
        g.r = Vec3((i + 0.5) * a, (j + 0.5) * a, 3.6 + 1.1 * k);
        g.v = Vec3(gauss(rng), gauss(rng), gauss(rng));
        if (mu > 0.0) g.w = Vec3(gauss(rng), gauss(rng), gauss(rng));
        s.grains.push_back(g);
      }
  auto e = make_engine(p, s);
  const double period = 2.0 * std::numbers::pi / p.plate.omega;
  e->advance_to(20.0 * period);  // transients
  char name[64];
  std::snprintf(name, sizeof name, "vibrated N=%zu mu=%.1f", n, mu);
  const Rates r = measure(*e, period / 10.0, seconds);  // 10 samples per cycle, rebuilds included
  report(name, r);
  std::printf("%-34s   %.3g events per cycle, tc-elastic %.2g%% of collisions\n", "",
              static_cast<double>(r.counters.events) / (r.sim_time / period),
              100.0 * static_cast<double>(r.counters.tc_elastic) /
                  static_cast<double>(r.counters.grain_collisions));
  report_rebuild(*e);
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  periodic_case(0.1, seconds);
  periodic_case(0.3, seconds);
  vibrated_case(0.0, seconds);
  vibrated_case(0.5, seconds);
  return 0;
}
