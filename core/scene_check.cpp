// Cross-key consistency of a scene (run right after the single-key checks) and derived figures.
#include "core/scene_check.hpp"

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <numbers>
#include <set>
#include <sstream>
#include <tuple>

#include "core/errors.hpp"
#include "core/units.hpp"

namespace shaker {

namespace {
std::string fmt(double x, int prec = 6) { return format_number(x, prec); }
// Reports a cross-key problem, naming where its values came from: the scene file, or --set when
// one of them was given there. A check reading a key already refused (whose default now stands
// in) stays silent: its complaint would be about a value nobody gave.
class Checker {
 public:
  Checker(const Scene& s, Diagnostics& d) : s_(s), refused_(d), d_(d) {}
  // keys: the key the problem is reported at, then every other key the check reads.
  void add(std::initializer_list<const char*> keys, const std::string& what) {
    for (const char* k : keys)
      if (refused_.has_key(k)) return;
    add_cross_key(s_, d_, keys, what);
  }

 private:
  const Scene& s_;
  const Diagnostics refused_;  // the single-key problems, before any cross-key one
  Diagnostics& d_;
};

}  // namespace

void add_cross_key(const Scene& s, Diagnostics& d, std::initializer_list<const char*> keys, const std::string& what) {
  std::string from_set;
  for (const char* k : keys)
    if (s.set_keys.count(k)) from_set += (from_set.empty() ? "" : ", ") + std::string(k);
  const std::string first = *keys.begin();
  if (from_set.empty()) d.add(s.file, first, what);
  else if (from_set == first) d.add("--set", first, what);
  else d.add("--set", first, what + "; from --set: " + from_set + ", the rest from " + s.file);
}

namespace {

// Cross-key checks of [hydro] (mode = "hydro" only); the files' contents are checked when read.
void check_hydro(const Scene& s, Checker& c) {
  const HydroSection& h = s.hydro;
  if (s.scene.geometry != GeometryKind::vibrated_bed) {
    c.add({"scene.geometry", "scene.mode"}, std::string("hydro needs gravity (given \"") + to_string(s.scene.geometry) +
                                   "\", allowed \"vibrated_bed\")");
  }
  if (!(h.z_bottom < s.box.height)) {
    c.add({"hydro.z_bottom", "box.height"}, "outside the box (given " + fmt(h.z_bottom) + " with box.height " + fmt(s.box.height) +
                                   ", allowed 0 <= z_bottom < box.height)");
  } else if (!(h.z_top > h.z_bottom)) {
    c.add({"hydro.z_top", "hydro.z_bottom", "box.height"}, "not above hydro.z_bottom (given " + fmt(h.z_top) + " with z_bottom " + fmt(h.z_bottom) +
                                ", allowed z_bottom < z_top <= box.height)");
  }
  if (h.z_top > s.box.height) {
    c.add({"hydro.z_top", "box.height"}, "above the lid (given " + fmt(h.z_top) + " with box.height " + fmt(s.box.height) +
                                ", allowed z_top <= box.height)");
  }
  if (!h.boundary_file.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(h.boundary_file, ec)) {
      c.add({"hydro.boundary_file"}, "boundary file missing or not a regular file (given \"" + h.boundary_file +
                                          "\", allowed the .h5 output of a particle run, or \"\" to use "
                                          "hydro.boundary_temperature and hydro.mass_above)");
    }
    if (h.boundary_temperature != 0.0 || h.mass_above != 0.0) {
      c.add({"hydro.boundary_file", "hydro.boundary_temperature", "hydro.mass_above"}, "boundary data given twice (boundary_file and boundary_temperature/mass_above; "
                                      "allowed one of the two: leave boundary_temperature and mass_above at 0 with a file)");
    }
  } else {
    if (!(h.boundary_temperature > 0.0)) {
      c.add({"hydro.boundary_temperature", "hydro.boundary_file"}, "needed without hydro.boundary_file (given " + fmt(h.boundary_temperature) +
                                                 ", allowed value > 0, in g sigma)");
    }
    if (!(h.mass_above > 0.0)) {
      c.add({"hydro.mass_above", "hydro.boundary_file"}, "needed without hydro.boundary_file (given " + fmt(h.mass_above) +
                                       ", allowed value > 0, grains per sigma^2 between z_bottom and z_top)");
    } else {
      const double per_area = static_cast<double>(s.grains.count) / (s.box.width * s.box.width);
      const double fits = 6.0 / std::numbers::pi * h.max_volume_fraction * (h.z_top - h.z_bottom);
      if (h.mass_above > per_area) {
        c.add({"hydro.mass_above", "grains.count", "box.width"}, "more grains above z_bottom than the scene holds (given " + fmt(h.mass_above) +
                                         " per sigma^2, allowed at most grains.count / box.width^2 = " + fmt(per_area) + ")");
      } else if (h.z_top > h.z_bottom && h.mass_above > fits) {
        c.add({"hydro.mass_above", "hydro.max_volume_fraction", "hydro.z_top", "hydro.z_bottom", "box.height"}, "does not fit between z_bottom and z_top (given " + fmt(h.mass_above) +
                                         " per sigma^2, allowed at most " + fmt(fits) +
                                         ": the number density at max_volume_fraction times z_top - z_bottom)");
      }
    }
  }
  if (h.restitution_model == HydroSection::RestitutionModel::cooling_run) {
    std::error_code ec;
    if (h.cooling_file.empty() || !std::filesystem::is_regular_file(h.cooling_file, ec)) {
      c.add({"hydro.cooling_file", "hydro.restitution_model"}, "cooling run missing or not a regular file (given \"" + h.cooling_file +
                                         "\", allowed the .h5 output of a periodic_cube run; needed by "
                                         "restitution_model = \"cooling_run\")");
    }
  }
  if (h.backend == HydroSection::Backend::kinsol && h.linear_solver == HydroSection::LinearSolver::krylov) {
    c.add({"hydro.linear_solver", "hydro.backend"}, "not offered by kinsol (given \"krylov\" with backend \"kinsol\", allowed \"direct\" "
                                    "(band LU), or backend = \"snes\" for GMRES + ILU)");
  }
}

// Cross-key checks of [hybrid] (mode = "hybrid" only). Its DSMC part obeys [dsmc]'s rules too.
void check_dsmc(const Scene& s, Checker& c);
void check_hybrid(const Scene& s, Checker& c) {
  const HybridSection& b = s.hybrid;
  if (s.scene.geometry != GeometryKind::vibrated_bed) {
    c.add({"scene.geometry", "scene.mode"}, std::string("a hybrid run needs a plate below and a gas above (given \"") +
                                   to_string(s.scene.geometry) + "\" with mode \"hybrid\", allowed \"vibrated_bed\")");
    return;
  }
  if (b.band == HybridSection::Band::automatic) {
    // The hand-placed band's keys would be ignored: say so rather than run another band.
    const HybridSection defaults;
    if (b.band_bottom != defaults.band_bottom)
      c.add({"hybrid.band_bottom", "hybrid.band"}, "used only with hybrid.band = \"manual\" (given " + fmt(b.band_bottom) +
                                                      " with band \"auto\", allowed: set hybrid.band = \"manual\" to place "
                                                      "the band by hand)");
    if (b.band_top != defaults.band_top)
      c.add({"hybrid.band_top", "hybrid.band"}, "used only with hybrid.band = \"manual\" (given " + fmt(b.band_top) +
                                                   " with band \"auto\", allowed: set hybrid.band = \"manual\" to place "
                                                   "the band by hand)");
    if (b.pilot_cycles > s.run.transient_cycles)
      c.add({"hybrid.pilot_cycles", "run.transient_cycles"},
            "longer than the transient (given " + std::to_string(b.pilot_cycles) + " with run.transient_cycles " +
                std::to_string(s.run.transient_cycles) +
                ", allowed value <= transient_cycles: the sampled cycles run the hybrid)");
    // The pilot counts whole exchange intervals that start in its second half and places the band
    // at the first exchange at or after its end: at least one such interval must end by then,
    // and the placement must fall within the transient.
    const auto P = static_cast<double>(b.pilot_cycles), dt = b.exchange_interval;
    const double counted = P - static_cast<double>(b.pilot_cycles / 2);
    const double per_pilot = P / dt;
    const bool on_grid = std::abs(per_pilot - std::round(per_pilot)) <= 1e-9 * per_pilot;
    if (2.0 * dt > counted)
      c.add({"hybrid.exchange_interval", "hybrid.pilot_cycles"},
            "too long for the pilot (given " + fmt(dt) + " with pilot_cycles " + std::to_string(b.pilot_cycles) +
                ", allowed value <= " + fmt(counted / 2.0) +
                ": half the pilot's counted cycles, so that it measures at least one interval)");
    else if (!on_grid && P + dt > static_cast<double>(s.run.transient_cycles))
      c.add({"hybrid.exchange_interval", "hybrid.pilot_cycles", "run.transient_cycles"},
            "places the band after the transient (given " + fmt(dt) + " with pilot_cycles " +
                std::to_string(b.pilot_cycles) + " and run.transient_cycles " + std::to_string(s.run.transient_cycles) +
                ", allowed a value that divides pilot_cycles, or pilot_cycles + value <= transient_cycles)");
    if (s.plate.amplitude + 1.0 + b.band_width > s.box.height - 1.0)
      c.add({"hybrid.band_width", "plate.amplitude", "box.height"},
            "no room for the band between the plate and the lid (given " + fmt(b.band_width) + " with plate.amplitude " +
                fmt(s.plate.amplitude) + " and box.height " + fmt(s.box.height) +
                ", allowed value <= height - amplitude - 2)");
  } else {
    if (!(b.band_top > b.band_bottom)) {
      c.add({"hybrid.band_top", "hybrid.band_bottom"}, "must lie above hybrid.band_bottom (given " + fmt(b.band_top) + " with band_bottom " +
                                      fmt(b.band_bottom) + ", allowed band_bottom < value)");
    }
    // Grains handed down must land clear of the plate, whose top reaches the amplitude.
    if (b.band_bottom < s.plate.amplitude + 1.0) {
      c.add({"hybrid.band_bottom", "plate.amplitude"}, "too close to the plate (given " + fmt(b.band_bottom) + " with plate.amplitude " +
                                         fmt(s.plate.amplitude) + ", allowed value >= amplitude + 1)");
    }
    if (b.band_top > s.box.height - 1.0) {
      c.add({"hybrid.band_top", "box.height"}, "at or above the lid (given " + fmt(b.band_top) + " with box.height " +
                                      fmt(s.box.height) + ", allowed value <= height - 1)");
    }
  }
  if (s.grains.restitution == 0.0) {
    c.add({"grains.restitution", "scene.mode"},
          "e0 = 0 cannot be run by the event-driven MD part (given 0, allowed 0 < value <= 1 with mode \"hybrid\")");
  }
  check_dsmc(s, c);
}

// Cross-key checks of [dsmc] (mode = "dsmc" only); the knobs' fitness is reported by `shaker check`.
void check_dsmc(const Scene& s, Checker& c) {
  const DsmcSection& k = s.dsmc;
  if (k.weight != 1.0) {
    // The driver's sampler counts simulators as grains and collision observer calls as grain
    // collisions; both would need scaling by the weight.
    c.add({"dsmc.weight", "scene.mode"}, "not available in this version (given " + fmt(k.weight) +
                                ", allowed 1: one simulator per grain)");
  }
  const double extent = s.scene.geometry == GeometryKind::vibrated_bed ? s.box.height : s.box.width;
  if (k.cell_height > extent) {
    c.add({"dsmc.cell_height", "box.height", "box.width", "scene.geometry"}, "taller than the box (given " + fmt(k.cell_height) + " with " +
                                     (s.scene.geometry == GeometryKind::vibrated_bed ? "box.height " : "box.width ") +
                                     fmt(extent) + ", allowed 0 <= value <= that)");
  }
  if (k.cell_width > s.box.width) {
    c.add({"dsmc.cell_width", "box.width"}, "wider than the box (given " + fmt(k.cell_width) + " with box.width " +
                                    fmt(s.box.width) + ", allowed 0 <= value <= box.width; 0 = whole layers)");
  }
}

void check_consistency(const Scene& s, Checker& c) {
  const double grain_volume = std::numbers::pi / 6.0;
  const double n = static_cast<double>(s.grains.count);
  const double w = s.box.width;
  if (s.scene.mode == Mode::hybrid) check_hybrid(s, c);
  if (s.scene.mode == Mode::hydro) check_hydro(s, c);
  if (s.scene.mode == Mode::dsmc) check_dsmc(s, c);
  if (s.scene.mode == Mode::md && s.grains.restitution == 0.0) {
    // A perfectly inelastic pair stays in contact after its impact: the event-driven MD would
    // collide it again at once, forever. DSMC and hydro accept e0 = 0.
    c.add({"grains.restitution", "scene.mode"},
          "e0 = 0 cannot be run by the event-driven MD (given 0, allowed 0 < value <= 1 with mode \"md\"; "
          "e.g. 0.01)");
  }
  if (s.scene.geometry == GeometryKind::vibrated_bed) {
    // The grains must fit below the lid, above the plate's top position, at random close packing.
    const double free_height = s.box.height - 2.0 * s.plate.amplitude - 1.0;
    if (free_height <= 1.0) {
      c.add({"plate.amplitude", "box.height"},
            "the plate reaches the lid (given amplitude " + fmt(s.plate.amplitude) + " with box.height " +
                fmt(s.box.height) + ", allowed 2 amplitude + 2 < height)");
    } else {
      const double nu = n * grain_volume / (w * w * free_height);
      if (nu > kRandomClosePacking) {
        c.add({"grains.count", "box.width", "box.height", "plate.amplitude"},
              "the grains do not fit below the lid (given " + std::to_string(s.grains.count) +
                  " grains, volume fraction " + fmt(nu, 3) + " of the free volume, allowed at most " +
                  fmt(kRandomClosePacking) + ": random close packing)");
      }
    }
    if (s.run.duration != 0.0) {
      c.add({"run.duration", "scene.geometry"}, "is for periodic_cube (given " + fmt(s.run.duration) +
                                   ", allowed 0 with vibrated_bed: use run.transient_cycles and run.sample_cycles)");
    }
  } else {
    if (s.has_plate_section) {
      c.add({"plate", "scene.geometry"}, "periodic_cube has no plate (given a [plate] section, allowed: none)");
    }
    const double nu = n * grain_volume / (w * w * w);
    // The cube is filled by lattice placement (simple cubic, spacing >= 1): at most floor(w)^3 grains.
    const double cells = std::floor(w) * std::floor(w) * std::floor(w);
    if (nu > 0.5 || n > cells) {
      c.add({"grains.count", "box.width", "scene.geometry"},
            "too many grains for the cube (given " + std::to_string(s.grains.count) + ", volume fraction " +
                fmt(nu, 3) + "; allowed at most " + fmt(std::min(cells, 0.5 * w * w * w / grain_volume), 10) +
                " grains for box.width " + fmt(w) + ": nu <= 0.5 and one lattice site per grain)");
    }
    if (s.grains.count < 2) {
      c.add({"grains.count", "scene.geometry"}, "a periodic cube needs at least two grains: its temperature is that of the velocities "
                               "about their mean (given " + std::to_string(s.grains.count) + ", allowed >= 2)");
    }
    if (!(s.run.duration > 0.0)) {
      c.add({"run.duration", "scene.geometry"}, "periodic_cube needs a run time (given " + fmt(s.run.duration) +
                                   ", allowed value > 0, in initial mean free times)");
    }
  }
  if (s.sampling.phases.size() > 1) {
    auto p = s.sampling.phases;
    for (std::size_t i = 1; i < p.size(); ++i) {
      if (!(p[i] > p[i - 1])) {
        c.add({"sampling.phases"}, "must be strictly increasing (given " + fmt(p[i - 1]) + " then " +
                                        fmt(p[i]) + ", allowed increasing values in [0, 1))");
        break;
      }
    }
  }
  if (s.sampling.lateral_column_width > w) {
    c.add({"sampling.lateral_column_width", "box.width"},
          "wider than the box (given " + fmt(s.sampling.lateral_column_width) + " with box.width " + fmt(w) +
              ", allowed 0 < value <= box.width)");
  }
  {
    const auto& e = s.sampling.lateral_bands;
    if (e.size() < 2) {
      c.add({"sampling.lateral_bands"}, "needs at least 2 edges (given " + std::to_string(e.size()) +
                                             ", allowed at least 2 strictly increasing edges in sigma)");
    }
    for (std::size_t i = 1; i < e.size(); ++i) {
      if (!(e[i] > e[i - 1])) {
        c.add({"sampling.lateral_bands"}, "must be strictly increasing (given " + fmt(e[i - 1]) + " then " +
                                               fmt(e[i]) + ", allowed strictly increasing edges in sigma)");
        break;
      }
    }
  }
  if (s.run.block_cycles > s.run.sample_cycles && s.scene.geometry == GeometryKind::vibrated_bed) {
    c.add({"run.block_cycles", "run.sample_cycles"},
          "longer than the sampling (given " + std::to_string(s.run.block_cycles) + " with run.sample_cycles " +
              std::to_string(s.run.sample_cycles) + ", allowed at most sample_cycles; two or more blocks give error bars)");
  }
}

}  // namespace

void check_scene_consistency(const Scene& s, Diagnostics& d) {
  Checker c(s, d);
  check_consistency(s, c);
}

DerivedFigures derive_figures(const Scene& s) {
  DerivedFigures df;
  const Units u(s.grains.diameter, s.scene.gravity);
  df.time_unit_s = u.time_unit();
  df.velocity_unit_ms = u.velocity_unit();
  const double n = static_cast<double>(s.grains.count);
  const double w = s.box.width;
  if (s.scene.geometry == GeometryKind::vibrated_bed) {
    const DriveFigures dr = drive_figures(u, s.plate.amplitude, s.plate.frequency);
    df.v_max_ms = dr.v_max_ms;
    df.a_max_over_g = dr.a_max_over_g;
    df.period_s = dr.period_s;
    df.grains_per_area = n / (w * w);
    df.layer_depth = df.grains_per_area * (std::numbers::pi / 6.0) / kRandomClosePacking;
    df.cycles = static_cast<double>(s.run.transient_cycles + s.run.sample_cycles);
    df.grain_cycles = n * df.cycles;
  } else {
    df.volume_fraction = n * (std::numbers::pi / 6.0) / (w * w * w);
  }
  return df;
}

std::string check_report(const Scene& s) {
  const DerivedFigures df = derive_figures(s);
  std::ostringstream o;
  o << "# resolved scene (" << s.file << ")\n" << to_toml(s) << "\n# derived figures\n";
  o << "# units: sigma = " << fmt(s.grains.diameter) << " m, time unit sqrt(sigma/g) = "
    << fmt(df.time_unit_s) << " s, velocity unit sqrt(g sigma) = " << fmt(df.velocity_unit_ms) << " m/s\n";
  if (s.scene.geometry == GeometryKind::vibrated_bed) {
    o << "# V_max = 2 pi f A = " << fmt(df.v_max_ms, 4) << " m/s\n";
    o << "# a_max/g = Gamma = A (2 pi f)^2 / g = " << fmt(df.a_max_over_g, 4) << "\n";
    o << "# period = " << fmt(df.period_s * 1e3, 5) << " ms\n";
    o << "# grains per area = " << fmt(df.grains_per_area, 5) << " per sigma^2 (paper: 3.333)\n";
    o << "# layer depth at rest = " << fmt(df.layer_depth, 4) << " sigma (at nu = 0.64)\n";
    o << "# expected cost: " << fmt(df.grain_cycles, 4) << " grain-cycles (" << fmt(df.cycles) << " cycles x "
      << s.grains.count << " grains)\n";
    if (s.scene.mode == Mode::hybrid && s.hybrid.band == HybridSection::Band::automatic) {
      o << "# hybrid band: auto, placed after a pilot of " << s.hybrid.pilot_cycles << " cycles of pure MD ("
        << fmt(static_cast<double>(s.hybrid.pilot_cycles) * static_cast<double>(s.grains.count), 4)
        << " grain-cycles of the cost above, in the transient) where the collisions per grain per cycle fall below "
        << fmt(s.hybrid.band_ncoll) << "\n";
    }
  } else {
    o << "# volume fraction = " << fmt(df.volume_fraction, 4) << "\n";
    o << "# expected cost: about " << fmt(static_cast<double>(s.grains.count) * s.run.duration / 2.0, 4)
      << " grain-grain collisions (N x duration / 2)\n";
  }
  return o.str();
}

}  // namespace shaker
