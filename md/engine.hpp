// The event-driven engine behind md::Simulation, one compiled variant per scene type (vibrated
// bed or periodic cube, rough or smooth grains) so the inner loop carries no unused physics and
// no virtual calls. Its three faces: the run, the hybrid's incremental changes, test hooks.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>

#include "md/simulation.hpp"

namespace shaker::md {

struct EngineStats {
  std::uint64_t stale_events = 0;  // popped events whose partner had changed (lazy invalidation)
  std::uint64_t rechecks = 0;      // re-predictions at a search horizon
  std::uint64_t wakes = 0;         // resting grains woken by an impact
  std::uint64_t pair_repairs = 0;  // impacts executed at an overlap beyond round-off of a contact
  std::uint64_t plate_repairs = 0; // plate impacts executed with the grain below the surface
  std::uint64_t full_scans = 0;    // predictions scanning the whole 3x3x3 block
  std::uint64_t partial_scans = 0; // predictions after a crossing scanning only the new layer
  std::size_t bytes = 0;           // memory the engine holds (all per-grain and per-cell arrays)
  std::size_t grains = 0;
  int cells = 0;
};

// Worst penetrations at the engine's current time (negative when none).
struct OverlapReport {
  double pair = -1.0;   // 1 - distance of the closest pair
  int i = -1, j = -1;
  double plate = -1.0;  // depth of the deepest grain below the plate surface (vibrated bed)
  int k = -1;
};

// The run face, all md::Simulation needs for a run (whose contract is core/particle_solver.hpp):
// advance_to(t) executes the events with time <= t, then synchronises every grain to t and
// rebuilds the calendar from that state. One virtual call per advance; the event loop inside is
// the variant's own code.
class Engine {
 public:
  virtual ~Engine() = default;
  virtual void advance_to(double t) = 0;
  virtual const MDState& state() const = 0;  // synchronised at state().time
  virtual void set_collision_observer(std::function<void(double z)> observer) = 0;
  virtual EngineStats stats() const = 0;
};

// Incremental changes at one instant, for the hybrid's band (coupling/hybrid). run_to(t)
// executes the events with time <= t and moves the engine's clock to t without synchronising the
// grains or rebuilding the calendar (state() stays at its last advance_to). At that instant the
// grains can then be read, removed, inserted or given a new motion, by external index: the index
// into state() as of the last advance_to, followed by the inserted grains in order. The next
// advance_to compacts the state: removed grains leave it and the others keep their order.
class IncrementalEngine {
 public:
  virtual void run_to(double t) = 0;
  virtual std::size_t external_count() const = 0;  // indices in use, removed ones included
  virtual bool present(std::size_t ext) const = 0;
  virtual GrainState grain_now(std::size_t ext) const = 0;  // at the clock; x, y in [0, width)
  virtual bool resting_now(std::size_t ext) const = 0;
  // The free (not resting) grains whose centre is at height z or above at the clock: their
  // external indices in increasing order and their states (one pass, no call per grain).
  virtual void free_grains_above(double z, std::vector<std::size_t>& ext, std::vector<GrainState>& states) const = 0;
  // No grain's centre within one diameter of r at the clock (r inside the box).
  virtual bool clear_at(const Vec3& r) const = 0;
  virtual GrainState remove(std::size_t ext) = 0;  // a free grain; returns its state at the clock
  // A free grain at the clock (inside the box, clear of the others: the caller checks with
  // clear_at); returns its external index.
  virtual std::size_t insert(const GrainState& g) = 0;
  // A free grain's velocity and spin change at the clock (an impact the engine did not see).
  virtual void set_motion(std::size_t ext, const Vec3& v, const Vec3& w) = 0;

 protected:
  ~IncrementalEngine() = default;  // owned and destroyed as a FullEngine
};

// Test and benchmark hooks: single events and checks of the live (unsynchronised) state. After
// step() the grains are not synchronised and state() is stale until the next advance_to.
class EngineProbe {
 public:
  virtual bool step() = 0;  // executes the next event; false when there is none
  virtual double now() const = 0;  // the engine's clock
  virtual double next_event_time() = 0;
  virtual OverlapReport overlaps() const = 0;          // all pairs, via the cells
  virtual double total_energy_now() const = 0;         // E at now(), without synchronising
  virtual const EnergyBudget& live_budget() const = 0;
  virtual const Counters& live_counters() const = 0;
  // Makes every later plate bounce apply (1 + f) times the rule's velocity change while booking
  // the rule's loss: a deliberately wrong impulse, so tests can check that the budget sees it.
  virtual void set_plate_impulse_error(double f) = 0;

 protected:
  ~EngineProbe() = default;  // owned and destroyed as a FullEngine
};

// The object make_engine builds, one compiled variant with all three faces. Each user takes the
// face it needs: md::Simulation runs the Engine and lends the hybrid incremental(); tests and
// benchmarks reach the hooks through probe().
class FullEngine : public Engine, public IncrementalEngine, protected EngineProbe {
 public:
  IncrementalEngine& incremental() { return *this; }
  EngineProbe& probe() { return *this; }
  const EngineProbe& probe() const { return *this; }
};

// Throws std::invalid_argument on invalid parameters or state (see Simulation).
std::unique_ptr<FullEngine> make_engine(const MDParams& params, MDState state);

}  // namespace shaker::md
