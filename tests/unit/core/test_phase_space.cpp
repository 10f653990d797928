// The (z, v) histograms of core/phase_space.hpp: each grain lands in the bin of its slab and
// velocity, once per histogram; grains outside the slabs or faster than v_max are left out.
#include <gtest/gtest.h>

#include <vector>

#include "core/phase_space.hpp"

namespace shaker {
namespace {

GrainState grain(double z, double vx, double vz) {
  GrainState g;
  g.r = Vec3(0.5, 0.5, z);
  g.v = Vec3(vx, 0.3, vz);
  return g;
}

TEST(PhaseSpace, EachGrainInItsBin) {
  PhaseSpaceGrid g;
  g.z_min = 1.0;
  g.bin_height = 2.0;
  g.nz = 3;
  g.nphases = 2;
  g.nv = 6;
  g.v_max = 3.0;  // bins of width 1 from -3
  std::vector<double> vz(g.size()), vx(g.size());
  const std::vector<GrainState> grains = {
      grain(1.0, -3.0, 2.5),    // slab 0 (its lower edge), v_x bin 0, v_z bin 5
      grain(4.9, 0.0, -0.5),    // slab 1, v_x bin 3, v_z bin 2
      grain(6.5, 1.2, 1.2),     // slab 2, both bin 4
      grain(0.9, 0.0, 0.0),     // below the slabs: not counted
      grain(7.0, 0.0, 0.0),     // above them (the upper edge is open): not counted
      grain(3.0, 3.0, -3.5),    // slab 1; v_x = v_max and v_z < -v_max: in neither histogram
  };
  add_phase_space(g, 1, grains, vz, vx);
  auto at = [&](const std::vector<double>& h, int ph, int k, int b) {
    return h[(static_cast<std::size_t>(ph) * g.nz + k) * g.nv + b];
  };
  EXPECT_EQ(at(vx, 1, 0, 0), 1.0);
  EXPECT_EQ(at(vz, 1, 0, 5), 1.0);
  EXPECT_EQ(at(vx, 1, 1, 3), 1.0);
  EXPECT_EQ(at(vz, 1, 1, 2), 1.0);
  EXPECT_EQ(at(vx, 1, 2, 4), 1.0);
  EXPECT_EQ(at(vz, 1, 2, 4), 1.0);
  double sx = 0, sz = 0, phase0 = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    sx += vx[i];
    sz += vz[i];
    if (i < g.size() / 2) phase0 += vx[i] + vz[i];
  }
  EXPECT_EQ(sx, 3.0);
  EXPECT_EQ(sz, 3.0);
  EXPECT_EQ(phase0, 0.0);  // the other phase untouched
  add_phase_space(g, 1, grains, vz, vx);  // a second snapshot adds
  EXPECT_EQ(at(vz, 1, 2, 4), 2.0);
  const std::vector<double> e = g.v_edges();
  ASSERT_EQ(e.size(), 7u);
  EXPECT_EQ(e.front(), -3.0);
  EXPECT_EQ(e.back(), 3.0);
  EXPECT_EQ(e[3], 0.0);
}

}  // namespace
}  // namespace shaker
