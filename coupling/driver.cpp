// The run driver's entry points: a scene run in its mode from the start or resumed from a
// checkpoint, through the run loop (coupling/run_loop.hpp) with the mode's solver traits.
#include "coupling/driver.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/output_lock.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/checkpoint_rules.hpp"
#include "coupling/run_loop.hpp"
#include "coupling/solver_traits.hpp"
#include "solvers/hydro_run.hpp"

namespace shaker {

ProfileGrid profile_grid(const Scene& s) {
  ProfileGrid g;
  const double h = s.sampling.bin_height;
  g.bin_height = h;
  g.z_min = -std::ceil(s.plate.amplitude / h) * h;
  g.nz = static_cast<int>(std::ceil((s.box.height - g.z_min) / h));
  g.nphases = static_cast<int>(s.sampling.phases.size());
  g.area = s.box.width * s.box.width;
  g.nc = static_cast<int>(s.sampling.vdf_bins);
  g.c_max = s.sampling.vdf_cmax;
  return g;
}

namespace {

// What every run checks and holds before its first event (docs/scene.md, "Guarantees"): the
// output and checkpoint paths writable, regular files or nothing, and the output's lock.
struct Reservation {
  std::vector<std::unique_ptr<OutputLock>> locks;
  void lock(const std::string& path, const std::string& lock_path) {
    for (const auto& l : locks)
      if (l->lock_path() == lock_path) return;
    locks.push_back(std::make_unique<OutputLock>(path, lock_path));
  }
};

void check_paths(const std::string& output, bool overwrite, bool particles) {
  check_output_path(output, overwrite, "output");
  if (particles) check_output_path(checkpoint_path_for(output), true, "checkpoint");
}

int interrupted_hydro() {
  std::fprintf(stderr, "\ninterrupted: hydro keeps no checkpoint (a steady solve starts over); nothing written\n");
  return 1;
}

}  // namespace

int run_scene(const Scene& scene, const RunOptions& options) {
  const SignalGuard signals;
  const bool particles = scene.scene.mode != Mode::hydro;
  const std::string cp = checkpoint_path_for(options.output);
  check_paths(options.output, options.overwrite, particles);
  Reservation held;
  held.lock(options.output, lock_path_for(options.output));
  check_paths(options.output, options.overwrite, particles);  // again, now that no other run can change them
  // A waiting checkpoint belongs to an earlier, interrupted run: only --force gives it up.
  if (particles && std::filesystem::exists(cp) && !options.overwrite)
    throw InputError(cp, "", "a checkpoint of an interrupted run on this output exists: continue it with `shaker "
                             "resume " + cp + "`, or give --force to start afresh (it is then replaced)");
  if (!particles) {
    try {
      return hydro::run_hydro(scene, {options.output, options.overwrite, options.quiet});
    } catch (const Interrupted&) {
      return interrupted_hydro();
    }
  }
  auto go = [&](auto solver) {
    Run<decltype(solver)> run(scene, to_toml(scene), options);
    run.start_fresh();
    return run.execute();
  };
  if (scene.scene.mode == Mode::hybrid) return go(HybridSolver{});
  return scene.scene.mode == Mode::dsmc ? go(DsmcSolver{}) : go(MdSolver{});
}

int resume_run(const std::string& checkpoint_path, const RunOptions& options) {
  const SignalGuard signals;
  namespace fs = std::filesystem;
  if (!fs::exists(checkpoint_path)) throw InputError(checkpoint_path, "", "file not found");
  if (!fs::is_regular_file(checkpoint_path))
    throw InputError(checkpoint_path, "", "not a regular file (a checkpoint is an HDF5 file)");
  Reservation held;
  // The checkpoint's own run (or another resume of it) must not be going on; in a folder that
  // takes no file, no run can be writing it.
  const fs::path cp_dir = fs::path(checkpoint_path).has_parent_path() ? fs::path(checkpoint_path).parent_path() : ".";
  if (::access(cp_dir.c_str(), W_OK | X_OK) == 0)
    held.lock(checkpoint_path, lock_path_of_checkpoint(checkpoint_path));
  Checkpoint cp = read_checkpoint(checkpoint_path);
  Scene scene = parse_scene(cp.scene_toml, checkpoint_path + ":/scene");
  RunOptions opt = options;
  // The result goes beside the checkpoint (the recorded path was relative to the first run's folder).
  if (opt.output.empty())
    opt.output = (fs::path(checkpoint_path).parent_path() / fs::path(cp.record.output_path).filename()).string();
  opt.overwrite = opt.overwrite || cp.record.overwrite;
  check_paths(opt.output, opt.overwrite, true);
  held.lock(opt.output, lock_path_for(opt.output));
  check_paths(opt.output, opt.overwrite, true);
  check_resume_target(checkpoint_path, opt.output);
  // The scene's mode picks the solver; start_from checks the checkpoint's solver tag against it.
  auto go = [&](auto solver) {
    Run<decltype(solver)> run(scene, cp.scene_toml, opt);
    run.start_from(std::move(cp), checkpoint_path);
    return run.execute();
  };
  if (scene.scene.mode == Mode::hybrid) return go(HybridSolver{});
  return scene.scene.mode == Mode::dsmc ? go(DsmcSolver{}) : go(MdSolver{});
}

}  // namespace shaker
