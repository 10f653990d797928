// One run of the driven bed of the convergence test (validate_dsmc_convergence.cpp) with free
// knobs, for side measurements in docs/dsmc_results.md (weight, time step and layer height studies).
// Not a test.

//   dsmc_bed_probe DT_PERIODS DZ CYCLES WARMUP SEED WEIGHT [GRAINS_PER_SIGMA2 = 3] [FIRST_LAYER = 0]
//                  [PROFILE_FILE]
//
// FIRST_LAYER > 0 fixes the height of the layer on the plate (DsmcParams::first_layer_height).
// PROFILE_FILE: also writes the volume fraction against height (0.05 sigma bins from -3 sigma,
// averaged over 8 phases per cycle), two columns "z nu", for the profile figure of docs/dsmc_results.md §2.1.
//
// 25 x 25 sigma^2, the paper's forcing and grains, Boltzmann, whole-layer cells. Prints one line:
// the knobs, grain-grain collisions per grain per cycle, grain-grain dissipation per grain per
// cycle, the mean height at phase 0 and the wall time.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <vector>

#include "dsmc_validation_util.hpp"
#include "kinetic/simulation.hpp"

using namespace shaker;
using namespace shaker::kinetic;

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: %s DT_PERIODS DZ CYCLES WARMUP SEED WEIGHT [GRAINS_PER_SIGMA2] [FIRST_LAYER]\n", argv[0]);
    return 2;
  }
  const double dt_periods = std::atof(argv[1]), dz = std::atof(argv[2]);
  const int cycles = std::atoi(argv[3]), warmup = std::atoi(argv[4]);
  const std::uint64_t seed = std::strtoull(argv[5], nullptr, 10);
  const double weight = std::atof(argv[6]);
  const double per_area = argc > 7 ? std::atof(argv[7]) : 3.0;
  const double first_layer = argc > 8 ? std::atof(argv[8]) : 0.0;
  const char* profile_file = argc > 9 ? argv[9] : nullptr;
  const double w = 25.0;
  DsmcParams p;
  p.width_x = p.width_y = w;
  p.height = 300.0;
  p.plate.amplitude = 3.0;
  p.plate.omega = 2.0 * std::numbers::pi * 169.0 * std::sqrt(165e-6 / 9.81);
  const double period = 2.0 * std::numbers::pi / p.plate.omega;
  p.time_step = dt_periods * period;
  p.cell_height = dz;
  p.first_layer_height = first_layer;
  p.weight = weight;
  p.model = CollisionModel::boltzmann;
  p.seed = seed;
  const double grains = per_area * w * w;
  const auto n = static_cast<std::size_t>(std::lround(grains / weight));
  const DsmcState s = validation::driven_bed_state(n, w, seed);
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(p, s);
  sim.advance_to(warmup * period);
  const double c0 = static_cast<double>(sim.counters().grain_collisions);
  const double d0 = sim.budget().dissipated_grain;
  double z = 0;
  constexpr double kBin = 0.05, kBottom = -3.0;
  constexpr int kBins = 1200, kPhases = 8;
  std::vector<double> hist(kBins, 0.0);
  auto add_profile = [&] {
    for (const auto& q : sim.grains()) {
      const int b = static_cast<int>(std::floor((q.r.z() - kBottom) / kBin));
      if (b >= 0 && b < kBins) hist[static_cast<std::size_t>(b)] += 1.0;
    }
  };
  for (int c = 0; c < cycles; ++c) {
    const double t_end = sim.time() + period;  // as before the profile option: same stops, same run
    if (profile_file) {  // the phases (k + 1) / 8 of this cycle (stops that split steps); the last
                         // is the cycle's end
      for (int k = 0; k + 1 < kPhases; ++k) {
        sim.advance_to((warmup + c + (k + 1.0) / kPhases) * period);
        add_profile();
      }
    }
    sim.advance_to(t_end);
    for (const auto& q : sim.grains()) z += q.r.z();
    if (profile_file) add_profile();
  }
  if (profile_file) {
    std::FILE* f = std::fopen(profile_file, "w");
    if (!f) {
      std::fprintf(stderr, "error: %s: cannot write the profile\n", profile_file);
      return 2;
    }
    const double to_nu = weight * (std::numbers::pi / 6.0) / (w * w * kBin * cycles * kPhases);
    for (int b = 0; b < kBins; ++b)
      std::fprintf(f, "%.3f %.6g\n", kBottom + (b + 0.5) * kBin, hist[static_cast<std::size_t>(b)] * to_nu);
    std::fclose(f);
  }
  const double sims = static_cast<double>(n);
  std::printf("first_layer %g dt_periods %g dz %g weight %g seed %llu collisions %.6f dissipated %.5f z %.4f wall %.2f\n",
              first_layer, dt_periods, dz, weight, static_cast<unsigned long long>(seed),
              (static_cast<double>(sim.counters().grain_collisions) - c0) / sims / cycles,
              (sim.budget().dissipated_grain - d0) / grains / cycles, z / sims / cycles,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}
