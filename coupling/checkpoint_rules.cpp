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

bool checkpoint_due(const Stop& st, bool last, std::int64_t every) {
  return !last && st.boundary && every > 0 && st.cycle > 0 && st.cycle % every == 0;
}

void check_checkpoint_solver(const std::string& solver, const std::string& tag, Mode mode,
                             const std::string& output) {
  if (solver != tag)
    throw InputError(output, "", "checkpoint of solver \"" + solver + "\" does not match its scene (mode \"" +
                                     to_string(mode) + "\")");
}

void check_checkpoint_record(const RunRecord& r, const RecordShape& e, const std::string& output) {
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
    throw InputError(output, "", "checkpoint does not match its scene");
  if (e.hybrid)
    for (const char* k : kOwnerSamplerSeries)
      if (r.series.find(k) == r.series.end())
        throw InputError(output, "", "checkpoint has no band fields: run the scene again");
}

void check_resume_target(const std::string& checkpoint_path, const std::string& output) {
  const std::string own = checkpoint_path_for(output);
  if (own != checkpoint_path && std::filesystem::exists(own) && !std::filesystem::equivalent(own, checkpoint_path))
    throw InputError(own, "", "another checkpoint exists for this output");
}

}  // namespace shaker
