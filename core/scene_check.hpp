// Cross-key checks of a scene and the derived figures `shaker check` prints.
#pragma once
#include <initializer_list>
#include <string>

#include "core/errors.hpp"

#include "core/scene.hpp"

namespace shaker {

struct DerivedFigures {
  double v_max_ms = 0, a_max_over_g = 0, period_s = 0;
  double grains_per_area = 0;    // per sigma^2
  double layer_depth = 0;        // sigma, at rest at random close packing (nu = 0.64)
  double volume_fraction = 0;    // periodic_cube: nu of the cube
  double time_unit_s = 0, velocity_unit_ms = 0;
  double cycles = 0;             // vibrated_bed: cycles run
  double grain_cycles = 0;       // N x cycles: the main cost driver
};

// Adds a problem that involves several keys, at the first of them, naming where their values
// came from: the scene file, or --set when one of them was given there (Scene::set_keys).
void add_cross_key(const Scene& s, Diagnostics& d, std::initializer_list<const char*> keys, const std::string& what);

DerivedFigures derive_figures(const Scene& s);
// Human-readable report: resolved scene plus derived figures and cost estimate.
std::string check_report(const Scene& s);

constexpr double kRandomClosePacking = 0.64;

// Bounds of a run's setup beyond which it would not fit in memory, checked before a run (and by
// `shaker check`) in coupling/setup_check.cpp; docs/scene.md states them.
inline constexpr double kMaxMdCells = 1u << 28;              // MD cells
inline constexpr double kMaxDsmcCells = 1e8;                 // DSMC collision cells
inline constexpr double kMaxSampleBytes = 4.0 * (1u << 30);  // profile arrays; the lateral map likewise

}  // namespace shaker
