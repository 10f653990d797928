// The run's schedule of stops (coupling/schedule.hpp).
#include "coupling/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shaker {

std::vector<Stop> make_schedule(const Scene& s, double plate_omega, double cube_omega0) {
  std::vector<Stop> out;
  if (s.scene.geometry == GeometryKind::vibrated_bed) {
    const double period = 2.0 * std::numbers::pi / plate_omega;
    const std::int64_t cycles = s.run.transient_cycles + s.run.sample_cycles;
    const auto ne = s.sampling.energy_points_per_cycle;
    for (std::int64_t c = 0; c < cycles; ++c) {
      // Fractions of the cycle at which something happens, merged.
      std::vector<Stop> in_cycle;
      in_cycle.push_back({0.0, c, -1, false, true});
      for (std::int64_t k = 0; k < ne; ++k) {
        in_cycle.push_back({static_cast<double>(k) / static_cast<double>(ne), c, -1, true, false});
      }
      if (c >= s.run.transient_cycles) {
        for (std::size_t i = 0; i < s.sampling.phases.size(); ++i)
          in_cycle.push_back({s.sampling.phases[i], c, static_cast<int>(i), false, false});
      }
      std::stable_sort(in_cycle.begin(), in_cycle.end(), [](const Stop& a, const Stop& b) { return a.time < b.time; });
      for (const Stop& x : in_cycle) {
        if (!out.empty() && out.back().cycle == c && std::abs(out.back().time - (static_cast<double>(c) + x.time) * period) < 1e-12 * period) {
          Stop& y = out.back();
          y.energy |= x.energy;
          y.boundary |= x.boundary;
          if (x.phase >= 0) y.phase = x.phase;
        } else {
          Stop z = x;
          z.time = (static_cast<double>(c) + x.time) * period;
          out.push_back(z);
        }
      }
    }
    out.push_back({static_cast<double>(cycles) * period, cycles, -1, true, true});
  } else {
    const auto np = s.sampling.timeseries_points;
    for (std::int64_t k = 0; k < np; ++k) {
      const double tau = s.run.duration * static_cast<double>(k) / static_cast<double>(np - 1);
      out.push_back({tau / cube_omega0, k, -1, true, k % std::max<std::int64_t>(1, np / 10) == 0});
    }
  }
  return out;
}

}  // namespace shaker
