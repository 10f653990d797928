// Builds the hybrid's parameters and initial state from a scene, and checks its band.
#include "coupling/hybrid_setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/units.hpp"
#include "coupling/dsmc_setup.hpp"
#include "coupling/md_setup.hpp"

namespace shaker {

hybrid::HybridParams hybrid_params(const Scene& s) {
  hybrid::HybridParams p;
  p.md = md_params(s);
  p.dsmc = dsmc_params(s);
  p.band_bottom = s.hybrid.band_bottom;
  p.band_top = s.hybrid.band_top;
  p.cross_cell_width = s.hybrid.cross_cell_width;
  const double period = 2.0 * std::numbers::pi / p.md.plate.omega;
  p.exchange_interval = s.hybrid.exchange_interval * 2.0 * std::numbers::pi / p.md.plate.omega;  // (rounding as before)
  if (s.hybrid.band == HybridSection::Band::automatic) {
    hybrid::AutoBand& a = p.auto_band;
    a.enabled = true;
    const auto cycles = s.hybrid.pilot_cycles;
    a.pilot_end = static_cast<double>(cycles) * period;
    a.measure_from = static_cast<double>(cycles / 2) * period;  // the last half (the layer expands first)
    a.period = period;
    a.threshold = s.hybrid.band_ncoll;
    a.width = s.hybrid.band_width;
    a.lowest = s.plate.amplitude + 1.0;  // as scene_check asks of a manual band
    a.highest = s.box.height - 1.0;
    a.slab = 1.0;
  }
  return p;
}

hybrid::HybridState hybrid_initial_state(const Scene& s, const hybrid::HybridParams& p) {
  return hybrid::split_initial(p, md_initial_state(s, p.md));
}

std::vector<std::string> hybrid_warnings(const Scene& s) {
  // Between two exchanges a grain past the band's edge meets only its own solver's grains; the
  // band must be thicker than the distance one covers per interval. Bound: the speed of a fall
  // from the lid to the band's top, sqrt(2 g (height - band_top)) (internal units).
  const Units u(s.grains.diameter, s.scene.gravity);
  const double period = 2.0 * std::numbers::pi / u.omega_from_hz(s.plate.frequency);
  // An automatic band is not placed yet: take the lowest it can go.
  const bool manual = s.hybrid.band == HybridSection::Band::manual;
  const double band_top = manual ? s.hybrid.band_top : s.plate.amplitude + 1.0 + s.hybrid.band_width;
  const double speed = std::sqrt(2.0 * std::max(0.0, s.box.height - band_top));
  const double reach = speed * s.hybrid.exchange_interval * period;
  const double thickness = manual ? s.hybrid.band_top - s.hybrid.band_bottom : s.hybrid.band_width;
  if (!(reach > thickness)) return {};
  std::ostringstream m;
  m.precision(3);
  m << "hybrid.exchange_interval: a grain falling from the lid covers " << reach
    << " sigma per exchange interval, more than the band's " << thickness
    << " sigma; grains past the band's edges meet the wrong population for longer than a band "
       "crossing (a shorter exchange_interval or a thicker band avoids it, docs/hybrid.md)";
  return {m.str()};
}

}  // namespace shaker
