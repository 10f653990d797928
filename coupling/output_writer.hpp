// Writes a run's result file: the run's attributes, time series, profiles and maps, and N_coll
// derived from the collision counts.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/hdf5_file.hpp"
#include "core/lateral_map.hpp"
#include "core/phase_space.hpp"
#include "core/profile_sampler.hpp"
#include "core/scene.hpp"
#include "coupling/checkpoint.hpp"

namespace shaker {

// N_coll(z): grain-grain collisions per grain per cycle in each slab, 2 x counts[k] / (mean
// grains in slab k x cycles), the mean occupancy nu (flat [np][nz]) averaged over the phases and
// turned into grains by area x bin_height / (pi/6); NaN where the slab holds no grains.
std::vector<double> collisions_per_grain_per_cycle(const std::vector<double>& nu, std::size_t nphases,
                                                   const std::vector<std::uint64_t>& counts, double area,
                                                   double bin_height, double cycles);

// Everything a finished run writes besides its counters.
struct ResultInputs {
  const Scene& scene;
  const std::string& scene_toml;
  const RunRecord& record;              // time series, (z, v) histograms, lateral maps, collision counts
  ProfileSampler& sampler;              // vibrated_bed: finished here
  const PhaseSpaceGrid& phase_space;
  const LateralGrid& lateral;
  std::vector<ProfileSampler>* owners;  // hybrid: the MD's and the DSMC's samplers; else nullptr
  std::uint64_t events;                 // for events_per_second
};

// Writes the result file atomically (opt.output; overwrite as --force).
void write_result(const std::string& output, bool overwrite, const ResultInputs& in,
                  const std::function<void(H5Writer&)>& counters);

}  // namespace shaker
