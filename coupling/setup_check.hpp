// What the solvers' setup would refuse for a valid scene (the initial lattice, the cell grids,
// the size of the measurement arrays), found from the scene before a run starts, so that
// `shaker check` refuses every scene `shaker run` would.
#pragma once
#include "core/errors.hpp"
#include "core/scene.hpp"
#include "core/scene_check.hpp"

namespace shaker {

// The bounds checked (kMaxMdCells, kMaxDsmcCells, kMaxSampleBytes) are in core/scene_check.hpp,
// whence docs/scene.md states them.

// Adds the problems of the scene's mode (hydro: its boundary and cooling files read and checked).
void check_setup(const Scene& s, Diagnostics& d);
// Throws InputError when check_setup finds anything.
void require_setup(const Scene& s);

}  // namespace shaker
