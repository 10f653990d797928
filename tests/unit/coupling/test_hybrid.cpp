// The hybrid solver's band (coupling/hybrid.hpp): grains keep their identity and are handed over
// where the band says, the MD never starts from an overlap, the energy budget of the two solvers
// together closes to round-off, and a run restarted from export_state() continues identically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/scene.hpp"
#include "coupling/dsmc_setup.hpp"
#include "coupling/hybrid.hpp"
#include "coupling/md_setup.hpp"

using namespace shaker;

namespace {

// A small vibrated bed (the paper's grains per area on 10 x 10 sigma^2) with the band low enough
// that both solvers hold grains and grains cross it both ways within a few cycles.
const char* kScene = R"(
[scene]
mode = "hybrid"
seed = 5
[grains]
count = 333
[box]
width = 10.0
height = 120.0
[plate]
amplitude = 3.0
frequency = 169.0
[hybrid]
band = "manual"
band_bottom = 14.0
band_top = 20.0
exchange_interval = 0.05
)";

struct HybridCase {
  Scene scene = parse_scene(kScene, "hybrid_test.toml");
  hybrid::HybridParams p;
  double period = 0.0;
  HybridCase() {
    p.md = md_params(scene);
    p.dsmc = dsmc_params(scene);
    p.band_bottom = scene.hybrid.band_bottom;
    p.band_top = scene.hybrid.band_top;
    p.cross_cell_width = scene.hybrid.cross_cell_width;
    period = 2.0 * std::numbers::pi / p.md.plate.omega;
    p.exchange_interval = scene.hybrid.exchange_interval * period;
  }
  hybrid::HybridState initial() const { return hybrid::split_initial(p, md_initial_state(scene, p.md)); }
};

double total_energy(const hybrid::Simulation& s) {
  return s.kinetic_energy() + s.rotational_energy() + s.potential_energy();
}

}  // namespace

TEST(Hybrid, InitialSplitFollowsTheBand) {
  HybridCase u;
  md::MDState all = md_initial_state(u.scene, u.p.md);
  all.grains[0].r.z() = u.p.band_top + 5.0;  // one grain above the band from the start
  const hybrid::HybridState s = hybrid::split_initial(u.p, all);
  ASSERT_EQ(s.dsmc_ids.size(), 1u);
  EXPECT_EQ(s.dsmc_ids[0], 0);
  EXPECT_EQ(s.md_ids.size(), all.grains.size() - 1);
  EXPECT_EQ(s.md.last_collision.size(), s.md.grains.size());
}

TEST(Hybrid, HandsGrainsOverBothWaysAndConservesThem) {
  HybridCase u;
  hybrid::Simulation sim(u.p, u.initial());
  const std::size_t n = sim.grains().size();
  const double e0 = total_energy(sim);
  double worst_budget = 0.0, scale = 0.0;
  std::uint64_t seen_exchanges = 0;
  for (int k = 1; k <= 200; ++k) {  // 10 cycles, stopping at every exchange time
    const double t = k * u.p.exchange_interval;
    sim.advance_to(t);
    ASSERT_EQ(sim.md_grains() + sim.dsmc_grains(), n);
    const hybrid::Counters& c = sim.counters();
    EXPECT_EQ(c.band.exchanges, ++seen_exchanges);
    // Right after an exchange no MD grain is above the band and no DSMC grain below it (unless
    // its handover was refused, which is counted).
    const hybrid::HybridState st = sim.export_state();
    for (const GrainState& g : st.md.grains) EXPECT_LE(g.r.z(), u.p.band_top);
    std::uint64_t below = 0;
    for (const GrainState& g : st.dsmc.grains) below += g.r.z() < u.p.band_bottom ? 1 : 0;
    EXPECT_LE(below, c.band.refused);
    // The MD's grains never overlap (the MD refuses an overlapping start; checked here anyway).
    for (std::size_t a = 0; a < st.md.grains.size(); ++a)
      for (std::size_t b = a + 1; b < st.md.grains.size(); ++b) {
        Vec3 d = st.md.grains[a].r - st.md.grains[b].r;
        d.x() -= u.p.md.width_x * std::round(d.x() / u.p.md.width_x);
        d.y() -= u.p.md.width_y * std::round(d.y() / u.p.md.width_y);
        ASSERT_GT(d.norm(), 1.0 - 1e-9) << "MD grains " << a << ", " << b << " overlap at t = " << t;
      }
    // Energy: E(t) - E(0) = injected - dissipated, to round-off of the sums.
    const EnergyBudget& b = sim.budget();
    const double residual = total_energy(sim) - e0 - (b.injected - b.dissipated_grain - b.dissipated_plate - b.dissipated_lid);
    scale = std::max(scale, std::fabs(b.injected) + std::fabs(e0));
    worst_budget = std::max(worst_budget, std::fabs(residual));
  }
  const hybrid::Counters& c = sim.counters();
  EXPECT_GT(c.band.to_dsmc, 0u);
  EXPECT_GT(c.band.to_md, 0u);
  EXPECT_GT(c.dsmc.grain_collisions + c.dsmc.plate_collisions, 0u) << "the DSMC must have done something";
  EXPECT_GT(c.md.grain_collisions, 0u);
  EXPECT_EQ(c.events, c.md.events + c.dsmc.events + c.band.cross_collisions);
  EXPECT_GT(c.band.cross_collisions, 0u);
  EXPECT_LT(worst_budget, 1e-12 * scale) << "budget residual " << worst_budget << " of " << scale;
  // Identity: every grain is in exactly one solver (the constructor checks the permutation too).
  const hybrid::HybridState st = sim.export_state();
  std::vector<int> seen(n, 0);
  for (auto id : st.md_ids) ++seen[static_cast<std::size_t>(id)];
  for (auto id : st.dsmc_ids) ++seen[static_cast<std::size_t>(id)];
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(n));
}

TEST(Hybrid, RestartFromExportedStateContinuesIdentically) {
  HybridCase u;
  const double t1 = 1.37 * u.period, t2 = 2.5 * u.period;  // t1 between two exchange times
  hybrid::Simulation a(u.p, u.initial());
  a.advance_to(t1);
  hybrid::Simulation b(u.p, a.export_state());
  a.advance_to(t2);
  b.advance_to(t2);
  ASSERT_EQ(a.grains().size(), b.grains().size());
  for (std::size_t k = 0; k < a.grains().size(); ++k) {
    EXPECT_EQ(a.grains()[k].r, b.grains()[k].r) << k;
    EXPECT_EQ(a.grains()[k].v, b.grains()[k].v) << k;
    EXPECT_EQ(a.grains()[k].w, b.grains()[k].w) << k;
  }
  EXPECT_EQ(a.counters().band.to_md, b.counters().band.to_md);
  EXPECT_EQ(a.counters().band.to_dsmc, b.counters().band.to_dsmc);
  EXPECT_EQ(a.counters().events, b.counters().events);
}

TEST(Hybrid, RejectsInconsistentStates) {
  HybridCase u;
  hybrid::HybridState s = u.initial();
  s.md_ids[0] = s.md_ids[1];  // a grain twice, another missing
  EXPECT_THROW(hybrid::Simulation(u.p, s), std::invalid_argument);
  s = u.initial();
  s.md_ids.pop_back();
  EXPECT_THROW(hybrid::Simulation(u.p, s), std::invalid_argument);
  hybrid::HybridParams q = u.p;
  q.band_top = q.band_bottom;
  EXPECT_THROW(hybrid::Simulation(q, u.initial()), std::invalid_argument);
  q = u.p;
  q.exchange_interval = 0.0;
  EXPECT_THROW(hybrid::Simulation(q, u.initial()), std::invalid_argument);
}

// The band's MD-DSMC collisions happen at the Boltzmann rate: in one cell of volume V holding
// n_a and n_b grains, sum over cross pairs of pi |v_ij| / V per unit time. Two counter-streaming
// populations (|v_ij| = 2 for every pair before any collision) in one layer, placed at random;
// each trial's expected count mu_k = sum over cells of n_a n_b 2 pi dt / V is computed here from
// the placement (cells of the width the band rounds cross_cell_width to), dt chosen for about 2
// collisions per trial. Over 4000 trials the total count is Poisson with mean sum mu_k, standard
// error sqrt(sum mu_k) (about 1.1% of it); the trials' earlier collisions change at most 4 of 2000
// velocities, a bias below 0.2%. Asserted within 4 standard errors, for whole layers and for two
// lateral cell sizes.
class CrossRate : public ::testing::TestWithParam<double> {};
TEST_P(CrossRate, CrossCollisionsAtTheBoltzmannRate) {
  HybridCase u;
  u.p.md.collision.e0 = 1.0;  // elastic and smooth: the counts do not depend on the rule anyway
  u.p.md.collision.law = RestitutionLaw::constant;
  u.p.md.collision.mu = 0.0;
  u.p.cross_cell_width = GetParam();
  const std::size_t n = 1000;
  const double h = hybrid::band_layer_height(u.p);
  const double wx = u.p.md.width_x, wy = u.p.md.width_y;
  const int nx = GetParam() > 0.0 ? std::max(1, static_cast<int>(std::round(wx / GetParam()))) : 1;
  const int ny = GetParam() > 0.0 ? std::max(1, static_cast<int>(std::round(wy / GetParam()))) : 1;
  const double cell_volume = wx / nx * wy / ny * h;
  const double dt = 2.0 * wx * wy * h / (static_cast<double>(n * n) * std::numbers::pi * 2.0);
  kinetic::Rng rng(kinetic::rng_state_from_seed(11));
  kinetic::Rng place(kinetic::rng_state_from_seed(12));
  const int trials = 4000;
  std::uint64_t total = 0;
  double expected = 0.0, dissipated = 0.0;
  for (int k = 0; k < trials; ++k) {
    std::vector<GrainState> a(n), b(n);
    std::vector<double> na(static_cast<std::size_t>(nx * ny), 0.0), nb(na);
    const auto cell = [&](const Vec3& r) {
      return static_cast<std::size_t>(std::min(static_cast<int>(r.y() / (wy / ny)), ny - 1) * nx +
                                      std::min(static_cast<int>(r.x() / (wx / nx)), nx - 1));
    };
    for (std::size_t i = 0; i < n; ++i) {
      a[i].r = Vec3(place.uniform() * wx, place.uniform() * wy, 20.0 * h + 0.3 * h);
      b[i].r = Vec3(place.uniform() * wx, place.uniform() * wy, 20.0 * h + 0.6 * h);
      a[i].v = Vec3(1.0, 0.0, 0.0);
      b[i].v = Vec3(-1.0, 0.0, 0.0);
      na[cell(a[i].r)] += 1.0;
      nb[cell(b[i].r)] += 1.0;
    }
    for (std::size_t c = 0; c < na.size(); ++c) expected += na[c] * nb[c] * std::numbers::pi * 2.0 * dt / cell_volume;
    hybrid::BandCounters band;
    dissipated += hybrid::cross_collide(u.p, dt, 0.0, 1e9, a, b, rng, band, nullptr);
    total += band.cross_collisions;
    // Elastic: the pair's momentum and energy are kept.
    Vec3 p = Vec3::Zero();
    double e = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      p += a[i].v + b[i].v;
      e += a[i].v.squaredNorm() + b[i].v.squaredNorm();
    }
    ASSERT_LT(p.norm(), 1e-12);
    ASSERT_NEAR(e, 2.0 * static_cast<double>(n), 1e-9);
  }
  EXPECT_NEAR(static_cast<double>(total), expected, 4.0 * std::sqrt(expected))
      << total << " collisions in " << trials << " trials, " << nx << " x " << ny << " columns";
  EXPECT_NEAR(dissipated, 0.0, 1e-9);
  // Outside [z_lo, z_hi) nothing collides.
  std::vector<GrainState> a(n), b(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i].r = b[i].r = Vec3(0.5, 0.5, 10.1);
    a[i].v = Vec3(1.0, 0.0, 0.0);
    b[i].v = Vec3(-1.0, 0.0, 0.0);
  }
  hybrid::BandCounters band;
  hybrid::cross_collide(u.p, 100.0 * dt, 11.0, 1e9, a, b, rng, band, nullptr);
  EXPECT_EQ(band.cross_collisions, 0u);
}
INSTANTIATE_TEST_SUITE_P(CellWidths, CrossRate, ::testing::Values(0.0, 5.0, 2.5));

// Local cells keep the cross collisions local: with the MD grains in the box's left half and the
// DSMC grains in its right half (10 sigma wide, cells of 5 sigma) none collide, while whole layers
// (the same grains) collide them at the Boltzmann rate (about 2 expected here, so some do with
// probability 1 - exp(-2 x 50 trials)).
TEST(Hybrid, LocalCrossCellsCollideOnlyNeighbours) {
  HybridCase u;
  const std::size_t n = 200;
  const double h = hybrid::band_layer_height(u.p);
  const double dt = 2.0 * u.p.md.width_x * u.p.md.width_y * h / (static_cast<double>(n * n) * std::numbers::pi * 2.0);
  kinetic::Rng place(kinetic::rng_state_from_seed(3));
  for (const double width : {5.0, 0.0}) {
    u.p.cross_cell_width = width;
    kinetic::Rng rng(kinetic::rng_state_from_seed(4));
    std::uint64_t total = 0;
    for (int k = 0; k < 50; ++k) {
      std::vector<GrainState> a(n), b(n);
      for (std::size_t i = 0; i < n; ++i) {
        a[i].r = Vec3(place.uniform() * 4.9, place.uniform() * 10.0, 20.4 * h);
        b[i].r = Vec3(5.05 + place.uniform() * 4.9, place.uniform() * 10.0, 20.4 * h);
        a[i].v = Vec3(1.0, 0.0, 0.0);
        b[i].v = Vec3(-1.0, 0.0, 0.0);
      }
      hybrid::BandCounters band;
      hybrid::cross_collide(u.p, dt, 0.0, 1e9, a, b, rng, band, nullptr);
      total += band.cross_collisions;
    }
    if (width > 0.0)
      EXPECT_EQ(total, 0u);
    else
      EXPECT_GT(total, 50u);  // about 100 expected (Poisson, sd 10)
  }
}

// ---- the hand-down's three outcomes and the grains that wait, forced by constructed states ----

namespace {

// MD grains md and DSMC grains ds (all at rest, so nothing collides before the first exchange),
// ids in that order.
hybrid::HybridState constructed(const std::vector<Vec3>& md, const std::vector<Vec3>& ds, double vz = 0.0) {
  hybrid::HybridState s;
  std::int64_t id = 0;
  for (const Vec3& r : md) {
    GrainState g;
    g.r = r;
    g.v = Vec3(0.0, 0.0, vz);
    s.md.grains.push_back(g);
    s.md.last_collision.push_back(-std::numeric_limits<double>::infinity());
    s.md.resting.push_back(0);
    s.md_ids.push_back(id++);
  }
  for (const Vec3& r : ds) {
    GrainState g;
    g.r = r;
    g.v = Vec3(0.0, 0.0, vz);
    s.dsmc.grains.push_back(g);
    s.dsmc_ids.push_back(id++);
  }
  return s;
}

// Runs to just past the first exchange (all grains fall by far less than a diameter till then).
hybrid::BandCounters first_exchange(hybrid::Simulation& sim, const hybrid::HybridParams& p) {
  sim.advance_to(1.5 * p.exchange_interval);
  const hybrid::BandCounters b = sim.counters().band;
  EXPECT_EQ(b.exchanges, 1u);
  return b;
}

}  // namespace

// A DSMC grain below the band, clear of the MD's grains, goes to the MD where it is.
TEST(Hybrid, HandDownOfAClearGrain) {
  HybridCase u;
  const Vec3 r(5.0, 5.0, 9.0);
  hybrid::Simulation sim(u.p, constructed({Vec3(2.0, 2.0, 9.0)}, {r}));
  const hybrid::BandCounters b = first_exchange(sim, u.p);
  EXPECT_EQ(b.to_md, 1u);
  EXPECT_EQ(b.displaced, 0u);
  EXPECT_EQ(b.refused, 0u);
  EXPECT_EQ(sim.md_grains(), 2u);
  EXPECT_EQ(sim.grains()[1].r.x(), r.x());
  EXPECT_EQ(sim.grains()[1].r.y(), r.y());
}

// Half a diameter beside an MD grain: moved sideways to a clear spot (at most one diameter away,
// at the same height) and handed down.
TEST(Hybrid, HandDownOfAnOverlappingGrainIsDisplaced) {
  HybridCase u;
  const Vec3 m(5.0, 5.0, 9.0), r(5.5, 5.0, 9.0);
  hybrid::Simulation sim(u.p, constructed({m}, {r}));
  const hybrid::BandCounters b = first_exchange(sim, u.p);
  EXPECT_EQ(b.to_md, 1u);
  EXPECT_EQ(b.displaced, 1u);
  EXPECT_EQ(b.refused, 0u);
  EXPECT_EQ(sim.md_grains(), 2u);
  const Vec3 a = sim.grains()[0].r, d = sim.grains()[1].r;
  EXPECT_GE((a - d).norm(), 1.0 - 1e-9) << "the handed-down grain overlaps";
  EXPECT_LE(std::hypot(d.x() - r.x(), d.y() - r.y()), 1.0 + 1e-12);
  EXPECT_NEAR(d.z(), a.z(), 1e-12);  // a sideways shift: the same height as its neighbour still
}

// Every spot within one diameter blocked (grains 0.6 above and below and four at one diameter
// around, which between them cover every ring of the search): the hand-down is refused and the
// grain waits in the DSMC, unchanged.
TEST(Hybrid, HandDownWithNoClearSpotIsRefused) {
  HybridCase u;
  const Vec3 r(5.0, 5.0, 9.0);
  const std::vector<Vec3> cage = {r + Vec3(0, 0, 0.6), r - Vec3(0, 0, 0.6), r + Vec3(1, 0, 0),
                                  r - Vec3(1, 0, 0),   r + Vec3(0, 1, 0),   r - Vec3(0, 1, 0)};
  hybrid::Simulation sim(u.p, constructed(cage, {r}));
  const hybrid::BandCounters b = first_exchange(sim, u.p);
  EXPECT_EQ(b.to_md, 0u);
  EXPECT_EQ(b.displaced, 0u);
  EXPECT_EQ(b.refused, 1u);
  EXPECT_EQ(sim.dsmc_grains(), 1u);
  EXPECT_EQ(sim.md_grains(), cage.size());
  EXPECT_EQ(sim.grains()[cage.size()].r.x(), r.x());
}

// A DSMC grain resting on the plate (still, so it stays there) is below the band but not taken
// by the MD: it waits in the DSMC, neither handed down nor refused.
TEST(Hybrid, GrainsAtRestOnThePlateStayInTheDsmc) {
  HybridCase u;
  u.p.md.plate.amplitude = 0.0;
  u.p.dsmc.plate.amplitude = 0.0;
  hybrid::HybridState s = constructed({Vec3(2.0, 2.0, 9.0)}, {Vec3(5.0, 5.0, 0.5)});
  s.dsmc.resting = {1};
  hybrid::Simulation sim(u.p, std::move(s));
  const hybrid::BandCounters b = first_exchange(sim, u.p);
  EXPECT_EQ(b.to_md, 0u);
  EXPECT_EQ(b.refused, 0u);
  EXPECT_EQ(sim.dsmc_grains(), 1u);
  EXPECT_EQ(sim.export_state().dsmc.resting.at(0), 1);
}
