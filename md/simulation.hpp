// Public face of the event-driven MD: its counters, its checkpoint state and the Simulation the
// driver runs, a particle solver (core/particle_solver.hpp) behind which md/engine.hpp works.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/energy_budget.hpp"
#include "core/grain.hpp"
#include "md/md_params.hpp"

namespace shaker::md {

// The energy budget is shared by all particle solvers (core/energy_budget.hpp).
using EnergyBudget = shaker::EnergyBudget;

struct Counters {
  std::uint64_t events = 0;            // every event popped and executed
  std::uint64_t grain_collisions = 0;
  std::uint64_t plate_collisions = 0;
  std::uint64_t lid_collisions = 0;
  std::uint64_t cell_crossings = 0;
  std::uint64_t tc_elastic = 0;        // collisions the TC model made elastic
  std::uint64_t rest_starts = 0;       // times a grain entered the resting-on-plate mode
  std::uint64_t repairs = 0;           // round-off overlaps repaired
};

// Everything needed to continue a run exactly (checkpoint content). Vectors are per grain.
struct MDState {
  double time = 0.0;
  std::vector<GrainState> grains;        // synchronised to `time`
  std::vector<double> last_collision;    // time of each grain's previous grain-grain collision
  std::vector<std::uint8_t> resting;     // 1 when the grain rides on the plate
  EnergyBudget budget;
  Counters counters;
};

class IncrementalEngine;

// A particle solver (the contract is core/particle_solver.hpp): events are executed exactly, in
// time order, so advance_to(t) leaves every grain at t with no time-step error.
class Simulation {
 public:
  using Params = MDParams;
  using State = MDState;
  using Counters = md::Counters;

  // Throws std::invalid_argument when two grains overlap or a grain lies outside the box.
  Simulation(const MDParams& params, MDState state);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void advance_to(double t);

  double time() const;
  const std::vector<GrainState>& grains() const;
  const EnergyBudget& budget() const;
  const Counters& counters() const;
  double kinetic_energy() const;
  double rotational_energy() const;
  double potential_energy() const;
  void set_collision_observer(std::function<void(double z)> observer);
  MDState export_state() const;

  // The engine's incremental changes at one instant, for the hybrid's band (md/engine.hpp):
  // after its run_to(t), grains() and the energies stay at the last advance_to until the next.
  IncrementalEngine& incremental();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shaker::md
