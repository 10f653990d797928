// Constitutive relations of a granular gas of smooth inelastic hard spheres: contact value g0,
// equation of state, thermal conductivity kappa, density-gradient heat-flux coefficient mu_D and
// the collisional cooling rate Gamma. Pure functions of (nu, T) and a parameter struct, so that
// the steady solver and a later time-dependent one share them. Formulas, with sources, are in
// docs/hydro.md §2.

// Units: sigma = m = g = 1. T is the granular temperature per unit mass, T = <|v - u|^2>/3 (the
// paper's T); n = 6 nu / pi is the number density; the heat flux is q = -kappa dT/dz - mu_D dn/dz
// and Gamma is the kinetic energy dissipated per unit volume and time.
#pragma once

namespace shaker::hydro {

enum class ClosureKind {
  garzo_dufty,      // Garzo & Dufty 1999 (Enskog, first Sonine, with the mu_D term)
  jenkins_richman,  // Lun et al. 1984 / Jenkins & Richman 1985 (no mu_D term)
};
enum class G0Kind {
  carnahan_starling,  // (1 - nu/2)/(1 - nu)^3, finite at close packing
  diverging,          // Lun & Savage 1986: (1 - nu/nu_max)^(-5 nu_max/2), diverges at nu_max
};
enum class KineticTheory {
  enskog,     // dense gas: g0 and collisional transfer as given by the closure
  boltzmann,  // dilute limit of the same closure: g0 = 1, no collisional transfer, p = nT
};

struct ClosureParams {
  ClosureKind kind = ClosureKind::garzo_dufty;
  G0Kind g0 = G0Kind::carnahan_starling;
  KineticTheory theory = KineticTheory::enskog;
  double restitution = 0.9;  // (effective) normal coefficient of restitution e, in (0, 1]
  double nu_max = 0.64;      // close packing: where the diverging g0 diverges
};

// Contact value of the pair distribution g0(nu) and nu d ln g0 / d nu.
double contact_value(const ClosureParams& c, double nu);
double contact_value_log_slope(const ClosureParams& c, double nu);

// Volume fraction at which the equation of state diverges: nu_max for the diverging g0, 1 for
// Carnahan-Starling, infinity for the Boltzmann limit.
double eos_limit(const ClosureParams& c);

// Sonine coefficient of the homogeneous cooling state in Garzo & Dufty's normalisation,
// c* = 2 a2 = 32 (1-e)(1-2e^2) / (81 - 17e + 30 e^2 (1-e))  (van Noije & Ernst 1998).
double sonine_c(double e);

// Reduced coefficients of the dilute (Boltzmann) limit, in the units of Brey et al.: kappa =
// kappa_star kappa0(T), mu_D = mu_star T kappa0(T) / n, zeta = zeta_star nu0 with
// kappa0 = (75/64) sqrt(T/pi) and nu0 = (16/5) sqrt(pi) n sqrt(T).
struct ReducedCoefficients {
  double kappa_star = 1.0;
  double mu_star = 0.0;
  double zeta_star = 0.0;
};
ReducedCoefficients dilute_coefficients(const ClosureParams& c);

// Everything the energy balance needs at one point.
struct Transport {
  double n = 0;               // number density
  double g0 = 1;              // contact value used (1 in the Boltzmann limit)
  double Z = 1;               // compressibility p / (n T)
  double pressure = 0;        // p = n T Z
  double kappa = 0;           // thermal conductivity
  double mu = 0;              // mu_D: q = -kappa dT/dz - mu_D dn/dz
  double n_mu = 0;            // n mu_D = mu* T kappa0 (finite as n -> 0)
  double cooling = 0;         // Gamma: energy dissipated per unit volume and time (>= 0)
  double kappa_star = 1, mu_star = 0;  // the reduced coefficients at this density
};
Transport transport(const ClosureParams& c, double nu, double T);

// Compressibility Z(nu) = p / (n T) and the pressure.
double compressibility(const ClosureParams& c, double nu);
double pressure(const ClosureParams& c, double nu, double T);

// Inverse of the equation of state: the unique nu in (0, eos_limit) with p(nu, T) = p, for
// p > 0 and T > 0 (nu Z(nu) is strictly increasing). Converged to round-off.
double volume_fraction(const ClosureParams& c, double p, double T);

// The paper's mean free path, lambda = sqrt(pi) / (12 sqrt(2) nu) (hard-sphere gas, sigma = 1).
double mean_free_path(double nu);

}  // namespace shaker::hydro
