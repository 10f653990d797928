// Checkpoint paths, when to write one and the checks on resume (coupling/checkpoint_rules.hpp).
#include "coupling/checkpoint_rules.hpp"

#include <algorithm>
#include <filesystem>
#include <iterator>

#include "core/errors.hpp"

namespace shaker {

std::string checkpoint_path_for(const std::string& output) {
  std::string base = output;
  if (base.size() > 3 && base.compare(base.size() - 3, 3, ".h5") == 0) base.resize(base.size() - 3);
  return base + ".checkpoint.h5";
}

std::string lock_path_for(const std::string& output) {
  std::string base = output;
  if (base.size() > 3 && base.compare(base.size() - 3, 3, ".h5") == 0) base.resize(base.size() - 3);
  return base + ".lock";
}

std::string lock_path_of_checkpoint(const std::string& checkpoint) {
  static const std::string suffix = ".checkpoint.h5";
  std::string base = checkpoint;
  if (base.size() > suffix.size() && base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0)
    base.resize(base.size() - suffix.size());
  return base + ".lock";
}

bool checkpoint_due(const Stop& st, bool last, std::int64_t every) {
  return !last && st.boundary && every > 0 && st.cycle > 0 && st.cycle % every == 0;
}

void check_checkpoint_solver(const std::string& solver, const std::string& tag, Mode mode,
                             const std::string& checkpoint) {
  if (solver != tag)
    throw InputError(checkpoint, "checkpoint.solver", "checkpoint of solver \"" + solver + "\" does not match its scene (mode \"" +
                                     to_string(mode) + "\")");
}

void check_checkpoint_record(const RunRecord& r, const RecordShape& e, const std::string& checkpoint) {
  const std::string& output = checkpoint;
  auto series_size = [&](const char* name) {
    const auto it = r.series.find(name);
    return it == r.series.end() ? std::size_t{0} : it->second.size();
  };
  const bool maps_ok =
      !e.bed || (series_size(kVzCountsSeries) == e.phase_space_size && series_size(kVxCountsSeries) == e.phase_space_size &&
                 std::all_of(std::begin(kLateralSeries), std::end(kLateralSeries),
                             [&](const char* k) { return series_size(k) == e.lateral_size; }));
  if (e.bed && std::any_of(std::begin(kLateralSeries), std::end(kLateralSeries),
                           [&](const char* k) { return series_size(k) == 0; }))
    throw InputError(output, "", "checkpoint has no lateral map (written by a shaker older than "
                                 "/lateral): run the scene again from the start");
  if (r.ncoll_counts.size() != e.nz || !maps_ok || r.next_stop < 0 ||
      r.next_stop > static_cast<std::int64_t>(e.stops))
    throw InputError(output, "", "checkpoint does not match its scene (its accumulators or its place in the "
                                 "schedule have other sizes than the stored scene gives)");
  if (e.hybrid)
    for (const char* k : kOwnerSamplerSeries)
      if (r.series.find(k) == r.series.end())
        throw InputError(output, "", "checkpoint has no band fields: run the scene again");
}

void check_checkpoint_state(std::size_t grains, std::size_t scene_grains, double time, double stop_time,
                            const std::string& checkpoint) {
  if (grains != scene_grains)
    throw InputError(checkpoint, "grains.count",
                     "checkpoint state does not match its scene (the state holds " + std::to_string(grains) +
                         " grains, the stored scene " + std::to_string(scene_grains) + ")");
  if (time != stop_time)
    throw InputError(checkpoint, "checkpoint.time",
                     "checkpoint state does not match its scene (state at t = " + std::to_string(time) +
                         ", the schedule's stop at t = " + std::to_string(stop_time) + ")");
}

void check_resume_target(const std::string& checkpoint_path, const std::string& output) {
  const std::string own = checkpoint_path_for(output);
  if (own != checkpoint_path && std::filesystem::exists(own) && !std::filesystem::equivalent(own, checkpoint_path))
    throw InputError(own, "", "another checkpoint exists for this output");
}

}  // namespace shaker
