// The lateral map (core/lateral_map.hpp): grains placed by hand in known columns and bands give
// exact counts and velocity sums; periodic coordinates at the box edge wrap consistently; grains
// outside every band are ignored.
#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "core/lateral_map.hpp"

using namespace shaker;

namespace {

GrainState grain(double x, double y, double z, double vx = 0.0, double vz = 0.0) {
  GrainState g;
  g.r = Vec3(x, y, z);
  g.v = Vec3(vx, 0.7, vz);
  return g;
}

struct Maps {
  std::vector<double> counts, vz, vx, vy, vh2;
  explicit Maps(const LateralGrid& g)
      : counts(g.size(), 0.0), vz(g.size(), 0.0), vx(g.size(), 0.0), vy(g.size(), 0.0), vh2(g.size(), 0.0) {}
  LateralSums sums() { return {counts, vz, vx, vy, vh2}; }
};

std::size_t at(const LateralGrid& g, int phase, int band, int iy, int ix) {
  return ((static_cast<std::size_t>(phase) * static_cast<std::size_t>(g.nbands()) + static_cast<std::size_t>(band)) *
              static_cast<std::size_t>(g.nc) + static_cast<std::size_t>(iy)) * static_cast<std::size_t>(g.nc) +
         static_cast<std::size_t>(ix);
}

}  // namespace

TEST(LateralMap, ColumnsFromTheWantedWidth) {
  const LateralGrid g = LateralGrid::make(50.0, 10.0, {0.0, 10.0, 20.0}, 3);
  EXPECT_EQ(g.nc, 5);
  EXPECT_DOUBLE_EQ(g.column_width(), 10.0);
  EXPECT_EQ(g.nbands(), 2);
  EXPECT_EQ(g.size(), 3u * 2u * 5u * 5u);
  const LateralGrid h = LateralGrid::make(50.0, 15.0, {0.0, 1.0}, 1);  // floor(50 / 15) = 3 columns of 16.67
  EXPECT_EQ(h.nc, 3);
  EXPECT_DOUBLE_EQ(h.column_width(), 50.0 / 3.0);
  EXPECT_EQ(LateralGrid::make(8.0, 10.0, {0.0, 1.0}, 1).nc, 1);  // at least one column
}

TEST(LateralMap, CountsAndSumsExact) {
  const LateralGrid g = LateralGrid::make(20.0, 10.0, {0.0, 10.0, 30.0}, 2);  // 2 x 2 columns, 2 bands
  Maps m(g);
  const std::vector<GrainState> grains = {
      grain(1.0, 1.0, 5.0, 0.5, 1.0),     // band 0, (iy 0, ix 0)
      grain(9.0, 2.0, 0.0, -1.5, 2.0),    // band 0 (lower edge included), (0, 0)
      grain(15.0, 3.0, 9.99, 2.0, -4.0),  // band 0, (0, 1)
      grain(12.0, 18.0, 10.0, 0.25, 3.0), // band 1 (edge 10 belongs to the upper band), (1, 1)
      grain(3.0, 11.0, 29.0, 1.0, -0.5),  // band 1, (1, 0)
  };
  add_lateral(g, 1, grains, m.sums());
  EXPECT_EQ(m.counts[at(g, 1, 0, 0, 0)], 2.0);
  EXPECT_EQ(m.vz[at(g, 1, 0, 0, 0)], 3.0);
  EXPECT_EQ(m.vx[at(g, 1, 0, 0, 0)], -1.0);
  EXPECT_DOUBLE_EQ(m.vy[at(g, 1, 0, 0, 0)], 1.4);                           // 0.7 + 0.7
  EXPECT_DOUBLE_EQ(m.vh2[at(g, 1, 0, 0, 0)], 0.25 + 0.49 + 2.25 + 0.49);    // v_x^2 + v_y^2 of both
  EXPECT_EQ(m.counts[at(g, 1, 0, 0, 1)], 1.0);
  EXPECT_EQ(m.vz[at(g, 1, 0, 0, 1)], -4.0);
  EXPECT_EQ(m.vx[at(g, 1, 0, 0, 1)], 2.0);
  EXPECT_EQ(m.counts[at(g, 1, 1, 1, 1)], 1.0);
  EXPECT_EQ(m.vz[at(g, 1, 1, 1, 1)], 3.0);
  EXPECT_EQ(m.vx[at(g, 1, 1, 1, 1)], 0.25);
  EXPECT_EQ(m.counts[at(g, 1, 1, 1, 0)], 1.0);
  EXPECT_EQ(m.vz[at(g, 1, 1, 1, 0)], -0.5);
  EXPECT_EQ(std::accumulate(m.counts.begin(), m.counts.end(), 0.0), 5.0);
  // Phase 0 untouched; a second snapshot adds.
  for (int b = 0; b < 2; ++b)
    for (int iy = 0; iy < 2; ++iy)
      for (int ix = 0; ix < 2; ++ix) EXPECT_EQ(m.counts[at(g, 0, b, iy, ix)], 0.0);
  add_lateral(g, 1, grains, m.sums());
  EXPECT_EQ(m.counts[at(g, 1, 0, 0, 0)], 4.0);
  EXPECT_EQ(m.vz[at(g, 1, 0, 0, 0)], 6.0);
}

TEST(LateralMap, GrainsOutsideTheBandsIgnored) {
  const LateralGrid g = LateralGrid::make(20.0, 10.0, {0.0, 10.0, 30.0}, 1);
  Maps m(g);
  add_lateral(g, 0, {grain(1, 1, -0.5, 1, 1), grain(1, 1, 30.0, 1, 1), grain(1, 1, 250.0, 1, 1), grain(1, 1, -3.0)},
              m.sums());
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(m.counts[i], 0.0);
    EXPECT_EQ(m.vz[i], 0.0);
    EXPECT_EQ(m.vx[i], 0.0);
  }
}

TEST(LateralMap, PeriodicEdgesWrapConsistently) {
  for (const double w : {20.0, 7.0, 50.0}) {
    const LateralGrid g = LateralGrid::make(w, w / 3.0, {0.0, 1.0}, 1);
    ASSERT_EQ(g.nc, 3) << w;
    EXPECT_EQ(g.column(0.0), 0);
    EXPECT_EQ(g.column(w), 0) << w;  // x = W is the image of x = 0
    EXPECT_EQ(g.column(w - 1e-9), 2) << w;
    EXPECT_EQ(g.column(-1e-12), 2) << w;  // just below 0 is the last column
    EXPECT_EQ(g.column(w + 1e-9), 0) << w;
    Maps m(g);
    add_lateral(g, 0, {grain(w, w, 0.5), grain(0.0, 0.0, 0.5), grain(-1e-12, w - 1e-9, 0.5)}, m.sums());
    EXPECT_EQ(m.counts[at(g, 0, 0, 0, 0)], 2.0) << w;
    EXPECT_EQ(m.counts[at(g, 0, 0, 2, 2)], 1.0) << w;
  }
}
