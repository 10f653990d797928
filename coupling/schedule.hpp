// The run's schedule: every stop at which the driver halts the solver (cycle boundaries, energy
// points, sampled phases; periodic_cube: time-series points), computed from the scene alone so
// that a resumed run rebuilds it identically.
#pragma once
#include <cstdint>
#include <vector>

#include "core/scene.hpp"

namespace shaker {

struct Stop {
  double time;             // internal units
  std::int64_t cycle;      // vibrated_bed: cycle index; periodic_cube: point index
  int phase = -1;          // index of a sampled phase, or -1
  bool energy = false;     // record the energy budget
  bool boundary = false;   // start of a cycle (checkpoint opportunity)
};

// vibrated_bed: per cycle a boundary at its start, sampling.energy_points_per_cycle energy points and,
// after the transient, the sampled phases, stops at the same time merged into one; then a last
// stop (energy, boundary) at the end of the last cycle. periodic_cube: sampling.timeseries_points
// energy points over run.duration (in mean free times, t = tau / cube_omega0), a boundary every
// tenth of them. plate_omega: the plate's angular frequency (internal units).
std::vector<Stop> make_schedule(const Scene& s, double plate_omega, double cube_omega0);

}  // namespace shaker
