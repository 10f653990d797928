// Collision cells: layer geometry following the plate, the canonical sort (independent of the
// order the simulators come in), and the displaced-point lookup of the Enskog partner.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "kinetic/collision_cells.hpp"
#include "dsmc_test_util.hpp"

namespace shaker::kinetic {
namespace {

TEST(DsmcCells, BedLayersFollowThePlate) {
  DsmcParams p = test::bed_params(20.0, 50.0, 3.0, 2.0, 1.0, 0.0);
  p.cell_width = 5.0;
  p.cell_height = 0.5;
  CellGrid g(p);
  EXPECT_EQ(g.nx(), 4);
  EXPECT_EQ(g.columns(), 16u);
  for (double t : {0.0, 0.3, 1.1, 2.5}) {
    g.set_time(t);
    const double zb = p.plate.z(t) + 0.5;
    EXPECT_DOUBLE_EQ(g.layer_bottom(0), zb);
    // Layers tile [z_p + 1/2, height - 1/2] exactly; the top one is between 1 and 2 dz tall.
    double sum = 0;
    for (int k = 0; k < g.layers(); ++k) sum += g.layer_height(k);
    EXPECT_NEAR(sum, 49.5 - zb, 1e-12);
    EXPECT_GE(g.layer_height(g.layers() - 1), 0.5 - 1e-12);
    EXPECT_LT(g.layer_height(g.layers() - 1), 1.0);
    EXPECT_EQ(g.layer_of(zb), 0);
    EXPECT_EQ(g.layer_of(zb + 0.75), 1);
    EXPECT_EQ(g.layer_of(49.5), g.layers() - 1);
    std::uint32_t c;
    EXPECT_FALSE(g.locate(1.0, 1.0, zb - 1e-6, c));
    EXPECT_TRUE(g.locate(-1.0, 21.0, zb + 0.1, c));  // wraps laterally
    EXPECT_EQ(c, g.index(Vec3(19.0, 1.0, zb + 0.1)));
    EXPECT_FALSE(g.locate(1.0, 1.0, 49.6, c));
  }
}

// A fixed first layer (convergence studies): layer 0 is first_layer_height tall, the others dz,
// the top one the remainder; layer_of agrees with layer_bottom / layer_height at every boundary.
TEST(DsmcCells, FixedFirstLayer) {
  for (double h0 : {0.25, 1.3}) {
    DsmcParams p = test::bed_params(20.0, 50.0, 3.0, 2.0, 1.0, 0.0);
    p.cell_height = 0.7;
    p.first_layer_height = h0;
    CellGrid g(p);
    for (double t : {0.0, 0.3, 1.1, 2.5}) {
      g.set_time(t);
      const double zb = p.plate.z(t) + 0.5;
      EXPECT_DOUBLE_EQ(g.layer_height(0), h0);
      EXPECT_DOUBLE_EQ(g.layer_bottom(1), zb + h0);
      double sum = 0;
      for (int k = 0; k < g.layers(); ++k) {
        if (k > 0 && k < g.layers() - 1) {
          EXPECT_DOUBLE_EQ(g.layer_height(k), 0.7);
        }
        EXPECT_NEAR(g.layer_bottom(k), zb + sum, 1e-12);
        EXPECT_EQ(g.layer_of(g.layer_bottom(k) + 0.5 * g.layer_height(k)), k);
        sum += g.layer_height(k);
      }
      EXPECT_NEAR(sum, 49.5 - zb, 1e-12);
      EXPECT_GE(g.layer_height(g.layers() - 1), 0.7 - 1e-12);
      EXPECT_LT(g.layer_height(g.layers() - 1), 1.4);
      EXPECT_EQ(g.layer_of(zb), 0);
      EXPECT_EQ(g.layer_of(zb + h0 - 1e-9), 0);
      EXPECT_EQ(g.layer_of(zb + h0 + 1e-9), 1);
      EXPECT_LE(static_cast<std::uint32_t>(g.layers()) * g.columns(), g.cell_count());
    }
  }
  // A first layer taller than the box: one layer holding the whole span.
  DsmcParams tall = test::bed_params(20.0, 50.0, 3.0, 2.0, 1.0, 0.0);
  tall.first_layer_height = 100.0;
  CellGrid gt(tall);
  gt.set_time(0.3);
  EXPECT_EQ(gt.layers(), 1);
  EXPECT_NEAR(gt.layer_height(0), 49.5 - (tall.plate.z(0.3) + 0.5), 1e-12);
  EXPECT_EQ(gt.layer_of(49.0), 0);
  DsmcParams bad = test::bed_params(20.0, 50.0, 3.0, 2.0, 1.0, 0.0);
  bad.first_layer_height = -1.0;
  EXPECT_THROW(CellGrid{bad}, std::invalid_argument);
}

TEST(DsmcCells, CubeCellsAndWrap) {
  DsmcParams p = test::cube_params(10.0);
  p.cell_width = 3.0;   // 10/3 -> 3 columns of 3.33
  p.cell_height = 2.4;  // 10/2.4 -> 4 layers of 2.5
  CellGrid g(p);
  EXPECT_EQ(g.nx(), 3);
  EXPECT_EQ(g.layers(), 4);
  EXPECT_DOUBLE_EQ(g.cell_volume(0), 10.0 / 3 * 10.0 / 3 * 2.5);
  std::uint32_t c;
  EXPECT_TRUE(g.locate(5.0, 5.0, -0.1, c));
  EXPECT_EQ(g.layer_of_cell(c), 3);
  EXPECT_EQ(g.layer_at(10.2), 0);
}

// The sorted store is a function of the set of simulators, not of their order.
TEST(DsmcCells, SortIsCanonical) {
  DsmcParams p = test::cube_params(10.0);
  p.cell_width = p.cell_height = 2.5;
  CellGrid g(p);
  const DsmcState s = test::random_state(500, 10, 10, 0, 10, 1.0, 0.0, 11);
  ParticleStore a, b;
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    Particle q;
    q.r = s.grains[i].r;
    q.v = s.grains[i].v;
    q.id = static_cast<std::uint32_t>(i);
    a.p.push_back(q);
  }
  b = a;
  std::mt19937_64 rng(3);
  std::shuffle(b.p.begin(), b.p.end(), rng);
  CellSorter sa, sb;
  sa.sort(g, a);
  sb.sort(g, b);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a.p[k].id, b.p[k].id);
  std::uint32_t total = 0;
  for (std::uint32_t c = 0; c < g.cell_count(); ++c) {
    for (std::uint32_t k = sa.start(c); k < sa.start(c) + sa.count(c); ++k) {
      ASSERT_EQ(g.index(a.p[k].r), c);
      if (k > sa.start(c)) {
        ASSERT_LT(a.p[k - 1].id, a.p[k].id);
      }
    }
    total += sa.count(c);
  }
  EXPECT_EQ(total, 500u);
  std::uint32_t layers = 0;
  for (int k = 0; k < g.layers(); ++k) layers += sa.layer_count(g, k);
  EXPECT_EQ(layers, 500u);
}

}  // namespace
}  // namespace shaker::kinetic
