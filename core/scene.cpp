// Strict scene parsing: TOML text -> Scene, every problem collected with file, key, value given
// and what is allowed. Single-key checks happen here; cross-key checks in scene_check.cpp.
#include "core/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "core/errors.hpp"

namespace shaker {

void check_scene_consistency(const Scene& s, Diagnostics& diags);  // scene_check.cpp

const char* to_string(Mode m) {
  switch (m) {
    case Mode::md: return "md";
    case Mode::dsmc: return "dsmc";
    case Mode::hybrid: return "hybrid";
    case Mode::hydro: return "hydro";
  }
  return "?";
}
const char* to_string(GeometryKind g) {
  return g == GeometryKind::vibrated_bed ? "vibrated_bed" : "periodic_cube";
}
const char* to_string(RestitutionLaw l) { return l == RestitutionLaw::walton ? "walton" : "constant"; }

namespace {
// Names of the [hydro] choices, shared by the reader and to_toml.
template <class E>
using Options = std::vector<std::pair<std::string, E>>;
using H = HydroSection;
const Options<H::Backend> kHydroBackends = {{"kinsol", H::Backend::kinsol}, {"snes", H::Backend::snes}};
const Options<H::LinearSolver> kHydroLinearSolvers = {{"direct", H::LinearSolver::direct},
                                                      {"krylov", H::LinearSolver::krylov}};
const Options<H::Closure> kHydroClosures = {{"garzo_dufty", H::Closure::garzo_dufty},
                                            {"jenkins_richman", H::Closure::jenkins_richman}};
const Options<H::G0> kHydroG0 = {{"carnahan_starling", H::G0::carnahan_starling}, {"diverging", H::G0::diverging}};
const Options<H::Theory> kHydroTheories = {{"enskog", H::Theory::enskog}, {"boltzmann", H::Theory::boltzmann}};
const Options<H::RestitutionModel> kHydroRestitution = {{"walton_average", H::RestitutionModel::walton_average},
                                                        {"normal", H::RestitutionModel::normal},
                                                        {"value", H::RestitutionModel::value},
                                                        {"cooling_run", H::RestitutionModel::cooling_run}};
const Options<H::Continuation> kHydroContinuation = {{"auto", H::Continuation::automatic},
                                                     {"none", H::Continuation::none},
                                                     {"restitution", H::Continuation::restitution},
                                                     {"mass", H::Continuation::mass}};
const Options<H::Fallback> kHydroFallback = {{"pseudo_transient", H::Fallback::pseudo_transient},
                                             {"none", H::Fallback::none}};
using D = DsmcSection;
const Options<D::Collision> kDsmcCollision = {{"boltzmann", D::Collision::boltzmann},
                                              {"enskog", D::Collision::enskog}};
const Options<D::EnskogDensity> kDsmcEnskogDensity = {{"layer", D::EnskogDensity::layer},
                                                      {"cell", D::EnskogDensity::cell}};
template <class E>
const char* name_of(const Options<E>& options, E v) {
  for (const auto& [name, x] : options)
    if (x == v) return name.c_str();
  return "?";
}
}  // namespace

const char* to_string(HydroSection::Backend v) { return name_of(kHydroBackends, v); }
const char* to_string(HydroSection::LinearSolver v) { return name_of(kHydroLinearSolvers, v); }
const char* to_string(HydroSection::Closure v) { return name_of(kHydroClosures, v); }
const char* to_string(HydroSection::G0 v) { return name_of(kHydroG0, v); }
const char* to_string(HydroSection::Theory v) { return name_of(kHydroTheories, v); }
const char* to_string(HydroSection::RestitutionModel v) { return name_of(kHydroRestitution, v); }
const char* to_string(HydroSection::Continuation v) { return name_of(kHydroContinuation, v); }
const char* to_string(HydroSection::Fallback v) { return name_of(kHydroFallback, v); }
const char* to_string(DsmcSection::Collision v) { return name_of(kDsmcCollision, v); }
const char* to_string(DsmcSection::EnskogDensity v) { return name_of(kDsmcEnskogDensity, v); }

CollisionParams Scene::collision() const {
  CollisionParams p;
  p.e0 = grains.restitution;
  p.law = grains.restitution_law;
  p.mu = grains.friction;
  p.beta0 = grains.tangential_restitution;
  return p;
}

namespace {

std::string fmt(double x) {
  std::ostringstream o;
  o.precision(10);
  o << x;
  return o.str();
}

std::string describe(const toml::node& n) {
  std::ostringstream o;
  if (n.is_string()) {
    o << '"' << n.as_string()->get() << '"';
  } else if (n.is_table()) {
    o << "a table";
  } else if (n.is_array()) {
    o << "an array";
  } else {
    n.visit([&](const auto& v) { o << v; });
  }
  return o.str();
}

std::string where(const toml::node& n) {
  const auto& src = n.source();
  if (src.begin.line == 0) return "";
  return " at line " + std::to_string(src.begin.line);
}

// Reads one section, remembering which keys were used so that the rest can be reported.
class SectionReader {
 public:
  SectionReader(const toml::table* tbl, std::string section, const std::string& file,
                Diagnostics& d)
      : tbl_(tbl), section_(std::move(section)), file_(file), d_(d) {}

  // A real number in [lo, hi] (open ends when lo_open/hi_open). Integers are accepted.
  double number(const std::string& key, double def, double lo, double hi, bool lo_open = false,
                bool hi_open = false, const std::string& allowed = "") {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    double x;
    if (auto f = n->as_floating_point()) {
      x = f->get();
    } else if (auto i = n->as_integer()) {
      x = static_cast<double>(i->get());
    } else {
      bad(key, "must be a number (given " + describe(*n) + where(*n) + ", allowed " +
                   (allowed.empty() ? range_text(lo, hi, lo_open, hi_open) : allowed) + ")");
      return def;
    }
    const bool ok = std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (!ok) {
      bad(key, "out of range (given " + describe(*n) + where(*n) + ", allowed " +
                   (allowed.empty() ? range_text(lo, hi, lo_open, hi_open) : allowed) + ")");
      return def;
    }
    return x;
  }

  std::int64_t integer(const std::string& key, std::int64_t def, std::int64_t lo, std::int64_t hi) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    auto i = n->as_integer();
    if (!i) {
      bad(key, "must be a whole number (given " + describe(*n) + where(*n) + ", allowed " +
                   std::to_string(lo) + " <= value <= " + std::to_string(hi) + ")");
      return def;
    }
    if (i->get() < lo || i->get() > hi) {
      bad(key, "out of range (given " + describe(*n) + where(*n) + ", allowed " +
                   std::to_string(lo) + " <= value <= " + std::to_string(hi) + ")");
      return def;
    }
    return i->get();
  }

  template <class E>
  E choice(const std::string& key, E def, const std::vector<std::pair<std::string, E>>& options) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    std::string allowed;
    for (const auto& [name, v] : options) allowed += (allowed.empty() ? "" : " | ") + ("\"" + name + "\"");
    auto s = n->as_string();
    if (!s) {
      bad(key, "must be a string (given " + describe(*n) + where(*n) + ", allowed " + allowed + ")");
      return def;
    }
    for (const auto& [name, v] : options)
      if (name == s->get()) return v;
    std::vector<std::string> names;
    for (const auto& o : options) names.push_back(o.first);
    const std::string near = nearest(s->get(), names);
    bad(key, "unknown value (given " + describe(*n) + where(*n) + ", allowed " + allowed + ")" +
                 (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
    return def;
  }

  std::vector<double> number_array(const std::string& key, std::vector<double> def, double lo,
                                   double hi, bool hi_open) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    auto a = n->as_array();
    if (!a) {
      bad(key, "must be an array of numbers (given " + describe(*n) + where(*n) + ", allowed [" +
                   range_text(lo, hi, false, hi_open) + ", ...])");
      return def;
    }
    std::vector<double> out;
    for (const auto& el : *a) {
      double x = NAN;
      if (auto f = el.as_floating_point()) x = f->get();
      else if (auto i = el.as_integer()) x = static_cast<double>(i->get());
      else {
        bad(key, "must be an array of numbers (given element " + describe(el) + where(*n) + ", allowed [" +
                     range_text(lo, hi, false, hi_open) + ", ...])");
        return def;
      }
      if (!std::isfinite(x) || x < lo || (hi_open ? x >= hi : x > hi)) {
        bad(key, "element out of range (given " + fmt(x) + where(*n) + ", allowed " +
                     range_text(lo, hi, false, hi_open) + ")");
        return def;
      }
      out.push_back(x);
    }
    if (out.empty()) {
      bad(key, "must not be empty (given [], allowed at least one value)");
      return def;
    }
    return out;
  }

  // A file path. A relative path written in the scene file is taken relative to the scene file's
  // folder, one given with --set relative to the working directory; the result is absolute, so
  // the resolved scene names the same file wherever it is read. "" stays "" (no file).
  std::string path(const std::string& key, const std::string& def) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    auto s = n->as_string();
    if (!s) {
      bad(key, "must be a string (given " + describe(*n) + where(*n) + ", allowed a file path)");
      return def;
    }
    if (s->get().empty()) return "";
    std::filesystem::path p(s->get());
    if (p.is_relative() && file_of(key) != "--set") p = std::filesystem::path(file_).parent_path() / p;
    std::error_code ec;
    const std::filesystem::path a = std::filesystem::absolute(p, ec);
    return (ec ? p : a).lexically_normal().string();
  }

  // Reports keys that no reader asked for, with the nearest valid key.
  void finish() {
    if (!tbl_) return;
    for (const auto& [k, v] : *tbl_) {
      const std::string key(k.str());
      if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
      const std::string near = nearest(key, known_);
      d_.add(file_of(key), section_ + "." + key,
             "unknown key (given " + describe(v) + where(v) + ", allowed keys of [" + section_ +
                 "]: " + list(known_) + ")" +
                 (near.empty() ? "" : "; did you mean \"" + section_ + "." + near + "\"?"));
    }
  }

  void set_override_keys(const std::set<std::string>* o) { overrides_ = o; }

 private:
  const toml::node* find(const std::string& key) const { return tbl_ ? tbl_->get(key) : nullptr; }
  std::string file_of(const std::string& key) const {
    return overrides_ && overrides_->count(section_ + "." + key) ? "--set" : file_;
  }
  void bad(const std::string& key, const std::string& what) {
    d_.add(file_of(key), section_ + "." + key, what);
  }
  static std::string range_text(double lo, double hi, bool lo_open, bool hi_open) {
    std::string s;
    if (std::isfinite(lo)) s += fmt(lo) + (lo_open ? " < " : " <= ");
    s += "value";
    if (std::isfinite(hi)) s += std::string(hi_open ? " < " : " <= ") + fmt(hi);
    if (!std::isfinite(lo) && !std::isfinite(hi)) s = "a finite number";
    return s;
  }
  static std::string list(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  const toml::table* tbl_;
  std::string section_;
  const std::string& file_;
  Diagnostics& d_;
  std::vector<std::string> known_;
  const std::set<std::string>* overrides_ = nullptr;
};

const std::vector<std::string> kSections = {"scene", "grains", "box", "plate", "run",
                                            "sampling", "md", "dsmc", "hybrid", "hydro"};

// Applies KEY=VALUE overrides onto the parsed table, reporting malformed ones.
void apply_overrides(toml::table& root, const std::vector<Override>& overrides, Diagnostics& d,
                     std::set<std::string>& override_keys) {
  for (const auto& o : overrides) {
    const auto dot = o.key.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == o.key.size() ||
        o.key.find('.', dot + 1) != std::string::npos) {
      d.add("--set", o.key, "key must be SECTION.KEY (given \"" + o.key + "\", e.g. grains.restitution)");
      continue;
    }
    const std::string sec = o.key.substr(0, dot), key = o.key.substr(dot + 1);
    if (std::find(kSections.begin(), kSections.end(), sec) == kSections.end()) {
      const std::string near = nearest(sec, kSections);
      d.add("--set", o.key, "unknown section (given \"" + sec + "\")" +
                                (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
      continue;
    }
    // The value is TOML; a bare word that does not parse is taken as a string (mode=md).
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + o.value);
    } catch (const toml::parse_error&) {
      std::string quoted = "\"";
      for (char c : o.value) {
        if (c == '"' || c == '\\') quoted += '\\';
        quoted += c;
      }
      quoted += "\"";
      try {
        parsed = toml::parse("v = " + quoted);
      } catch (const toml::parse_error& e) {
        d.add("--set", o.key, std::string("value is not valid TOML (given \"") + o.value + "\")");
        continue;
      }
    }
    toml::node* v = parsed.get("v");
    auto* section = root.get(sec);
    if (section && !section->is_table()) {
      d.add("--set", sec, "is not a table in the scene file");
      continue;
    }
    if (!section) {
      root.insert(sec, toml::table{});
      section = root.get(sec);
    }
    section->as_table()->insert_or_assign(key, *v);
    override_keys.insert(o.key);
  }
}

Scene read_table(const toml::table& root, const std::string& file,
                 const std::set<std::string>& override_keys, Diagnostics& d) {
  Scene s;
  s.file = file;
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (std::find(kSections.begin(), kSections.end(), key) == kSections.end()) {
      const std::string near = nearest(key, kSections);
      d.add(file, key, "unknown section (given " + describe(v) + where(v) +
                           ", allowed: scene, grains, box, plate, run, sampling, md, dsmc, hybrid, hydro)" +
                           (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
    } else if (!v.is_table()) {
      d.add(file, key, "must be a table (given " + describe(v) + where(v) + ", allowed [" + key + "] with its keys)");
    }
  }
  auto table_of = [&](const char* name) -> const toml::table* {
    const toml::node* n = root.get(name);
    return n ? n->as_table() : nullptr;
  };
  const double inf = INFINITY;

  {
    SectionReader r(table_of("scene"), "scene", file, d);
    r.set_override_keys(&override_keys);
    s.scene.mode = r.choice<Mode>("mode", Mode::md,
                                  {{"md", Mode::md}, {"dsmc", Mode::dsmc}, {"hybrid", Mode::hybrid},
                                   {"hydro", Mode::hydro}});
    s.scene.geometry = r.choice<GeometryKind>(
        "geometry", GeometryKind::vibrated_bed,
        {{"vibrated_bed", GeometryKind::vibrated_bed}, {"periodic_cube", GeometryKind::periodic_cube}});
    s.scene.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, INT64_MAX));
    s.scene.gravity = r.number("gravity", 9.81, 0.0, inf, true, false, "value > 0 (m/s^2)");
    r.finish();
  }
  {
    SectionReader r(table_of("grains"), "grains", file, d);
    r.set_override_keys(&override_keys);
    s.grains.count = r.integer("count", s.grains.count, 1, 100'000'000);
    s.grains.diameter = r.number("diameter", s.grains.diameter, 0.0, inf, true, false, "value > 0 (metres)");
    s.grains.restitution = r.number("restitution", s.grains.restitution, 0.0, 1.0);
    s.grains.restitution_law = r.choice<RestitutionLaw>(
        "restitution_law", RestitutionLaw::walton,
        {{"walton", RestitutionLaw::walton}, {"constant", RestitutionLaw::constant}});
    s.grains.friction = r.number("friction", s.grains.friction, 0.0, inf, false, false, "0 <= value (finite)");
    s.grains.tangential_restitution = r.number("tangential_restitution", s.grains.tangential_restitution, -1.0, 1.0);
    s.grains.temperature_ratio = r.number("temperature_ratio", 1.0, 0.0, inf, false, false, "0 <= value (finite)");
    r.finish();
  }
  {
    SectionReader r(table_of("box"), "box", file, d);
    r.set_override_keys(&override_keys);
    s.box.width = r.number("width", s.box.width, 4.0, 1e6, false, false, "4 <= value <= 1e6 (sigma)");
    s.box.height = r.number("height", s.box.height, 4.0, 1e7, false, false, "4 <= value <= 1e7 (sigma)");
    r.finish();
  }
  {
    s.has_plate_section = table_of("plate") != nullptr;
    SectionReader r(table_of("plate"), "plate", file, d);
    r.set_override_keys(&override_keys);
    s.plate.amplitude = r.number("amplitude", s.plate.amplitude, 0.0, 1e6, false, false, "0 <= value (sigma)");
    s.plate.frequency = r.number("frequency", s.plate.frequency, 0.0, 1e7, true, false, "value > 0 (Hz)");
    r.finish();
  }
  {
    SectionReader r(table_of("run"), "run", file, d);
    r.set_override_keys(&override_keys);
    s.run.transient_cycles = r.integer("transient_cycles", s.run.transient_cycles, 0, 100'000'000);
    s.run.sample_cycles = r.integer("sample_cycles", s.run.sample_cycles, 1, 100'000'000);
    s.run.duration = r.number("duration", s.run.duration, 0.0, 1e9, false, false, "0 <= value (mean free times)");
    s.run.checkpoint_every = r.integer("checkpoint_every", s.run.checkpoint_every, 0, 100'000'000);
    s.run.block_cycles = r.integer("block_cycles", s.run.block_cycles, 0, 100'000'000);
    // 0: one-cycle blocks, or longer ones for long runs so that at most 128 are kept (each holds
    // every slab and phase's moments); the error bars join them into batches anyway.
    if (s.run.block_cycles == 0) s.run.block_cycles = std::max<std::int64_t>(1, s.run.sample_cycles / 128);
    r.finish();
  }
  {
    SectionReader r(table_of("sampling"), "sampling", file, d);
    r.set_override_keys(&override_keys);
    s.sampling.bin_height = r.number("bin_height", s.sampling.bin_height, 0.0, 1e6, true, false, "value > 0 (sigma)");
    s.sampling.phases = r.number_array("phases", s.sampling.phases, 0.0, 1.0, true);
    s.sampling.vdf_bins = r.integer("vdf_bins", s.sampling.vdf_bins, 2, 100'000);
    s.sampling.vdf_cmax = r.number("vdf_cmax", s.sampling.vdf_cmax, 0.0, 1e3, true, false, "0 < value <= 1000");
    s.sampling.energy_points_per_cycle = r.integer("energy_points_per_cycle", s.sampling.energy_points_per_cycle, 1, 10'000);
    s.sampling.timeseries_points = r.integer("timeseries_points", s.sampling.timeseries_points, 2, 10'000'000);
    s.sampling.phase_space_bins = r.integer("phase_space_bins", s.sampling.phase_space_bins, 2, 100'000);
    s.sampling.phase_space_vmax = r.number("phase_space_vmax", s.sampling.phase_space_vmax, 0.0, 1e6, true, false,
                                           "value > 0 (sqrt(g sigma))");
    // Default 10 sigma, or the box width in a narrower box (checked against box.width in scene_check).
    s.sampling.lateral_column_width =
        r.number("lateral_column_width", std::min(10.0, s.box.width), 0.0, 1e6, true, false,
                 "0 < value <= box.width (sigma)");
    s.sampling.lateral_bands = r.number_array("lateral_bands", s.sampling.lateral_bands, -inf, inf, false);
    r.finish();
  }
  {
    SectionReader r(table_of("md"), "md", file, d);
    r.set_override_keys(&override_keys);
    s.md.collapse_time = r.number("collapse_time", s.md.collapse_time, 0.0, 1.0, false, false, "0 <= value <= 1");
    s.md.rest_speed = r.number("rest_speed", s.md.rest_speed, 0.0, 1.0, false, false, "0 <= value <= 1");
    r.finish();
  }
  {
    SectionReader r(table_of("hydro"), "hydro", file, d);
    r.set_override_keys(&override_keys);
    HydroSection& h = s.hydro;
    h.backend = r.choice<H::Backend>("backend", h.backend, kHydroBackends);
    h.linear_solver = r.choice<H::LinearSolver>("linear_solver", h.linear_solver, kHydroLinearSolvers);
    h.closure = r.choice<H::Closure>("closure", h.closure, kHydroClosures);
    h.g0 = r.choice<H::G0>("g0", h.g0, kHydroG0);
    h.theory = r.choice<H::Theory>("theory", h.theory, kHydroTheories);
    h.max_volume_fraction = r.number("max_volume_fraction", h.max_volume_fraction, 0.3, 0.74);
    h.grid_points = r.integer("grid_points", h.grid_points, 8, 1'000'000);
    h.z_bottom = r.number("z_bottom", h.z_bottom, 0.0, 1e7, false, false, "0 <= value <= 1e7 (sigma)");
    h.z_top = r.number("z_top", s.box.height, 0.0, 1e7, true, false, "0 < value <= 1e7 (sigma; default box.height)");
    h.boundary_file = r.path("boundary_file", h.boundary_file);
    h.boundary_temperature = r.number("boundary_temperature", h.boundary_temperature, 0.0, 1e12, false, false,
                                      "0 <= value (g sigma; 0 = from boundary_file)");
    h.mass_above = r.number("mass_above", h.mass_above, 0.0, 1e9, false, false,
                            "0 <= value (grains per sigma^2; 0 = from boundary_file)");
    h.restitution_model = r.choice<H::RestitutionModel>("restitution_model", h.restitution_model, kHydroRestitution);
    h.restitution_value = r.number("restitution_value", h.restitution_value, 0.0, 1.0, true, false);
    h.cooling_file = r.path("cooling_file", h.cooling_file);
    h.tolerance = r.number("tolerance", h.tolerance, 0.0, 1e-2, true, false);
    h.max_iterations = r.integer("max_iterations", h.max_iterations, 1, 10'000);
    h.continuation = r.choice<H::Continuation>("continuation", h.continuation, kHydroContinuation);
    h.fallback = r.choice<H::Fallback>("fallback", h.fallback, kHydroFallback);
    h.max_pseudo_steps = r.integer("max_pseudo_steps", h.max_pseudo_steps, 1, 1'000'000);
    r.finish();
  }
  {
    SectionReader r(table_of("dsmc"), "dsmc", file, d);
    r.set_override_keys(&override_keys);
    DsmcSection& k = s.dsmc;
    k.collision = r.choice<D::Collision>("collision", k.collision, kDsmcCollision);
    k.enskog_density = r.choice<D::EnskogDensity>("enskog_density", k.enskog_density, kDsmcEnskogDensity);
    k.time_step = r.number("time_step", k.time_step, 0.0, 1e6, false, false,
                           "0 <= value (bed: plate periods, cube: tau0; 0 = auto)");
    k.cell_height = r.number("cell_height", k.cell_height, 0.0, 1e7, false, false, "0 <= value (sigma; 0 = auto)");
    k.cell_width = r.number("cell_width", k.cell_width, 0.0, 1e7, false, false,
                            "0 <= value (sigma; 0 = whole layers)");
    k.subcell_simulators = r.number("subcell_simulators", k.subcell_simulators, 0.0, 1e9, false, false,
                                    "0 <= value (simulators per sub-cell; 0 = off)");
    k.weight = r.number("weight", k.weight, 0.0, 1e9, true, false, "value > 0 (grains per simulator)");
    r.finish();
  }
  {
    SectionReader r(table_of("hybrid"), "hybrid", file, d);
    r.set_override_keys(&override_keys);
    HybridSection& b = s.hybrid;
    b.band_bottom = r.number("band_bottom", b.band_bottom, 0.0, 1e7, true, false,
                             "value > 0 (sigma above the plate's mean position)");
    b.band_top = r.number("band_top", b.band_top, 0.0, 1e7, true, false,
                          "value > 0 (sigma above the plate's mean position)");
    b.exchange_interval = r.number("exchange_interval", b.exchange_interval, 0.0, 1e3, true, false,
                                   "value > 0 (plate periods)");
    b.cross_cell_width = r.number("cross_cell_width", b.cross_cell_width, 0.0, 1e7, false, false,
                                  "0 <= value (sigma; 0 = whole layers)");
    r.finish();
  }
  check_scene_consistency(s, d);
  return s;
}

}  // namespace

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", text, "must be KEY=VALUE (given \"" + text + "\", e.g. grains.restitution=0.85)");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

Scene parse_scene(const std::string& toml_text, const std::string& file,
                  const std::vector<Override>& overrides) {
  toml::table root;
  try {
    root = toml::parse(toml_text, file);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw InputError(file, "",
                     "malformed TOML at line " + std::to_string(src.begin.line) + ", column " +
                         std::to_string(src.begin.column) + ": " + std::string(e.description()));
  }
  Diagnostics d;
  std::set<std::string> override_keys;
  apply_overrides(root, overrides, d, override_keys);
  Scene s = read_table(root, file, override_keys, d);
  if (!d.empty()) d.raise();
  return s;
}

Scene load_scene(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the scene file (missing or unreadable)");
  std::stringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read the scene file");
  return parse_scene(buf.str(), path, overrides);
}

namespace {

// Shortest decimal that reads back as the same double (toml++'s printer uses 17 digits).
std::string format_float(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string format_value(const toml::node& v) {
  if (auto f = v.as_floating_point()) return format_float(f->get());
  if (auto a = v.as_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + format_value(*a->get(i));
    return s + "]";
  }
  std::ostringstream o;
  v.visit([&](const auto& x) { o << x; });
  return o.str();
}

// The resolved scene as TOML: one [section] per table, keys in the table's (sorted) order.
std::string format_toml(const toml::table& root) {
  std::string out;
  for (const auto& [name, sec] : root) {
    const auto* t = sec.as_table();
    if (!t) continue;
    out += (out.empty() ? "[" : "\n[") + std::string(name.str()) + "]\n";
    for (const auto& [k, v] : *t) out += std::string(k.str()) + " = " + format_value(v) + "\n";
  }
  return out;
}

}  // namespace

std::string to_toml(const Scene& s) {
  toml::table root;
  root.insert("scene", toml::table{{"mode", to_string(s.scene.mode)},
                                   {"geometry", to_string(s.scene.geometry)},
                                   {"seed", static_cast<std::int64_t>(s.scene.seed)},
                                   {"gravity", s.scene.gravity}});
  root.insert("grains", toml::table{{"count", s.grains.count},
                                    {"diameter", s.grains.diameter},
                                    {"restitution", s.grains.restitution},
                                    {"restitution_law", to_string(s.grains.restitution_law)},
                                    {"friction", s.grains.friction},
                                    {"tangential_restitution", s.grains.tangential_restitution},
                                    {"temperature_ratio", s.grains.temperature_ratio}});
  root.insert("box", toml::table{{"width", s.box.width}, {"height", s.box.height}});
  if (s.scene.geometry == GeometryKind::vibrated_bed) {
    root.insert("plate", toml::table{{"amplitude", s.plate.amplitude}, {"frequency", s.plate.frequency}});
  }
  root.insert("run", toml::table{{"transient_cycles", s.run.transient_cycles},
                                 {"sample_cycles", s.run.sample_cycles},
                                 {"duration", s.run.duration},
                                 {"checkpoint_every", s.run.checkpoint_every},
                                 {"block_cycles", s.run.block_cycles}});
  toml::array phases;
  for (double p : s.sampling.phases) phases.push_back(p);
  toml::array bands;
  for (double e : s.sampling.lateral_bands) bands.push_back(e);
  root.insert("sampling", toml::table{{"bin_height", s.sampling.bin_height},
                                      {"phases", phases},
                                      {"vdf_bins", s.sampling.vdf_bins},
                                      {"vdf_cmax", s.sampling.vdf_cmax},
                                      {"energy_points_per_cycle", s.sampling.energy_points_per_cycle},
                                      {"timeseries_points", s.sampling.timeseries_points},
                                      {"phase_space_bins", s.sampling.phase_space_bins},
                                      {"phase_space_vmax", s.sampling.phase_space_vmax},
                                      {"lateral_column_width", s.sampling.lateral_column_width},
                                      {"lateral_bands", bands}});
  root.insert("md", toml::table{{"collapse_time", s.md.collapse_time}, {"rest_speed", s.md.rest_speed}});
  const DsmcSection& k = s.dsmc;
  root.insert("dsmc", toml::table{{"collision", to_string(k.collision)},
                                  {"enskog_density", to_string(k.enskog_density)},
                                  {"time_step", k.time_step},
                                  {"cell_height", k.cell_height},
                                  {"cell_width", k.cell_width},
                                  {"subcell_simulators", k.subcell_simulators},
                                  {"weight", k.weight}});
  root.insert("hybrid", toml::table{{"band_bottom", s.hybrid.band_bottom},
                                    {"band_top", s.hybrid.band_top},
                                    {"exchange_interval", s.hybrid.exchange_interval},
                                    {"cross_cell_width", s.hybrid.cross_cell_width}});
  const HydroSection& h = s.hydro;
  root.insert("hydro", toml::table{{"backend", to_string(h.backend)},
                                   {"linear_solver", to_string(h.linear_solver)},
                                   {"closure", to_string(h.closure)},
                                   {"g0", to_string(h.g0)},
                                   {"theory", to_string(h.theory)},
                                   {"max_volume_fraction", h.max_volume_fraction},
                                   {"grid_points", h.grid_points},
                                   {"z_bottom", h.z_bottom},
                                   {"z_top", h.z_top},
                                   {"boundary_file", h.boundary_file},
                                   {"boundary_temperature", h.boundary_temperature},
                                   {"mass_above", h.mass_above},
                                   {"restitution_model", to_string(h.restitution_model)},
                                   {"restitution_value", h.restitution_value},
                                   {"cooling_file", h.cooling_file},
                                   {"tolerance", h.tolerance},
                                   {"max_iterations", h.max_iterations},
                                   {"continuation", to_string(h.continuation)},
                                   {"fallback", to_string(h.fallback)},
                                   {"max_pseudo_steps", h.max_pseudo_steps}});
  return format_toml(root);
}

}  // namespace shaker
