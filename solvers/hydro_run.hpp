// mode = "hydro": from a validated scene to the steady profiles on disk. Boundary data come from
// a particle run's output (time-averaged T at z0 and the mass above z0) or from the scene, the
// effective restitution from the chosen model, the solution from solve_to_lid, and the result is
// written (atomically) only when the solver converged: a failure leaves no file.
#pragma once
#include <string>

#include "core/scene.hpp"
#include "solvers/steady_model.hpp"
#include "solvers/steady_solve.hpp"

namespace shaker::hydro {

struct HydroOptions {
  std::string output;      // HDF5 result path
  bool overwrite = false;
  bool quiet = false;      // no summary line on stderr
};

struct BoundaryData {
  double z0 = 0;            // sigma
  double temperature = 0;   // T(z0), g sigma
  double mass_above = 0;    // grains per sigma^2 between z0 and the top of the data
  std::string source;       // "scene" or the file
};

// Time-averaged (phase-averaged) profile of a particle run: T linearly interpolated between bin
// centres at z0, the mass above z0 integrated over the bins (n = 6 nu / pi, bins cut at z0).
// Throws InputError (key hydro.boundary_file) when the file has no usable profile at z0.
BoundaryData boundary_from_file(const std::string& path, double z0);

// The model and solver settings a scene asks for (the effective restitution already resolved).
struct HydroSetup {
  ModelParams model;
  StrategySettings strategy;
  BoundaryData boundary;
  double z_top = 0;
  double effective_restitution = 1;
  std::string restitution_note;  // how it was obtained
};
// Reads the boundary and cooling files and checks what the solver needs (InputError otherwise):
// `shaker check` calls it too, so that it refuses what a hydro run would before solving.
HydroSetup hydro_setup(const Scene& scene);

// Runs the scene (mode hydro). Returns 0; throws InputError (exit 2) for unusable input and
// SolverError / std::runtime_error (exit 1) when the solver fails.
int run_hydro(const Scene& scene, const HydroOptions& options);

}  // namespace shaker::hydro
