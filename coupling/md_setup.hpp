// From a scene (paper units) to the MD's parameters and initial state (internal units): the one
// place where the scene's physics meets the engine.
#pragma once
#include "core/hard_spheres.hpp"
#include "core/scene.hpp"
#include "md/simulation.hpp"

namespace shaker {

md::MDParams md_params(const Scene& s);
// Initial grains: vibrated_bed on a jittered lattice in layers above the plate's highest point
// with small random velocities; periodic_cube on a lattice with Maxwellian velocities at T0 = 1
// (and rotational temperature temperature_ratio when rough). Deterministic in scene.seed.
md::MDState md_initial_state(const Scene& s, const md::MDParams& p);

// vibrated_bed: the initial lattice of md_initial_state (shared by dsmc and hybrid modes), so
// that a scene it cannot hold is refused before a run starts.
struct BedLattice {
  std::int64_t per_side = 0;   // lattice sites along each side of the box
  std::int64_t layers = 0;     // layers the grains take
  double top = 0.0;            // highest centre the jitter allows (sigma above the mean plate)
  double ceiling = 0.0;        // highest centre allowed (half a grain below the lid)
  std::int64_t most = 0;       // the most grains whose lattice stays below the ceiling
};
BedLattice bed_lattice(const Scene& s);

// periodic_cube: the initial Enskog collision frequency omega0 = 4 sqrt(pi) g0(nu) n sigma^2
// sqrt(T0) with Carnahan-Starling g0 (internal units: T0 = 1), so that t = tau / omega0.
double cube_collision_frequency(const Scene& s);

}  // namespace shaker
