// Elastic smooth grains in a closed box under gravity on a still plate relax to equilibrium:
// energy conserved over 10^7 events, equipartition T_x = T_z independent of height, Maxwellian
// velocities (kurtosis 0), and the barometric law n(z) ~ exp(-z/T) in the dilute upper part.
#include <gtest/gtest.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "md/simulation.hpp"

using namespace shaker;

namespace {

md::MDParams box_params() {
  md::MDParams p;
  p.geometry = md::Geometry::vibrated_bed;
  p.width_x = p.width_y = 20.0;
  p.height = 400.0;
  p.gravity = 1.0;
  p.plate.amplitude = 0.0;
  p.plate.omega = 1.0;
  p.collision.e0 = 1.0;
  p.collision.law = RestitutionLaw::constant;
  p.collision.mu = 0.0;
  p.tc = 0.0;
  p.rest_speed = 0.0;
  return p;
}

md::MDState hot_gas(std::size_t n, double temperature, unsigned long seed) {
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  md::MDState st;
  st.grains.resize(n);
  st.last_collision.assign(n, -INFINITY);
  st.resting.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    // 9 x 9 sites per layer, 2 sigma apart: no overlaps.
    const std::size_t layer = i / 81, in = i % 81;
    st.grains[i].r = Vec3(1.0 + 2.0 * static_cast<double>(in % 9), 1.0 + 2.0 * static_cast<double>(in / 9),
                          1.0 + 2.0 * static_cast<double>(layer));
    for (int k = 0; k < 3; ++k) st.grains[i].v[k] = gsl_ran_gaussian_ziggurat(rng.get(), std::sqrt(temperature));
  }
  return st;
}

double total_energy(const md::Simulation& s) {
  return s.kinetic_energy() + s.rotational_energy() + s.potential_energy();
}

}  // namespace

TEST(MdEquilibrium, ElasticGasUnderGravity) {
  const md::MDParams p = box_params();
  md::Simulation sim(p, hot_gas(300, 20.0, 4));
  const double e_start = total_energy(sim);
  // Equilibrate, then sample positions and velocities at 400 times, 20 time units (about two
  // flights to the scale height and back) apart.
  sim.advance_to(200.0);
  const int samples = 400;
  std::vector<double> z;
  double sx2 = 0, sz2 = 0, sx4 = 0, cnt = 0;
  // Per block of 40 snapshots: T_x, T_z, the moments of v_x and the mean excess above z = 20.
  std::vector<double> tx_blocks, tz_blocks, kurt_blocks, scale_blocks;
  double bx = 0, bz = 0, bc = 0, b2 = 0, b4 = 0, bex = 0, bn = 0;
  for (int k = 1; k <= samples; ++k) {
    sim.advance_to(200.0 + 20.0 * k);
    for (const auto& g : sim.grains()) {
      z.push_back(g.r.z());
      sx2 += g.v.x() * g.v.x() + g.v.y() * g.v.y();
      sx4 += std::pow(g.v.x(), 4) + std::pow(g.v.y(), 4);
      sz2 += g.v.z() * g.v.z();
      cnt += 1;
      bx += 0.5 * (g.v.x() * g.v.x() + g.v.y() * g.v.y());
      bz += g.v.z() * g.v.z();
      bc += 1;
      b2 += g.v.x() * g.v.x() + g.v.y() * g.v.y();
      b4 += std::pow(g.v.x(), 4) + std::pow(g.v.y(), 4);
      if (g.r.z() > 20.0) {
        bex += g.r.z() - 20.0;
        bn += 1;
      }
    }
    if (k % 40 == 0) {
      tx_blocks.push_back(bx / bc);
      tz_blocks.push_back(bz / bc);
      const double m2 = b2 / (2 * bc);
      kurt_blocks.push_back(b4 / (2 * bc) / (m2 * m2) - 3.0);
      scale_blocks.push_back(bex / bn);
      bx = bz = bc = b2 = b4 = bex = bn = 0;
    }
  }
  const double e_end = total_energy(sim);
  std::printf("events %llu, relative energy drift %.3e\n",
              static_cast<unsigned long long>(sim.counters().events), std::abs(e_end - e_start) / e_start);
  EXPECT_GE(sim.counters().events, 10'000'000u);
  EXPECT_LT(std::abs(e_end - e_start) / e_start, 1e-9);

  const double tx = 0.5 * sx2 / cnt, tz = sz2 / cnt;
  // Equipartition: T_x = T_z within 3 standard errors of the block means (10 blocks).
  auto se = [](const std::vector<double>& b) {
    double m = 0;
    for (double x : b) m += x;
    m /= static_cast<double>(b.size());
    double s = 0;
    for (double x : b) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(b.size() - 1) / static_cast<double>(b.size()));
  };
  const double err_t = std::hypot(se(tx_blocks), se(tz_blocks));
  std::printf("T_x %.4f, T_z %.4f, +- %.4f\n", tx, tz, err_t);
  EXPECT_NEAR(tx, tz, 3.0 * err_t);
  // Maxwellian: kurtosis of v_x is 0. Its error is the standard error of the 10 block values
  // (blocks of 40 snapshots, 800 time units, far longer than the velocities' correlation time);
  // 4 of them: Student-t with 9 dof exceeds that with probability 0.003.
  const double kurt = (sx4 / (2 * cnt)) / (tx * tx) - 3.0;
  std::printf("kurtosis of v_x %.4f +- %.4f\n", kurt, se(kurt_blocks));
  EXPECT_NEAR(kurt, 0.0, 4.0 * se(kurt_blocks));
  // Barometric law: the density above z = 20 (nu < 0.003, so the hard-sphere correction
  // 4 nu < 1.2%) decays as exp(-z/T). Maximum-likelihood scale height of an exponential
  // truncated below at z = 20 is the mean excess; its error the standard error of the blocks'
  // mean excesses, 4 of them as above, plus the 1.2% of the correction.
  double excess = 0, n_above = 0;
  for (double x : z) {
    if (x > 20.0) {
      excess += x - 20.0;
      n_above += 1;
    }
  }
  const double scale = excess / n_above;
  const double t = (2.0 * tx + tz) / 3.0;
  std::printf("scale height %.3f, T %.3f, +- %.3f\n", scale, t, se(scale_blocks));
  EXPECT_NEAR(scale, t, 4.0 * se(scale_blocks) + 0.012 * t);
}
