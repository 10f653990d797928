// The run driver's entry points: a scene run in its mode from the start or resumed from a
// checkpoint, through the run loop (coupling/run_loop.hpp) with the mode's solver traits.
#include "coupling/driver.hpp"

#include <cmath>
#include <filesystem>

#include "core/errors.hpp"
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

int run_scene(const Scene& scene, const RunOptions& options) {
  if (std::filesystem::exists(options.output) && !options.overwrite)
    throw InputError(options.output, "", "output file exists (use --force to overwrite it)");
  if (scene.scene.mode == Mode::hydro)
    return hydro::run_hydro(scene, {options.output, options.overwrite, options.quiet});
  auto go = [&](auto solver) {
    Run<decltype(solver)> run(scene, to_toml(scene), options);
    run.start_fresh();
    return run.execute();
  };
  if (scene.scene.mode == Mode::hybrid) return go(HybridSolver{});
  return scene.scene.mode == Mode::dsmc ? go(DsmcSolver{}) : go(MdSolver{});
}

int resume_run(const std::string& checkpoint_path, const RunOptions& options) {
  Checkpoint cp = read_checkpoint(checkpoint_path);
  Scene scene = parse_scene(cp.scene_toml, checkpoint_path + ":/scene");
  RunOptions opt = options;
  if (opt.output.empty()) opt.output = cp.record.output_path;
  opt.overwrite = opt.overwrite || cp.record.overwrite;
  check_resume_target(checkpoint_path, opt.output);
  // The scene's mode picks the solver; start_from checks the checkpoint's solver tag against it.
  auto go = [&](auto solver) {
    Run<decltype(solver)> run(scene, cp.scene_toml, opt);
    run.start_from(std::move(cp));
    return run.execute();
  };
  if (scene.scene.mode == Mode::hybrid) return go(HybridSolver{});
  return scene.scene.mode == Mode::dsmc ? go(DsmcSolver{}) : go(MdSolver{});
}

}  // namespace shaker
