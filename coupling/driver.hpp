// Runs a scene in its mode from start to the output file, with checkpoints, resume and progress.
#pragma once
#include <cstdint>
#include <string>

#include "core/profile_sampler.hpp"
#include "core/scene.hpp"
#include "coupling/checkpoint_rules.hpp"  // checkpoint_path_for

namespace shaker {

struct RunOptions {
  std::string output;            // HDF5 result path
  bool overwrite = false;        // --force
  bool quiet = false;            // no progress
  std::int64_t stop_after = -1;  // testing aid: behave as if interrupted after this many schedule stops
  std::int64_t interrupt_after = -1;  // testing aid: raise SIGINT's flag at this many grain collisions
                                      // (inside an advance, at a reproducible point)
};

// Exit status: 0 finished; 1 interrupted (a checkpoint was written) or failed.
int run_scene(const Scene& scene, const RunOptions& options);
int resume_run(const std::string& checkpoint_path, const RunOptions& options);

// The slabs and phases a vibrated-bed run samples: from just below the plate's lowest point to
// the lid, in slabs of sampling.bin_height.
ProfileGrid profile_grid(const Scene& scene);

}  // namespace shaker
