// The hybrid solver: two solvers side by side, grains handed between them at exchange times.
#include "coupling/hybrid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/collision.hpp"
#include "core/interrupt.hpp"
#include "core/particle_solver.hpp"
#include "kinetic/collision_cells.hpp"
#include "kinetic/random.hpp"
#include "md/engine.hpp"

namespace shaker::hybrid {

static_assert(ParticleSolver<Simulation>);

namespace {

void validate(const HybridParams& p) {
  const AutoBand& a = p.auto_band;
  if (a.enabled) {
    if (!(a.width > 0.0) || !(a.slab > 0.0) || !(a.period > 0.0) || !(a.threshold > 0.0) ||
        !(a.lowest + a.width <= a.highest) || !std::isfinite(a.highest) || !(a.measure_from < a.pilot_end) ||
        !std::isfinite(a.pilot_end))
      throw std::invalid_argument("hybrid: the automatic band's parameters are inconsistent");
  } else if (!(p.band_top > p.band_bottom) || !std::isfinite(p.band_top) || !std::isfinite(p.band_bottom)) {
    throw std::invalid_argument("hybrid: band_top must lie above band_bottom");
  }
  if (!(p.exchange_interval > 0.0) || !std::isfinite(p.exchange_interval))
    throw std::invalid_argument("hybrid: exchange_interval must be > 0");
  if (!(p.cross_cell_width >= 0.0) || !std::isfinite(p.cross_cell_width))
    throw std::invalid_argument("hybrid: cross_cell_width must be finite and >= 0");
  if (p.md.geometry != md::Geometry::vibrated_bed)
    throw std::invalid_argument("hybrid: only the vibrated bed has a dense layer and a gas above it");
}

// A DSMC grain (no excluded volume) may sit inside an MD grain when it is handed down. It is
// moved sideways to the nearest clear spot found on rings of radius 0.1 ... 1 sigma (a fixed,
// deterministic search): a horizontal shift changes neither its energy (gravity acts along z, the
// sides are periodic) nor its momentum, and in the dilute band it rarely exceeds a fraction of
// the mean free path. Returns false (r unchanged) when no spot within one diameter is clear.
template <class Clear>
bool shift_clear(const Clear& clear_at, Vec3& r, double wx, double wy) {
  constexpr int kRings = 10, kAngles = 16;
  for (int ring = 1; ring <= kRings; ++ring) {
    const double rho = static_cast<double>(ring) / kRings;
    for (int a = 0; a < kAngles; ++a) {
      const double phi = 2.0 * std::numbers::pi * (a + 0.5 * (ring % 2)) / kAngles;
      double x = r.x() + rho * std::cos(phi), y = r.y() + rho * std::sin(phi);
      x -= wx * std::floor(x / wx);  // back into [0, w) on the periodic sides
      y -= wy * std::floor(y / wy);
      if (x >= wx) x = 0.0;
      if (y >= wy) y = 0.0;
      const Vec3 q(x, y, r.z());
      if (clear_at(q)) {
        r = q;
        return true;
      }
    }
  }
  return false;
}

void check_ids(const HybridState& s) {
  const std::size_t n = s.md_ids.size() + s.dsmc_ids.size();
  if (s.md_ids.size() != s.md.grains.size() || s.dsmc_ids.size() != s.dsmc.grains.size())
    throw std::invalid_argument("hybrid: ids do not match the grains of the two solvers");
  std::vector<char> seen(n, 0);
  for (const auto* ids : {&s.md_ids, &s.dsmc_ids})
    for (const std::int64_t id : *ids) {
      if (id < 0 || static_cast<std::size_t>(id) >= n || seen[static_cast<std::size_t>(id)])
        throw std::invalid_argument("hybrid: grain ids are not a permutation of 0..N-1");
      seen[static_cast<std::size_t>(id)] = 1;
    }
}

std::size_t pilot_slabs(const AutoBand& a) { return static_cast<std::size_t>(std::ceil(a.highest / a.slab)) + 1; }

}  // namespace

BandPlacement place_band(const AutoBand& a, const std::vector<double>& collisions,
                         const std::vector<double>& occupancy, std::int64_t snapshots, double cycles) {
  const auto n = std::min(collisions.size(), occupancy.size());
  const auto window_rate = [&](double b) {
    const auto k0 = static_cast<std::size_t>(std::max(0.0, std::floor(b / a.slab + 1e-9)));
    const auto k1 = static_cast<std::size_t>(std::max(0.0, std::floor((b + a.width) / a.slab + 1e-9)));
    double c = 0.0, g = 0.0;
    for (std::size_t k = k0; k < std::min(k1, n); ++k) {
      c += collisions[k];
      g += occupancy[k];
    }
    const double grains = snapshots > 0 ? g / static_cast<double>(snapshots) : 0.0;
    return grains > 0.0 && cycles > 0.0 ? 2.0 * c / (grains * cycles) : 0.0;
  };
  // Candidate bottoms on the slab grid from the lowest allowed one; scan down from the top so
  // that "this window and every one above it" is one running condition.
  const double first = a.slab * std::ceil(a.lowest / a.slab - 1e-9);
  const double last = a.highest - a.width;
  BandPlacement out{last, a.highest, false};
  if (first > last || snapshots <= 0) return out;  // nothing measured: no height is known to be dilute
  const auto steps = static_cast<std::int64_t>(std::floor((last - first) / a.slab + 1e-9));
  for (std::int64_t i = steps; i >= 0; --i) {
    const double b = first + static_cast<double>(i) * a.slab;
    if (!(window_rate(b) < a.threshold)) break;
    out = {b, b + a.width, true};
  }
  return out;
}

HybridState split_initial(const HybridParams& p, const md::MDState& all) {
  HybridState s;
  const bool pilot = p.auto_band.enabled;
  const double band_top = pilot ? std::numeric_limits<double>::infinity() : p.band_top;
  s.band_bottom = pilot ? band_top : p.band_bottom;
  s.band_top = band_top;
  if (pilot) {
    s.pilot.done = false;
    s.pilot.found = false;  // until the pilot places the band
    s.pilot.collisions.assign(pilot_slabs(p.auto_band), 0.0);
    s.pilot.occupancy.assign(pilot_slabs(p.auto_band), 0.0);
  }
  s.time = all.time;
  s.next_exchange = static_cast<std::int64_t>(std::floor(all.time / p.exchange_interval)) + 1;
  s.md.time = s.dsmc.time = all.time;
  for (std::size_t k = 0; k < all.grains.size(); ++k) {
    const GrainState& g = all.grains[k];
    const bool resting = !all.resting.empty() && all.resting[k];
    if (g.r.z() > band_top && !resting) {
      s.dsmc.grains.push_back(g);
      s.dsmc_ids.push_back(static_cast<std::int64_t>(k));
    } else {
      s.md.grains.push_back(g);
      s.md_ids.push_back(static_cast<std::int64_t>(k));
      s.md.resting.push_back(resting ? 1 : 0);
      s.md.last_collision.push_back(all.last_collision.empty() ? -std::numeric_limits<double>::infinity()
                                                               : all.last_collision[k]);
    }
  }
  return s;
}

// Cells of height h and lateral sides dx, dy (whole layers when cross_cell_width = 0; otherwise
// an integer number of columns per box side, the nearest to cross_cell_width); candidates come at
// the majorant rate n_a n_b pi g_max / V (first at u / rate, then every 1 / rate, re-evaluated
// when g_max grows) and are accepted with probability |v_ij| / g_max; g_max = 2 R with R the
// radius of a ball around the cell's mean velocity holding all its velocities, enlarged after
// each collision. Every cross pair of a cell collides at its Boltzmann rate, whatever the cell's
// size, so smaller cells only make the collisions more local (and each cell's sample smaller).
double cross_collide(const HybridParams& p, double dt, double z_lo, double z_hi, std::vector<GrainState>& a,
                     std::vector<GrainState>& b, kinetic::Rng& rng, BandCounters& band,
                     const std::function<void(double)>& observer) {
  const double h = band_layer_height(p);
  const auto columns = [&](double w) {
    return std::int64_t{p.cross_cell_width > 0.0 ? kinetic::cells_along(w, p.cross_cell_width) : 1};
  };
  const std::int64_t nx = columns(p.md.width_x), ny = columns(p.md.width_y);
  const double dx = p.md.width_x / static_cast<double>(nx), dy = p.md.width_y / static_cast<double>(ny);
  const auto column_of = [](double x, double d, std::int64_t n) {
    return std::clamp(static_cast<std::int64_t>(std::floor(x / d)), std::int64_t{0}, n - 1);
  };
  const auto cell_of = [&](const Vec3& r) {
    const std::int64_t layer = static_cast<std::int64_t>(std::floor(r.z() / h));
    return (layer * ny + column_of(r.y(), dy, ny)) * nx + column_of(r.x(), dx, nx);
  };
  // (cell, population, index), sorted: each cell's MD grains, then its DSMC grains, in a fixed
  // order (so the random stream is used in a fixed order).
  struct Entry {
    std::int64_t cell;
    int pop;
    std::size_t k;
    bool operator<(const Entry& o) const {
      return cell != o.cell ? cell < o.cell : pop != o.pop ? pop < o.pop : k < o.k;
    }
  };
  std::vector<Entry> entries;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].r.z() >= z_lo && a[k].r.z() < z_hi) entries.push_back({cell_of(a[k].r), 0, k});
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b[k].r.z() >= z_lo && b[k].r.z() < z_hi) entries.push_back({cell_of(b[k].r), 1, k});
  std::sort(entries.begin(), entries.end());
  const CollisionParams& cp = p.md.collision;
  const bool rough = cp.rough();
  const double volume = dx * dy * h;
  double dissipated = 0.0;
  std::vector<std::size_t> ia, ib;
  for (std::size_t e0 = 0; e0 < entries.size();) {
    std::size_t e1 = e0;
    ia.clear();
    ib.clear();
    for (; e1 < entries.size() && entries[e1].cell == entries[e0].cell; ++e1)
      (entries[e1].pop == 0 ? ia : ib).push_back(entries[e1].k);
    e0 = e1;
    if (ia.empty() || ib.empty()) continue;
    Vec3 c = Vec3::Zero();
    for (std::size_t k : ia) c += a[k].v;
    for (std::size_t k : ib) c += b[k].v;
    c /= static_cast<double>(ia.size() + ib.size());
    double r2 = 0.0;
    for (std::size_t k : ia) r2 = std::max(r2, (a[k].v - c).squaredNorm());
    for (std::size_t k : ib) r2 = std::max(r2, (b[k].v - c).squaredNorm());
    double gmax = 2.0 * std::sqrt(r2) * (1.0 + 1e-12);
    if (!(gmax > 0.0)) continue;
    const double rate_per_g = static_cast<double>(ia.size()) * static_cast<double>(ib.size()) * std::numbers::pi / volume;
    double rate = rate_per_g * gmax;
    for (double t = rng.uniform_pos() / rate; t < dt; t += 1.0 / rate) {
      ++band.cross_candidates;
      GrainState& gi = a[ia[rng.below(static_cast<std::uint32_t>(ia.size()))]];
      GrainState& gj = b[ib[rng.below(static_cast<std::uint32_t>(ib.size()))]];
      const Vec3 g = gi.v - gj.v;
      const double g2 = g.squaredNorm();
      const double u = rng.uniform() * gmax;
      if (!(u * u < g2)) continue;
      const Vec3 n = kinetic::kernel_normal(rng, g / std::sqrt(g2));
      const ImpactOutcome o = collide_grains(cp, n, gi.v, gj.v, rough ? &gi.w : nullptr, rough ? &gj.w : nullptr);
      dissipated += o.energy_loss;
      ++band.cross_collisions;
      if (observer) observer(0.5 * (gi.r.z() + gj.r.z()));
      const double q2 = std::max((gi.v - c).squaredNorm(), (gj.v - c).squaredNorm());
      if (q2 > 0.25 * gmax * gmax) {
        gmax = 2.0 * std::sqrt(q2) * (1.0 + 1e-12);
        rate = rate_per_g * gmax;
      }
    }
  }
  return dissipated;
}

struct Simulation::Impl {
  HybridParams p;
  kinetic::Rng rng{kinetic::RngState{1, 0, 0, 0}};
  double band_dissipated = 0.0;
  std::unique_ptr<md::Simulation> md;
  std::unique_ptr<kinetic::Simulation> dsmc;
  std::vector<std::int64_t> md_ids, dsmc_ids;
  std::int64_t next_exchange = 1;
  BandCounters band;
  double band_bottom = 0.0, band_top = 0.0;  // in use (HybridState)
  PilotRecord pilot;
  bool counting = false;  // the pilot counts the MD's collisions in the current interval
  std::function<void(double)> observer;
  mutable std::vector<GrainState> all;  // identity order, assembled on demand
  mutable bool all_valid = false;
  mutable EnergyBudget budget;
  mutable Counters counters;

  void start(md::MDState m, kinetic::DsmcState d) {
    md = std::make_unique<md::Simulation>(p.md, std::move(m));
    start_dsmc(std::move(d));
    install_md_observer();
    all_valid = false;
  }
  // During the pilot the MD's collisions are also counted by height (a wrapper only then, so a
  // placed band costs no extra call per collision).
  void install_md_observer() {
    if (pilot.done) {
      md->set_collision_observer(observer);
      return;
    }
    md->set_collision_observer([this](double z) {
      if (counting) {
        const double k = std::floor(z / p.auto_band.slab);
        if (k >= 0.0 && k < static_cast<double>(pilot.collisions.size())) pilot.collisions[static_cast<std::size_t>(k)] += 1.0;
      }
      if (observer) observer(z);
    });
  }
  // The interval (exchange k-1, exchange k] with k = next_exchange is counted once it starts at or
  // after measure_from.
  void update_counting() {
    counting = !pilot.done && exchange_time(next_exchange - 1) >= p.auto_band.measure_from * (1.0 - 1e-12);
  }
  // The pilot at exchange time te: a snapshot of the grains by height if the interval was
  // counted; at the pilot's end the band is placed.
  void pilot_exchange(double te) {
    const AutoBand& a = p.auto_band;
    const auto& inc = md->incremental();
    if (counting) {
      for (std::size_t e = 0; e < inc.external_count(); ++e) {
        if (!inc.present(e)) continue;
        const double k = std::floor(inc.grain_now(e).r.z() / a.slab);
        if (k >= 0.0 && k < static_cast<double>(pilot.occupancy.size())) pilot.occupancy[static_cast<std::size_t>(k)] += 1.0;
      }
      ++pilot.snapshots;
    }
    if (te < a.pilot_end * (1.0 - 1e-12)) return;
    const double cycles = static_cast<double>(pilot.snapshots) * p.exchange_interval / a.period;
    const BandPlacement b = place_band(a, pilot.collisions, pilot.occupancy, pilot.snapshots, cycles);
    band_bottom = b.bottom;
    band_top = b.top;
    pilot.found = b.found;
    pilot.done = true;
    pilot.md_events = md->counters().events;
    counting = false;
    install_md_observer();
  }
  void start_dsmc(kinetic::DsmcState d) {
    dsmc = std::make_unique<kinetic::Simulation>(p.dsmc, std::move(d));
    if (observer) dsmc->set_collision_observer(observer);
  }

  double exchange_time(std::int64_t k) const { return static_cast<double>(k) * p.exchange_interval; }

  // Both solvers to t. At an exchange time the MD only runs its events (run_to): the band then
  // changes it grain by grain, and its calendar is rebuilt only at the driver's stops (advance_to),
  // where md_ids is compacted the way the MD compacts its state (removed grains leave, the order
  // is kept).
  void advance_both(double t, bool stop) {
    if (stop) {
      md->advance_to(t);
      md_ids.erase(std::remove(md_ids.begin(), md_ids.end(), std::int64_t{-1}), md_ids.end());
    } else {
      md->incremental().run_to(t);
    }
    dsmc->advance_to(t);
    all_valid = false;
  }

  // Both solvers are at the same time (the MD through run_to): the interval's collisions across
  // the two populations, then every grain past the band's far edge changes owner.
  void exchange() {
    ++band.exchanges;
    md::IncrementalEngine& mdi = md->incremental();  // the MD is read and changed at the exchange time
    kinetic::DsmcState ds = dsmc->export_state();
    if (ds.resting.empty()) ds.resting.assign(ds.grains.size(), 0);
    bool dsmc_changed = false;
    // The MD's grains that can meet a DSMC grain or leave: at or above the lowest DSMC grain's
    // layer, or above the band (read at the exchange time without synchronising the MD).
    double z_min = band_top;
    for (const GrainState& g : ds.grains) z_min = std::min(z_min, g.r.z());
    const double h = band_layer_height(p);
    const double z_cut = h * std::floor(z_min / h);
    std::vector<std::size_t> ext;
    std::vector<GrainState> near;
    mdi.free_grains_above(z_cut, ext, near);
    if (!ds.grains.empty() && !near.empty()) {
      const std::vector<GrainState> before = near;
      const std::uint64_t n0 = band.cross_collisions;
      band_dissipated += cross_collide(p, p.exchange_interval, -std::numeric_limits<double>::infinity(),
                                       std::numeric_limits<double>::infinity(), near, ds.grains, rng, band,
                                       observer);
      if (band.cross_collisions != n0) {
        dsmc_changed = true;
        for (std::size_t k = 0; k < near.size(); ++k)
          if (near[k].v != before[k].v || near[k].w != before[k].w) mdi.set_motion(ext[k], near[k].v, near[k].w);
      }
    }
    // Up: MD grains above the band go to the DSMC.
    std::vector<GrainState> up;
    std::vector<std::int64_t> up_ids;
    for (std::size_t k = 0; k < near.size(); ++k) {
      if (!(near[k].r.z() > band_top)) continue;
      up.push_back(mdi.remove(ext[k]));
      up_ids.push_back(md_ids[ext[k]]);
      md_ids[ext[k]] = -1;
    }
    // Down: DSMC grains below the band go to the MD, each clear of the MD's grains (those handed
    // down before it included); a grain with no clear spot stays in the DSMC until next time.
    kinetic::DsmcState nd;
    nd.time = ds.time;
    nd.budget = ds.budget;
    nd.counters = ds.counters;
    nd.rng = ds.rng;
    std::vector<std::int64_t> nd_ids;
    const auto clear = [&](const Vec3& r) { return mdi.clear_at(r); };
    for (std::size_t k = 0; k < ds.grains.size(); ++k) {
      GrainState g = ds.grains[k];
      bool handed = false;
      // (A grain already down at the plate, possible after refusals, waits in the DSMC: the MD
      // takes grains clear of the plate's surface only.)
      if (g.r.z() < band_bottom && !ds.resting[k] && g.r.z() > p.md.plate.z(ds.time) + 0.5 + 1e-9) {
        if (clear(g.r)) {
          handed = true;
        } else if (shift_clear(clear, g.r, p.md.width_x, p.md.width_y)) {
          handed = true;
          ++band.displaced;
        } else {
          ++band.refused;
        }
      }
      if (handed) {
        if (mdi.insert(g) != md_ids.size())  // md_ids mirrors the MD's external indices
          throw std::logic_error("hybrid: the MD's grain indices and the band's ids disagree");
        md_ids.push_back(dsmc_ids[k]);
        ++band.to_md;
        dsmc_changed = true;
      } else {
        nd.grains.push_back(g);
        nd.resting.push_back(ds.resting[k]);
        nd_ids.push_back(dsmc_ids[k]);
      }
    }
    for (std::size_t k = 0; k < up.size(); ++k) {
      nd.grains.push_back(up[k]);
      nd.resting.push_back(0);
      nd_ids.push_back(up_ids[k]);
      ++band.to_dsmc;
      dsmc_changed = true;
    }
    if (!dsmc_changed) return;
    dsmc_ids = std::move(nd_ids);
    dsmc->restart(std::move(nd));
    all_valid = false;
  }

  void assemble() const {
    if (all_valid) return;
    all.resize(md_ids.size() + dsmc_ids.size());
    const auto& mg = md->grains();
    const auto& dg = dsmc->grains();
    for (std::size_t k = 0; k < mg.size(); ++k) all[static_cast<std::size_t>(md_ids[k])] = mg[k];
    for (std::size_t k = 0; k < dg.size(); ++k) all[static_cast<std::size_t>(dsmc_ids[k])] = dg[k];
    all_valid = true;
  }
};

Simulation::Simulation(const HybridParams& params, HybridState state) : impl_(std::make_unique<Impl>()) {
  validate(params);
  check_ids(state);
  if (state.md.time != state.time || state.dsmc.time != state.time)
    throw std::invalid_argument("hybrid: the two solvers' states are not at the same time");
  impl_->p = params;
  impl_->md_ids = std::move(state.md_ids);
  impl_->dsmc_ids = std::move(state.dsmc_ids);
  impl_->next_exchange = state.next_exchange;
  impl_->band = state.band;
  impl_->band_dissipated = state.band_dissipated;
  impl_->pilot = std::move(state.pilot);
  if (!impl_->pilot.done && !params.auto_band.enabled)
    throw std::invalid_argument("hybrid: a pilot is under way but the band is not automatic");
  // A state made without a band (by hand, in tests) takes the params' band.
  const bool has_band = impl_->pilot.done ? state.band_top > state.band_bottom : true;
  impl_->band_bottom = has_band ? state.band_bottom : params.band_bottom;
  impl_->band_top = has_band ? state.band_top : params.band_top;
  const bool fresh = (state.rng[0] | state.rng[1] | state.rng[2] | state.rng[3]) == 0;
  // A stream of its own, derived from the DSMC's seed (so a fresh run is a function of the scene).
  impl_->rng = kinetic::Rng(fresh ? kinetic::rng_state_from_seed(params.dsmc.seed ^ 0x6a09e667f3bcc908ULL)
                                  : state.rng);
  impl_->start(std::move(state.md), std::move(state.dsmc));
}

Simulation::~Simulation() = default;

void Simulation::advance_to(double t) {
  Impl& m = *impl_;
  if (!(t >= time()))
    throw std::invalid_argument("hybrid advance_to: time " + std::to_string(t) + " is before the current time");
  m.update_counting();
  for (double te = m.exchange_time(m.next_exchange); te <= t; te = m.exchange_time(m.next_exchange)) {
    throw_if_interrupted();  // the driver then checkpoints its copy of the last stop's state
    m.advance_both(te, false);
    if (!m.pilot.done) m.pilot_exchange(te);
    if (m.pilot.done) m.exchange();  // (the exchange that ends the pilot hands the gas to the DSMC)
    ++m.next_exchange;
    m.update_counting();
  }
  m.advance_both(t, true);
}

double Simulation::time() const { return impl_->md->time(); }

const std::vector<GrainState>& Simulation::grains() const {
  impl_->assemble();
  return impl_->all;
}

const EnergyBudget& Simulation::budget() const {
  const EnergyBudget &a = impl_->md->budget(), &b = impl_->dsmc->budget();
  impl_->budget = {a.injected + b.injected, a.dissipated_grain + b.dissipated_grain + impl_->band_dissipated,
                   a.dissipated_plate + b.dissipated_plate, a.dissipated_lid + b.dissipated_lid};
  return impl_->budget;
}

const Counters& Simulation::counters() const {
  Counters& c = impl_->counters;
  c.md = impl_->md->counters();
  c.dsmc = impl_->dsmc->counters();
  c.band = impl_->band;
  c.events = c.md.events + c.dsmc.events + c.band.cross_collisions;
  c.grain_collisions = c.md.grain_collisions + c.dsmc.grain_collisions + c.band.cross_collisions;
  return c;
}

double Simulation::kinetic_energy() const { return impl_->md->kinetic_energy() + impl_->dsmc->kinetic_energy(); }
double Simulation::rotational_energy() const {
  return impl_->md->rotational_energy() + impl_->dsmc->rotational_energy();
}
double Simulation::potential_energy() const {
  return impl_->md->potential_energy() + impl_->dsmc->potential_energy();
}

void Simulation::set_collision_observer(std::function<void(double z)> observer) {
  impl_->observer = std::move(observer);
  impl_->install_md_observer();
  impl_->dsmc->set_collision_observer(impl_->observer);
}

HybridState Simulation::export_state() const {
  HybridState s;
  s.time = time();
  s.next_exchange = impl_->next_exchange;
  s.md = impl_->md->export_state();
  s.md_ids = impl_->md_ids;
  s.dsmc = impl_->dsmc->export_state();
  s.dsmc_ids = impl_->dsmc_ids;
  s.band = impl_->band;
  s.band_dissipated = impl_->band_dissipated;
  s.rng = impl_->rng.state();
  s.band_bottom = impl_->band_bottom;
  s.band_top = impl_->band_top;
  s.pilot = impl_->pilot;
  return s;
}

const std::vector<GrainState>& Simulation::md_grain_states() const { return impl_->md->grains(); }
const std::vector<GrainState>& Simulation::dsmc_grain_states() const { return impl_->dsmc->grains(); }

std::size_t Simulation::md_grains() const { return impl_->md_ids.size(); }
std::size_t Simulation::dsmc_grains() const { return impl_->dsmc_ids.size(); }
double Simulation::band_bottom() const { return impl_->band_bottom; }
double Simulation::band_top() const { return impl_->band_top; }
const PilotRecord& Simulation::pilot() const { return impl_->pilot; }

}  // namespace shaker::hybrid
