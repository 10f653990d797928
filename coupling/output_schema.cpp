// The result file's table (coupling/output_schema.hpp) and the page and Python module made from it.
#include "coupling/output_schema.hpp"

#include <algorithm>
#include <cstring>
#include <sstream>
#include <vector>

namespace shaker {

namespace {

constexpr unsigned kAll = kAllSolvers, kBoth = kBothGeometries, kBed = kBedBit, kCube = kCubeBit;

// Rows before the /run counters, then after them (the counters go between, in run_counters order).
const OutputRow kHead[] = {
    {"/scene", "toml", "string", "", kAll, kBoth, "the fully resolved scene as run (`shaker run` of it repeats the run)"},
    {"/run", "mode", "string", "", kAll, kBoth, "scene.mode: md, dsmc or hybrid"},
    {"/run", "geometry", "string", "", kAll, kBoth, "scene.geometry: vibrated_bed or periodic_cube"},
    {"/run", "version", "string", "", kAll, kBoth, "the shaker version that wrote the file"},
    {"/run", "seed", "int", "", kAll, kBoth, "scene.seed"},
    {"/run", "wall_seconds", "double", "s", kAll, kBoth, "wall-clock time of the run, resumed parts included"},
};

const OutputRow kTail[] = {
    {"/run", "band_bottom", "double", "σ", kHybridBit, kBed,
     "the band's bottom in use: `hybrid.band_bottom`, or where the pilot placed it (`hybrid.band = \"auto\"`)"},
    {"/run", "band_top", "double", "σ", kHybridBit, kBed, "the band's top in use"},
    {"/run", "pilot_md_events", "int", "", kHybridBit, kBed,
     "automatic band: the MD's events over the pilot (its cost); 0 with a manual band"},
    {"/run", "pilot_found", "int", "", kHybridBit, kBed,
     "automatic band: 1 when a height was dilute enough, 0 when the band went to the top and the run stayed "
     "pure MD; 1 with a manual band"},
    {"/run", "events_per_second", "double", "1/s", kAll, kBoth, "`events` / `wall_seconds` (0 when no time was measured)"},
    {"/run", "grains", "int", "", kAll, kBoth, "grains.count"},
    {"/run", "time_unit_seconds", "double", "s", kAll, kBoth,
     "vibrated_bed: the internal time unit √(σ/g) in seconds; periodic_cube: 0"},
    // Plain time series (the driver's record, written in the order of their names).
    {"/energy/dissipated", nullptr, "nt", "mgσ", kAll, kBoth,
     "energy dissipated so far, `dissipated_grain` + `dissipated_plate` + the lid's: E(t) − E(0) = `injected` − `dissipated` to round-off"},
    {"/energy/dissipated_grain", nullptr, "nt", "mgσ", kAll, kBoth, "energy dissipated so far in grain–grain collisions"},
    {"/energy/dissipated_plate", nullptr, "nt", "mgσ", kAll, kBoth, "energy dissipated so far in collisions with the plate"},
    {"/energy/injected", nullptr, "nt", "mgσ", kAll, kBoth, "energy injected so far by the plate"},
    {"/energy/kinetic", nullptr, "nt", "mgσ", kAll, kBoth, "translational kinetic energy of all grains"},
    {"/energy/potential", nullptr, "nt", "mgσ", kAll, kBoth, "gravitational potential energy of all grains"},
    {"/energy/rotational", nullptr, "nt", "mgσ", kAll, kBoth, "rotational kinetic energy of all grains"},
    {"/energy/time", nullptr, "nt", "√(σ/g); τ0", kAll, kBoth,
     "time of each energy point: vibrated_bed in internal units, periodic_cube in mean free times τ = ω0 t"},
    {"/timeseries/T_rotational", nullptr, "nt", "T0", kAll, kCube, "rotational temperature per degree of freedom"},
    {"/timeseries/T_translational", nullptr, "nt", "T0", kAll, kCube, "translational temperature per degree of freedom"},
    {"/timeseries/a2", nullptr, "nt", "", kAll, kCube, "Sonine coefficient a2 of the velocity distribution"},
    {"/timeseries/time", nullptr, "nt", "τ0", kAll, kCube, "time of each point in mean free times"},
    // Vibrated bed: profiles by phase and slab.
    {"/profiles/z", nullptr, "nz", "σ", kAll, kBed, "slab centres above the plate's mean position"},
    {"/profiles/phase", nullptr, "np", "", kAll, kBed, "sampled phases ft (sampling.phases)"},
    {"/profiles/nu", nullptr, "np, nz", "", kAll, kBed, "volume fraction (NaN in an empty slab)"},
    {"/profiles/T", nullptr, "np, nz", "gσ", kAll, kBed, "granular temperature per unit mass"},
    {"/profiles/Tx", nullptr, "np, nz", "gσ", kAll, kBed, "horizontal temperature (x and y pooled)"},
    {"/profiles/Tz", nullptr, "np, nz", "gσ", kAll, kBed, "vertical temperature"},
    {"/profiles/gamma3", nullptr, "np, nz", "", kAll, kBed, "skewness of c_x (x and y pooled)"},
    {"/profiles/gamma4", nullptr, "np, nz", "", kAll, kBed, "kurtosis of c_x (x and y pooled)"},
    {"/profiles/nu_err", nullptr, "np, nz", "", kAll, kBed,
     "one standard error: delete-one-batch jackknife over batches of consecutive blocks of run.block_cycles "
     "cycles (the longest leaving at least 10), times the AR(1) factor √((1+ρ)/(1−ρ)) where consecutive batches "
     "are significantly correlated (core/profile_sampler.hpp)"},
    {"/profiles/T_err", nullptr, "np, nz", "gσ", kAll, kBed, "one standard error of T, as `nu_err`"},
    {"/profiles/Tx_err", nullptr, "np, nz", "gσ", kAll, kBed, "one standard error of Tx, as `nu_err`"},
    {"/profiles/Tz_err", nullptr, "np, nz", "gσ", kAll, kBed, "one standard error of Tz, as `nu_err`"},
    {"/profiles/gamma3_err", nullptr, "np, nz", "", kAll, kBed,
     "one standard error of gamma3, as `nu_err` (none for a slab seen in fewer than 3 batches)"},
    {"/profiles/gamma4_err", nullptr, "np, nz", "", kAll, kBed, "one standard error of gamma4, as `gamma3_err`"},
    {"/profiles/nu_dev_err", nullptr, "np, nz", "", kAll, kBed,
     "one standard error of each phase's deviation from the mean over the phases, the same jackknife taken on the "
     "deviation, no AR(1) factor: for comparing phases (a difference of two phases is noisy by about √2 × this)"},
    {"/profiles/T_dev_err", nullptr, "np, nz", "gσ", kAll, kBed, "as `nu_dev_err`, for T"},
    {"/profiles/Tx_dev_err", nullptr, "np, nz", "gσ", kAll, kBed, "as `nu_dev_err`, for Tx"},
    {"/profiles/Tz_dev_err", nullptr, "np, nz", "gσ", kAll, kBed, "as `nu_dev_err`, for Tz"},
    {"/profiles/gamma3_dev_err", nullptr, "np, nz", "", kAll, kBed, "as `nu_dev_err`, for gamma3"},
    {"/profiles/gamma4_dev_err", nullptr, "np, nz", "", kAll, kBed, "as `nu_dev_err`, for gamma4"},
    {"/profiles/err_rho", nullptr, "6, nz", "", kAll, kBed,
     "lag-1 autocorrelation ρ of consecutive batches per field (order of `err_rho_fields`) and slab, bias-corrected, "
     "at most 0.9; the AR(1) factor applies only where the raw ρ exceeds 3/√(pairs of consecutive batches)"},
    {"/profiles", "err_rho_fields", "string", "", kAll, kBed, "the fields of `err_rho` and `jackknife`: \"nu T Tx Tz gamma3 gamma4\""},
    {"/profiles", "err_batch_cycles", "int", "", kAll, kBed, "cycles per batch of the errors"},
    {"/profiles", "err_batches", "int", "", kAll, kBed, "batches of the errors (nbatch)"},
    {"/profiles/jackknife", nullptr, "6, nbatch, np, nz", "", kAll, kBed,
     "delete-one-batch estimates behind the errors: [f, b, ph, k] is field f of phase ph and slab k from every batch "
     "but b (NaN where b gave none); the error of a derived quantity θ is √((nb−1)/nb Σ_b (θ_b − θ̄)²) "
     "(studies/paper/common.py `window_mean`)"},
    {"/phase_space/v_edges", nullptr, "nv+1", "√(gσ)", kAll, kBed, "velocity bin edges, ±sampling.phase_space_vmax"},
    {"/phase_space/vz_counts", nullptr, "np, nz, nv", "", kAll, kBed,
     "grains by phase, slab and v_z over the sampled cycles (grains beyond the edges are not counted)"},
    {"/phase_space/vx_counts", nullptr, "np, nz, nv", "", kAll, kBed, "as `vz_counts`, by v_x"},
    {"/lateral/band_edges", nullptr, "nbands+1", "σ", kAll, kBed,
     "the lateral map's height bands above the plate's mean position (sampling.lateral_bands)"},
    {"/lateral/column_width", nullptr, "1", "σ", kAll, kBed,
     "the column side W / ncol, ncol = floor(W / sampling.lateral_column_width) ≥ 1"},
    {"/lateral/counts", nullptr, "np, nbands, ncol, ncol", "", kAll, kBed,
     "grains per phase, band and column (iy, ix) over the sampled cycles, positions wrapped periodically "
     "(grains outside the bands are not counted)"},
    {"/lateral/vz_sum", nullptr, "np, nbands, ncol, ncol", "√(gσ)", kAll, kBed,
     "sum of v_z over the grains of `counts` (vz_sum / counts is the column-mean v_z)"},
    {"/lateral/vx_sum", nullptr, "np, nbands, ncol, ncol", "√(gσ)", kAll, kBed, "sum of v_x, as `vz_sum`"},
    {"/lateral/vy_sum", nullptr, "np, nbands, ncol, ncol", "√(gσ)", kAll, kBed, "sum of v_y, as `vz_sum`"},
    {"/lateral/vh2_sum", nullptr, "np, nbands, ncol, ncol", "gσ", kAll, kBed,
     "sum of v_x² + v_y²: a column's horizontal temperature is (vh2_sum/n − (vx_sum² + vy_sum²)/n²)/2"},
    {"/vdf/c_edges", nullptr, "nc+1", "", kAll, kBed, "bin edges of the scaled velocity c_x (sampling.vdf_cmax)"},
    {"/vdf/counts", nullptr, "np, nz, nc", "", kAll, kBed, "histograms of c_x per phase and slab"},
    {"/profiles/ncoll", nullptr, "nz", "1/cycle", kAll, kBed,
     "grain–grain collisions per grain per cycle: 2 × collisions in the slab / (mean grains in the slab over the "
     "phases × sampled cycles); NaN in an empty slab (collisions_per_grain_per_cycle)"},
    // Hybrid: the band's fields from each solver.
    {"/band/edges", nullptr, "2", "σ", kHybridBit, kBed, "the band's bottom and top in use (as /run `band_bottom`, `band_top`)"},
    {"/band/nu_md", nullptr, "np, nz", "", kHybridBit, kBed,
     "volume fraction of the grains the MD held at the sampled instants (`nu_md` + `nu_dsmc` = /profiles/nu)"},
    {"/band/T_md", nullptr, "np, nz", "gσ", kHybridBit, kBed, "temperature of the MD's grains"},
    {"/band/Tx_md", nullptr, "np, nz", "gσ", kHybridBit, kBed, "horizontal temperature of the MD's grains"},
    {"/band/Tz_md", nullptr, "np, nz", "gσ", kHybridBit, kBed, "vertical temperature of the MD's grains"},
    {"/band/nu_md_err", nullptr, "np, nz", "", kHybridBit, kBed, "one standard error of `nu_md`, as /profiles/nu_err"},
    {"/band/T_md_err", nullptr, "np, nz", "gσ", kHybridBit, kBed, "one standard error of `T_md`"},
    {"/band/nu_dsmc", nullptr, "np, nz", "", kHybridBit, kBed, "volume fraction of the grains the DSMC held"},
    {"/band/T_dsmc", nullptr, "np, nz", "gσ", kHybridBit, kBed, "temperature of the DSMC's grains"},
    {"/band/Tx_dsmc", nullptr, "np, nz", "gσ", kHybridBit, kBed, "horizontal temperature of the DSMC's grains"},
    {"/band/Tz_dsmc", nullptr, "np, nz", "gσ", kHybridBit, kBed, "vertical temperature of the DSMC's grains"},
    {"/band/nu_dsmc_err", nullptr, "np, nz", "", kHybridBit, kBed, "one standard error of `nu_dsmc`"},
    {"/band/T_dsmc_err", nullptr, "np, nz", "gσ", kHybridBit, kBed, "one standard error of `T_dsmc`"},
    {"/profiles/ncoll_counts", nullptr, "nz", "", kAll, kBed, "grain–grain collisions by slab over the sampled cycles (behind `ncoll`)"},
};

using MdC = md::Counters;
using DsC = kinetic::Counters;
using HyC = hybrid::Counters;

// One row per /run counter; a solver without the counter has nullptr. The order merges the three
// solvers' orders of writing.
const CounterRow kCounters[] = {
    {"events", "events executed (dsmc: `collisions` + `plate_collisions` + `lid_collisions`; hybrid: the MD's, the DSMC's and the band's)",
     [](const MdC& c) { return c.events; }, [](const DsC& c) { return c.events; }, [](const HyC& c) { return c.events; }},
    {"collisions", "grain–grain collisions (hybrid: the MD's, the DSMC's and the band's MD–DSMC collisions)",
     [](const MdC& c) { return c.grain_collisions; }, [](const DsC& c) { return c.grain_collisions; },
     [](const HyC& c) { return c.grain_collisions; }},
    {"md_events", "the MD's events", nullptr, nullptr, [](const HyC& c) { return c.md.events; }},
    {"md_collisions", "the MD's grain–grain collisions", nullptr, nullptr, [](const HyC& c) { return c.md.grain_collisions; }},
    {"plate_collisions", "collisions with the plate", [](const MdC& c) { return c.plate_collisions; },
     [](const DsC& c) { return c.plate_collisions; },
     [](const HyC& c) { return c.md.plate_collisions + c.dsmc.plate_collisions; }},
    {"lid_collisions", "collisions with the lid", [](const MdC& c) { return c.lid_collisions; },
     [](const DsC& c) { return c.lid_collisions; }, [](const HyC& c) { return c.md.lid_collisions + c.dsmc.lid_collisions; }},
    {"cell_crossings", "the MD's cell crossings", [](const MdC& c) { return c.cell_crossings; }, nullptr,
     [](const HyC& c) { return c.md.cell_crossings; }},
    {"tc_elastic", "collisions the TC model made elastic", [](const MdC& c) { return c.tc_elastic; }, nullptr,
     [](const HyC& c) { return c.md.tc_elastic; }},
    {"rest_starts", "grains that came to rest on the plate", [](const MdC& c) { return c.rest_starts; },
     [](const DsC& c) { return c.rest_starts; }, [](const HyC& c) { return c.md.rest_starts + c.dsmc.rest_starts; }},
    {"repairs", "round-off overlaps the MD repaired", [](const MdC& c) { return c.repairs; }, nullptr,
     [](const HyC& c) { return c.md.repairs; }},
    {"dsmc_events", "the DSMC's events", nullptr, nullptr, [](const HyC& c) { return c.dsmc.events; }},
    {"dsmc_collisions", "the DSMC's grain–grain collisions", nullptr, nullptr, [](const HyC& c) { return c.dsmc.grain_collisions; }},
    {"dsmc_steps", "the DSMC's time steps", nullptr, nullptr, [](const HyC& c) { return c.dsmc.steps; }},
    {"steps", "collision phases (a step split by a stop counts twice)", nullptr, [](const DsC& c) { return c.steps; }, nullptr},
    {"moves", "simulator free flights", nullptr, [](const DsC& c) { return c.moves; }, nullptr},
    {"candidates", "candidate pairs drawn", nullptr, [](const DsC& c) { return c.candidates; }, nullptr},
    {"majorant_misses", "candidates whose acceptance ratio exceeded 1 (a bug if > 0)", nullptr,
     [](const DsC& c) { return c.majorant_misses; }, [](const HyC& c) { return c.dsmc.majorant_misses; }},
    {"subcell_partners", "Boltzmann partners taken from the sub-cell", nullptr, [](const DsC& c) { return c.subcell_partners; }, nullptr},
    {"chi_capped", "Enskog collisions whose g0 density was capped", nullptr, [](const DsC& c) { return c.chi_capped; }, nullptr},
    {"impact_caps", "flights that hit the plate-impact limit", nullptr, [](const DsC& c) { return c.impact_caps; }, nullptr},
    {"coarse_dt_moves", "simulator-steps in cells whose time step is coarse (docs/dsmc.md)", nullptr,
     [](const DsC& c) { return c.coarse_dt_moves; }, nullptr},
    {"coarse_height_moves", "simulator-steps in cells taller than the local mean free path", nullptr,
     [](const DsC& c) { return c.coarse_height_moves; }, nullptr},
    {"coarse_width_moves", "simulator-steps in cells wider than the local mean free path", nullptr,
     [](const DsC& c) { return c.coarse_width_moves; }, nullptr},
    {"band_exchanges", "exchange times passed (docs/hybrid.md)", nullptr, nullptr, [](const HyC& c) { return c.band.exchanges; }},
    {"band_to_dsmc", "grains handed up, MD to DSMC", nullptr, nullptr, [](const HyC& c) { return c.band.to_dsmc; }},
    {"band_to_md", "grains handed down, DSMC to MD", nullptr, nullptr, [](const HyC& c) { return c.band.to_md; }},
    {"band_cross_collisions", "MD–DSMC pairs collided in the band at exchange times", nullptr, nullptr, [](const HyC& c) { return c.band.cross_collisions; }},
    {"band_cross_candidates", "the band's MD–DSMC candidate pairs", nullptr, nullptr, [](const HyC& c) { return c.band.cross_candidates; }},
    {"band_displaced", "grains handed down after a sideways shift off an MD grain", nullptr, nullptr, [](const HyC& c) { return c.band.displaced; }},
    {"band_refused", "handovers down postponed: no clear spot within one diameter", nullptr, nullptr, [](const HyC& c) { return c.band.refused; }},
};

std::vector<OutputRow> make_schema() {
  std::vector<OutputRow> rows(std::begin(kHead), std::end(kHead));
  for (const CounterRow& c : kCounters) {
    const unsigned bits = (c.md ? kMdBit : 0u) | (c.dsmc ? kDsmcBit : 0u) | (c.hybrid ? kHybridBit : 0u);
    rows.push_back({"/run", c.name, "int", "", bits, kBoth, c.doc});
  }
  rows.insert(rows.end(), std::begin(kTail), std::end(kTail));
  return rows;
}

std::string solvers_text(unsigned b) {
  if (b == kAll) return "all";
  std::string s;
  for (auto [bit, name] : {std::pair{kMdBit, "md"}, {kDsmcBit, "dsmc"}, {kHybridBit, "hybrid"}})
    if (b & bit) s += (s.empty() ? "" : ", ") + std::string(name);
  return s;
}

std::string geometries_text(unsigned g) {
  return g == kBoth ? "both" : g == kBed ? "vibrated_bed" : "periodic_cube";
}

std::string py_str(const char* s) {
  std::string o = "\"";
  for (const char* p = s; *p; ++p) {
    if (*p == '"' || *p == '\\') o += '\\';
    o += *p;
  }
  return o + "\"";
}

}  // namespace

std::span<const OutputRow> output_schema() {
  static const std::vector<OutputRow> rows = make_schema();
  return rows;
}

std::span<const CounterRow> run_counters() { return kCounters; }

const OutputRow* find_output_row(const std::string& path, const char* attribute) {
  for (const OutputRow& r : output_schema()) {
    if (path != r.path) continue;
    if (attribute == nullptr ? r.attribute == nullptr : r.attribute != nullptr && std::strcmp(attribute, r.attribute) == 0)
      return &r;
  }
  return nullptr;
}

unsigned solver_bit(Mode mode) {
  switch (mode) {
    case Mode::md: return kMdBit;
    case Mode::dsmc: return kDsmcBit;
    case Mode::hybrid: return kHybridBit;
    default: return 0;
  }
}

std::string output_reference_page() {
  std::ostringstream o;
  o << "# Output files (HDF5)\n\n"
       "<!-- Generated from coupling/output_schema.cpp: build/shaker-docs output > docs/output.md -->\n\n"
       "A run of mode md, dsmc or hybrid writes one HDF5 file. The tables list every dataset and\n"
       "attribute, the modes (`scene.mode`) and geometries (`scene.geometry`) it appears in, its shape\n"
       "and its unit (internal units: σ the grain diameter, g gravity, m the grain mass; τ0 the initial\n"
       "mean free time of a periodic cube). The studies read files through `studies/shaker_output.py`,\n"
       "generated from the same table, which checks these shapes.\n\n"
       "Shapes: np sampled phases, nz slabs of `sampling.bin_height`, nt energy points, nc velocity\n"
       "bins of `/vdf`, nv of `/phase_space`, nbands height bands and ncol × ncol columns of `/lateral`,\n"
       "nbatch the batches of the errors (`err_batches`).\n";
  // Sections by top-level group in order of first appearance; /scene with /run.
  std::vector<std::string> sections;
  auto section_of = [](const OutputRow& r) {
    const std::string path = r.path;
    const std::string top = path.substr(0, path.find('/', 1));
    return top == "/scene" ? std::string("/run") : top;
  };
  for (const OutputRow& r : output_schema())
    if (std::find(sections.begin(), sections.end(), section_of(r)) == sections.end()) sections.push_back(section_of(r));
  for (const std::string& sec : sections) {
    o << "\n## " << (sec == "/run" ? "/scene and /run attributes" : sec) << "\n\n"
      << "| path | shape | unit | modes | geometry | meaning |\n| --- | --- | --- | --- | --- | --- |\n";
    for (const OutputRow& r : output_schema()) {
      if (section_of(r) != sec) continue;
      o << "| `" << r.path << "`";
      if (r.attribute) o << " attribute `" << r.attribute << "` | " << r.shape;
      else o << " | [" << r.shape << "]";
      o << " | " << r.unit << " | " << solvers_text(r.solvers) << " | " << geometries_text(r.geometries) << " | " << r.doc
        << " |\n";
    }
  }
  o << "\n## Files\n\n"
       "A result file is written to `OUT.h5.tmp-PID` and renamed into place when complete; an existing\n"
       "`OUT.h5` is never overwritten without `--force`. Checkpoints (`OUT.checkpoint.h5`) hold the\n"
       "whole state and the resolved scene (format version 1; attribute `/checkpoint/solver` = `\"md\"`,\n"
       "`\"dsmc\"` or `\"hybrid\"`, absent in older MD checkpoints = `\"md\"`); resume picks the solver\n"
       "from the scene's mode and refuses a checkpoint of another solver. They are removed when the run\n"
       "finishes. Mode hydro writes its own file (solvers/hydro_run.hpp).\n";
  return o.str();
}

std::string output_python_schema() {
  std::ostringstream o;
  o << "\"\"\"Reads shaker's result files: the table of their datasets and attributes, and load().\n\n"
       "Generated from coupling/output_schema.cpp (build/shaker-docs python > studies/shaker_output.py);\n"
       "docs/output.md is the same table as a page.\n\"\"\"\n\n"
       "import h5py\nimport numpy as np\n\n"
       "# (path, attribute or None, shape symbols or type, unit, modes, geometries, doc)\nSCHEMA = [\n";
  for (const OutputRow& r : output_schema()) {
    std::string modes;
    for (auto [bit, name] : {std::pair{kMdBit, "md"}, {kDsmcBit, "dsmc"}, {kHybridBit, "hybrid"}})
      if (r.solvers & bit) modes += (modes.empty() ? "" : ", ") + py_str(name);
    std::string geos;
    if (r.geometries & kBed) geos += "\"vibrated_bed\"";
    if (r.geometries & kCube) geos += std::string(geos.empty() ? "" : ", ") + "\"periodic_cube\"";
    o << "    (" << py_str(r.path) << ", " << (r.attribute ? py_str(r.attribute) : "None") << ", " << py_str(r.shape) << ", "
      << py_str(r.unit) << ", (" << modes << (modes.find(',') == std::string::npos ? "," : "") << "), (" << geos
      << (geos.find(',') == std::string::npos ? "," : "") << "),\n     " << py_str(r.doc) << "),\n";
  }
  o << "]\n\n"
       "\n"
       "def _text(v):\n"
       "    return v.decode() if isinstance(v, bytes) else v\n"
       "\n"
       "\n"
       "class Output(dict):\n"
       "    \"\"\"The datasets of a result file by path (\"/profiles/nu\": numpy array), and .attrs:\n"
       "    the attributes by group (\"/run\": {name: value}, strings decoded).\"\"\"\n"
       "\n"
       "    def __init__(self, path):\n"
       "        super().__init__()\n"
       "        self.path = path\n"
       "        self.attrs = {}\n"
       "\n"
       "    def group(self, name):\n"
       "        \"\"\"The datasets of one group by their names: group(\"/profiles\")[\"nu\"].\"\"\"\n"
       "        prefix = name.rstrip(\"/\") + \"/\"\n"
       "        return {k[len(prefix):]: v for k, v in self.items() if k.startswith(prefix) and \"/\" not in k[len(prefix):]}\n"
       "\n"
       "\n"
       "def _bind(sizes, symbol, n, where):\n"
       "    name, plus = (symbol[:-2], 1) if symbol.endswith(\"+1\") else (symbol, 0)\n"
       "    if name.isdigit():\n"
       "        ok = n == int(name) + plus\n"
       "    else:\n"
       "        ok = sizes.setdefault(name, n - plus) == n - plus\n"
       "    if not ok:\n"
       "        raise ValueError(f\"{where}: dimension {symbol} is {n}, not as the other datasets say\")\n"
       "\n"
       "\n"
       "def load(path, check=True):\n"
       "    \"\"\"Every dataset and attribute of the file at path, checked (check_shapes) unless told not.\"\"\"\n"
       "    out = Output(path)\n"
       "    with h5py.File(path, \"r\") as f:\n"
       "        def visit(name, obj):\n"
       "            if isinstance(obj, h5py.Dataset):\n"
       "                out[\"/\" + name] = obj[()]\n"
       "        f.visititems(visit)\n"
       "        for g in [\"/\"] + [\"/\" + k for k, v in f.items() if isinstance(v, h5py.Group)]:\n"
       "            if len(f[g].attrs):\n"
       "                out.attrs[g] = {k: _text(v) for k, v in f[g].attrs.items()}\n"
       "    if check:\n"
       "        check_shapes(out)\n"
       "    return out\n"
       "\n"
       "\n"
       "def check_shapes(out):\n"
       "    \"\"\"ValueError unless every row of the table for the file's mode and geometry is there with\n"
       "    its shape, each symbol of one size throughout (files of mode hydro, which the table does not\n"
       "    describe, pass unchecked).\"\"\"\n"
       "    run = out.attrs.get(\"/run\", {})\n"
       "    mode, geometry = run.get(\"mode\"), run.get(\"geometry\")\n"
       "    if not any(mode in m for _, _, _, _, m, _, _ in SCHEMA):\n"
       "        return\n"
       "    sizes = {}\n"
       "    for p, a, shape, _, modes, geometries, _ in SCHEMA:\n"
       "        if mode not in modes or geometry not in geometries:\n"
       "            continue\n"
       "        where = f\"{out.path}:{p}\" + (f\" attribute {a}\" if a else \"\")\n"
       "        if a is not None:\n"
       "            if a not in out.attrs.get(p, {}):\n"
       "                raise ValueError(f\"{where}: missing\")\n"
       "            continue\n"
       "        if p not in out:\n"
       "            raise ValueError(f\"{where}: missing\")\n"
       "        dims = [s.strip() for s in shape.split(\",\")]\n"
       "        got = np.shape(out[p])\n"
       "        if len(got) != len(dims):\n"
       "            raise ValueError(f\"{where}: shape {got}, the table says [{shape}]\")\n"
       "        for s, n in zip(dims, got):\n"
       "            _bind(sizes, s, n, where)\n";
  return o.str();
}

}  // namespace shaker
