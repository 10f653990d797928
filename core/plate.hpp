// The sinusoidally oscillating plate z_p(t) = A sin(omega t) and the search for a grain's
// earliest contact with it (docs/physics.md §3), which provably finds the earliest root.
#pragma once
#include <cmath>
#include <optional>

namespace shaker {

struct Plate {
  double amplitude = 0.0;  // A (sigma)
  double omega = 0.0;      // 2 pi f (1/sqrt(sigma/g))
  double z(double t) const { return amplitude * std::sin(omega * t); }
  double vz(double t) const { return amplitude * omega * std::cos(omega * t); }
  double az(double t) const { return -amplitude * omega * omega * std::sin(omega * t); }
  double max_speed() const { return amplitude * omega; }
  double max_accel() const { return amplitude * omega * omega; }
};

// The gap h(t) = z(t) - radius - z_p(t) between a free-flying grain (state z0, vz0 at t0, gravity
// g >= 0) and the plate is judged zero ("touching") when h <= plate_gap_tolerance(...). The
// tolerance is 1e-12 plus a few ulps of the terms that h is computed from (it grows with |t|,
// because the phase omega t carries a relative rounding error), so round-off never decides
// whether a grain touches.
double plate_gap_tolerance(const Plate& plate, double g, double t0, double z0, double vz0,
                           double radius, double t);

enum class PlateSearchStatus {
  contact,         // t is the earliest contact time
  no_contact,      // no contact in the interval
  iteration_cap,   // safety net, not reached in testing: no contact before t was proven, t is
                   // NOT a contact (the caller should search again from t)
};

struct PlateSearchResult {
  PlateSearchStatus status = PlateSearchStatus::no_contact;
  double t = 0.0;
  int iterations = 0;  // bound evaluations used (for tests and benchmarks)
};

// A grain of radius `radius` at height z0 with vertical velocity vz0 at time t0 falls freely under
// gravity g >= 0: z(t) = z0 + vz0 (t - t0) - g/2 (t - t0)^2. Finds the earliest t in [t0, t_max]
// with h(t) = z(t) - radius - plate.z(t) touching zero (see plate_gap_tolerance) and the gap not
// opening. Conventions at t0, with tol = plate_gap_tolerance at t0:
//  * h(t0) <= tol and separating (h'(t0) > 0, or h'(t0) == 0 and h''(t0) >= 0): the contact at
//    t0 (the impact just handled) is never returned. The search restarts from h = 0 and returns
//    only a later contact (strictly > t0); a dip of the gap to within tol right after t0 is part
//    of the same separation. A grain below the plate (h < 0, including a deep overlap) that moves
//    out of it is treated the same way: it is let out, and a later contact is returned only when
//    it turns back towards the plate.
//  * h(t0) <= tol and not separating (h'(t0) < 0, or h'(t0) == 0 and h''(t0) < 0): returns t0
//    itself ("contact now"); this is how round-off overlaps and grains pushed into the plate by
//    a grain-grain collision get their impact. When h'(t0) == 0 exactly the impact has v_n = 0
//    and collide_plate does nothing: that is a resting grain and the caller's contact mode must
//    take it (otherwise it would get t0 again).
// Otherwise the result is > t0. The returned contact has h in [-tol, tol] and h' <= 0, except when
// the contact is closer than the resolution of t itself: then it is the next double after the
// current time (gap error at most |h'| ulp(t)).
PlateSearchResult plate_contact_search(const Plate& plate, double g, double t0, double z0,
                                       double vz0, double radius, double t_max);

// plate_contact_search reduced to a time: the contact time, or nothing when there is none in
// [t0, t_max]. On the (untested-in-practice) iteration cap it returns the proven-safe time, which
// is not a contact: a caller that wants to tell the two apart uses plate_contact_search.
std::optional<double> plate_contact_time(const Plate& plate, double g, double t0, double z0,
                                         double vz0, double radius, double t_max);

}  // namespace shaker
