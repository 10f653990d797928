// From a scene to the hybrid's parameters and initial state (MD near the plate, DSMC above,
// coupling/hybrid.hpp): the hybrid's twin of md_setup and dsmc_setup.
#pragma once
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "coupling/hybrid.hpp"

namespace shaker {

// Both solvers' parameters from the scene, the band in sigma and the exchange interval in plate
// periods (hybrid.exchange_interval) turned into internal time.
hybrid::HybridParams hybrid_params(const Scene& s);
// MD's initial grains (md_initial_state), split between the solvers by height.
hybrid::HybridState hybrid_initial_state(const Scene& s, const hybrid::HybridParams& p);
// vibrated_bed: a warning when a grain falling from the lid covers more than the band's thickness
// per exchange interval (it then meets the wrong population for longer than a band crossing).
std::vector<std::string> hybrid_warnings(const Scene& s);

}  // namespace shaker
