// The Walton collision rule (docs/physics.md §2): one pure function for grain-grain impacts and
// one for grain-plate impacts, shared by MD and DSMC so that the two agree by construction.

// Everything is inline: these run once per collision in both particle solvers, and inlining lets
// the compiler drop the whole tangential part for smooth grains (mu = 0).
//
// Units: sigma = m = 1, so the moment of inertia is I = K/4 and the contact point sits at
// -n/2 from the centre of grain 1 (n points from grain 2 to grain 1, or from the plate up).
//
// Sign derivation (why the paper's printed signs are not used). With the contact at -n/2 from
// grain 1 and +n/2 from grain 2, the contact-point velocities are v1 + (1/2) n x w1 and
// v2 - (1/2) n x w2, so their difference is v12 + (1/2) n x (w1 + w2): its tangential part is the
// paper's v_s. An impulse J on grain 1 (-J on grain 2) applied at the contact point gives
//   dv1 = J, dv2 = -J, dw1 = dw2 = (1/I)(-n/2) x J = -(2/K) n x J.
// For the tangential part J_t = -K(1+beta)/(2(K+1)) v_s this is dw1 = dw2 = (1+beta)/(K+1) n x v_s,
// and dv_s = 2 J_t + n x dw = -(1+beta) v_s, i.e. v_s* = -beta v_s as the paper defines beta.
// The plate (infinite mass, no rotation) is the same with the factor 2 of the reduced mass gone:
//   J_t = -K(1+beta)/(K+1) v_s, dw = 2(1+beta)/(K+1) n x v_s.
// Sliding (|J_t| = mu |J_n|) gives 1 + beta = mu (1+e)(1 + 1/K) |v_n| / |v_s| in both cases.
//
// Energy: an impulse J at a contact with relative contact velocity u changes the kinetic energy
// by J . (u + u*)/2, so the loss is exactly
//   grain-grain: (1-e^2) v_n^2 / 4 + K (1-beta^2) v_s^2 / (4(K+1))
//   grain-plate: (1-e^2) v_n^2 / 2 + K (1-beta^2) v_s^2 / (2(K+1))   (plate frame)
// We report these closed forms: they are >= 0 by construction and carry no cancellation error.
#pragma once
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>  // cross products (vec.hpp brings only Eigen/Core)

#include "core/vec.hpp"

namespace shaker {

enum class RestitutionLaw { walton, constant };

struct CollisionParams {
  double e0 = 0.9;                          // normal restitution (constant law) or its floor (walton)
  RestitutionLaw law = RestitutionLaw::walton;
  double mu = 0.5;                          // Coulomb friction; 0 = smooth spheres (beta = -1)
  double beta0 = 0.35;                      // maximum tangential restitution, in [-1, 1]
  double K = 0.4;                           // 4 I / (m sigma^2); 2/5 for a uniform sphere
  bool rough() const { return mu > 0.0; }
};

// What one impact did: the coefficients used and the kinetic energy (translational plus
// rotational, unit mass) it removed. A pair that does not approach is left alone and reports
// e = 1, beta = -1, no loss and no work.
struct ImpactOutcome {
  double e = 1.0;
  double beta = -1.0;
  double energy_loss = 0.0;  // KE_before - KE_after in the frame where it is Galilean-invariant
                             // (centre of mass for grains, the plate's frame for the plate); >= 0
  double plate_work = 0.0;   // plate only: work the plate did on the grain in the lab frame,
                             // plate_vz * dv_z (may be negative). Lab-frame KE change of the grain
                             // is exactly plate_work - energy_loss (Galilean shift by the plate).
};

// Normal restitution for an approach speed |v_n| (in units of sqrt(g sigma)).
// walton: e = max[e0, 1 - (1 - e0) |v_n|^{3/4}]; constant: e = e0.
inline double normal_restitution(const CollisionParams& p, double vn_abs) {
  if (p.law == RestitutionLaw::constant) return p.e0;
  if (vn_abs >= 1.0 && p.e0 <= 1.0) return p.e0;  // the floor already wins: skip the roots
  const double v34 = std::sqrt(vn_abs * std::sqrt(vn_abs));  // |v_n|^{3/4} without pow()
  return std::max(p.e0, 1.0 - (1.0 - p.e0) * v34);
}

// Tangential restitution beta = min[beta0, -1 + mu (1+e)(1+1/K) |v_n| / |v_s|] for vs2 = |v_s|^2 > 0.
// The comparison is done without dividing, so a huge mu (or a tiny |v_s|) gives beta0 and never
// inf or NaN; the division only happens on the sliding branch, where the quotient is < 1 + beta0.
inline double tangential_restitution(const CollisionParams& p, double e, double vn_abs,
                                     double vs2) {
  const double slide = p.mu * (1.0 + e) * (1.0 + 1.0 / p.K) * vn_abs;  // (1 + beta)|v_s| if sliding
  const double stick = 1.0 + p.beta0;
  if (slide * slide >= stick * stick * vs2) return p.beta0;  // overflow of slide^2 -> inf -> beta0
  return -1.0 + slide / std::sqrt(vs2);
}

// Grain-grain impact of two unit-mass spheres of diameter 1. n = (r1 - r2)/|r1 - r2|.
// v1, v2, w1, w2 are updated in place. When p.rough() is false, w1 and w2 are not read or written
// (they may be null). Requires the pair to approach (v12 . n < 0); otherwise nothing changes.
inline ImpactOutcome collide_grains(const CollisionParams& p, const Vec3& n, Vec3& v1, Vec3& v2,
                                    Vec3* w1, Vec3* w2) {
  ImpactOutcome out;
  const Vec3 v12 = v1 - v2;
  const double vn = v12.dot(n);
  if (!(vn < 0.0)) return out;  // separating, grazing or NaN: no impulse
  const double e = normal_restitution(p, -vn);
  out.e = e;
  const Vec3 dvn = (-0.5 * (1.0 + e) * vn) * n;
  v1 += dvn;
  v2 -= dvn;
  out.energy_loss = 0.25 * (1.0 - e * e) * vn * vn;
  if (!p.rough()) return out;

  // v12 is the pre-collision relative velocity: the normal impulse does not change v_s.
  const Vec3 vs = (v12 - vn * n) + 0.5 * n.cross(*w1 + *w2);
  const double vs2 = vs.squaredNorm();
  if (vs2 == 0.0) return out;  // the paper: no surface slip -> frictionless collision
  const double beta = tangential_restitution(p, e, -vn, vs2);
  out.beta = beta;
  const double c = (1.0 + beta) / (p.K + 1.0);
  const Vec3 dvt = (-0.5 * p.K * c) * vs;
  v1 += dvt;
  v2 -= dvt;
  const Vec3 dw = c * n.cross(vs);
  *w1 += dw;
  *w2 += dw;
  out.energy_loss += 0.25 * p.K * (1.0 - beta * beta) / (p.K + 1.0) * vs2;
  return out;
}

// Grain-plate impact: the plate is an infinitely massive, non-rotating sphere of the same
// material moving with vertical velocity plate_vz; the normal is +z. v and w are updated in place;
// w may be null when !p.rough(). energy_loss is the kinetic energy lost in the plate's frame (>= 0);
// plate_work is what the plate gave the grain in the lab frame. Requires v_z < plate_vz.
inline ImpactOutcome collide_plate(const CollisionParams& p, double plate_vz, Vec3& v, Vec3* w) {
  ImpactOutcome out;
  const double vn = v.z() - plate_vz;
  if (!(vn < 0.0)) return out;
  const double e = normal_restitution(p, -vn);
  out.e = e;
  const double dvz = -(1.0 + e) * vn;
  v.z() += dvz;
  out.energy_loss = 0.5 * (1.0 - e * e) * vn * vn;
  out.plate_work = plate_vz * dvz;
  if (!p.rough()) return out;

  // v_s = v_t + (1/2) z x w, with z x w = (-w_y, w_x, 0); the normal update left v_x, v_y alone.
  const Vec3& wr = *w;
  const double sx = v.x() - 0.5 * wr.y();
  const double sy = v.y() + 0.5 * wr.x();
  const double vs2 = sx * sx + sy * sy;
  if (vs2 == 0.0) return out;
  const double beta = tangential_restitution(p, e, -vn, vs2);
  out.beta = beta;
  const double c = (1.0 + beta) / (p.K + 1.0);
  v.x() -= p.K * c * sx;
  v.y() -= p.K * c * sy;
  w->x() -= 2.0 * c * sy;  // dw = 2c z x v_s = 2c (-s_y, s_x, 0)
  w->y() += 2.0 * c * sx;
  out.energy_loss += 0.5 * p.K * (1.0 - beta * beta) / (p.K + 1.0) * vs2;
  return out;
}

}  // namespace shaker
