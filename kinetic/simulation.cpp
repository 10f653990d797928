// The DSMC run: state, validation, the step loop in its fixed phase order, and state export.
#include "kinetic/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/interrupt.hpp"
#include "core/particle_solver.hpp"
#include "kinetic/collision_cells.hpp"
#include "kinetic/collision_sampling.hpp"
#include "kinetic/free_flight.hpp"
#include "kinetic/particles.hpp"

namespace shaker::kinetic {

static_assert(ParticleSolver<Simulation>);

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("DSMC: " + what);
}

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

void validate(const DsmcParams& p) {
  require(finite_positive(p.width_x) && finite_positive(p.width_y), "box widths must be positive");
  require(finite_positive(p.height), "box height must be positive");
  require(finite_positive(p.time_step), "time_step must be positive");
  require(finite_positive(p.weight), "weight must be positive");
  require(std::isfinite(p.subcell_simulators) && p.subcell_simulators >= 0.0,
          "subcell_simulators must be >= 0");
  require(std::isfinite(p.rest_speed) && p.rest_speed >= 0.0, "rest_speed must be >= 0");
  const CollisionParams& c = p.collision;
  require(c.e0 >= 0.0 && c.e0 <= 1.0, "restitution must be in [0, 1]");
  require(c.beta0 >= -1.0 && c.beta0 <= 1.0, "tangential restitution must be in [-1, 1]");
  require(c.mu >= 0.0 && !std::isnan(c.mu), "friction must be >= 0");
  require(finite_positive(c.K), "K must be positive");
  if (p.geometry == Geometry::vibrated_bed) {
    require(std::isfinite(p.gravity) && p.gravity >= 0.0, "gravity must be >= 0");
    require(std::isfinite(p.plate.amplitude) && p.plate.amplitude >= 0.0, "plate amplitude must be >= 0");
    require(std::isfinite(p.plate.omega) && p.plate.omega >= 0.0, "plate omega must be >= 0");
    require(p.height - 1.0 > 2.0 * p.plate.amplitude, "the lid must clear the plate's highest point");
  } else {
    require(p.gravity == 0.0, "periodic_cube has no gravity");
  }
}

FlightContext flight_context(const DsmcParams& p) {
  FlightContext c;
  c.width_x = p.width_x;
  c.width_y = p.width_y;
  c.height = p.height;
  c.gravity = p.gravity;
  c.plate = p.plate;
  c.collision = p.collision;
  c.rest_speed = p.rest_speed;
  return c;
}

}  // namespace

struct Simulation::Impl {
  DsmcParams p;
  FlightContext flight;
  CellGrid grid;
  CellSorter sorter;
  CollisionSampler sampler;
  ParticleStore store;
  Rng rng;
  double time;
  EnergyBudget budget;
  Counters counters;
  std::function<void(double)> observer;
  PhaseTimes times;
  mutable std::vector<GrainState> grains_view;  // identity order, rebuilt lazily
  mutable bool view_valid = false;

  Impl(const DsmcParams& params, DsmcState s)
      : p(params), flight(flight_context(params)), grid(params), sampler(params), rng(s.rng) {
    validate(p);
    load(std::move(s));
  }

  // Takes the whole run state from s (everything else is a function of the parameters).
  void load(DsmcState s) {
    time = s.time;
    budget = s.budget;
    counters = s.counters;
    rng = Rng(s.rng);
    view_valid = false;
    require(std::isfinite(s.time), "state time must be finite");
    const std::size_t n = s.grains.size();
    require(n < std::numeric_limits<std::uint32_t>::max(), "too many simulators");
    require(s.resting.empty() || s.resting.size() == n, "resting flags do not match the grains");
    if ((s.rng[0] | s.rng[1] | s.rng[2] | s.rng[3]) == 0) rng = Rng(rng_state_from_seed(p.seed));
    const bool bed = p.geometry == Geometry::vibrated_bed;
    const bool rough = p.collision.rough();
    const double zlo = bed ? p.plate.z(time) + 0.5 : 0.0;
    const double zhi = bed ? p.height - 0.5 : p.height;
    // Round-off tolerance on the walls (the plate search lets a hair-deep grain out).
    const double tol = 1e-9;
    store.p.assign(n, Particle{});
    store.w.assign(rough ? n : 0, Vec3::Zero());
    for (std::size_t i = 0; i < n; ++i) {
      const GrainState& g = s.grains[i];
      require(g.r.allFinite() && g.v.allFinite() && g.w.allFinite(),
              "grain " + std::to_string(i) + " has a non-finite state");
      require(g.r.x() >= 0.0 && g.r.x() < p.width_x && g.r.y() >= 0.0 && g.r.y() < p.width_y,
              "grain " + std::to_string(i) + " lies outside the periodic box");
      if (bed)
        require(g.r.z() >= zlo - tol && g.r.z() <= zhi + tol,
                "grain " + std::to_string(i) + " lies below the plate or above the lid");
      else
        require(g.r.z() >= 0.0 && g.r.z() < zhi, "grain " + std::to_string(i) + " lies outside the cube");
      Particle& q = store.p[i];
      q.r = g.r;
      q.v = g.v;
      q.id = static_cast<std::uint32_t>(i);
      q.resting = s.resting.empty() ? 0 : s.resting[i];
      if (rough) store.w[i] = g.w;
    }
    // Nothing depends on the store's order (the sort into cells is canonical, flight sums are
    // exact, energies are summed in identity order), so the store starts in identity order.
  }

  // Next point of the step grid after t. Points within 1e-6 steps above t count as reached, so a
  // stop that rounding placed a hair before a grid point does not leave a sliver step behind.
  double next_grid_point(double t) const {
    const double k = std::floor(t / p.time_step + 1e-6) + 1.0;
    return k * p.time_step;
  }

  // Free flight of every simulator from t0 to t1 (phase 1).
  void fly_all(double t0, double t1, FlightTally& ft) {
    if (!(t1 > t0)) return;
    const auto c0 = std::chrono::steady_clock::now();
    if (p.geometry == Geometry::vibrated_bed) {
      for (std::size_t k = 0; k < store.size(); ++k) fly_bed(flight, store.p[k], store.w_at(k), t0, t1, ft);
    } else {
      const double h = t1 - t0;
      for (std::size_t k = 0; k < store.size(); ++k) fly_cube(store.p[k], h, p.width_x, p.width_y, p.height);
    }
    times.flight += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  }

  // Phases 2 and 3 at time tm for a step of length h.
  void sort_and_collide(double tm, double h) {
    using clock = std::chrono::steady_clock;
    const auto c1 = clock::now();
    grid.set_time(tm);  // the layers follow the plate
    sorter.sort(grid, store);
    const auto c2 = clock::now();
    CollisionTally ct;
    sampler.collide(grid, sorter, store, rng, h, observer, ct);
    times.sort += std::chrono::duration<double>(c2 - c1).count();
    times.collide += std::chrono::duration<double>(clock::now() - c2).count();
    budget.dissipated_grain += p.weight * ct.dissipated;
    counters.grain_collisions += ct.collisions;
    counters.events += ct.collisions;
    counters.steps += 1;
    counters.moves += store.size();
    counters.candidates += ct.candidates;
    counters.majorant_misses += ct.majorant_misses;
    counters.subcell_partners += ct.subcell_partners;
    counters.chi_capped += ct.chi_capped;
    counters.coarse_dt_moves += ct.coarse_dt_moves;
    counters.coarse_height_moves += ct.coarse_height_moves;
    counters.coarse_width_moves += ct.coarse_width_moves;
  }

  // Symmetric (Strang) splitting: each step [a, b] flies to its midpoint, collides there for the
  // whole step length, and flies on to b. Flights always stop at the grid points, so stops placed
  // on grid points (the sampled phases, usually) do not change the run at all.
  void advance_to(double t) {
    if (!(t > time)) return;
    view_valid = false;
    FlightTally ft;
    while (time < t) {
      throw_if_interrupted();  // the driver then checkpoints its copy of the last stop's state
      const double a = time, b = std::min(t, next_grid_point(a)), m = 0.5 * (a + b);
      fly_all(a, m, ft);
      sort_and_collide(m, b - a);
      fly_all(m, b, ft);
      time = b;
    }
    time = t;
    budget.injected += p.weight * ft.injected.value();
    budget.dissipated_plate += p.weight * ft.dissipated_plate.value();
    counters.plate_collisions += ft.plate_collisions;
    counters.lid_collisions += ft.lid_collisions;
    counters.events += ft.plate_collisions + ft.lid_collisions;
    counters.rest_starts += ft.rest_starts;
    counters.impact_caps += ft.impact_caps;
  }

  void build_view() const {
    grains_view.resize(store.size());
    for (std::size_t k = 0; k < store.size(); ++k) {
      const Particle& q = store.p[k];
      GrainState& g = grains_view[q.id];
      g.r = q.r;
      g.v = q.v;
      g.w = store.w.empty() ? Vec3::Zero() : store.w[k];
    }
    view_valid = true;
  }
};

Simulation::Simulation(const DsmcParams& params, DsmcState state)
    : impl_(std::make_unique<Impl>(params, std::move(state))) {}
Simulation::~Simulation() = default;

void Simulation::advance_to(double t) { impl_->advance_to(t); }
void Simulation::restart(DsmcState state) { impl_->load(std::move(state)); }
double Simulation::time() const { return impl_->time; }

const std::vector<GrainState>& Simulation::grains() const {
  if (!impl_->view_valid) impl_->build_view();
  return impl_->grains_view;
}

const EnergyBudget& Simulation::budget() const { return impl_->budget; }
const Counters& Simulation::counters() const { return impl_->counters; }
const DsmcParams& Simulation::params() const { return impl_->p; }
const PhaseTimes& Simulation::phase_times() const { return impl_->times; }

// Energies are summed in identity order (via grains()), so they do not depend on the store's order.
double Simulation::kinetic_energy() const {
  double e = 0.0;
  for (const GrainState& g : grains()) e += 0.5 * g.v.squaredNorm();
  return impl_->p.weight * e;
}

double Simulation::rotational_energy() const {
  if (!impl_->p.collision.rough()) return 0.0;
  const double inertia = impl_->p.collision.K / 4.0;
  double e = 0.0;
  for (const GrainState& g : grains()) e += 0.5 * inertia * g.w.squaredNorm();
  return impl_->p.weight * e;
}

double Simulation::potential_energy() const {
  double e = 0.0;
  for (const GrainState& g : grains()) e += g.r.z();
  return impl_->p.weight * impl_->p.gravity * e;
}

void Simulation::set_collision_observer(std::function<void(double z)> observer) {
  impl_->observer = std::move(observer);
}

DsmcState Simulation::export_state() const {
  DsmcState s;
  s.time = impl_->time;
  s.grains = grains();
  s.resting.assign(impl_->store.size(), 0);
  bool any = false;
  for (const Particle& q : impl_->store.p) {
    s.resting[q.id] = q.resting;
    any = any || q.resting != 0;
  }
  if (!any) s.resting.clear();
  s.rng = impl_->rng.state();
  s.budget = impl_->budget;
  s.counters = impl_->counters;
  return s;
}

}  // namespace shaker::kinetic
