// What the solvers' setup would refuse for a valid scene (the initial lattice, the cell grids,
// the size of the measurement arrays), found from the scene before a run starts, so that
// `shaker check` refuses every scene `shaker run` would.
#pragma once
#include "core/errors.hpp"
#include "core/scene.hpp"

namespace shaker {

// Bounds beyond which a run would not fit in memory (docs/scene.md states them).
inline constexpr double kMaxMdCells = 1u << 28;             // MD cells (4 bytes of heads each, and more)
inline constexpr double kMaxDsmcCells = 1e8;                // DSMC collision cells
inline constexpr double kMaxSampleBytes = 4.0 * (1u << 30);  // profile, VDF, phase-space and lateral arrays

// Adds the problems of the scene's mode (hydro: its boundary and cooling files read and checked).
void check_setup(const Scene& s, Diagnostics& d);
// Throws InputError when check_setup finds anything.
void require_setup(const Scene& s);

}  // namespace shaker
