// The rules around checkpoints: where one is written, when, and which checkpoint a run accepts
// on resume (its solver, its accumulators' sizes, its place in the schedule, its output).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/scene.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/schedule.hpp"

namespace shaker {

// "<output>.checkpoint.h5" (a trailing ".h5" of the output is dropped first).
std::string checkpoint_path_for(const std::string& output);
// "<output>.lock" (a trailing ".h5" dropped): the lock a run holds on its output and checkpoint.
std::string lock_path_for(const std::string& output);
// The same lock named from a checkpoint's path ("X.checkpoint.h5" -> "X.lock").
std::string lock_path_of_checkpoint(const std::string& checkpoint);

// A periodic checkpoint after stop `st`: at a cycle boundary that is a positive multiple of
// run.checkpoint_every (0 = never), never after the last stop (the result is written instead).
bool checkpoint_due(const Stop& st, bool last, std::int64_t checkpoint_every);

// What a run expects of a checkpoint's record.
struct RecordShape {
  bool bed = true;                     // vibrated_bed: phase-space and lateral maps present
  bool hybrid = false;                 // the per-solver band samplers present
  std::size_t nz = 0;                  // ncoll_counts' length: the profile grid's slabs
  std::size_t phase_space_size = 0;    // each (z, v) histogram's length
  std::size_t lateral_size = 0;        // each lateral map's length
  std::size_t stops = 0;               // the schedule's length (next_stop in [0, stops])
};

// InputError naming the checkpoint unless its solver tag is the one of the scene's mode.
void check_checkpoint_solver(const std::string& solver, const std::string& tag, Mode mode,
                             const std::string& checkpoint);
// InputError naming the checkpoint unless the record fits the scene (RecordShape).
void check_checkpoint_record(const RunRecord& record, const RecordShape& expected, const std::string& checkpoint);
// InputError naming the checkpoint unless its state holds the scene's grains (grains.count) at
// the time of the stop it was written at.
void check_checkpoint_state(std::size_t grains, std::size_t scene_grains, double time, double stop_time,
                            const std::string& checkpoint);
// resume: InputError when another run's checkpoint sits where this run would write its own.
void check_resume_target(const std::string& checkpoint_path, const std::string& output);

}  // namespace shaker
