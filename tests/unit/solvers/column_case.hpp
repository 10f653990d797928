// The gas column the solver tests share: 0.67 grains per sigma^2 above z0 = 35 sigma at
// T(z0) = 30 g sigma (about the reference case's gas above its dense layer).
#pragma once
#include "solvers/steady_model.hpp"

namespace shaker::hydro::test {

inline ModelParams gas_column(double restitution, int points) {
  ModelParams p;
  p.closure.restitution = restitution;
  p.mass = 0.67;
  p.bottom_temperature = 30.0;
  p.z_bottom = 35.0;
  p.points = points;
  return p;
}

}  // namespace shaker::hydro::test
