// Constitutive relations (see closures.hpp). The formulas, with their sources and DOIs, are in
// docs/hydro.md §2; d = 3 throughout, phi = nu the solid volume fraction, chi = g0 its contact
// value, e the normal restitution, c* = 2 a2 of van Noije & Ernst in Garzo & Dufty's normalisation.

// MFIX (gt_pde_gd) implements the same Garzo-Dufty expressions but writes phi d_phi chi where the
// paper has phi d_phi ln chi in the first and third terms of mu_k*: we follow the paper (the two
// agree in the dilute limit).
#include "solvers/closures.hpp"

#include "core/hard_spheres.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace shaker::hydro {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kSqrtPi = 1.7724538509055160273;  // sqrt(pi)
}  // namespace

double contact_value(const ClosureParams& c, double nu) {
  if (c.theory == KineticTheory::boltzmann) return 1.0;
  switch (c.g0) {
    case G0Kind::carnahan_starling:
      return carnahan_starling_g0(nu);
    case G0Kind::diverging:
      return std::pow(1.0 - nu / c.nu_max, -2.5 * c.nu_max);
  }
  return 1.0;
}

double contact_value_log_slope(const ClosureParams& c, double nu) {
  if (c.theory == KineticTheory::boltzmann) return 0.0;
  switch (c.g0) {
    case G0Kind::carnahan_starling: return nu * (3.0 / (1.0 - nu) - 1.0 / (2.0 - nu));
    case G0Kind::diverging: return 2.5 * nu / (1.0 - nu / c.nu_max);
  }
  return 0.0;
}

double eos_limit(const ClosureParams& c) {
  if (c.theory == KineticTheory::boltzmann) return std::numeric_limits<double>::infinity();
  return c.g0 == G0Kind::diverging ? c.nu_max : 1.0;
}

double sonine_c(double e) {
  return 32.0 * (1.0 - e) * (1.0 - 2.0 * e * e) / (81.0 - 17.0 * e + 30.0 * e * e * (1.0 - e));
}

double compressibility(const ClosureParams& c, double nu) {
  if (c.theory == KineticTheory::boltzmann) return 1.0;
  return 1.0 + 2.0 * (1.0 + c.restitution) * nu * contact_value(c, nu);
}

double pressure(const ClosureParams& c, double nu, double T) {
  return 6.0 * nu / kPi * T * compressibility(c, nu);
}

namespace {

// Reduced coefficients kappa* = kappa/kappa0, mu* = mu_D n/(T kappa0), zeta* = zeta/nu0 at
// volume fraction phi with contact value chi and phi d ln chi / d phi = L.
ReducedCoefficients garzo_dufty(double e, double phi, double chi, double L) {
  const double c = sonine_c(e);
  const double p_star = 1.0 + 2.0 * (1.0 + e) * phi * chi;
  const double zeta = (5.0 / 12.0) * chi * (1.0 - e * e) * (1.0 + 3.0 * c / 32.0);
  const double nu_kappa =
      (chi / 3.0) * (1.0 + e) * (1.0 + (33.0 / 16.0) * (1.0 - e) + (19.0 - 3.0 * e) * c / 1024.0);
  const double kappa_k =
      (2.0 / 3.0) *
      (1.0 + 0.5 * (1.0 + p_star) * c +
       0.6 * phi * chi * (1.0 + e) * (1.0 + e) * (2.0 * e - 1.0 + (0.5 * (1.0 + e) - 5.0 / (3.0 * (1.0 + e))) * c)) /
      (nu_kappa - 2.0 * zeta);
  const double transfer = 1.0 + 1.2 * phi * chi * (1.0 + e);
  ReducedCoefficients r;
  r.zeta_star = zeta;
  r.kappa_star = kappa_k * transfer + (256.0 / (25.0 * kPi)) * phi * phi * chi * (1.0 + e) * (1.0 + 7.0 * c / 32.0);
  // (p*/3)(1 + phi d ln p*/d phi) = (p* + phi dp*/dphi)/3, phi dp*/dphi = 2(1+e) phi chi (1 + L).
  const double pressure_term = (p_star + 2.0 * (1.0 + e) * phi * chi * (1.0 + L)) / 3.0;
  const double mu_k = 2.0 *
                      (zeta * kappa_k * (1.0 + L) + pressure_term * c -
                       0.8 * phi * chi * (1.0 + 0.5 * L) * (1.0 + e) *
                           (e * (1.0 - e) + 0.25 * (4.0 / 3.0 + e * (1.0 - e)) * c)) /
                      (2.0 * nu_kappa - 3.0 * zeta);
  r.mu_star = mu_k * transfer;
  return r;
}

ReducedCoefficients lun(double e, double phi, double chi) {
  const double eta = 0.5 * (1.0 + e);
  const double x = eta * phi * chi;
  ReducedCoefficients r;
  r.kappa_star = 8.0 / (eta * (41.0 - 33.0 * eta)) / chi *
                 ((1.0 + 2.4 * x) * (1.0 + 2.4 * eta * (4.0 * eta - 3.0) * x) +
                  (64.0 / (25.0 * kPi)) * (41.0 - 33.0 * eta) * x * x);
  r.mu_star = 0.0;
  r.zeta_star = (5.0 / 12.0) * chi * (1.0 - e * e);
  return r;
}

ReducedCoefficients reduced(const ClosureParams& c, double nu) {
  const bool dense = c.theory == KineticTheory::enskog;
  const double phi = dense ? nu : 0.0;
  const double chi = contact_value(c, nu);
  const double L = contact_value_log_slope(c, nu);
  return c.kind == ClosureKind::garzo_dufty ? garzo_dufty(c.restitution, phi, chi, L)
                                            : lun(c.restitution, phi, chi);
}

}  // namespace

ReducedCoefficients dilute_coefficients(const ClosureParams& c) {
  ClosureParams b = c;
  b.theory = KineticTheory::boltzmann;
  return reduced(b, 0.0);
}

Transport transport(const ClosureParams& c, double nu, double T) {
  Transport t;
  t.n = 6.0 * nu / kPi;
  t.g0 = contact_value(c, nu);
  t.Z = compressibility(c, nu);
  t.pressure = t.n * T * t.Z;
  const ReducedCoefficients r = reduced(c, nu);
  const double kappa0 = (75.0 / 64.0) * std::sqrt(T / kPi);
  t.kappa_star = r.kappa_star;
  t.mu_star = r.mu_star;
  t.kappa = r.kappa_star * kappa0;
  t.n_mu = r.mu_star * T * kappa0;
  t.mu = t.n > 0.0 ? t.n_mu / t.n : 0.0;
  // Gamma = (3/2) n T zeta; for GD this is 2 sqrt(pi) chi (1-e^2)(1+3c/32) n^2 T^(3/2).
  const double nu0 = (16.0 / 5.0) * kSqrtPi * t.n * std::sqrt(T);
  t.cooling = 1.5 * t.n * T * r.zeta_star * nu0;
  return t;
}

double volume_fraction(const ClosureParams& c, double p, double T) {
  const double y = kPi * p / (6.0 * T);  // nu Z(nu) = y
  if (!(y > 0.0) || !std::isfinite(y)) return std::numeric_limits<double>::quiet_NaN();
  if (c.theory == KineticTheory::boltzmann) return y;
  const double a = 2.0 * (1.0 + c.restitution);
  double lo = 0.0, hi = eos_limit(c);
  // f(nu) = nu + a nu^2 g0(nu) is strictly increasing from 0 to infinity on (0, hi).
  double nu = std::min(y, 0.5 * hi);
  for (int it = 0; it < 200; ++it) {
    const double g = contact_value(c, nu);
    const double f = nu + a * nu * nu * g - y;
    if (f > 0.0) hi = nu;
    else lo = nu;
    if (f == 0.0) return nu;
    const double df = 1.0 + a * nu * g * (2.0 + contact_value_log_slope(c, nu));
    double next = nu - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - nu) <= 4.0 * std::numeric_limits<double>::epsilon() * nu) return next;
    nu = next;
  }
  return nu;
}

double mean_free_path(double nu) { return kSqrtPi / (12.0 * std::numbers::sqrt2 * nu); }

}  // namespace shaker::hydro
