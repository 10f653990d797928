// Unit tests of the oscillating plate and of plate_contact_search, checked against a certified
// brute force on 1e5 random cases (generic, grazing, starting in contact, far above).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/collision.hpp"
#include "core/plate.hpp"

namespace shaker {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

// One search problem.
struct Case {
  Plate plate;
  double g = 1.0, t0 = 0.0, z0 = 0.0, vz0 = 0.0, radius = 0.5, t_max = 0.0;
};

// The gap h(t) and its derivative, written out independently of the code under test (the same
// formula, because the search is defined on exactly this floating-point function).
struct Gap {
  const Case& c;
  double h(double t) const {
    const double tau = t - c.t0;
    return c.z0 + tau * (c.vz0 - 0.5 * c.g * tau) - c.radius - c.plate.z(t);
  }
  double hp(double t) const { return c.vz0 - c.g * (t - c.t0) - c.plate.vz(t); }
  // |h''| <= |g| + |A| omega^2 on any interval.
  double curvature_bound() const { return std::fabs(c.g) + std::fabs(c.plate.max_accel()); }
  double tol(double t) const {
    return plate_gap_tolerance(c.plate, c.g, c.t0, c.z0, c.vz0, c.radius, t);
  }
};

// Brute force. A uniform grid of kGrid cells, each refined by bisection wherever the chord bound
// cannot exclude h < -thr: with |h''| <= M, on a cell [a, b] of width w,
//     h(t) >= min(h(a), h(b)) - M w^2 / 8,
// so a cell whose bound is >= -thr is certified free of points with h < -thr. Cells are bisected
// down to kLeaf = 1e-9, where the bound's slack M w^2/8 <= 100 * 1e-18 / 8 ~ 1e-17 is far below
// any threshold used (>= 1e-12): a dip deeper than thr + 1e-17 inside a leaf would show in its
// end values. Returns the earliest sample found with h < -thr (within kLeaf of the earliest such
// point), or +inf when none exists in [a, b].
constexpr int kGrid = 1000;
constexpr double kLeaf = 1e-9;

double first_below_cell(const Gap& gap, double M, double a, double b, double ha, double hb,
                        double thr) {
  if (ha < -thr) return a;
  const double w = b - a;
  if (std::min(ha, hb) - M * w * w / 8.0 >= -thr) return kInf;
  if (w <= kLeaf) return hb < -thr ? b : kInf;
  const double mid = 0.5 * (a + b);
  const double hm = gap.h(mid);
  const double left = first_below_cell(gap, M, a, mid, ha, hm, thr);
  if (left < kInf) return left;
  return first_below_cell(gap, M, mid, b, hm, hb, thr);
}

double first_below(const Gap& gap, double a, double b, double thr) {
  if (!(b > a)) return kInf;
  const double M = gap.curvature_bound();
  double ta = a, ha = gap.h(a);
  for (int i = 1; i <= kGrid; ++i) {
    const double tb = i == kGrid ? b : a + (b - a) * i / kGrid;
    const double hb = gap.h(tb);
    const double r = first_below_cell(gap, M, ta, tb, ha, hb, thr);
    if (r < kInf) return r;
    ta = tb;
    ha = hb;
  }
  return kInf;
}

Plate random_plate(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> amp(0.5, 10.0), gamma(5.0, 100.0);
  Plate p;
  p.amplitude = amp(rng);
  p.omega = std::sqrt(gamma(rng) / p.amplitude);  // a_max = Gamma g with g = 1
  return p;
}

double period(const Plate& p) { return 2.0 * kPi / p.omega; }

enum Kind { generic, grazing, leaving, arriving, far_above, n_kinds };
const char* kind_name[] = {"generic", "grazing", "leaving", "arriving", "far_above"};

struct Generated {
  Case c;
  Kind kind;
  double delta = 0.0;      // grazing: offset of the tangency from the plate (negative = dips in)
  double t_tangent = 0.0;  // grazing: time of the tangency
  bool convex = true;      // grazing: h'' >= 0 at the tangency (a true local minimum of h)
};

// Offsets of the constructed tangencies: exact, inside the noise, around the tolerance, beyond.
const double kDeltas[] = {0.0,    1e-14,  -1e-14, 1e-13, -1e-13, 5e-13, -5e-13, 2e-12, -2e-12,
                          1e-11,  -1e-11, 1e-9,   -1e-9, 1e-7,   -1e-7, 1e-5,   -1e-5};

Generated generate(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Generated out;
  Case& c = out.c;
  c.plate = random_plate(rng);
  c.g = u01(rng) < 0.9 ? 1.0 : 0.0;
  c.radius = 0.5;
  const double A = c.plate.amplitude, w = c.plate.omega, T = period(c.plate);
  const double k = u01(rng);
  out.kind = k < 0.40 ? generic : k < 0.72 ? grazing : k < 0.92 ? leaving : k < 0.95 ? arriving
                                                                                     : far_above;
  switch (out.kind) {
    case generic: {
      c.t0 = 50.0 * u01(rng);
      c.z0 = c.radius + c.plate.z(c.t0) + 1e-6 + (2.0 * A + 3.0) * u01(rng);
      c.vz0 = -15.0 + 30.0 * u01(rng);
      c.t_max = c.t0 + (0.05 + 3.0 * u01(rng)) * T;
      break;
    }
    case grazing: {
      // A tangency at tc: grain and plate share height (+ delta) and velocity there. It is a
      // local minimum of h when h''(tc) = -g + A w^2 sin(w tc) >= 0; some are taken right at the
      // inflection limit (h'' ~ 0, the slowest kind), and 20% are concave (the grain clips).
      const double smin = c.g / (A * w * w);
      double sphi;
      const double r = u01(rng);
      if (r < 0.15) {
        sphi = smin * (1.0 + 1e-6 * u01(rng));
      } else if (r < 0.8) {
        sphi = smin + (1.0 - smin) * u01(rng);
      } else {
        sphi = -1.0 + (1.0 + smin) * u01(rng);
        out.convex = false;
      }
      double phi = std::asin(std::min(1.0, sphi));
      if (u01(rng) < 0.5) phi = kPi - phi;
      const double tc = (phi + 2.0 * kPi * std::ceil((1.0 + 59.0 * u01(rng)) * w / (2 * kPi))) / w;
      out.delta = kDeltas[static_cast<std::size_t>(u01(rng) * std::size(kDeltas)) %
                          std::size(kDeltas)];
      out.t_tangent = tc;
      const double zc = c.radius + c.plate.z(tc) + out.delta;
      const double vc = c.plate.vz(tc);
      for (int attempt = 0;; ++attempt) {
        const double d = (attempt < 20 ? 0.001 + 1.5 * u01(rng) : 1e-3 * u01(rng) + 1e-6) * T;
        c.t0 = tc - d;
        c.vz0 = vc + c.g * d;
        c.z0 = zc - c.vz0 * d + 0.5 * c.g * d * d;
        const Gap gap{c};
        if (gap.h(c.t0) > gap.tol(c.t0)) break;
        if (attempt > 40) {  // give up on this tangency: a generic start just above it
          c.z0 += 1.0;
          out.t_tangent = kInf;
          break;
        }
      }
      c.t_max = u01(rng) < 0.9 ? tc + T * u01(rng) : c.t0 + (tc - c.t0) * u01(rng);
      break;
    }
    case leaving:
    case arriving: {
      // In contact at t0 (within the tolerance, either side) and moving apart or together.
      c.t0 = 50.0 * u01(rng);
      const double delta = u01(rng) < 0.3 ? 0.0 : (2.0 * u01(rng) - 1.0) * 0.9e-12;
      c.z0 = c.radius + c.plate.z(c.t0) + delta;
      const double speed = std::pow(10.0, -9.0 + 10.3 * u01(rng));
      c.vz0 = c.plate.vz(c.t0) + (out.kind == leaving ? speed : -speed);
      c.t_max = c.t0 + (0.05 + 3.0 * u01(rng)) * T;
      break;
    }
    case far_above: {
      c.t0 = 50.0 * u01(rng);
      c.z0 = c.radius + 2.0 * A + 300.0 * u01(rng);
      c.vz0 = -20.0 + 40.0 * u01(rng);
      const double flight = (c.vz0 + std::sqrt(c.vz0 * c.vz0 + 2.0 * c.z0)) / 1.0;
      c.g = 1.0;
      c.t_max = c.t0 + flight + 2.0 * T * u01(rng);
      break;
    }
    default:
      break;
  }
  (void)w;
  return out;
}

TEST(Plate, Kinematics) {
  Plate p{3.0, 4.36};
  for (double t : {0.0, 0.1, 1.234, 77.7}) {
    EXPECT_DOUBLE_EQ(p.z(t), 3.0 * std::sin(4.36 * t));
    // Central differences: truncation dt^2/6 times the third (fourth) derivative of z, below
    // 2e-10, plus round-off eps |z| / dt (eps |v| / dt), below 3e-9: the tolerances hold both.
    const double dt = 1e-6;
    EXPECT_NEAR(p.vz(t), (p.z(t + dt) - p.z(t - dt)) / (2 * dt), 1e-7);
    EXPECT_NEAR(p.az(t), (p.vz(t + dt) - p.vz(t - dt)) / (2 * dt), 1e-6);
  }
  EXPECT_DOUBLE_EQ(p.max_speed(), 3.0 * 4.36);
  EXPECT_DOUBLE_EQ(p.max_accel(), 3.0 * 4.36 * 4.36);
  EXPECT_EQ(p.z(0.0), 0.0);  // the paper's phase: mean position, moving up, at t = 0
  EXPECT_GT(p.vz(0.0), 0.0);
}

// The main property test: no missed root, no spurious root, against the brute force.
TEST(PlateContactSearch, MatchesCertifiedBruteForce) {
  std::mt19937_64 rng(0x5EED2024);
  constexpr int kCases = 100000;
  int count[n_kinds] = {}, contacts[n_kinds] = {};
  int max_iter = 0, grazing_found = 0, grazing_needed = 0, near_miss_reported = 0, near_miss = 0;
  long total_iter = 0;
  double max_gap_at_contact = 0.0;  // max |h(t*)| / tol(t*)
  double max_dt_transversal = 0.0;  // |t* - brute-force root| where |h'(t*)| > 1e-2
  for (int i = 0; i < kCases; ++i) {
    const Generated gen = generate(rng);
    const Case& c = gen.c;
    const Gap gap{c};
    ++count[gen.kind];
    const PlateSearchResult r =
        plate_contact_search(c.plate, c.g, c.t0, c.z0, c.vz0, c.radius, c.t_max);
    total_iter += r.iterations;
    max_iter = std::max(max_iter, r.iterations);
    ASSERT_NE(r.status, PlateSearchStatus::iteration_cap) << "case " << i;

    // thr: the search's own tolerance, at its largest over the interval (it grows with t).
    const double thr = gap.tol(c.t_max);
    if (r.status == PlateSearchStatus::contact) {
      ++contacts[gen.kind];
      const double ts = r.t;
      ASSERT_GE(ts, c.t0) << "case " << i;
      ASSERT_LE(ts, c.t_max) << "case " << i;
      // A contact at t0 itself only when arriving (touching and closing at t0).
      if (gen.kind == arriving) {
        EXPECT_EQ(ts, c.t0) << "case " << i;
      } else {
        ASSERT_GT(ts, c.t0) << "case " << i << " kind " << kind_name[gen.kind];
      }
      // Not spurious: the grain touches the plate (|h| <= tol) with the gap closing.
      const double h = gap.h(ts), hp = gap.hp(ts);
      ASSERT_LE(std::fabs(h), gap.tol(ts)) << "case " << i << " kind " << kind_name[gen.kind];
      ASSERT_LE(hp, 0.0) << "case " << i;
      max_gap_at_contact = std::max(max_gap_at_contact, std::fabs(h) / gap.tol(ts));
      // Earliest: the brute force finds no point before t* where the grain is inside the plate.
      ASSERT_EQ(first_below(gap, c.t0, ts, thr), kInf)
          << "missed root, case " << i << " kind " << kind_name[gen.kind];
      if (hp < -1e-2 && (gen.kind == generic || gen.kind == far_above)) {
        // Transversal root: the brute force's first crossing of h = 0 lies within kLeaf plus
        // tol/|h'| (the gap left at t*) of t*.
        const double t_bf = first_below(gap, c.t0, c.t_max, 0.0);
        if (t_bf < kInf) {
          max_dt_transversal = std::max(max_dt_transversal, std::fabs(t_bf - ts));
          EXPECT_LE(std::fabs(t_bf - ts), kLeaf + 2.0 * gap.tol(ts) / -hp) << "case " << i;
        }
      }
    } else {
      ASSERT_EQ(first_below(gap, c.t0, c.t_max, thr), kInf)
          << "missed root (none reported), case " << i << " kind " << kind_name[gen.kind];
    }

    if (gen.kind == grazing && gen.convex && gen.t_tangent <= c.t_max) {
      // A tangency that dips into the plate by more than the rounding noise (<= tol/8 by the
      // tolerance's construction) must be reported, at or before the tangency.
      if (gen.delta <= -gap.tol(gen.t_tangent) / 4.0) {
        ++grazing_needed;
        ASSERT_EQ(r.status, PlateSearchStatus::contact) << "grazing contact missed, case " << i;
        EXPECT_LE(r.t, gen.t_tangent + 1e-6) << "case " << i;
        ++grazing_found;
      } else if (gen.delta <= gap.tol(gen.t_tangent)) {
        ++near_miss;
        if (r.status == PlateSearchStatus::contact) ++near_miss_reported;
      }
    }
  }
  std::printf("[plate_contact_search] %d brute-force cases:", kCases);
  for (int k = 0; k < n_kinds; ++k)
    std::printf(" %s %d (%d contacts);", kind_name[k], count[k], contacts[k]);
  std::printf("\n  iterations mean %.2f max %d\n", static_cast<double>(total_iter) / kCases,
              max_iter);
  std::printf("  max |h(t*)|/tol %.3f; max |t* - t_bruteforce| (transversal) %.2e\n",
              max_gap_at_contact, max_dt_transversal);
  std::printf("  grazing dips beyond noise found %d/%d; tangencies within [-tol/4, tol] reported "
              "as contact %d/%d\n",
              grazing_found, grazing_needed, near_miss_reported, near_miss);
  EXPECT_GT(grazing_needed, 5000);
}

TEST(PlateContactSearch, StillPlateClosedForm) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int i = 0; i < 10000; ++i) {
    const Plate p{i % 2 == 0 ? 0.0 : 3.0, i % 2 == 0 ? 4.0 : 0.0};  // A = 0, or omega = 0
    const double g = 1.0, r = 0.5, t0 = 10.0 * u01(rng);
    const double h0 = 5.0 * u01(rng) + 1e-3, v0 = -10.0 + 20.0 * u01(rng);
    const auto t = plate_contact_time(p, g, t0, r + h0, v0, r, kInf);
    ASSERT_TRUE(t.has_value());
    const double tau = (v0 + std::sqrt(v0 * v0 + 2.0 * g * h0)) / g;
    EXPECT_NEAR(*t, t0 + tau, 1e-12 * (1.0 + t0 + tau));
    // Cut off just before and just after.
    EXPECT_FALSE(plate_contact_time(p, g, t0, r + h0, v0, r, t0 + tau - 1e-9).has_value());
    EXPECT_TRUE(plate_contact_time(p, g, t0, r + h0, v0, r, t0 + tau + 1e-9).has_value());
  }
  // Leaving the still plate at speed u comes back after 2u/g; with g = 0 never.
  const Plate still{0.0, 0.0};
  EXPECT_DOUBLE_EQ(*plate_contact_time(still, 1.0, 2.0, 0.5, 3.0, 0.5, kInf), 2.0 + 6.0);
  EXPECT_FALSE(plate_contact_time(still, 0.0, 2.0, 0.5, 3.0, 0.5, kInf).has_value());
  EXPECT_DOUBLE_EQ(*plate_contact_time(still, 0.0, 2.0, 1.5, -2.0, 0.5, kInf), 2.5);
}

TEST(PlateContactSearch, ZeroGravity) {
  const Plate p{3.0, 4.0};
  // A grain at rest inside the plate's reach: the rising plate meets it at asin(y/A)/omega.
  for (double y : {0.01, 0.5, 1.5, 2.9, 2.999999}) {
    const auto t = plate_contact_time(p, 0.0, 0.0, 0.5 + y, 0.0, 0.5, 10.0);
    ASSERT_TRUE(t.has_value());
    EXPECT_NEAR(*t, std::asin(y / 3.0) / 4.0, 1e-10);
  }
  // Leaving faster than the plate can ever move: no contact, even with no horizon.
  const PlateSearchResult r = plate_contact_search(p, 0.0, 0.0, 0.5, 12.5, 0.5, kInf);
  EXPECT_EQ(r.status, PlateSearchStatus::no_contact);
  EXPECT_LT(r.iterations, 100);
}

TEST(PlateContactSearch, FarAboveSkipsToTheDescent) {
  const Plate p{3.0, 4.36};
  for (double z0 : {10.0, 50.0, 299.0}) {
    const PlateSearchResult r = plate_contact_search(p, 1.0, 1.0, z0, 2.0, 0.5, 1e3);
    ASSERT_EQ(r.status, PlateSearchStatus::contact);
    // Not before the parabola reaches the plate's top (A + radius).
    const double d = z0 - 0.5 - 3.0;
    EXPECT_GE(r.t, 1.0 + 2.0 + std::sqrt(4.0 + 2.0 * d) - 2.0);
    EXPECT_LT(r.iterations, 40);
    const Case c{p, 1.0, 1.0, z0, 2.0, 0.5, 1e3};
    const Gap gap{c};
    EXPECT_LE(std::fabs(gap.h(r.t)), gap.tol(r.t));
    EXPECT_EQ(first_below(gap, c.t0, r.t, gap.tol(r.t)), kInf);
  }
  // The horizon ends before the descent: nothing.
  EXPECT_FALSE(plate_contact_time(p, 1.0, 0.0, 100.0, 0.0, 0.5, 5.0).has_value());
}

TEST(PlateContactSearch, TMaxCutoff) {
  const Plate p{3.0, 4.36};
  const double t0 = 0.3, z0 = 6.0, v0 = -1.0;
  const auto t = plate_contact_time(p, 1.0, t0, z0, v0, 0.5, 100.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_FALSE(plate_contact_time(p, 1.0, t0, z0, v0, 0.5, *t - 1e-9).has_value());
  const auto t2 = plate_contact_time(p, 1.0, t0, z0, v0, 0.5, *t + 1e-9);
  ASSERT_TRUE(t2.has_value());
  EXPECT_EQ(*t2, *t);
  // t_max == t0: only a contact right now counts; t_max < t0: nothing.
  EXPECT_FALSE(plate_contact_time(p, 1.0, t0, z0, v0, 0.5, t0).has_value());
  EXPECT_FALSE(plate_contact_time(p, 1.0, t0, z0, v0, 0.5, t0 - 1.0).has_value());
}

TEST(PlateContactSearch, ConventionsAtT0) {
  const Plate p{3.0, 4.36};
  const double t0 = 0.7, r = 0.5, zp = p.z(t0), vp = p.vz(t0);
  // Touching and separating: the root at t0 is skipped, the next contact is later.
  for (double delta : {0.0, 5e-13, -5e-13}) {
    for (double u : {1e-8, 1e-3, 1.0, 10.0}) {
      const auto t = plate_contact_time(p, 1.0, t0, r + zp + delta, vp + u, r, t0 + 10.0);
      ASSERT_TRUE(t.has_value());
      EXPECT_GT(*t, t0);
    }
  }
  // Touching (or a round-off overlap) and closing: contact now.
  for (double delta : {0.0, 5e-13, -5e-13, -1e-6}) {
    EXPECT_EQ(*plate_contact_time(p, 1.0, t0, r + zp + delta, vp - 1e-3, r, t0 + 10.0), t0);
  }
  // Resting exactly (h = h' = 0) while the plate pushes up (h'' = -g - a_p < 0): contact now.
  const double t_push = 3.0 * kPi / 2.0 / 4.36;  // plate at its bottom, a_p = +A omega^2
  EXPECT_EQ(*plate_contact_time(p, 1.0, t_push, r + p.z(t_push), p.vz(t_push), r, 10.0), t_push);
  // Resting while the plate falls away faster than g (h'' > 0): it separates, later contact.
  const double t_fall = kPi / 2.0 / 4.36;  // plate at its top, a_p = -A omega^2
  const auto t_sep = plate_contact_time(p, 1.0, t_fall, r + p.z(t_fall), p.vz(t_fall), r, 10.0);
  ASSERT_TRUE(t_sep.has_value());
  EXPECT_GT(*t_sep, t_fall + 0.1);
  // A deep overlap moving out is let out: the next contact is after it has turned back.
  const auto t_out = plate_contact_time(p, 1.0, t0, r + zp - 0.1, vp + 1.0, r, t0 + 10.0);
  ASSERT_TRUE(t_out.has_value());
  EXPECT_GT(*t_out, t0);
}

// How the MD engine uses it: a grain bouncing on the plate, impact after impact, each search
// started at the impact just handled (t0 = impact time, post-impact velocity: h(t0) ~ 0, h' > 0).
struct BounceStats {
  int impacts = 0, max_iterations = 0;
  double t_end = 0.0, min_vn = kInf;
};

BounceStats bounce(const Plate& p, const CollisionParams& cp, double t_stop, int max_impacts) {
  BounceStats st;
  const double r = 0.5;
  double t = 0.0, z = r + p.amplitude + 1.0, vz = 0.0;
  while (t < t_stop && st.impacts < max_impacts) {
    const PlateSearchResult s = plate_contact_search(p, 1.0, t, z, vz, r, 1e9);
    EXPECT_EQ(s.status, PlateSearchStatus::contact) << "impact " << st.impacts;
    if (s.status != PlateSearchStatus::contact) break;
    st.max_iterations = std::max(st.max_iterations, s.iterations);
    if (st.impacts > 0) {
      EXPECT_GT(s.t, t) << "impact " << st.impacts;  // the impact just handled is never returned
    }
    const Case c{p, 1.0, t, z, vz, r, s.t};
    const Gap gap{c};
    if (st.impacts % 20 == 0) {
      EXPECT_EQ(first_below(gap, t, s.t, gap.tol(s.t)), kInf) << "impact " << st.impacts;
    }
    const double tau = s.t - t;
    z = z + vz * tau - 0.5 * tau * tau;
    Vec3 v(0.0, 0.0, vz - tau);
    const double vn = v.z() - p.vz(s.t);  // = h'(t*): a contact closes the gap
    EXPECT_LE(vn, 0.0) << "impact " << st.impacts;
    st.min_vn = std::min(st.min_vn, -vn);
    collide_plate(cp, p.vz(s.t), v, nullptr);
    vz = v.z();
    t = s.t;
    ++st.impacts;
  }
  st.t_end = t;
  return st;
}

TEST(PlateContactSearch, BouncingGrainSequence) {
  const Plate p{0.5, std::sqrt(3.0 / 0.5)};  // Gamma = 3
  CollisionParams cp;
  cp.mu = 0.0;  // walton law, e0 = 0.9
  const BounceStats st = bounce(p, cp, 3000.0, 100000);
  std::printf("[bouncing grain] %d impacts up to t = %.1f, max iterations %d\n", st.impacts,
              st.t_end, st.max_iterations);
  EXPECT_GT(st.impacts, 200);
  EXPECT_GE(st.t_end, 3000.0);
}

// A constant e = 0.5 on a weakly shaken plate collapses onto it (v_n -> 0 geometrically, then
// round-off): the search must keep returning strictly later contacts and never stall or loop.
// Taking the grain out of this regime is the engine's contact model, not the search's job.
TEST(PlateContactSearch, InelasticCollapseStillProgresses) {
  const Plate p{0.5, std::sqrt(3.0 / 0.5)};
  CollisionParams cp;
  cp.mu = 0.0;
  cp.law = RestitutionLaw::constant;
  cp.e0 = 0.5;
  const BounceStats st = bounce(p, cp, 1e9, 20000);
  std::printf("[collapse] %d impacts up to t = %.15f, min |v_n| %.2e, max iterations %d\n",
              st.impacts, st.t_end, st.min_vn, st.max_iterations);
  EXPECT_EQ(st.impacts, 20000);
  EXPECT_LT(st.min_vn, 1e-12);
}

}  // namespace
}  // namespace shaker
