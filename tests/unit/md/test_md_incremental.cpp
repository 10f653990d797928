// Incremental changes at one instant (md::IncrementalEngine: run_to, remove, insert, set_motion), which the
// hybrid's band uses instead of restarting the MD: a grain inserted or given a new motion is seen
// by its neighbours (the collision it is heading for happens, nothing ever overlaps), a removed
// grain is forgotten by everyone, and the next advance_to compacts the state in a fixed order.
#include <gtest/gtest.h>

#include <cmath>

#include "md/engine.hpp"
#include "md_test_util.hpp"

using namespace shaker;
using namespace shaker::md;
using namespace shaker::md::test;

namespace {

// Steps every event up to t, checking after each one that no two grains overlap.
double run_checked(FullEngine& e, double t) {
  EngineProbe& probe = e.probe();
  double worst = -1.0;
  while (probe.next_event_time() <= t) {
    probe.step();
    worst = std::max(worst, probe.overlaps().pair);
  }
  e.incremental().run_to(t);
  return worst;
}

}  // namespace

TEST(MdIncremental, InsertedGrainCollidesWithWhatItIsHeadingFor) {
  // Two grains in an otherwise empty elastic cube; a third inserted later, aimed head-on at the
  // first: the engine must find the contact and swap their velocities (equal masses, e = 1).
  MDParams p = cube_params(12.0);
  MDState s;
  GrainState a, b;
  a.r = Vec3(3.0, 6.0, 6.0);
  b.r = Vec3(9.0, 2.0, 2.0);
  s.grains = {a, b};
  auto e = make_engine(p, s);
  IncrementalEngine& band = e->incremental();
  EngineProbe& probe = e->probe();
  band.run_to(1.0);
  GrainState c;
  c.r = Vec3(6.0, 6.0, 6.0);
  c.v = Vec3(-1.0, 0.0, 0.0);
  ASSERT_FALSE(band.clear_at(Vec3(3.5, 6.0, 6.0)));
  ASSERT_TRUE(band.clear_at(c.r));
  const std::size_t k = band.insert(c);
  EXPECT_EQ(k, 2u);
  EXPECT_EQ(band.external_count(), 3u);
  EXPECT_LT(run_checked(*e, 4.0), 1e-12);
  const GrainState ga = band.grain_now(0), gc = band.grain_now(2);
  EXPECT_NEAR(ga.v.x(), -1.0, 1e-12) << "the inserted grain's impact was missed";
  EXPECT_NEAR(gc.v.x(), 0.0, 1e-12);
  EXPECT_EQ(probe.live_counters().grain_collisions, 1u);
  e->advance_to(4.0);
  ASSERT_EQ(e->state().grains.size(), 3u);
  EXPECT_NEAR(e->state().grains[2].r.x(), 4.0, 1e-9);  // contact at x = 4 (a at 3 + 1), then at rest
}

TEST(MdIncremental, NewMotionIsSeenAndRemovedGrainIsForgotten) {
  MDParams p = cube_params(12.0);
  MDState s;
  GrainState a, b, d;
  a.r = Vec3(3.0, 6.0, 6.0);
  b.r = Vec3(6.0, 6.0, 6.0);  // at rest between a and d
  d.r = Vec3(9.0, 6.0, 6.0);
  d.v = Vec3(-1.0, 0.0, 0.0);  // heading for b: contact at t = 2
  s.grains = {a, b, d};
  auto e = make_engine(p, s);
  IncrementalEngine& band = e->incremental();
  EngineProbe& probe = e->probe();
  band.run_to(0.5);
  band.set_motion(0, Vec3(1.0, 0.0, 0.0), Vec3::Zero());  // a heads for b too: contact at t = 2.5
  const GrainState gone = band.remove(2);                 // d leaves before its impact
  EXPECT_NEAR(gone.r.x(), 8.5, 1e-12);
  EXPECT_FALSE(band.present(2));
  EXPECT_THROW(band.grain_now(2), std::invalid_argument);
  EXPECT_LT(run_checked(*e, 3.0), 1e-12);
  EXPECT_EQ(probe.live_counters().grain_collisions, 1u);  // a with b only; d's impact never happens
  EXPECT_NEAR(band.grain_now(1).v.x(), 1.0, 1e-12);
  EXPECT_NEAR(band.grain_now(0).v.x(), 0.0, 1e-12);
  // Compaction: the removed grain leaves, the others keep their order.
  e->advance_to(3.0);
  ASSERT_EQ(e->state().grains.size(), 2u);
  EXPECT_NEAR(e->state().grains[0].r.x(), 5.0, 1e-9);  // a stopped at the contact (t = 2.5)
  EXPECT_NEAR(e->state().grains[1].r.x(), 6.5, 1e-9);  // b moving on at +1 since then
  EXPECT_EQ(band.external_count(), 2u);
}

TEST(MdIncremental, ManyChangesInADenseRoughBedNeverOverlap) {
  // A vibrated rough bed; every 0.05 time units (200 times) a grain is removed, one is inserted at
  // a clear spot above the layer and one gets a random new motion. Checked after every event: no
  // overlap; after every change: the engine's energy budget closes once the energies the changes
  // moved in and out are counted.
  const double w = 8.0;
  MDParams p = bed_params(w, 60.0, 1.0, reference_omega(), 0.8, 0.5);
  auto e = make_engine(p, lattice_state(200, w, w, 1.6, 20.0, 1.1, 1.0, 1.0, 4));
  IncrementalEngine& band = e->incremental();
  EngineProbe& probe = e->probe();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  double worst = -1.0;
  int inserted = 0, removed = 0, moved = 0;
  // Energy the changes moved in or out of the engine (its own budget cannot see them).
  const double K = p.collision.K;
  auto energy = [&](const GrainState& g) { return 0.5 * g.v.squaredNorm() + K / 8.0 * g.w.squaredNorm() + g.r.z(); };
  const double e0 = probe.total_energy_now();
  double moved_in = 0.0, worst_budget = 0.0;
  for (int step = 1; step <= 200; ++step) {
    const double t = 0.05 * step;
    worst = std::max(worst, run_checked(*e, t));
    // remove the first present free grain from a random start
    const std::size_t n = band.external_count();
    for (std::size_t k = 0, s0 = static_cast<std::size_t>(u(rng) * static_cast<double>(n)); k < n; ++k) {
      const std::size_t x = (s0 + k) % n;
      if (band.present(x) && !band.resting_now(x)) {
        moved_in -= energy(band.remove(x));
        ++removed;
        break;
      }
    }
    for (int tries = 0; tries < 50; ++tries) {
      GrainState g;
      g.r = Vec3(u(rng) * w, u(rng) * w, 3.0 + 20.0 * u(rng));
      g.v = Vec3(gauss(rng), gauss(rng), gauss(rng));
      g.w = Vec3(gauss(rng), gauss(rng), gauss(rng));
      if (!band.clear_at(g.r)) continue;
      band.insert(g);
      moved_in += energy(g);
      ++inserted;
      break;
    }
    for (std::size_t k = 0, s0 = static_cast<std::size_t>(u(rng) * static_cast<double>(band.external_count())); k < band.external_count(); ++k) {
      const std::size_t x = (s0 + k) % band.external_count();
      if (band.present(x) && !band.resting_now(x)) {
        const double before = energy(band.grain_now(x));
        band.set_motion(x, Vec3(gauss(rng), gauss(rng), gauss(rng)), Vec3(gauss(rng), gauss(rng), gauss(rng)));
        moved_in += energy(band.grain_now(x)) - before;
        ++moved;
        break;
      }
    }
    if (step % 10 == 0) {
      e->advance_to(t);  // compaction in the middle of the sequence too
      ASSERT_EQ(e->state().grains.size(), band.external_count());
    }
    // E(t) - E(0) = injected - dissipated + what the changes moved, to round-off.
    const double residual = probe.total_energy_now() - e0 - budget_balance(probe.live_budget()) - moved_in;
    worst_budget = std::max(worst_budget, std::fabs(residual));
  }
  EXPECT_LT(worst_budget, 1e-10 * (std::fabs(e0) + probe.live_budget().injected));
  EXPECT_GT(probe.live_counters().grain_collisions, 2000u);
  EXPECT_EQ(removed, 200);
  EXPECT_GT(inserted, 150);
  EXPECT_EQ(moved, 200);
  EXPECT_LT(worst, 1e-10) << "deepest overlap after an event";
  e->advance_to(10.5);
  EXPECT_EQ(static_cast<int>(e->state().grains.size()), 200 - removed + inserted);
  EXPECT_LT(probe.overlaps().pair, 1e-10);
}
