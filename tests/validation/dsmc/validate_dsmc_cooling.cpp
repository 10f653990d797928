// Homogeneous cooling of the DSMC in a periodic cube against kinetic theory and against MD:
// Haff's law (Boltzmann with g0 = 1, Enskog with Carnahan-Starling g0), the Sonine coefficient a2
// against van Noije & Ernst, the rough-sphere temperature ratio against Luding et al., and the
// same dilute cube in MD and DSMC. Every tolerance = k standard errors from independent replicas
// (k stated per test) plus, where stated, the documented accuracy of the theory itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/profile_sampler.hpp"
#include "core/scene.hpp"
#include "coupling/dsmc_setup.hpp"
#include "coupling/md_setup.hpp"
#include "dsmc_validation_util.hpp"
#include "md/simulation.hpp"

using namespace shaker;
using namespace shaker::kinetic;
using namespace shaker::kinetic::validation;

namespace {

// Haff's law T(tau) = 1/(1 + tau/t0)^2, t0 = 6/((1 - e^2)(1 + 3 a2/16)) in initial mean free times
// tau0 = 1/omega0, omega0 = 4 sqrt(pi) g0 n sigma^2 sqrt(T0) (Brilliantov & Poschel, Kinetic Theory
// of Granular Gases, OUP 2004, doi:10.1093/acprof:oso/9780198530381.001.0001). Measured: the slope
// of sqrt(1/T) - 1 against tau over [0, 2 t0], per replica (a straight line if and only if Haff's
// law holds; the residual of the fit is checked too). Tolerance on 1/slope: 4 standard errors of
// the replica mean, plus 0.5% for the a2 transient (the initial Maxwellian reaches the HCS a2 in a
// few collisions, which shifts the slope by at most 3|a2|/16 over those collisions: < 0.3%).
void check_haff(CollisionModel model, double nu, std::size_t n, double e, int replicas) {
  const double t0 = 6.0 / ((1.0 - e * e) * (1.0 + 3.0 * a2_vne(e) / 16.0));
  std::vector<double> fitted, worst;
  for (int r = 0; r < replicas; ++r) {
    CubeSetup c;
    c.model = model;
    c.nu = nu;
    c.simulators = n;
    c.e = e;
    c.seed = 100 + static_cast<std::uint64_t>(r);
    const Series s = run_cube(c, 2.0 * t0, 40);
    std::vector<double> y;
    for (double T : s.t_tr) y.push_back(1.0 / std::sqrt(T) - 1.0);
    const double b = slope(s.tau, y);
    const double a = mean(y) - b * mean(s.tau);
    fitted.push_back(1.0 / b);
    double dev = 0;  // largest deviation of T from the fitted Haff curve (linearity)
    for (std::size_t i = 0; i < s.tau.size(); ++i) {
      const double Tfit = 1.0 / std::pow(1.0 + a + b * s.tau[i], 2);
      dev = std::max(dev, std::fabs(s.t_tr[i] / Tfit - 1.0));
    }
    worst.push_back(dev);
  }
  const double m = mean(fitted), se = std_error(fitted);
  std::printf("Haff %s nu=%.2f e=%.2f: t0 = %.3f +- %.3f (theory %.3f), max |T/T_fit - 1| = %.4f\n",
              model == CollisionModel::enskog ? "enskog" : "boltzmann", nu, e, m, se, t0, mean(worst));
  EXPECT_NEAR(m, t0, 4.0 * se + 0.005 * t0);
  EXPECT_LT(mean(worst), 0.01);  // Haff's functional form to 1% over two t0
}

}  // namespace

TEST(DsmcCooling, HaffBoltzmann) { check_haff(CollisionModel::boltzmann, 0.01, 20000, 0.9, 6); }
TEST(DsmcCooling, HaffBoltzmannStrongDissipation) {
  check_haff(CollisionModel::boltzmann, 0.01, 20000, 0.7, 6);
}
// Enskog at nu = 0.2 (g0 = 1.76): the same law in units of the Enskog tau0, i.e. the cooling rate
// carries g0. A small box (L = 30, 90 free paths) limits the clustering instability; whole-layer
// cells damp the shear modes that drive it.
TEST(DsmcCooling, HaffEnskog) { check_haff(CollisionModel::enskog, 0.2, 10000, 0.9, 6); }

// a2 of the homogeneous cooling state against the first Sonine approximation of van Noije & Ernst.
// Measured in the scaled HCS (run_scaled_cube: one collision per grain per tau0): the average of
// a2 over collisions 10 to 40 per grain, after the relaxation of the initial Maxwellian, per
// replica. Tolerance: 4 standard errors of the replica mean plus the truncation error of the first
// Sonine approximation, max(15% of a2, 0.004): accurate solutions of the Boltzmann equation differ
// from it by about 10% (docs/physics.md §8; Santos & Montanero, Granular Matter 11, 157 (2009),
// doi:10.1007/s10035-009-0132-8), and by a few 1e-3 where a2 crosses zero (e ~ 0.7), where a3 is
// of the same order.
class DsmcSonine : public ::testing::TestWithParam<double> {};

TEST_P(DsmcSonine, A2AgainstVanNoijeErnst) {
  const double e = GetParam();
  std::vector<double> reps;
  for (int r = 0; r < 4; ++r) {
    CubeSetup c;
    c.simulators = 50000;
    c.e = e;
    c.seed = 200 + static_cast<std::uint64_t>(r);
    const Series s = run_scaled_cube(c, 40.0, 1.0);
    std::vector<double> a;
    for (std::size_t i = 0; i < s.tau.size(); ++i)
      if (s.tau[i] >= 10.0) a.push_back(s.a2[i]);
    reps.push_back(mean(a));
  }
  const double m = mean(reps), se = std_error(reps), th = a2_vne(e);
  const double allowance = std::max(0.15 * std::fabs(th), 0.004);
  std::printf("a2 e=%.2f: %.5f +- %.5f (van Noije-Ernst %.5f, allowance %.4f)\n", e, m, se, th, allowance);
  EXPECT_NEAR(m, th, 4.0 * se + allowance);
}

INSTANTIATE_TEST_SUITE_P(Restitution, DsmcSonine, ::testing::Values(0.5, 0.6, 0.7, 0.8, 0.9, 0.95));

// Rough spheres with constant beta (mu huge, so beta = beta0 in every collision): T_rot/T_tr tends
// to h + sqrt(1 + h^2) (Maxwellian theory of Luding et al.). Measured in the scaled HCS: the
// average of the ratio over collisions 40 to 80 per grain (the ratio relaxes slowly for weak
// roughness: about 15 collisions at beta = -0.5), per replica. Tolerance: 4 standard errors plus
// 10%, the documented error of the Maxwellian approximation at intermediate beta (up to 5-8%,
// docs/physics.md §8; Santos, Kremer & dos Santos, Phys. Fluids 23, 030604 (2011),
// doi:10.1063/1.3558876, find the same with the Sonine correction; the measured deviations are in
// docs/validation.md).
struct RoughCase {
  double e, beta;
};
class DsmcRough : public ::testing::TestWithParam<RoughCase> {};

TEST_P(DsmcRough, TemperatureRatioAgainstLuding) {
  const RoughCase k = GetParam();
  const double R = rough_ratio(k.e, k.beta);
  std::vector<double> reps;
  for (int r = 0; r < 3; ++r) {
    CubeSetup c;
    c.simulators = 20000;
    c.e = k.e;
    c.mu = 1e300;
    c.beta0 = k.beta;
    c.seed = 300 + static_cast<std::uint64_t>(r);
    const Series s = run_scaled_cube(c, 80.0, 1.0);
    std::vector<double> ratio;
    for (std::size_t i = 0; i < s.tau.size(); ++i)
      if (s.tau[i] >= 40.0) ratio.push_back(s.t_rot[i] / s.t_tr[i]);
    reps.push_back(mean(ratio));
  }
  const double m = mean(reps), se = std_error(reps);
  std::printf("rough e=%.2f beta=%+.2f: R = %.4f +- %.4f (Luding et al. %.4f, %+.1f%%)\n", k.e, k.beta, m,
              se, R, 100.0 * (m / R - 1.0));
  EXPECT_NEAR(m, R, 4.0 * se + 0.10 * R);
}

INSTANTIATE_TEST_SUITE_P(Cases, DsmcRough,
                         ::testing::Values(RoughCase{0.9, -0.5}, RoughCase{0.9, 0.0}, RoughCase{0.9, 0.5},
                                           RoughCase{0.7, 0.0}, RoughCase{0.95, 0.9},
                                           RoughCase{1.0, 1.0}));

// MD and DSMC (Enskog, weight 1, the same initial grains) on the same dilute cube (nu = 0.01,
// 8000 grains, L = 75 sigma = 6 free paths): cooling (T after 30 tau0), a2 (time average over
// tau 10..30) for smooth e = 0.9, and the temperature ratio for rough grains with constant
// beta = 0.35. Tolerance: 4 combined standard errors of 4 + 4 replicas, plus 1% on temperatures
// for the MD's velocity correlations beyond Enskog (ring collisions, O(nu) at this density).
namespace {
Scene cube_scene(double e, double mu, double beta0, std::uint64_t seed) {
  Scene s;
  s.scene.geometry = GeometryKind::periodic_cube;
  s.scene.seed = seed;
  s.grains.count = 8000;
  s.grains.restitution = e;
  s.grains.restitution_law = RestitutionLaw::constant;
  s.grains.friction = mu;
  s.grains.tangential_restitution = beta0;
  s.grains.temperature_ratio = 1.0;
  s.box.width = std::cbrt(8000.0 * std::numbers::pi / 6.0 / 0.01);
  s.md.collapse_time = 0.0;
  return s;
}

struct Observed {
  double T30, a2, ratio;
};

template <class Sim>
Observed observe(Sim& sim, double omega0, double K) {
  Observed o{0, 0, 0};
  int na = 0;
  for (int k = 1; k <= 30; ++k) {
    sim.advance_to(k / omega0);
    const CubeMoments m = cube_moments(sim.grains(), K);
    if (k >= 10) {
      o.a2 += m.a2;
      o.ratio += m.T_rotational / m.T_translational;
      ++na;
    }
    if (k == 30) o.T30 = m.T_translational;
  }
  o.a2 /= na;
  o.ratio /= na;
  return o;
}
}  // namespace

TEST(DsmcCooling, MdAndDsmcAgreeOnADiluteCube) {
  for (bool rough : {false, true}) {
    std::vector<double> md_T, md_a2, md_R, ds_T, ds_a2, ds_R;
    for (int r = 0; r < 4; ++r) {
      const Scene s = cube_scene(0.9, rough ? 1e300 : 0.0, 0.35, 400 + static_cast<std::uint64_t>(r));
      {
        const md::MDParams p = md_params(s);
        md::Simulation sim(p, md_initial_state(s, p));
        const Observed o = observe(sim, cube_collision_frequency(s), p.collision.K);
        md_T.push_back(o.T30);
        md_a2.push_back(o.a2);
        md_R.push_back(o.ratio);
      }
      {
        Scene se = s;
        se.dsmc.collision = DsmcSection::Collision::enskog;
        const DsmcParams p = dsmc_params(se);
        Simulation sim(p, dsmc_initial_state(se, p));
        const Observed o = observe(sim, dsmc_cube_collision_frequency(se), p.collision.K);
        ds_T.push_back(o.T30);
        ds_a2.push_back(o.a2);
        ds_R.push_back(o.ratio);
      }
    }
    auto combined = [](const std::vector<double>& a, const std::vector<double>& b) {
      return std::hypot(std_error(a), std_error(b));
    };
    std::printf("%s: T(30 tau0) MD %.4f DSMC %.4f (+- %.4f); a2 MD %+.4f DSMC %+.4f (+- %.4f); "
                "R MD %.4f DSMC %.4f (+- %.4f)\n",
                rough ? "rough" : "smooth", mean(md_T), mean(ds_T), combined(md_T, ds_T), mean(md_a2),
                mean(ds_a2), combined(md_a2, ds_a2), mean(md_R), mean(ds_R), combined(md_R, ds_R));
    EXPECT_NEAR(mean(ds_T), mean(md_T), 4.0 * combined(md_T, ds_T) + 0.01 * mean(md_T));
    EXPECT_NEAR(mean(ds_a2), mean(md_a2), 4.0 * combined(md_a2, ds_a2));
    if (rough) {
      EXPECT_NEAR(mean(ds_R), mean(md_R), 4.0 * combined(md_R, ds_R) + 0.01 * mean(md_R));
    }
  }
}
