// The steady, laterally uniform granular column without mean flow, written once: grid, residual
// and Jacobian that every backend solves (docs/hydro.md §1, §4).

// The model:
//   dp/dz = -n m g,   dq/dz = -Gamma,   q = -kappa dT/dz - mu_D dn/dz,
// in the mass coordinate xi (p = m g xi exactly, so the momentum balance is solved by
// construction and n follows from the equation of state at each node). With d/dz = -n d/dxi:
//   q = n (kappa dT/dxi + mu_D dn/dxi),   dq/dxi = Gamma / n.
// Domain: xi in [xi_top, xi_top + M], where M is the mass (grains per unit area) between the
// bottom z0 and the top, and xi_top the load on the top boundary (p at the top / m g). Boundary
// conditions: T = T0 at the bottom, q = q_top (0 for a physical run) at the top.
//
// Discretisation: nodes uniform in s = ln xi (the node spacing in z is then a fixed fraction of
// the local scale height T/(m g Z)), node 0 at the top, node N-1 at the bottom. Vertex-centred
// finite volumes: face fluxes q_{i+1/2} from two-point differences with arithmetic face averages
// of n kappa and n mu_D, a half cell at the top carrying the flux condition, the cooling
// integrated over each cell's mass. Second order in the grid spacing. The unknowns are ln T_i
// (T > 0 always); nu_i is the unique root of p(nu, T_i) = xi_i in (0, eos limit), so nu stays
// in (0, nu_max) with the diverging g0. The heights z_i follow from dz = -(xi/n) ds (trapezoid).
// Neighbour differences of T, n and xi are formed from differences of their logarithms (expm1).
// Each flux row is divided by an upper bound of its Jacobian diagonal, so the residual measures
// the local correction of ln T still needed; its round-off floor is about eps |ln T| on any grid
// (the error of smooth modes is then at most about 0.2 N^2 times the residual).
#pragma once
#include <vector>

#include "solvers/closures.hpp"
#include "solvers/nonlinear_system.hpp"

namespace shaker::hydro {

struct ModelParams {
  ClosureParams closure;
  double mass = 1.0;                // M: grains per sigma^2 between z0 and the top
  double top_load = 1e-4;           // xi_top > 0: p at the top over m g (grains per sigma^2)
  double bottom_temperature = 1.0;  // T0 (g sigma)
  double z_bottom = 0.0;            // z0 (sigma)
  int points = 200;                 // grid nodes, >= 3
  double dissipation_scale = 1.0;   // multiplies Gamma (0: verification problems without cooling)
  double top_heat_flux = 0.0;       // q at the top (verification problems; 0 in physical runs)
};

// The solved column, bottom to top (index 0 at z0).
struct Profile {
  std::vector<double> z, xi, nu, T, p, q, kappa, mu, cooling, knudsen, mean_free_path;
  double bottom_heat_flux = 0;  // energy per unit area and time entering at z0
  double z_top = 0;             // height of the top node
};

class SteadyModel final : public BandSystem {
 public:
  explicit SteadyModel(const ModelParams& p);  // throws std::invalid_argument on bad parameters

  int size() const override { return n_; }
  int half_bandwidth() const override { return 1; }
  bool residual(const double* u, double* r) const override;

  const ModelParams& params() const { return p_; }
  const std::vector<double>& xi() const { return xi_; }  // node masses, top to bottom
  std::vector<double> initial_guess() const;            // isothermal: ln T0 everywhere
  // Everything derived from a solution u (ln T at the nodes). Requires residual(u) to succeed.
  Profile profile(const std::vector<double>& u) const;
  // Height of the top node for solution u (cheap: the z quadrature only).
  double top_height(const std::vector<double>& u) const;

 private:
  struct Nodes {
    std::vector<double> u, T, nu, n, lnZ, a, b, src, scale;  // a = n kappa, b = n mu_D, src = Gamma/n
  };
  bool evaluate(const double* u, Nodes& s) const;
  // Upward heat flux through the face between node i and node i+1 (below it).
  double face_flux(const Nodes& s, std::size_t i) const;

  ModelParams p_;
  int n_;
  double h_;                                   // spacing in ln xi
  std::vector<double> xi_, cell_;              // node masses, cell masses (xi_{i+1/2} - xi_{i-1/2})
};

}  // namespace shaker::hydro
