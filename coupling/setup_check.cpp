// Refusals of the solvers' setup found from the scene: the initial lattice below the lid, the
// MD's and the DSMC's cell grids (as the engines build them), the measurement arrays' and the
// schedule's size, and hydro's input files.
#include "coupling/setup_check.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/scene_check.hpp"
#include "coupling/dsmc_setup.hpp"
#include "coupling/hybrid_setup.hpp"
#include "coupling/md_setup.hpp"
#include "md/cell_grid.hpp"
#include "solvers/hydro_run.hpp"

namespace shaker {

namespace {

std::string fmt(double x) { return format_number(x, 4); }

void check_lattice(const Scene& s, Diagnostics& d) {
  const BedLattice l = bed_lattice(s);
  if (l.top <= l.ceiling) return;
  add_cross_key(s, d, {"grains.count", "box.width", "box.height", "plate.amplitude"},
                "the initial lattice does not fit below the lid (given " + std::to_string(s.grains.count) + " grains: " +
                    std::to_string(l.layers) + " layers of " + std::to_string(l.per_side) + " x " +
                    std::to_string(l.per_side) + " at spacing 1.1 above the plate's top, reaching " + fmt(l.top) +
                    " sigma with box.height " + fmt(s.box.height) + "; allowed at most " + std::to_string(l.most) +
                    " grains for this box and plate, or a taller box)");
}

// The MD engine's cell grid: at most 65535 cells along an axis, and a bounded total.
void check_md_cells(const Scene& s, const md::MDParams& p, Diagnostics& d) {
  try {
    const md::CellGrid g(p, md::default_layout(p, static_cast<std::size_t>(s.grains.count)));
    const double total = static_cast<double>(g.x().n) * g.y().n * g.z().n;
    if (g.x().n > 65535 || g.y().n > 65535 || g.z().n > 65535 || total > kMaxMdCells) {
      add_cross_key(s, d, {"box.width", "box.height", "grains.count"},
                    "too large for the MD's cell grid (given a grid of " + std::to_string(g.x().n) + " x " +
                        std::to_string(g.y().n) + " x " + std::to_string(g.z().n) + " cells, allowed at most 65535 "
                        "along an axis and " + fmt(kMaxMdCells) + " in all)");
    }
  } catch (const std::invalid_argument& e) {
    add_cross_key(s, d, {"box.width", "box.height", "plate.amplitude"}, std::string("refused by the MD (") + e.what() + ")");
  }
}

void check_dsmc_cells(const Scene& s, const kinetic::DsmcParams& p, Diagnostics& d) {
  // As kinetic::CellGrid counts them: columns of cell_width (or whole layers), layers of
  // cell_height over the most the plate's motion opens.
  const auto along = [](double len, double target) { return std::max(1.0, std::round(len / target)); };
  const double cols = p.cell_width > 0.0 ? along(p.width_x, p.cell_width) * along(p.width_y, p.cell_width) : 1.0;
  const bool bed = p.geometry == kinetic::Geometry::vibrated_bed;
  const double layers = bed ? std::floor((p.height - 1.0 + std::fabs(p.plate.amplitude)) / p.cell_height) + 1.0
                            : along(p.height, p.cell_height);
  if (cols * layers > kMaxDsmcCells) {
    add_cross_key(s, d, {"dsmc.cell_height", "dsmc.cell_width", "box.width", "box.height"},
                  "too many DSMC collision cells (given " + fmt(cols) + " columns x " + fmt(layers) +
                      " layers, allowed at most " + fmt(kMaxDsmcCells) + ": larger cells, or 0 for the defaults)");
  }
}

// The sampler's arrays per (phase, slab): two velocity histograms, one cell per block of cycles,
// the c_x VDF and the two phase-space histograms; and the lateral map's cells.
void check_sample_size(const Scene& s, Diagnostics& d) {
  const SamplingSection& m = s.sampling;
  const double h = m.bin_height;
  const double slabs = std::ceil((s.box.height + std::ceil(s.plate.amplitude / h) * h) / h);
  const double phases = static_cast<double>(m.phases.size());
  const double blocks = std::ceil(static_cast<double>(s.run.sample_cycles) / static_cast<double>(s.run.block_cycles));
  const double per_slab = 2.0 * 64.0 + blocks * 96.0 + 16.0 * static_cast<double>(m.vdf_bins) +
                          16.0 * static_cast<double>(m.phase_space_bins) + 400.0;
  const double bytes = phases * slabs * per_slab;
  if (!(slabs <= 1e7) || !(bytes <= kMaxSampleBytes)) {
    add_cross_key(s, d, {"sampling.bin_height", "box.height", "sampling.phases", "run.block_cycles",
                         "run.sample_cycles", "sampling.vdf_bins", "sampling.phase_space_bins"},
                  "the profiles would not fit in memory (given " + fmt(slabs) + " slabs of " + fmt(h) + " sigma x " +
                      fmt(phases) + " phases x " + fmt(blocks) + " blocks of cycles: about " +
                      fmt(bytes / (1u << 30)) + " GiB, allowed at most " + fmt(kMaxSampleBytes / (1u << 30)) +
                      " GiB: taller slabs, longer blocks or fewer phases)");
  }
  // The lateral map: five sums per (phase, band, column), kept and written.
  const double columns = std::floor(s.box.width / m.lateral_column_width);
  const double lateral = columns * columns * static_cast<double>(m.lateral_bands.size()) * phases * 80.0;
  if (!(lateral <= kMaxSampleBytes)) {
    add_cross_key(s, d, {"sampling.lateral_column_width", "box.width", "sampling.lateral_bands", "sampling.phases"},
                  "the lateral map would not fit in memory (given " + fmt(columns) + " x " + fmt(columns) +
                      " columns x " + std::to_string(m.lateral_bands.size() - 1) + " bands x " + fmt(phases) +
                      " phases: about " + fmt(lateral / (1u << 30)) + " GiB, allowed at most " +
                      fmt(kMaxSampleBytes / (1u << 30)) + " GiB: wider columns)");
  }
}

// The schedule (every stop, computed up front) and the energy series recorded at its energy
// points: a long run with many energy points per cycle would exhaust memory at the start.
void check_schedule_size(const Scene& s, Diagnostics& d) {
  const double cycles = static_cast<double>(s.run.transient_cycles) + static_cast<double>(s.run.sample_cycles);
  const double energy = cycles * static_cast<double>(s.sampling.energy_points_per_cycle);
  const double stops = cycles + energy + static_cast<double>(s.run.sample_cycles) * static_cast<double>(s.sampling.phases.size());
  const double bytes = stops * 32.0 + energy * 8.0 * 16.0;
  if (!(bytes <= kMaxSampleBytes)) {
    add_cross_key(s, d, {"run.transient_cycles", "run.sample_cycles", "sampling.energy_points_per_cycle", "sampling.phases"},
                  "the run's schedule and energy series would not fit in memory (given " + fmt(cycles) + " cycles x " +
                      std::to_string(s.sampling.energy_points_per_cycle) + " energy points: about " +
                      fmt(bytes / (1u << 30)) + " GiB, allowed at most " + fmt(kMaxSampleBytes / (1u << 30)) +
                      " GiB: fewer cycles, or fewer energy points per cycle)");
  }
}

}  // namespace

void check_setup(const Scene& s, Diagnostics& d) {
  if (s.scene.mode == Mode::hydro) {
    // The boundary and cooling files read, the closure's range and the backend, as run_hydro
    // does before solving.
    try {
      (void)hydro::hydro_setup(s);
    } catch (const InputError& e) {
      for (const Diagnostic& x : e.diagnostics()) d.add(x.file, x.key, x.what);
    }
    return;
  }
  const bool bed = s.scene.geometry == GeometryKind::vibrated_bed;
  if (bed) {
    check_lattice(s, d);
    check_sample_size(s, d);
    check_schedule_size(s, d);
  }
  if (s.scene.mode == Mode::md) check_md_cells(s, md_params(s), d);
  if (s.scene.mode == Mode::dsmc) check_dsmc_cells(s, dsmc_params(s), d);
  if (s.scene.mode == Mode::hybrid) {
    const hybrid::HybridParams p = hybrid_params(s);
    check_md_cells(s, p.md, d);
    check_dsmc_cells(s, p.dsmc, d);
  }
}

void require_setup(const Scene& s) {
  Diagnostics d;
  check_setup(s, d);
  if (!d.empty()) d.raise();
}

}  // namespace shaker
