// A scene file (TOML) parsed once into validated, typed parameter structs, in the paper's units
// as written (sigma in metres, f in Hz, lengths in sigma). Strict: unknown keys, wrong types,
// out-of-range values and cross-key contradictions are all reported at once (InputError).
// A new key is a member here plus its row in core/scene_table.cpp (which parses, writes and
// documents it).
#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/collision.hpp"

namespace shaker {

enum class Mode { md, dsmc, hybrid, hydro };
enum class GeometryKind { vibrated_bed, periodic_cube };

const char* to_string(Mode m);
const char* to_string(GeometryKind g);
const char* to_string(RestitutionLaw l);

struct SceneSection {
  Mode mode = Mode::md;
  GeometryKind geometry = GeometryKind::vibrated_bed;
  std::uint64_t seed = 1;
  double gravity = 9.81;  // m/s^2 (vibrated_bed only; periodic_cube has no gravity)
};

struct GrainsSection {
  std::int64_t count = 8333;
  double diameter = 165e-6;  // m
  double restitution = 0.9;
  RestitutionLaw restitution_law = RestitutionLaw::walton;
  double friction = 0.5;
  double tangential_restitution = 0.35;
  double temperature_ratio = 1.0;  // periodic_cube: initial T_rot / T_tr
};

struct BoxSection {
  double width = 50.0;    // sigma
  double height = 300.0;  // sigma
};

struct PlateSection {
  double amplitude = 3.0;    // sigma
  double frequency = 169.0;  // Hz
};

struct RunSection {
  std::int64_t transient_cycles = 50;
  std::int64_t sample_cycles = 40;
  double duration = 0.0;        // periodic_cube: in initial mean free times
  std::int64_t checkpoint_every = 10;
  std::int64_t block_cycles = 0;  // cycles per block for the error bars (0: 1, or sample_cycles / 128)
};

struct SamplingSection {
  double bin_height = 1.0;  // sigma
  std::vector<double> phases = {0.0, 0.2, 0.4, 0.6, 0.8};
  std::int64_t vdf_bins = 80;
  double vdf_cmax = 5.0;
  std::int64_t energy_points_per_cycle = 5;  // vibrated_bed: energy budget samples per cycle
  std::int64_t timeseries_points = 100;      // periodic_cube: samples over the duration
  std::int64_t phase_space_bins = 120;       // vibrated_bed: velocity bins of the (z, v) histograms
  double phase_space_vmax = 30.0;            // their range [-vmax, vmax] (sqrt(g sigma))
  // vibrated_bed lateral map (core/lateral_map.hpp): wanted column side (sigma; parsed default
  // min(10, box.width)) and height band edges (sigma above the plate's mean position).
  double lateral_column_width = 10.0;
  std::vector<double> lateral_bands = {0.0, 10.0, 20.0, 35.0, 60.0, 100.0};
};

// Knobs of the event-driven MD (all dimensionless; see docs/scene.md).
struct MdSection {
  double collapse_time = 1e-5;  // TC model t_c, in internal time units (sqrt(sigma/g); for
                                // periodic_cube sigma/sqrt(T0)); 0 disables
  double rest_speed = 1e-3;     // resting-on-plate threshold, in sqrt(g sigma) (see docs/physics.md)
};

// Knobs of the steady continuum solver (mode = "hydro"; see docs/scene.md and docs/hydro.md).
struct HydroSection {
  enum class Backend { kinsol, snes };
  enum class LinearSolver { direct, krylov };
  enum class Closure { garzo_dufty, jenkins_richman };
  enum class G0 { carnahan_starling, diverging };
  enum class Theory { enskog, boltzmann };
  enum class RestitutionModel { walton_average, normal, value, cooling_run };
  enum class Continuation { automatic, none, restitution, mass };
  enum class Fallback { pseudo_transient, none };

  Backend backend = Backend::kinsol;
  LinearSolver linear_solver = LinearSolver::direct;  // snes: LU or GMRES + ILU(0)
  Closure closure = Closure::garzo_dufty;
  G0 g0 = G0::carnahan_starling;
  Theory theory = Theory::enskog;
  double max_volume_fraction = 0.64;  // close packing: the diverging g0's pole, the nu check
  std::int64_t grid_points = 400;
  double z_bottom = 35.0;             // sigma: where the boundary data apply (z0)
  double z_top = 300.0;               // sigma: top boundary, zero heat flux (default box.height)
  std::string boundary_file;          // a particle run's .h5; empty = the two values below
  double boundary_temperature = 0.0;  // T(z0) in g sigma (0 = from boundary_file)
  double mass_above = 0.0;            // grains per sigma^2 between z0 and z_top (0 = from file)
  RestitutionModel restitution_model = RestitutionModel::walton_average;
  double restitution_value = 0.9;     // restitution_model = "value"
  std::string cooling_file;           // restitution_model = "cooling_run": a periodic_cube .h5
  double tolerance = 1e-12;           // max-norm of the scaled residual (local ln T correction)
  std::int64_t max_iterations = 50;   // Newton iterations per solve
  Continuation continuation = Continuation::automatic;
  Fallback fallback = Fallback::pseudo_transient;
  std::int64_t max_pseudo_steps = 500;
};

// Knobs of the DSMC (mode = "dsmc"; see docs/scene.md and docs/dsmc.md). 0 = the documented
// geometry-dependent default where stated.
struct DsmcSection {
  enum class Collision { boltzmann, enskog };
  enum class EnskogDensity { layer, cell };
  Collision collision = Collision::boltzmann;
  EnskogDensity enskog_density = EnskogDensity::layer;
  double time_step = 0.0;           // vibrated_bed: plate periods; periodic_cube: tau0; 0 = auto
  double cell_height = 0.0;         // sigma; 0 = auto (0.5 bed; lambda0/4 cube)
  double cell_width = 0.0;          // sigma; 0 = whole layers
  double subcell_simulators = 0.0;  // simulators per Boltzmann sub-cell; 0 = off
  double weight = 1.0;              // grains per simulator (1 only in this version)
};

// Knobs of the hybrid (mode = "hybrid"; docs/hybrid.md): event-driven MD below the band, DSMC
// above, grains handed over across it. Heights are of grain centres above the plate's mean
// position.
struct HybridSection {
  enum class Band { automatic, manual };
  Band band = Band::automatic;     // auto: placed after a pure-MD pilot (docs/hybrid.md §7)
  double band_ncoll = 0.25;        // auto: collisions per grain per cycle the band must fall below
  double band_width = 10.0;        // auto: sigma, band_top - band_bottom
  std::int64_t pilot_cycles = 10;  // auto: cycles of pure MD before the band is placed
  double band_bottom = 35.0;       // manual, sigma: a DSMC grain below this is handed to the MD
  double band_top = 45.0;          // manual, sigma: an MD grain above this is handed to the DSMC
  double exchange_interval = 0.1;  // plate periods between handovers
  double cross_cell_width = 10.0;  // sigma: lateral side of the band's cross-collision cells (0 = whole layers)
};

const char* to_string(HybridSection::Band v);
const char* to_string(DsmcSection::Collision v);
const char* to_string(DsmcSection::EnskogDensity v);

const char* to_string(HydroSection::Backend v);
const char* to_string(HydroSection::LinearSolver v);
const char* to_string(HydroSection::Closure v);
const char* to_string(HydroSection::G0 v);
const char* to_string(HydroSection::Theory v);
const char* to_string(HydroSection::RestitutionModel v);
const char* to_string(HydroSection::Continuation v);
const char* to_string(HydroSection::Fallback v);

struct Scene {
  std::string file;  // where it was read from (for messages)
  SceneSection scene;
  GrainsSection grains;
  BoxSection box;
  PlateSection plate;
  RunSection run;
  SamplingSection sampling;
  MdSection md;
  HydroSection hydro;
  DsmcSection dsmc;
  HybridSection hybrid;
  bool has_plate_section = false;
  std::set<std::string> set_keys;  // keys given with --set: messages about them name --set

  CollisionParams collision() const;
};

// "KEY=VALUE" overrides; VALUE is TOML (a bare word is taken as a string).
struct Override {
  std::string key, value;
};

// Reads, merges overrides, validates. Throws InputError listing every problem.
Scene load_scene(const std::string& path, const std::vector<Override>& overrides = {});
// Same, from TOML text (file is the name used in messages).
Scene parse_scene(const std::string& toml_text, const std::string& file,
                  const std::vector<Override>& overrides = {});
// The fully resolved scene (defaults filled in) as TOML; parse_scene(to_toml(s)) == s.
std::string to_toml(const Scene& s);
// Parses "KEY=VALUE"; throws InputError on a malformed override.
Override parse_override(const std::string& text);

}  // namespace shaker
