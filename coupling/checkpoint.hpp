// Checkpoint files: the whole state of a run (MD or DSMC state, accumulators, where in the
// schedule it stopped) plus the resolved scene, in HDF5 with a format version and a solver tag
// (/checkpoint attribute "solver": "md", "dsmc" or "hybrid"; absent = "md"), written atomically.
// A hybrid checkpoint holds both solvers' states (/state/md, /state/dsmc) and the grain ids.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "coupling/hybrid.hpp"
#include "kinetic/simulation.hpp"
#include "md/simulation.hpp"

namespace shaker {

// 2: with /checkpoint:checksum over every other item (verified on read).
constexpr std::int64_t kCheckpointFormat = 2;

// Names of the record's series that are not plain time series: the (z, v) histograms and the
// lateral maps (in LateralSums order), written shaped into the output, and the hybrid's
// per-solver samplers, which travel only in checkpoints.
inline constexpr const char* kVzCountsSeries = "phase_space/vz_counts";
inline constexpr const char* kVxCountsSeries = "phase_space/vx_counts";
inline constexpr const char* kLateralSeries[] = {"lateral/counts", "lateral/vz_sum", "lateral/vx_sum",
                                                 "lateral/vy_sum", "lateral/vh2_sum"};
inline constexpr const char* kOwnerSamplerSeries[2] = {"band_sampler/md", "band_sampler/dsmc"};

// Everything the driver accumulates besides the solver state and the sampler.
struct RunRecord {
  std::int64_t next_stop = 0;       // index into the driver's schedule
  double wall_seconds = 0.0;        // spent before this checkpoint
  std::string output_path;          // where the finished run writes its result
  bool overwrite = false;           // --force given to the original run
  std::map<std::string, std::vector<double>> series;  // energy and time series so far
  std::vector<std::uint64_t> ncoll_counts;            // grain-grain collisions by height bin
};

void write_checkpoint(const std::string& path, const std::string& scene_toml, const md::MDState& state,
                      const std::vector<double>& sampler_raw, const RunRecord& record);
void write_checkpoint(const std::string& path, const std::string& scene_toml, const kinetic::DsmcState& state,
                      const std::vector<double>& sampler_raw, const RunRecord& record);

void write_checkpoint(const std::string& path, const std::string& scene_toml, const hybrid::HybridState& state,
                      const std::vector<double>& sampler_raw, const RunRecord& record);

struct Checkpoint {
  std::string scene_toml;
  std::string solver = "md";     // which of the states below is filled: "md", "dsmc" or "hybrid"
  md::MDState state;             // solver "md"
  kinetic::DsmcState dsmc_state; // solver "dsmc"
  hybrid::HybridState hybrid_state;  // solver "hybrid"
  std::vector<double> sampler_raw;
  RunRecord record;
};
// InputError naming `path` when not a valid checkpoint, or when its checksum does not match.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace shaker
