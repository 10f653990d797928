// Public face of the DSMC: its counters, its checkpoint state and the Simulation the driver runs,
// a particle solver (core/particle_solver.hpp) advanced in fixed time steps.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/energy_budget.hpp"
#include "core/grain.hpp"
#include "kinetic/dsmc_params.hpp"
#include "kinetic/random.hpp"

namespace shaker::kinetic {

// The energy budget is shared by all particle solvers (core/energy_budget.hpp).
using EnergyBudget = shaker::EnergyBudget;

// Counts of simulator events (multiply collision counts by the weight for grain events).
struct Counters {
  std::uint64_t events = 0;             // grain_collisions + plate_collisions + lid_collisions
  std::uint64_t grain_collisions = 0;
  std::uint64_t plate_collisions = 0;
  std::uint64_t lid_collisions = 0;
  std::uint64_t rest_starts = 0;        // times a simulator entered the resting-on-plate mode
  std::uint64_t steps = 0;              // collision phases (time steps; a step split by a stop counts twice)
  std::uint64_t moves = 0;              // simulator free flights (simulators x steps)
  std::uint64_t candidates = 0;         // candidate pairs drawn
  std::uint64_t majorant_misses = 0;    // candidates whose acceptance ratio exceeded 1 (a bug if > 0)
  std::uint64_t subcell_partners = 0;   // Boltzmann partners taken from the sub-cell
  std::uint64_t chi_capped = 0;         // Enskog collisions whose g0 density was capped
  std::uint64_t impact_caps = 0;        // flights that reached kMaxImpactsPerFlight plate impacts
  // Knob diagnostics (simulator-steps in cells with at least two simulators, see docs/dsmc.md):
  std::uint64_t coarse_dt_moves = 0;     // dt > kCoarseStepFraction x local mean free time
  std::uint64_t coarse_height_moves = 0; // cell height > local mean free path
  std::uint64_t coarse_width_moves = 0;  // cell width > local mean free path
};

// Wall-clock seconds spent in each phase of the step since construction (not part of the state).
struct PhaseTimes {
  double flight = 0.0;
  double sort = 0.0;
  double collide = 0.0;
};

// Everything needed to continue a run exactly (checkpoint content). Vectors are per simulator,
// in identity order.
struct DsmcState {
  double time = 0.0;
  std::vector<GrainState> grains;      // at `time`
  std::vector<std::uint8_t> resting;   // 1 while riding on the plate; empty = none resting
  RngState rng{};                      // all zero = fresh: seeded from DsmcParams::seed
  EnergyBudget budget;
  Counters counters;
};

// A particle solver (the contract is core/particle_solver.hpp). One step [a, b], in this fixed
// order (symmetric splitting, docs/dsmc.md):
//   1. free flight   to the midpoint (a + b)/2: exact parabolas with plate impacts (core's contact
//                    search and Walton rule), the lid and the periodic sides
//   2. sort          into collision cells at the midpoint (canonical order: cell, then identity)
//   3. collide       per cell for the whole step b - a: majorant sampling, Boltzmann or Enskog,
//                    core's Walton rule
//   4. free flight   to b (merged with the next step's first half unless b is a stop)
// Steps lie on the grid k * time_step; a step that a stop t falls inside is split there into two
// steps, each with its own midpoint collision phase. Sampling happens at the stops the driver
// chooses, never inside a step. The symmetric order makes the time-step error second order
// (docs/dsmc_results.md §2).
class Simulation {
 public:
  using Params = DsmcParams;
  using State = DsmcState;
  using Counters = kinetic::Counters;

  // Throws std::invalid_argument on invalid parameters, a simulator outside the box (or below
  // the plate), or a non-finite state. Overlaps are allowed (no excluded volume in DSMC).
  Simulation(const DsmcParams& params, DsmcState state);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void advance_to(double t);

  double time() const;
  const std::vector<GrainState>& grains() const;  // identity order
  const EnergyBudget& budget() const;
  const Counters& counters() const;
  // Simulator sums times the weight.
  double kinetic_energy() const;
  double rotational_energy() const;
  double potential_energy() const;

  // The contact height is the pair's mid-height (Boltzmann) or r_i - n/2 (Enskog); one call
  // stands for `weight` grain collisions.
  void set_collision_observer(std::function<void(double z)> observer);

  // Continues from `state` exactly as Simulation(params(), state) would, keeping the collision
  // cells and the rest of what depends on the parameters alone (cheap: the hybrid's band changes
  // the simulators at every exchange). Throws like the constructor.
  void restart(DsmcState state);

  DsmcState export_state() const;

  const DsmcParams& params() const;
  const PhaseTimes& phase_times() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shaker::kinetic
