// Unit tests of the Walton collision rule: restitution laws, and the conservation laws and
// coefficient definitions (v_n* = -e v_n, v_s* = -beta v_s) that fix the signs of docs/physics.md §2.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/collision.hpp"

namespace shaker {
namespace {

constexpr double kK = 0.4;
constexpr double kI = kK / 4.0;  // moment of inertia for m = sigma = 1

struct Pair {
  Vec3 n, v1, v2, w1, w2;
};

Vec3 gaussian_vec(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> d(0.0, scale);
  return {d(rng), d(rng), d(rng)};
}

// A random approaching pair: n uniform on the sphere, flipped if the pair separates.
Pair random_pair(std::mt19937_64& rng, double vscale, double wscale) {
  Pair p;
  do {
    p.n = gaussian_vec(rng, 1.0).normalized();
    p.v1 = gaussian_vec(rng, vscale);
    p.v2 = gaussian_vec(rng, vscale);
  } while ((p.v1 - p.v2).dot(p.n) == 0.0);
  if ((p.v1 - p.v2).dot(p.n) > 0.0) p.n = -p.n;
  p.w1 = gaussian_vec(rng, wscale);
  p.w2 = gaussian_vec(rng, wscale);
  return p;
}

Vec3 surface_velocity(const Pair& p) {
  const Vec3 v12 = p.v1 - p.v2;
  return v12 - v12.dot(p.n) * p.n + 0.5 * p.n.cross(p.w1 + p.w2);
}

double kinetic_energy(const Pair& p) {
  return 0.5 * (p.v1.squaredNorm() + p.v2.squaredNorm()) +
         0.5 * kI * (p.w1.squaredNorm() + p.w2.squaredNorm());
}

// Angular momentum about the contact point: r1 = +n/2, r2 = -n/2 relative to it.
Vec3 contact_angular_momentum(const Pair& p) {
  return (0.5 * p.n).cross(p.v1) + (-0.5 * p.n).cross(p.v2) + kI * (p.w1 + p.w2);
}

// The paper's beta formula written the plain way, as an independent oracle.
double beta_oracle(const CollisionParams& c, double e, double vn_abs, double vs_abs) {
  return std::min(c.beta0, -1.0 + c.mu * (1.0 + e) * (1.0 + 1.0 / c.K) * vn_abs / vs_abs);
}

CollisionParams params(RestitutionLaw law, double e0, double mu, double beta0) {
  CollisionParams c;
  c.law = law;
  c.e0 = e0;
  c.mu = mu;
  c.beta0 = beta0;
  c.K = kK;
  return c;
}

TEST(NormalRestitution, WaltonLawValues) {
  const CollisionParams c = params(RestitutionLaw::walton, 0.9, 0.5, 0.35);
  EXPECT_DOUBLE_EQ(normal_restitution(c, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(normal_restitution(c, 1.0), 0.9);
  EXPECT_DOUBLE_EQ(normal_restitution(c, 0.5), 1.0 - 0.1 * std::pow(0.5, 0.75));
  EXPECT_DOUBLE_EQ(normal_restitution(c, 0.01), 1.0 - 0.1 * std::pow(0.01, 0.75));
  EXPECT_DOUBLE_EQ(normal_restitution(c, 2.0), 0.9);
  EXPECT_DOUBLE_EQ(normal_restitution(c, 1e6), 0.9);
  // Monotone non-increasing in |v_n| and continuous at the switch-over |v_n| = 1.
  double prev = 1.0;
  for (double v = 0.0; v < 3.0; v += 1e-3) {
    const double e = normal_restitution(c, v);
    EXPECT_LE(e, prev + 1e-15);
    EXPECT_GE(e, 0.9);
    prev = e;
  }
  EXPECT_NEAR(normal_restitution(c, 1.0 - 1e-9), 0.9, 1e-9);
}

TEST(NormalRestitution, ConstantLaw) {
  const CollisionParams c = params(RestitutionLaw::constant, 0.7, 0.5, 0.35);
  for (double v : {0.0, 1e-8, 0.3, 1.0, 50.0}) EXPECT_EQ(normal_restitution(c, v), 0.7);
}

// The core property test: many random pairs, both laws, several friction regimes.
TEST(CollideGrains, DefinitionsAndConservationLaws) {
  std::mt19937_64 rng(20240611);
  struct Regime {
    RestitutionLaw law;
    double e0, mu, beta0;
  };
  const Regime regimes[] = {
      {RestitutionLaw::walton, 0.9, 0.5, 0.35},   {RestitutionLaw::constant, 0.9, 0.5, 0.35},
      {RestitutionLaw::walton, 0.7, 0.1, 0.35},   {RestitutionLaw::constant, 0.85, 2.0, -0.2},
      {RestitutionLaw::walton, 0.95, 1e6, 0.35},  {RestitutionLaw::constant, 0.5, 0.05, 1.0},
  };
  int sliding = 0, sticking = 0;
  double max_rel_err = 0.0;
  for (const Regime& r : regimes) {
    const CollisionParams c = params(r.law, r.e0, r.mu, r.beta0);
    for (int i = 0; i < 20000; ++i) {
      // Velocity scales around the walton switch-over |v_n| = 1 and well beyond it.
      const double vscale = std::pow(10.0, std::uniform_real_distribution<double>(-2, 1.5)(rng));
      const double wscale = vscale * std::uniform_real_distribution<double>(0, 3)(rng);
      const Pair before = random_pair(rng, vscale, wscale);
      Pair after = before;
      const double vn = (before.v1 - before.v2).dot(before.n);
      const Vec3 vs = surface_velocity(before);
      const ImpactOutcome out = collide_grains(c, after.n, after.v1, after.v2, &after.w1, &after.w2);
      // Scale for round-off: every check is relative to the largest velocity involved.
      const double scale = std::max({before.v1.norm(), before.v2.norm(), before.w1.norm(),
                                     before.w2.norm()});
      const double tol = 64 * std::numeric_limits<double>::epsilon() * scale;

      const double e = normal_restitution(c, -vn);
      EXPECT_EQ(out.e, e);
      const double beta = beta_oracle(c, e, -vn, vs.norm());
      EXPECT_NEAR(out.beta, beta, 1e-12);
      (beta == r.beta0 ? sticking : sliding)++;

      const double vn_after = (after.v1 - after.v2).dot(after.n);
      EXPECT_NEAR(vn_after, -e * vn, tol);
      const Vec3 vs_after = surface_velocity(after);
      EXPECT_LE((vs_after + out.beta * vs).norm(), tol);
      EXPECT_LE((after.v1 + after.v2 - before.v1 - before.v2).norm(), tol);
      EXPECT_LE((contact_angular_momentum(after) - contact_angular_momentum(before)).norm(), tol);

      const double loss = kinetic_energy(before) - kinetic_energy(after);
      EXPECT_GE(out.energy_loss, 0.0);
      EXPECT_NEAR(out.energy_loss, loss, tol * scale);
      max_rel_err = std::max(max_rel_err, std::fabs(out.energy_loss - loss) / (scale * scale));
    }
  }
  // Both branches of the beta law were exercised.
  EXPECT_GT(sliding, 10000);
  EXPECT_GT(sticking, 10000);
  std::printf("[collide_grains] 120000 impacts: %d sliding, %d sticking, max |dE - loss|/v^2 = %.2e\n",
              sliding, sticking, max_rel_err);
}

TEST(CollideGrains, ElasticLimitsConserveEnergy) {
  std::mt19937_64 rng(7);
  // e = 1 with beta = +1 (mu huge so beta = beta0 = 1) and with beta = -1 (mu = 0, and mu huge
  // with beta0 = -1): no energy is lost.
  const CollisionParams cases[] = {params(RestitutionLaw::constant, 1.0, 1e6, 1.0),
                                   params(RestitutionLaw::constant, 1.0, 0.0, 0.35),
                                   params(RestitutionLaw::constant, 1.0, 1e6, -1.0)};
  for (const CollisionParams& c : cases) {
    for (int i = 0; i < 5000; ++i) {
      const Pair before = random_pair(rng, 1.0, 2.0);
      Pair after = before;
      const ImpactOutcome out = collide_grains(c, after.n, after.v1, after.v2, &after.w1, &after.w2);
      const double ke = kinetic_energy(before);
      EXPECT_NEAR(kinetic_energy(after), ke, 1e-14 * (1.0 + ke));
      EXPECT_NEAR(out.energy_loss, 0.0, 1e-14 * (1.0 + ke));
      if (c.mu > 0) {
        EXPECT_EQ(out.beta, c.beta0);
      }
    }
  }
}

TEST(CollideGrains, SmoothGrainsLeaveSpinAlone) {
  std::mt19937_64 rng(11);
  const CollisionParams c = params(RestitutionLaw::walton, 0.9, 0.0, 0.35);
  for (int i = 0; i < 1000; ++i) {
    Pair p = random_pair(rng, 1.0, 1.0);
    const Pair before = p;
    const ImpactOutcome out = collide_grains(c, p.n, p.v1, p.v2, &p.w1, &p.w2);
    EXPECT_EQ(out.beta, -1.0);
    EXPECT_EQ(p.w1, before.w1);
    EXPECT_EQ(p.w2, before.w2);
    // Only the normal component changed.
    const Vec3 dv = p.v1 - before.v1;
    EXPECT_LE((dv - dv.dot(p.n) * p.n).norm(), 1e-15);
    // Null spin pointers are allowed for smooth grains.
    Pair q = before;
    collide_grains(c, q.n, q.v1, q.v2, nullptr, nullptr);
    EXPECT_EQ(q.v1, p.v1);
    EXPECT_EQ(q.v2, p.v2);
  }
}

TEST(CollideGrains, HugeFrictionGivesBeta0WithoutOverflow) {
  std::mt19937_64 rng(13);
  for (double mu : {1e6, 1e300, std::numeric_limits<double>::max()}) {
    const CollisionParams c = params(RestitutionLaw::walton, 0.9, mu, 0.35);
    for (int i = 0; i < 1000; ++i) {
      Pair p = random_pair(rng, 1e3, 1e3);
      const ImpactOutcome out = collide_grains(c, p.n, p.v1, p.v2, &p.w1, &p.w2);
      EXPECT_EQ(out.beta, 0.35);
      EXPECT_TRUE(std::isfinite(out.energy_loss));
      EXPECT_TRUE(p.v1.allFinite() && p.w1.allFinite() && p.v2.allFinite() && p.w2.allFinite());
    }
  }
  // A tiny surface slip with an ordinary mu: beta = beta0, no division blow-up.
  const CollisionParams c = params(RestitutionLaw::walton, 0.9, 0.5, 0.35);
  Pair p{Vec3::UnitZ(), Vec3(1e-150, 0, -1), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const ImpactOutcome out = collide_grains(c, p.n, p.v1, p.v2, &p.w1, &p.w2);
  EXPECT_EQ(out.beta, 0.35);
  EXPECT_TRUE(p.w1.allFinite());
}

TEST(CollideGrains, ZeroSurfaceVelocityIsFrictionless) {
  const CollisionParams c = params(RestitutionLaw::constant, 0.8, 0.5, 0.35);
  // Head-on along z with v_t cancelled exactly by the spins: v_t = -(1/2) z x (w1 + w2).
  Pair p{Vec3::UnitZ(), Vec3(0.5, 0.0, -1.0), Vec3(0.0, 0.0, 1.0), Vec3(0.0, 0.5, 0.0),
         Vec3(0.0, 0.5, 0.0)};
  ASSERT_EQ(surface_velocity(p).squaredNorm(), 0.0);
  const Pair before = p;
  const ImpactOutcome out = collide_grains(c, p.n, p.v1, p.v2, &p.w1, &p.w2);
  EXPECT_EQ(out.beta, -1.0);
  EXPECT_EQ(p.w1, before.w1);
  EXPECT_EQ(p.w2, before.w2);
  EXPECT_DOUBLE_EQ(p.v1.z(), -1.0 + 0.5 * 1.8 * 2.0);
  EXPECT_EQ(p.v1.x(), 0.5);
  EXPECT_NEAR(out.energy_loss, 0.25 * (1 - 0.64) * 4.0, 1e-15);
}

TEST(CollideGrains, SeparatingPairIsUntouched) {
  const CollisionParams c = params(RestitutionLaw::walton, 0.9, 0.5, 0.35);
  Pair p{Vec3::UnitZ(), Vec3(0.3, 0, 1), Vec3(0, 0.2, 0), Vec3(1, 2, 3), Vec3(-1, 0, 1)};
  const Pair before = p;
  const ImpactOutcome out = collide_grains(c, p.n, p.v1, p.v2, &p.w1, &p.w2);
  EXPECT_EQ(out.energy_loss, 0.0);
  EXPECT_EQ(p.v1, before.v1);
  EXPECT_EQ(p.v2, before.v2);
  EXPECT_EQ(p.w1, before.w1);
}

// --- grain-plate ------------------------------------------------------------------------------

struct PlateCase {
  Vec3 v, w;
};

double plate_frame_energy(const PlateCase& s, double plate_vz) {
  const Vec3 u = s.v - plate_vz * Vec3::UnitZ();
  return 0.5 * u.squaredNorm() + 0.5 * kI * s.w.squaredNorm();
}
double lab_energy(const PlateCase& s) {
  return 0.5 * s.v.squaredNorm() + 0.5 * kI * s.w.squaredNorm();
}
Vec3 plate_surface_velocity(const PlateCase& s) {
  return Vec3(s.v.x(), s.v.y(), 0.0) + 0.5 * Vec3::UnitZ().cross(s.w);
}
// About the contact point, which is -z/2 from the centre: the impulse acts there, so this is
// conserved even though the plate absorbs momentum.
Vec3 plate_contact_angular_momentum(const PlateCase& s) {
  return (0.5 * Vec3::UnitZ()).cross(s.v) + kI * s.w;
}

TEST(CollidePlate, DefinitionsAndConservationLaws) {
  std::mt19937_64 rng(99);
  int sliding = 0, sticking = 0;
  for (RestitutionLaw law : {RestitutionLaw::walton, RestitutionLaw::constant}) {
    for (double mu : {0.5, 0.05, 1e6}) {
      const CollisionParams c = params(law, 0.85, mu, 0.35);
      for (int i = 0; i < 20000; ++i) {
        const double vscale = std::pow(10.0, std::uniform_real_distribution<double>(-2, 1.5)(rng));
        const double plate_vz = std::uniform_real_distribution<double>(-15, 15)(rng);
        PlateCase s{gaussian_vec(rng, vscale), gaussian_vec(rng, vscale)};
        s.v.z() = plate_vz - std::fabs(s.v.z()) - 1e-3 * vscale;  // approaching the plate
        const PlateCase before = s;
        const double vn = before.v.z() - plate_vz;
        const Vec3 vs = plate_surface_velocity(before);
        const ImpactOutcome out = collide_plate(c, plate_vz, s.v, &s.w);
        const double scale = std::max({before.v.norm(), before.w.norm(), std::fabs(plate_vz)});
        const double tol = 64 * std::numeric_limits<double>::epsilon() * scale;

        const double e = normal_restitution(c, -vn);
        EXPECT_EQ(out.e, e);
        EXPECT_NEAR(out.beta, beta_oracle(c, e, -vn, vs.norm()), 1e-12);
        (out.beta == c.beta0 ? sticking : sliding)++;
        EXPECT_NEAR(s.v.z() - plate_vz, -e * vn, tol);
        EXPECT_LE((plate_surface_velocity(s) + out.beta * vs).norm(), tol);
        EXPECT_LE((plate_contact_angular_momentum(s) - plate_contact_angular_momentum(before)).norm(),
                  tol);
        const double loss = plate_frame_energy(before, plate_vz) - plate_frame_energy(s, plate_vz);
        EXPECT_GE(out.energy_loss, 0.0);
        EXPECT_NEAR(out.energy_loss, loss, tol * scale);
        // Lab frame: the grain gains exactly the plate's work minus the loss.
        EXPECT_NEAR(lab_energy(s) - lab_energy(before), out.plate_work - out.energy_loss,
                    tol * scale);
      }
    }
  }
  EXPECT_GT(sliding, 10000);
  EXPECT_GT(sticking, 10000);
}

TEST(CollidePlate, ElasticLimitsConservePlateFrameEnergy) {
  std::mt19937_64 rng(5);
  for (double beta0 : {1.0, -1.0}) {
    const CollisionParams c = params(RestitutionLaw::constant, 1.0, 1e6, beta0);
    for (int i = 0; i < 5000; ++i) {
      const double plate_vz = std::uniform_real_distribution<double>(-10, 10)(rng);
      PlateCase s{gaussian_vec(rng, 2.0), gaussian_vec(rng, 2.0)};
      s.v.z() = plate_vz - std::fabs(s.v.z()) - 1e-3;
      const double ke = plate_frame_energy(s, plate_vz);
      const ImpactOutcome out = collide_plate(c, plate_vz, s.v, &s.w);
      EXPECT_NEAR(plate_frame_energy(s, plate_vz), ke, 1e-13 * (1.0 + ke));
      EXPECT_NEAR(out.energy_loss, 0.0, 1e-13 * (1.0 + ke));
      EXPECT_EQ(out.beta, beta0);
    }
  }
}

TEST(CollidePlate, SmoothAndSpecialCases) {
  const CollisionParams smooth = params(RestitutionLaw::walton, 0.9, 0.0, 0.35);
  Vec3 v(0.3, -0.2, -2.0);
  Vec3 w(1.0, 2.0, 3.0);
  const Vec3 w_before = w;
  ImpactOutcome out = collide_plate(smooth, 0.5, v, &w);
  EXPECT_EQ(w, w_before);
  EXPECT_EQ(v.x(), 0.3);
  EXPECT_EQ(v.y(), -0.2);
  EXPECT_DOUBLE_EQ(v.z(), 0.5 + 0.9 * 2.5);  // v_n = -2.5 -> walton floor e0
  EXPECT_DOUBLE_EQ(out.plate_work, 0.5 * 1.9 * 2.5);
  Vec3 v2(0.3, -0.2, -2.0);
  collide_plate(smooth, 0.5, v2, nullptr);
  EXPECT_EQ(v2, v);

  // v_s = 0 exactly: frictionless. v_x = +w_y / 2 cancels (z x w)_x = -w_y.
  const CollisionParams rough = params(RestitutionLaw::walton, 0.9, 0.5, 0.35);
  Vec3 v3(0.5, 0.0, -1.0);
  Vec3 w3(0.0, 1.0, 0.0);
  out = collide_plate(rough, 0.0, v3, &w3);
  EXPECT_EQ(out.beta, -1.0);
  EXPECT_EQ(w3, Vec3(0.0, 1.0, 0.0));
  EXPECT_EQ(v3.x(), 0.5);

  // Separating from the plate: nothing happens.
  Vec3 v4(1.0, 1.0, 0.2);
  Vec3 w4(1.0, 0.0, 0.0);
  out = collide_plate(rough, 0.1, v4, &w4);
  EXPECT_EQ(out.energy_loss, 0.0);
  EXPECT_EQ(v4, Vec3(1.0, 1.0, 0.2));
  EXPECT_EQ(w4, Vec3(1.0, 0.0, 0.0));

  // Huge mu: beta0, finite.
  const CollisionParams sticky = params(RestitutionLaw::walton, 0.9, 1e6, 0.35);
  Vec3 v5(3.0, -1.0, -1e-3);
  Vec3 w5(0.0, 0.0, 0.0);
  out = collide_plate(sticky, 0.0, v5, &w5);
  EXPECT_EQ(out.beta, 0.35);
  EXPECT_TRUE(v5.allFinite() && w5.allFinite());
}

}  // namespace
}  // namespace shaker
