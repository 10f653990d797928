// Effective restitution of frictional grains (see effective_restitution.hpp; docs/hydro.md §3).

// Collision-weighted Maxwellian averages. For a pair at translational temperature T (per unit
// mass) and rotational temperature T_r = I <w_x^2> (I = K/4), the approach speed g_n has the
// weight g_n exp(-g_n^2/(4T)), and the contact slip v_s = v_t + (1/2) n x (w1 + w2) is an
// independent 2D Gaussian with variance 2T + 2T_r/K per component. The Walton rule changes the
// relative tangential velocity by -k v_s with k = K(1+beta)/(K+1), so with
// E[v_t . v_s | v_s] = tau |v_s|^2, tau = T/(T + T_r/K), the energy changes per collision are
//   dE_tr  = -(1 - e^2) g_n^2/4 + (k^2 - 2 k tau) |v_s|^2/4
//   dE_rot = -K (1 - beta^2) |v_s|^2 / (4(K+1)) - (k^2 - 2 k tau) |v_s|^2/4,
// whose sum is the exact loss of core/collision.hpp. e and beta come from the same functions
// that MD uses (normal_restitution, tangential_restitution). The balance <dE_rot> = 0 fixes
// T_r/T; then (1 - e_eff^2) <g_n^2>/4 = -<dE_tr>. Related calculations: McNamara & Luding,
// Phys. Rev. E 58, 2247 (1998), doi:10.1103/PhysRevE.58.2247; Jenkins & Zhang, Phys. Fluids 14,
// 1228 (2002), doi:10.1063/1.1449466 (nearly elastic, frictional spheres).
#include "solvers/effective_restitution.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"

namespace shaker::hydro {

namespace {

struct Averages {
  double rot = 0, tr = 0, gn2 = 0;
};

// Composite 4-point Gauss-Legendre on [0, 36] in a = g^2/(4T) and b = |v_s|^2/(2 s^2), with the
// weights exp(-a) exp(-b) (the collision-weighted Maxwellian in these variables).
struct Rule {
  std::vector<double> x, w;
  Rule() {
    const std::array<double, 4> gx = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
    const std::array<double, 4> gw = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
    const int panels = 144;
    const double top = 36.0, h = top / panels;
    double norm = 0;
    for (int p = 0; p < panels; ++p)
      for (std::size_t k = 0; k < 4; ++k) {
        const double a = h * (p + 0.5 + 0.5 * gx[k]);
        x.push_back(a);
        w.push_back(0.5 * h * gw[k] * std::exp(-a));
        norm += w.back();
      }
    for (double& v : w) v /= norm;
  }
};

Averages average(const CollisionParams& c, double T, double R) {
  static const Rule rule;
  const double K = c.K;
  const double s2 = 2.0 * T + 2.0 * R * T / K;
  const double tau = 1.0 / (1.0 + R / K);
  Averages out;
  for (std::size_t i = 0; i < rule.x.size(); ++i) {
    const double g = 2.0 * std::sqrt(T * rule.x[i]);
    const double e = normal_restitution(c, g);
    const double normal = -0.25 * (1.0 - e * e) * g * g;
    double tr = 0, rot = 0;
    if (c.rough()) {
      for (std::size_t j = 0; j < rule.x.size(); ++j) {
        const double vs2 = 2.0 * s2 * rule.x[j];
        if (vs2 <= 0.0) continue;
        const double beta = tangential_restitution(c, e, g, vs2);
        const double k = K * (1.0 + beta) / (K + 1.0);
        const double exchange = 0.25 * (k * k - 2.0 * k * tau) * vs2;
        tr += rule.w[j] * exchange;
        rot += rule.w[j] * (-0.25 * K * (1.0 - beta * beta) / (K + 1.0) * vs2 - exchange);
      }
    }
    out.tr += rule.w[i] * (normal + tr);
    out.rot += rule.w[i] * rot;
    out.gn2 += rule.w[i] * g * g;
  }
  return out;
}

double a2_hcs(double e) { return 16.0 * (1.0 - e) * (1.0 - 2.0 * e * e) / (81.0 - 17.0 * e + 30.0 * e * e * (1.0 - e)); }

}  // namespace

WaltonAverage walton_effective_restitution(const CollisionParams& c, double T) {
  if (!(T > 0.0) || !std::isfinite(T)) throw std::invalid_argument("effective restitution: temperature must be > 0");
  WaltonAverage out;
  double R = 0.0;
  if (c.rough()) {
    // <dE_rot>(R) decreases from > 0 at R = 0 (rotation is fed) to < 0 for large R.
    double lo = 0.0, hi = 1.0;
    while (average(c, T, hi).rot > 0.0 && hi < 1e6) hi *= 2.0;
    double flo = average(c, T, lo).rot, fhi = average(c, T, hi).rot;
    if (flo <= 0.0) {
      R = 0.0;  // beta = -1 everywhere in effect: no coupling
    } else {
      for (int it = 0; it < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++it) {
        double m = hi - fhi * (hi - lo) / (fhi - flo);
        if (!(m > lo && m < hi) || it % 3 == 2) m = 0.5 * (lo + hi);
        const double fm = average(c, T, m).rot;
        if (fm > 0.0) {
          lo = m;
          flo = fm;
        } else {
          hi = m;
          fhi = fm;
        }
      }
      R = 0.5 * (lo + hi);
    }
  }
  const Averages a = average(c, T, R);
  out.rotational_ratio = R;
  out.restitution = std::sqrt(std::max(0.0, 1.0 + 4.0 * a.tr / a.gn2));
  return out;
}

double haff_factor(double e) { return (1.0 - e * e) * (1.0 + 3.0 * a2_hcs(e) / 16.0); }

double restitution_from_haff_factor(double factor) {
  const double fmax = haff_factor(0.0);
  if (!(factor >= 0.0) || factor > fmax)
    throw std::invalid_argument("cooling factor out of range (given " + std::to_string(factor) + ", allowed 0 to " +
                                std::to_string(fmax) + ")");
  double lo = 0.0, hi = 1.0;  // haff_factor decreases from fmax at e = 0 to 0 at e = 1
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (lo + hi);
    if (haff_factor(m) > factor) lo = m;
    else hi = m;
  }
  return 0.5 * (lo + hi);
}

CoolingCalibration restitution_from_cooling_run(const std::string& path) {
  const std::string key = "hydro.cooling_file";
  H5Reader f(path);
  auto bad = [&](const std::string& what) { throw InputError(path, key, what); };
  if (!f.has("/timeseries/time") || !f.has("/timeseries/T_translational"))
    bad("not a cooling run (no /timeseries/time and /timeseries/T_translational; allowed: the output of a periodic_cube run)");
  const std::vector<double> t = f.read_doubles("/timeseries/time");
  const std::vector<double> T = f.read_doubles("/timeseries/T_translational");
  if (t.size() != T.size() || t.size() < 10) bad("too few time points (need at least 10)");
  // Fit the second half of the run, where the rotational transient has died out.
  const double t1 = 0.5 * t.back();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t1) continue;
    if (!(T[i] > 0.0) || !std::isfinite(T[i])) bad("non-positive temperature in the fitted window");
    const double y = 1.0 / std::sqrt(T[i]);
    sx += t[i];
    sy += y;
    sxx += t[i] * t[i];
    sxy += t[i] * y;
    ++m;
  }
  if (m < 5) bad("too few time points in the second half of the run (need at least 5)");
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  if (!(slope > 0.0)) bad("the translational temperature does not decay (Haff fit slope " + std::to_string(slope) + ")");
  CoolingCalibration c;
  c.t0 = 1.0 / slope;
  c.fit_from = t1;
  c.points = m;
  try {
    c.restitution = restitution_from_haff_factor(6.0 / c.t0);
  } catch (const std::invalid_argument& e) {
    bad(std::string("cooling faster than Haff's law allows for any e: ") + e.what());
  }
  return c;
}

}  // namespace shaker::hydro
