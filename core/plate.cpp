// Earliest grain-plate contact: steps along a certified lower bound of the gap, so no root is
// skipped (docs/physics.md §3).

// The gap h(t) = z(t) - radius - A sin(omega t) has h''(t) = -g + A omega^2 sin(omega t). On a
// window [t, t + W] let m be the exact minimum of h'' (cheap: the minimum of a sine over an
// interval). Taylor's theorem with the integral remainder gives, for 0 <= s <= W,
//     h(t + s) >= q(s) = h(t) + h'(t) s + m s^2 / 2,
// so h > 0 on [t, t + s*) where s* is the first positive root of q (or on the whole window when q
// has none). Stepping to min(s*, W) therefore never passes a root. Near a transversal root this is
// a one-sided Newton-like iteration with quadratic convergence (the undershoot is O(s^2)); near a
// tangential (grazing) root the window shrinks with the step, m approaches h'' at the root, and
// the iteration still converges superlinearly instead of the geometric crawl of a global bound
// |h''| <= g + A omega^2. We stop when h <= tol with the gap closing: the returned time has the
// grain at most tol above the plate, never (beyond round-off) inside it.
#include "core/plate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace shaker {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;
constexpr double kTolFloor = 1e-12;  // sigma; far below any physical length in the problem
constexpr double kMinWindow = 1e-10; // smallest window for the bound: keeps progress certain
constexpr int kMaxIterations = 100000;

// Rounding-error scale of h: the terms it is summed from, the phase error |omega t| eps times A.
double gap_tolerance(double A, double omega, double g, double z0, double vz0, double radius,
                     double tau, double t) {
  const double terms = std::fabs(z0) + std::fabs(vz0 * tau) + 0.5 * std::fabs(g) * tau * tau +
                       std::fabs(radius) + std::fabs(A) * (2.0 + std::fabs(omega * t));
  return kTolFloor + 8.0 * kEps * terms;
}

// The grain's parabola against the plate.
struct GapModel {
  double A, omega, g, t0, z0, vz0, radius;

  struct Sample {
    double h;       // gap
    double hp;      // its time derivative (grain minus plate vertical velocity)
    double above;   // height of the grain's bottom above the plate's highest point
    double vg;      // grain vertical velocity
    double tol;     // gap tolerance at this time
    double sin_ph;  // sin(omega t), reused for h'' and the window minimum
  };

  Sample at(double t) const {
    const double tau = t - t0;
    const double zg = z0 + tau * (vz0 - 0.5 * g * tau);
    const double ph = omega * t;
    const double s = std::sin(ph);
    const double c = std::cos(ph);
    Sample r;
    r.h = zg - radius - A * s;
    r.vg = vz0 - g * tau;
    r.hp = r.vg - A * omega * c;
    r.above = zg - radius - std::fabs(A);
    r.tol = gap_tolerance(A, omega, g, z0, vz0, radius, tau, t);
    r.sin_ph = s;
    return r;
  }

  double hpp(double sin_ph) const { return -g + A * omega * omega * sin_ph; }

  // Exact minimum of h'' over [t, t + w] (w >= 0), given sin(omega t).
  double min_hpp(double t, double w, double sin_ph) const {
    const double u = omega * t;
    const double v = omega * (t + w);
    const double a2 = A * omega * omega;
    // A sin x is smallest at the troughs of sin (A > 0) or its crests (A < 0), else at an end.
    const double extremum = A >= 0.0 ? 1.5 * kPi : 0.5 * kPi;
    if (v - u >= 2.0 * kPi) return -g - std::fabs(a2);
    const double k = std::ceil((u - extremum) / (2.0 * kPi));
    if (extremum + 2.0 * kPi * k <= v) return -g - std::fabs(a2);
    return -g + std::min(a2 * sin_ph, a2 * std::sin(v));
  }
};

// Smallest s > 0 with h + hp s + m s^2 / 2 = 0, for h >= 0; infinity when there is none.
// Written in the cancellation-free forms of the quadratic formula.
double first_root(double h, double hp, double m) {
  if (hp < 0.0) {
    const double d = hp * hp - 2.0 * m * h;
    if (d < 0.0) return kInf;  // only for m > 0: the bound turns up before reaching zero
    return 2.0 * h / (std::sqrt(d) - hp);
  }
  if (m < 0.0) return (hp + std::sqrt(hp * hp - 2.0 * m * h)) / (-m);
  return kInf;
}

// Time for a grain with vertical velocity vg to descend by d > 0 under gravity g >= 0.
double descent_time(double d, double vg, double g) {
  if (g > 0.0) {
    const double disc = std::sqrt(vg * vg + 2.0 * g * d);
    return vg >= 0.0 ? (vg + disc) / g : 2.0 * d / (disc - vg);
  }
  if (g == 0.0 && vg < 0.0) return d / (-vg);
  return kInf;
}

double ulp_at(double t) { return std::nextafter(t, kInf) - t; }

PlateSearchResult make(PlateSearchStatus status, double t, int iterations) {
  PlateSearchResult r;
  r.status = status;
  r.t = t;
  r.iterations = iterations;
  return r;
}

// A still plate (A = 0 or omega = 0, so z_p = 0): the gap is a parabola, solved in closed form
// with the same conventions as the oscillating case.
PlateSearchResult still_plate(const Plate& plate, double g, double t0, double z0, double vz0,
                              double radius, double t_max) {
  double h = z0 - radius;
  const double tol = gap_tolerance(plate.amplitude, plate.omega, g, z0, vz0, radius, 0.0, t0);
  if (h <= tol) {
    if (vz0 < 0.0 || (vz0 == 0.0 && -g < 0.0)) return make(PlateSearchStatus::contact, t0, 1);
    h = 0.0;  // separating from the contact at t0: look for the return only
  }
  const double tau = first_root(h, vz0, -g);
  if (!(tau < kInf)) return make(PlateSearchStatus::no_contact, t_max, 1);
  double t = t0 + tau;
  if (!(t > t0)) t = std::nextafter(t0, kInf);
  if (t > t_max) return make(PlateSearchStatus::no_contact, t_max, 1);
  return make(PlateSearchStatus::contact, t, 1);
}

}  // namespace

double plate_gap_tolerance(const Plate& plate, double g, double t0, double z0, double vz0,
                           double radius, double t) {
  return gap_tolerance(plate.amplitude, plate.omega, g, z0, vz0, radius, t - t0, t);
}

PlateSearchResult plate_contact_search(const Plate& plate, double g, double t0, double z0,
                                       double vz0, double radius, double t_max) {
  // A non-finite state has no contact to find; t_max may be +infinity (no horizon).
  if (!std::isfinite(t0) || !std::isfinite(z0) || !std::isfinite(vz0) || !(t_max >= t0))
    return make(PlateSearchStatus::no_contact, t0, 0);
  if (plate.amplitude == 0.0 || plate.omega == 0.0)
    return still_plate(plate, g, t0, z0, vz0, radius, t_max);

  const GapModel gap{plate.amplitude, plate.omega, g, t0, z0, vz0, radius};
  const double m_global = -std::fabs(g) - std::fabs(plate.amplitude) * plate.omega * plate.omega;
  const double w_max = kPi / std::fabs(plate.omega);  // half a period: the bound is global beyond
  double t = t0;
  double w = 0.0;  // current window; 0 = choose afresh from the global bound
  for (int it = 1; it <= kMaxIterations; ++it) {
    const GapModel::Sample s = gap.at(t);
    double h = s.h;
    if (h <= s.tol) {
      const bool closing = s.hp < 0.0 || (s.hp == 0.0 && gap.hpp(s.sin_ph) < 0.0);
      if (closing) return make(PlateSearchStatus::contact, t, it);
      h = 0.0;  // touching but separating: only a later return counts
    } else if (s.above > s.tol && g >= 0.0) {
      // Above the plate's highest point no contact is possible until the parabola comes down
      // to it: jump there exactly.
      const double t_land = t + descent_time(s.above, s.vg, g);
      if (!(t_land <= t_max)) return make(PlateSearchStatus::no_contact, t_max, it);
      if (t_land > t) {
        t = t_land;
        w = 0.0;
        continue;
      }
    }
    if (t >= t_max) return make(PlateSearchStatus::no_contact, t_max, it);

    const double w_min = std::max(4.0 * ulp_at(t), kMinWindow);
    if (w <= 0.0) w = 2.0 * first_root(h, s.hp, m_global);
    w = std::min({std::max(w, w_min), w_max, t_max - t});
    const double step = first_root(h, s.hp, gap.min_hpp(t, w, s.sin_ph));
    if (step > w) {  // no root of the bound in the window: the whole window is contact-free
      t = std::min(t + w, t_max);
      w *= 2.0;
      continue;
    }
    if (t + step > t) {
      t = std::min(t + step, t_max);
      w = 2.0 * step;
      continue;
    }
    // The bound's root is closer than t can resolve. Retry once with the tightest window; if it
    // is still there, the contact is real to within one ulp of t.
    if (w > w_min) {
      w = w_min;
      continue;
    }
    const double t_next = std::nextafter(t, kInf);
    if (t_next > t_max) return make(PlateSearchStatus::no_contact, t_max, it);
    return make(PlateSearchStatus::contact, t_next, it);
  }
  return make(PlateSearchStatus::iteration_cap, t, kMaxIterations);
}

std::optional<double> plate_contact_time(const Plate& plate, double g, double t0, double z0,
                                         double vz0, double radius, double t_max) {
  const PlateSearchResult r = plate_contact_search(plate, g, t0, z0, vz0, radius, t_max);
  if (r.status == PlateSearchStatus::no_contact) return std::nullopt;
  return r.t;
}

}  // namespace shaker
