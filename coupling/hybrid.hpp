// The hybrid solver (docs/hybrid.md): the event-driven MD holds the dense layer near the plate,
// the DSMC the dilute gas above; grains change owner across a band, where the two populations
// also collide with each other.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/energy_budget.hpp"
#include "core/grain.hpp"
#include "kinetic/random.hpp"
#include "kinetic/simulation.hpp"
#include "md/simulation.hpp"

namespace shaker::hybrid {

// The automatic band (hybrid.band = "auto", docs/hybrid.md §7): the run starts as pure MD (every
// grain in the MD); over the pilot's last part the MD's collisions and grains are counted by
// height, and at the first exchange at or after pilot_end the band is placed (place_band) and the
// grains above it go to the DSMC.
struct AutoBand {
  bool enabled = false;
  double pilot_end = 0.0;     // internal time
  double measure_from = 0.0;  // internal time: counting starts at the first exchange at or after it
  double period = 1.0;        // the plate's period (internal time), for rates per cycle
  double threshold = 0.5;     // collisions per grain per cycle
  double width = 10.0;        // band_top - band_bottom
  double lowest = 4.0;        // lowest band_bottom allowed (clear of the plate)
  double highest = 299.0;     // highest band_top allowed (below the lid)
  double slab = 1.0;          // height of the pilot's slabs, from the plate's mean position up
};

// The pilot's counts, per slab of AutoBand::slab (part of the state: a resumed run places the
// same band).
struct PilotRecord {
  bool done = true;                // the band is placed (always, with a manual band)
  std::vector<double> collisions;  // the MD's grain-grain collisions by contact height
  std::vector<double> occupancy;   // grains by height, summed over the snapshots
  std::int64_t snapshots = 0;      // one per exchange counted
  std::uint64_t md_events = 0;     // the MD's events when the band was placed: the pilot's cost
  bool found = true;               // false: no height was dilute enough, the band went to the top
};

struct BandPlacement {
  double bottom = 0.0, top = 0.0;
  bool found = false;
};

// The band's bottom is the lowest height b >= lowest such that the collisions per grain per cycle
// pooled over [b, b + width) (2 x collisions / (mean grains x cycles)), and over every such
// window above it up to highest, are below threshold; a window without grains counts as dilute.
// When no height qualifies, or nothing was counted, the band goes to the top (found = false), so
// the run stays pure MD but for the grains that reach it. Slab k covers [k slab, (k+1) slab).
BandPlacement place_band(const AutoBand& a, const std::vector<double>& collisions,
                         const std::vector<double>& occupancy, std::int64_t snapshots, double cycles);

struct HybridParams {
  md::MDParams md;
  kinetic::DsmcParams dsmc;  // the same box, plate and collision rule as md
  double band_bottom = 35.0;       // internal units (sigma above the plate's mean position)
  double band_top = 45.0;
  double exchange_interval = 0.1;  // internal time units
  // Lateral side of the band's cross-collision cells (sigma; an integer number per box side, as
  // the DSMC's columns); 0 = whole layers. Local cells let the cross collisions follow lateral
  // structure (the frictional layer's convection, docs/hybrid_results.md §2).
  double cross_cell_width = 10.0;
  AutoBand auto_band;  // enabled: band_bottom and band_top are placed by the pilot
};

// The height of the band's collision layers: the DSMC's cell height.
inline double band_layer_height(const HybridParams& p) { return p.dsmc.cell_height; }

// The band's bookkeeping.
struct BandCounters {
  std::uint64_t exchanges = 0;  // exchange times passed
  std::uint64_t to_dsmc = 0;    // grains handed up (MD -> DSMC)
  std::uint64_t to_md = 0;      // grains handed down (DSMC -> MD)
  std::uint64_t cross_collisions = 0;  // MD-DSMC pairs collided in the band (at exchange times)
  std::uint64_t cross_candidates = 0;
  std::uint64_t displaced = 0;  // grains handed down after a sideways shift off an MD grain
  std::uint64_t refused = 0;    // handovers down postponed: no clear spot within one diameter
};

struct Counters {
  std::uint64_t events = 0;            // MD events + DSMC events + the band's cross collisions
  std::uint64_t grain_collisions = 0;  // both solvers and the band
  md::Counters md;
  kinetic::Counters dsmc;
  BandCounters band;
};

// Everything needed to continue a run exactly. md.grains[k] is grain md_ids[k], dsmc.grains[k]
// is grain dsmc_ids[k]; together the ids are 0..N-1 once each.
struct HybridState {
  double time = 0.0;
  std::int64_t next_exchange = 1;  // index k of the next exchange time k * exchange_interval
  md::MDState md;
  std::vector<std::int64_t> md_ids;
  kinetic::DsmcState dsmc;
  std::vector<std::int64_t> dsmc_ids;
  BandCounters band;
  double band_dissipated = 0.0;  // energy lost in the band's MD-DSMC collisions
  kinetic::RngState rng{};       // the band's random stream (all zero = fresh: from the DSMC's seed)
  double band_bottom = 0.0, band_top = 0.0;  // the band in use (the params' unless placed by a pilot)
  PilotRecord pilot;
};

// A fresh state: every grain of `grains` (at `time`, ids 0..N-1) goes to the solver its height
// says (above band_top: DSMC; with an automatic band every grain starts in the MD), all in the
// MD's resting/last-collision defaults.
HybridState split_initial(const HybridParams& p, const md::MDState& all);

// The MD-DSMC collisions of an interval dt between grains a (MD) and b (DSMC), both at the same
// time, in the cells between heights z_lo and z_hi: each cross pair in a cell of volume V
// collides at the Boltzmann rate pi sigma^2 |v_ij| / V, sampled like the DSMC's Boltzmann
// collisions (a provable majorant, the contact normal drawn with the |v_ij . n| kernel, core's
// Walton rule). The cells are the DSMC's cell height high and cross_cell_width wide. Velocities
// and spins are updated in place; returns the energy dissipated. (The band calls it at every
// exchange; public for tests.)
double cross_collide(const HybridParams& p, double dt, double z_lo, double z_hi, std::vector<GrainState>& a,
                     std::vector<GrainState>& b, kinetic::Rng& rng, BandCounters& band,
                     const std::function<void(double)>& observer);

// A particle solver (the contract is core/particle_solver.hpp). A grain changes owner across the
// band [band_bottom, band_top] with hysteresis: an MD grain goes to the DSMC once above band_top,
// a DSMC grain to the MD once below band_bottom. Handovers happen at fixed exchange times
// k * exchange_interval; in between both solvers run on their own, each over the whole box (free
// flight, plate and lid are the same in both), so a grain past the band's edge between two
// exchanges is still moved exactly. Grains keep their identity (index into grains()), so mass,
// momentum and energy are conserved by construction; the budget is the sum of the two solvers'
// budgets and the band's.
//
// Each solver collides only its own grains, so at every exchange time the band adds the MD-DSMC
// collisions of the interval just ended (cross_collide), before the handovers. What remains
// approximate is measured against pure MD in docs/hybrid_results.md.
class Simulation {
 public:
  using Params = HybridParams;
  using State = HybridState;
  using Counters = hybrid::Counters;

  // Throws std::invalid_argument on invalid parameters or state (as the two solvers do, or ids
  // that are not a permutation of 0..N-1).
  Simulation(const HybridParams& params, HybridState state);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Performs every exchange with time <= t on the way.
  void advance_to(double t);

  double time() const;
  const std::vector<GrainState>& grains() const;  // identity order
  const EnergyBudget& budget() const;
  const Counters& counters() const;
  double kinetic_energy() const;
  double rotational_energy() const;
  double potential_energy() const;
  void set_collision_observer(std::function<void(double z)> observer);
  HybridState export_state() const;

  // The grains each solver holds, at time() (in no particular order): the band's fields.
  const std::vector<GrainState>& md_grain_states() const;
  const std::vector<GrainState>& dsmc_grain_states() const;

  std::size_t md_grains() const;
  std::size_t dsmc_grains() const;
  // The band in use (before an automatic band is placed: the pilot's, above the lid) and the pilot.
  double band_bottom() const;
  double band_top() const;
  const PilotRecord& pilot() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shaker::hybrid
