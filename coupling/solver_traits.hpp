// What the driver needs of each solver beyond the ParticleSolver interface
// (core/particle_solver.hpp): its parameters from the scene, initial state, cube time scale,
// checkpoint tag and state; its /run counters come from the output table (output_schema.cpp).
#pragma once
#include "core/particle_solver.hpp"
#include "core/scene.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/dsmc_setup.hpp"
#include "coupling/hybrid.hpp"
#include "coupling/hybrid_setup.hpp"
#include "coupling/md_setup.hpp"

namespace shaker {

struct MdSolver {
  using Simulation = md::Simulation;
  using Params = Simulation::Params;
  using State = Simulation::State;
  static Params params(const Scene& s) { return md_params(s); }
  static double cube_omega0(const Scene& s) { return cube_collision_frequency(s); }
  static State initial_state(const Scene& s, const Params& p) { return md_initial_state(s, p); }
  static const char* tag() { return "md"; }
  static State& state_of(Checkpoint& cp) { return cp.state; }
};

// Weight 1 (scene_check): simulator events are grain events.
struct DsmcSolver {
  using Simulation = kinetic::Simulation;
  using Params = Simulation::Params;
  using State = Simulation::State;
  static Params params(const Scene& s) { return dsmc_params(s); }
  static double cube_omega0(const Scene& s) { return dsmc_cube_collision_frequency(s); }
  static State initial_state(const Scene& s, const Params& p) { return dsmc_initial_state(s, p); }
  static const char* tag() { return "dsmc"; }
  static State& state_of(Checkpoint& cp) { return cp.dsmc_state; }
};

// MD near the plate, DSMC above (coupling/hybrid.hpp).
struct HybridSolver {
  using Simulation = hybrid::Simulation;
  using Params = Simulation::Params;
  using State = Simulation::State;
  static Params params(const Scene& s) { return hybrid_params(s); }
  static double cube_omega0(const Scene& s) { return cube_collision_frequency(s); }  // (no cube hybrid)
  static State initial_state(const Scene& s, const Params& p) { return hybrid_initial_state(s, p); }
  static const char* tag() { return "hybrid"; }
  static State& state_of(Checkpoint& cp) { return cp.hybrid_state; }
};

}  // namespace shaker
