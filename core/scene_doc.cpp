// docs/scene.md from the settings table: the page's prose lives here, the keys' tables are
// generated from the rows (default, accepted values, unit, meaning).
#include "core/scene_doc.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>

#include "core/errors.hpp"
#include "core/scene_check.hpp"
#include "core/scene_reader.hpp"
#include "core/scene_table.hpp"

namespace shaker {

namespace {

const char* kIntro = R"(# Scene reference

<!-- Generated from core/scene_table.cpp by `build/shaker-docs scene > docs/scene.md`: edit the
rows there (or the prose in core/scene_doc.cpp), not this page; a unit test checks the two agree. -->

A scene is a TOML file. Every key is optional (defaults below); unknown keys are errors with a
suggestion. Lengths are in grain diameters σ unless stated; σ itself is in metres, frequencies in
Hz, gravity in m/s². Internally shaker works in σ = m = g = 1 (time unit √(σ/g), velocity unit
√(gσ)); the conversion happens once, in `core/units.cpp`. `shaker check SCENE.toml` prints the
resolved scene and derived figures. `--set SECTION.KEY=VALUE` overrides a key with the same checks
(VALUE is one TOML value; a bare word is taken as a string). What is checked before a run: the
last section.

Each section's table gives a key's default, the values the key accepts on its own (brackets:
closed ends, parentheses: open ends), its unit and its meaning. The cross-key checks at the end
narrow some of these.

What a run guarantees (`shaker run --help`, `shaker resume --help`):

- **Checked before the first event**: the output `OUT.h5` and its checkpoint `OUT.checkpoint.h5`
  each a regular file or nothing (never a directory or a device), in a folder that exists and
  takes a new file; a lock (`OUT.lock`, flock) held for the run's lifetime, so a second run or
  resume on the same output is refused (exit 2). `resume` checks its output the same way, and
  writes it beside the checkpoint unless `-o` is given.
- **`--force` may replace** a regular `OUT.h5` and the waiting checkpoint of an earlier,
  interrupted run, nothing else; without it a waiting checkpoint is never deleted.
- **A checkpoint** is written at a stop of the schedule (every `run.checkpoint_every` cycles, and
  on SIGINT/SIGTERM, which are seen within about a second inside any advance: the last stop's
  state is written, exit 1; a second signal exits at once). It holds a checksum over its state and
  scene; `resume` verifies it and checks the state against the stored scene (solver, grains, time),
  naming the checkpoint when it refuses (exit 2). A resumed run's output equals an uninterrupted
  one's. Mode hydro keeps no checkpoint: an interrupt ends it with nothing written.
- **Temporary files** (`OUT.h5.tmp-PID`) are renamed into place or removed, on every failure path.
)";

// Prose before a section's table.
const std::map<std::string, std::string> kSectionIntro = {
    {"dsmc",
     "The DSMC (`scene.mode = \"dsmc\"`; model, knobs and their effect in [dsmc.md](dsmc.md)). The keys are\n"
     "read and checked in every mode, used only in dsmc mode (the cross-key checks below too). `shaker\n"
     "check` prints a `# warning:` line for each knob that looks coarse for the scene\n"
     "(`kinetic::check_knobs`): the scene is still valid.\n"},
    {"hybrid",
     "The band between the MD and the DSMC (`scene.mode = \"hybrid\"`, vibrated_bed only; method and cost\n"
     "in [hybrid.md](hybrid.md)). Heights are of grain centres above the plate's mean position. The DSMC\n"
     "part takes its knobs from `[dsmc]` (same rules as dsmc mode). `shaker check` warns when a grain\n"
     "falling from the lid would cover more than the band's thickness in one exchange interval.\n"},
    {"hydro",
     "The steady continuum solver (`scene.mode = \"hydro\"`; model, closures and numerics in\n"
     "[hydro.md](hydro.md)). The keys are read and checked in every mode, used only in hydro mode.\n"
     "Temperatures in gσ (per unit mass, as in the output), masses in grains per σ².\n"},
};

const char* kOutro = R"(
## Paths and cross-key checks

File paths written in a scene are relative to the scene file's folder; given with `--set`, to the
working directory; the resolved scene holds them absolute.

Cross-key checks: the grains must fit under the lid at random close packing (ν ≤ 0.64 of the volume
between the plate's top position and the lid); 2A + 2 < height; periodic_cube takes no `[plate]`,
needs `run.duration` > 0 and at least two grains, and at most one lattice site per grain with ν ≤ 0.5;
vibrated_bed takes no `run.duration` and needs `run.block_cycles` ≤ `run.sample_cycles`;
`sampling.phases` and `sampling.lateral_bands` strictly increasing, at least 2 band edges;
`sampling.lateral_column_width` ≤ `box.width`. `grains.restitution` = 0 is refused in md and hybrid
modes. In dsmc and hybrid modes: `dsmc.weight` = 1, `dsmc.cell_height` at most the box's height
(bed) or side (cube), `dsmc.cell_width` ≤ `box.width`. In hybrid mode: geometry vibrated_bed; with
`band = "manual"`, `plate.amplitude` + 1 ≤ `band_bottom` < `band_top` ≤ `box.height` − 1; with
`band = "auto"`, `band_bottom` and `band_top` left at their defaults, `pilot_cycles` ≤
`run.transient_cycles`, `plate.amplitude` + 2 + `band_width` ≤ `box.height`, `exchange_interval`
at most half the pilot's counted (second-half) cycles, and, unless it divides `pilot_cycles`,
`pilot_cycles` + `exchange_interval` ≤ `run.transient_cycles`. In hydro mode: geometry
vibrated_bed; `z_bottom` < `box.height`, `z_bottom` < `z_top` ≤ `box.height`; either an existing
`boundary_file` (and `boundary_temperature` = `mass_above` = 0) or both values > 0, with
`mass_above` at most `grains.count / box.width²` and at most what fits between z_bottom and z_top at
`max_volume_fraction`; `cooling_file` must exist with `restitution_model = "cooling_run"`;
`linear_solver = "krylov"` needs `backend = "snes"`; the boundary file is read (by `shaker check`
too): `z_bottom` must lie within its profile with grains there in every sampled phase.
)";

std::string number_text(double x);

// What is refused before a run, stated from the bounds the code checks.
std::string checks_text() {
  const auto mib = [](double b) { return std::to_string(static_cast<long long>(b / (1u << 20))) + " MiB"; };
  const auto gib = [](double b) { return std::to_string(static_cast<long long>(b / (1u << 30))) + " GiB"; };
  std::string s = R"(
## Checked before a run

`shaker check` and `shaker run` apply the same checks, all before a run's first event (or a hydro
solve), and refuse with exit status 2 and one line per problem, `error: FILE: KEY: what is wrong
(given VALUE, allowed ...)`: at most )";
  s += std::to_string(kMaxDiagnostics) + R"( lines, then a count of the rest. FILE is the scene file,
or `--set` when the value (or, for a cross-key problem, one of the values it reads) came from
`--set`; a cross-key check that reads a value already refused stays silent (its default stands in,
which nobody gave).

- The scene file: a regular file (a directory, FIFO or device is refused) of at most )";
  s += mib(static_cast<double>(scene_detail::kMaxSceneBytes)) + ",\n  nested at most " +
       std::to_string(scene_detail::kMaxNesting) + R"( levels (tables, dotted keys, arrays, inline tables), valid TOML.
- `--set KEY=VALUE`: KEY is SECTION.KEY, each at most once; VALUE is exactly one TOML value on one
  line (a bare word without spaces or TOML punctuation is a string; anything else that does not
  parse is refused, never cut short).
- Every key: its type and the range in its table (messages state both limits); the cross-key
  checks above.
- The solvers' setup. On the vibrated bed in md, dsmc and hybrid modes the initial lattice (spacing
  1.1σ, in layers above the plate's top) must stay half a grain below the lid; the MD's cell grid
  has at most 65535 cells along an axis and )";
  s += "2^" + std::to_string(static_cast<int>(std::log2(kMaxMdCells))) + " in all; the DSMC has at most " +
       number_text(kMaxDsmcCells) + R"( collision cells; the profile arrays
  (slabs × phases × blocks of cycles, each slab with its velocity, VDF and phase-space histograms),
  the lateral map, and the schedule of stops with its energy series take at most )";
  s += gib(kMaxSampleBytes) + R"( each. In hydro mode the boundary and cooling files are read and
  checked, and the backend must be part of the build.
- Options: each at most once, but `--set`; `-o` names a file, not a folder.

A result that contradicts its own targets is an error (exit 1, nothing written): hydro's column top
must lie within 10⁻³ (relative to its height above `z_bottom`) of `z_top`.
)";
  return s;
}

// A number as the docs write it: shortest form, 10⁶ for large powers of ten, 1e-5 not 1e-05.
std::string number_text(double x) {
  if (std::isinf(x)) return x > 0 ? "∞" : "−∞";
  const double k = std::log10(std::abs(x));
  if (x > 0 && k >= 4 && k == std::round(k)) {
    static const char* sup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string e;
    for (char c : std::to_string(static_cast<int>(k))) e += sup[c - '0'];
    return "10" + e;
  }
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, res.ptr);
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '-') out += i == 0 ? "−" : "-";
    else if (s[i] == '+') continue;
    else if (s[i] == '0' && i > 0 && (s[i - 1] == 'e' || s[i - 1] == '-' || s[i - 1] == '+') && s.find('e') < i) continue;
    else out += s[i];
  }
  return out;
}

std::string range_text(double lo, double hi, bool lo_open, bool hi_open) {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (!has_lo && !has_hi) return "finite";
  std::string s;  // appended piece by piece (GCC 12 warns falsely on "literal" + temporary)
  if (!has_hi) return s.append(lo_open ? "> " : "≥ ").append(number_text(lo));
  if (!has_lo) return s.append(hi_open ? "< " : "≤ ").append(number_text(hi));
  s.append(lo_open ? "(" : "[").append(number_text(lo)).append(", ").append(number_text(hi));
  return s.append(hi_open ? ")" : "]");
}

std::string quoted(const std::string& s) { return "`\"" + s + "\"`"; }

std::string default_text(const Setting& row) {
  if (!row.default_text.empty()) return row.default_text;
  const SettingValue& v = row.default_value;
  if (const auto* x = std::get_if<double>(&v)) return number_text(*x);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return number_text(static_cast<double>(*i));
  if (const auto* s = std::get_if<std::string>(&v)) return quoted(*s);
  std::string a = "[";
  for (double e : std::get<std::vector<double>>(v)) a += (a.size() > 1 ? ", " : "") + number_text(e);
  return a + "]";
}

std::string allowed_text(const Setting& row) {
  switch (row.type) {
    case SettingType::number: return range_text(row.lo, row.hi, row.lo_open, row.hi_open);
    case SettingType::integer:
      if (row.int_hi == std::numeric_limits<std::int64_t>::max()) return "whole, ≥ " + number_text(double(row.int_lo));
      return "whole, " + number_text(double(row.int_lo)) + " … " + number_text(double(row.int_hi));
    case SettingType::choice: {
      std::string s;
      for (const auto& o : row.options) s += (s.empty() ? "" : ", ") + quoted(o);
      return s;
    }
    case SettingType::number_array: {
      const std::string r = range_text(row.lo, row.hi, false, row.hi_open);
      return "non-empty array, elements " + (r == "finite" ? r : "in " + r);
    }
    case SettingType::path: return "a file path, or `\"\"`";
    case SettingType::string: return "a string";
  }
  return "";
}

}  // namespace

std::string scene_reference_page() {
  std::string out = kIntro;
  for (const std::string& section : scene_sections()) {
    out += "\n## [" + section + "]\n\n";
    if (const auto it = kSectionIntro.find(section); it != kSectionIntro.end()) out += it->second + "\n";
    out += "| key | default | allowed | unit | meaning |\n| --- | --- | --- | --- | --- |\n";
    for (const Setting& row : scene_settings()) {
      if (row.section != section) continue;
      out += "| `" + row.name() + "` | " + default_text(row) + " | " + allowed_text(row) + " | " + row.unit +
             " | " + row.doc + " |\n";
    }
  }
  return out + kOutro + checks_text();
}

}  // namespace shaker
