// What the driver needs of each solver beyond the shared interface of md::Simulation,
// kinetic::Simulation and hybrid::Simulation (advance_to, grains, budget, counters, energies,
// collision observer, export_state): its parameters, initial state, cube time scale, checkpoint
// tag and state, and its /run counters.
#pragma once
#include <cstdint>

#include "core/hdf5_file.hpp"
#include "core/scene.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/dsmc_setup.hpp"
#include "coupling/hybrid.hpp"
#include "coupling/hybrid_setup.hpp"
#include "coupling/md_setup.hpp"

namespace shaker {

struct MdSolver {
  using Simulation = md::Simulation;
  using Params = md::MDParams;
  using State = md::MDState;
  static Params params(const Scene& s) { return md_params(s); }
  static double cube_omega0(const Scene& s) { return cube_collision_frequency(s); }
  static State initial_state(const Scene& s, const Params& p) { return md_initial_state(s, p); }
  static const char* tag() { return "md"; }
  static State& state_of(Checkpoint& cp) { return cp.state; }
  static void write_counters(H5Writer& w, const md::Counters& c) {
    w.attribute("/run", "events", static_cast<std::int64_t>(c.events));
    w.attribute("/run", "collisions", static_cast<std::int64_t>(c.grain_collisions));
    w.attribute("/run", "plate_collisions", static_cast<std::int64_t>(c.plate_collisions));
    w.attribute("/run", "lid_collisions", static_cast<std::int64_t>(c.lid_collisions));
    w.attribute("/run", "cell_crossings", static_cast<std::int64_t>(c.cell_crossings));
    w.attribute("/run", "tc_elastic", static_cast<std::int64_t>(c.tc_elastic));
    w.attribute("/run", "rest_starts", static_cast<std::int64_t>(c.rest_starts));
    w.attribute("/run", "repairs", static_cast<std::int64_t>(c.repairs));
  }
};

// Weight 1 (scene_check): simulator events are grain events.
struct DsmcSolver {
  using Simulation = kinetic::Simulation;
  using Params = kinetic::DsmcParams;
  using State = kinetic::DsmcState;
  static Params params(const Scene& s) { return dsmc_params(s); }
  static double cube_omega0(const Scene& s) { return dsmc_cube_collision_frequency(s); }
  static State initial_state(const Scene& s, const Params& p) { return dsmc_initial_state(s, p); }
  static const char* tag() { return "dsmc"; }
  static State& state_of(Checkpoint& cp) { return cp.dsmc_state; }
  // docs/output.md lists the meanings.
  static void write_counters(H5Writer& w, const kinetic::Counters& c) {
    auto put = [&](const char* name, std::uint64_t x) { w.attribute("/run", name, static_cast<std::int64_t>(x)); };
    put("events", c.events);
    put("collisions", c.grain_collisions);
    put("plate_collisions", c.plate_collisions);
    put("lid_collisions", c.lid_collisions);
    put("rest_starts", c.rest_starts);
    put("steps", c.steps);
    put("moves", c.moves);
    put("candidates", c.candidates);
    put("majorant_misses", c.majorant_misses);
    put("subcell_partners", c.subcell_partners);
    put("chi_capped", c.chi_capped);
    put("impact_caps", c.impact_caps);
    put("coarse_dt_moves", c.coarse_dt_moves);
    put("coarse_height_moves", c.coarse_height_moves);
    put("coarse_width_moves", c.coarse_width_moves);
  }
};

// MD near the plate, DSMC above (coupling/hybrid.hpp).
struct HybridSolver {
  using Simulation = hybrid::Simulation;
  using Params = hybrid::HybridParams;
  using State = hybrid::HybridState;
  static Params params(const Scene& s) { return hybrid_params(s); }
  static double cube_omega0(const Scene& s) { return cube_collision_frequency(s); }  // (no cube hybrid)
  static State initial_state(const Scene& s, const Params& p) { return hybrid_initial_state(s, p); }
  static const char* tag() { return "hybrid"; }
  static State& state_of(Checkpoint& cp) { return cp.hybrid_state; }
  static void write_counters(H5Writer& w, const hybrid::Counters& c) {
    auto put = [&](const char* name, std::uint64_t x) { w.attribute("/run", name, static_cast<std::int64_t>(x)); };
    put("events", c.events);
    put("collisions", c.grain_collisions);  // MD + DSMC + the band's MD-DSMC collisions
    put("md_events", c.md.events);
    put("md_collisions", c.md.grain_collisions);
    put("plate_collisions", c.md.plate_collisions + c.dsmc.plate_collisions);
    put("lid_collisions", c.md.lid_collisions + c.dsmc.lid_collisions);
    put("cell_crossings", c.md.cell_crossings);
    put("tc_elastic", c.md.tc_elastic);
    put("rest_starts", c.md.rest_starts + c.dsmc.rest_starts);
    put("repairs", c.md.repairs);
    put("dsmc_events", c.dsmc.events);
    put("dsmc_collisions", c.dsmc.grain_collisions);
    put("dsmc_steps", c.dsmc.steps);
    put("majorant_misses", c.dsmc.majorant_misses);
    put("band_exchanges", c.band.exchanges);
    put("band_to_dsmc", c.band.to_dsmc);
    put("band_to_md", c.band.to_md);
    put("band_cross_collisions", c.band.cross_collisions);
    put("band_cross_candidates", c.band.cross_candidates);
    put("band_displaced", c.band.displaced);
    put("band_refused", c.band.refused);
  }
};

}  // namespace shaker
