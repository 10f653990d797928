// mode = "hydro": the scene's [hydro] keys and cross-checks, boundary data from a particle run's
// file, the output layout, and failures that leave no file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/scene.hpp"
#include "require_backend.hpp"
#include "solvers/hydro_run.hpp"

using namespace shaker;
using namespace shaker::hydro;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("shaker_hydro_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

const std::string kScene = R"([scene]
mode = "hydro"
[grains]
count = 8333
[box]
width = 50.0
height = 300.0
[hydro]
grid_points = 120
z_bottom = 35.0
boundary_temperature = 30.0
mass_above = 0.6
)";

std::vector<Diagnostic> errors_of(const std::string& text, const std::vector<Override>& o = {}) {
  try {
    parse_scene(text, "s.toml", o);
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

bool has_error(const std::vector<Diagnostic>& d, const std::string& key, const std::string& text) {
  for (const auto& x : d)
    if (x.key == key && x.what.find(text) != std::string::npos) return true;
  return false;
}

// A fake particle-run file: 2 phases, bins of height 1 from z = 0.5 to 299.5, nu = 0.01 e^{-z/20},
// T = 10 + z/10 (phase 1 a little hotter than phase 0 near the plate only).
std::string write_particle_run(const fs::path& dir) {
  const std::string path = (dir / "md.h5").string();
  const std::size_t nz = 300, np = 2;
  std::vector<double> z(nz), nu(np * nz), T(np * nz);
  for (std::size_t k = 0; k < nz; ++k) {
    z[k] = 0.5 + static_cast<double>(k);
    for (std::size_t p = 0; p < np; ++p) {
      nu[p * nz + k] = 0.01 * std::exp(-z[k] / 20.0);
      T[p * nz + k] = 10.0 + z[k] / 10.0 + (z[k] < 10.0 ? 5.0 * static_cast<double>(p) : 0.0);
    }
  }
  T[1 * nz + 250] = NAN;  // an empty slab in one phase, high up
  H5Writer w(path, true);
  w.write("/profiles/z", z);
  w.write("/profiles/nu", nu, {np, nz});
  w.write("/profiles/T", T, {np, nz});
  w.commit();
  return path;
}

}  // namespace

TEST(HydroScene, KeysRoundTripAndDefaults) {
  const Scene s = parse_scene(kScene, "s.toml", {{"hydro.backend", "snes"}, {"hydro.closure", "jenkins_richman"}});
  EXPECT_EQ(s.scene.mode, Mode::hydro);
  EXPECT_EQ(s.hydro.backend, HydroSection::Backend::snes);
  EXPECT_EQ(s.hydro.closure, HydroSection::Closure::jenkins_richman);
  EXPECT_EQ(s.hydro.z_top, 300.0);  // default: box.height
  EXPECT_EQ(s.hydro.grid_points, 120);
  const Scene t = parse_scene(to_toml(s), "again.toml");
  EXPECT_EQ(to_toml(t), to_toml(s));
}

TEST(HydroScene, CrossKeyChecks) {
  EXPECT_TRUE(errors_of(kScene).empty());
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.boundary_temperature", "0"}}), "hydro.boundary_temperature", "needed"));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.boundary_temperature", "-3"}}), "hydro.boundary_temperature", "out of range"));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.z_bottom", "400"}}), "hydro.z_bottom", "outside the box"));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.z_top", "500"}}), "hydro.z_top", "above the lid"));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.z_top", "20"}}), "hydro.z_top", "not above"));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.mass_above", "10"}}), "hydro.mass_above", "more grains"));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.boundary_file", "/nonexistent/md.h5"}}), "hydro.boundary_file", "missing"));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.linear_solver", "krylov"}}), "hydro.linear_solver", "kinsol"));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.backend", "petsc"}}), "hydro.backend", "allowed \"kinsol\" | \"snes\""));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.closure", "garzo_dufy"}}), "hydro.closure", "did you mean \"garzo_dufty\""));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.restitution_model", "cooling_run"}}), "hydro.cooling_file", "missing"));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.tolerance", "0"}}), "hydro.tolerance", "out of range"));
  EXPECT_TRUE(has_error(errors_of(kScene, {{"scene.geometry", "periodic_cube"}, {"run.duration", "1"}}), "scene.geometry", "gravity"));
  EXPECT_TRUE(errors_of(kScene, {{"scene.mode", "hybrid"}}).empty());  // the hydro scene runs as a hybrid too
  EXPECT_TRUE(has_error(errors_of(kScene, {{"hydro.grid_poins", "10"}}), "hydro.grid_poins", "did you mean \"hydro.grid_points\""));
}

TEST(HydroRun, BoundaryDataFromAParticleRun) {
  const fs::path dir = temp_dir();
  const std::string md = write_particle_run(dir);
  const BoundaryData b = boundary_from_file(md, 35.25);
  EXPECT_NEAR(b.temperature, 10.0 + 3.525, 1e-12);  // linear between bin centres
  // Mass above z0: bins are piecewise constant, the one holding z0 is cut at z0.
  double m = 0;
  for (int k = 0; k < 300; ++k) {
    const double zc = 0.5 + k, lo = std::max(zc - 0.5, 35.25), hi = zc + 0.5;
    if (hi > lo) m += 6.0 / std::numbers::pi * 0.01 * std::exp(-zc / 20.0) * (hi - lo);
  }
  EXPECT_NEAR(b.mass_above / m, 1.0, 1e-12);
  auto key_of = [&](double z0) {
    try {
      boundary_from_file(md, z0);
    } catch (const InputError& e) {
      return e.diagnostics().at(0).key + ": " + e.diagnostics().at(0).what;
    }
    return std::string("no error");
  };
  EXPECT_NE(key_of(0.1).find("outside the file's profile"), std::string::npos);
  EXPECT_NE(key_of(250.0).find("no temperature"), std::string::npos);
  EXPECT_EQ(key_of(0.1).rfind("hydro.boundary_file", 0), 0u);
  fs::remove_all(dir);
}

TEST(HydroScene, RelativePathsAreRelativeToTheSceneFile) {
  const fs::path dir = temp_dir();
  write_particle_run(dir);
  std::string text = kScene;
  text.replace(text.find("boundary_temperature = 30.0\nmass_above = 0.6\n"), std::string("boundary_temperature = 30.0\nmass_above = 0.6\n").size(),
               "boundary_file = \"md.h5\"\n");
  const Scene s = parse_scene(text, (dir / "s.toml").string());
  EXPECT_EQ(s.hydro.boundary_file, (dir / "md.h5").string());
  EXPECT_EQ(parse_scene(to_toml(s), "/elsewhere/resolved.toml").hydro.boundary_file, (dir / "md.h5").string());
  fs::remove_all(dir);
}

TEST(HydroRun, WritesTheProfilesAndTheConvergenceRecord) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol);
  const fs::path dir = temp_dir();
  const std::string md = write_particle_run(dir);
  const Scene s = parse_scene(kScene, "s.toml",
                              {{"hydro.boundary_file", "\"" + md + "\""}, {"hydro.boundary_temperature", "0"}, {"hydro.mass_above", "0"}});
  const std::string out = (dir / "hydro.h5").string();
  ASSERT_EQ(run_hydro(s, {out, true, true}), 0);
  H5Reader r(out);
  std::vector<std::size_t> dims;
  const std::vector<double> z = r.read_doubles("/profiles/z");
  const std::vector<double> nu = r.read_doubles("/profiles/nu", &dims);
  const std::vector<double> T = r.read_doubles("/profiles/T");
  ASSERT_EQ(dims.size(), 2u);
  EXPECT_EQ(dims[0], 1u);
  EXPECT_EQ(dims[1], 120u);
  EXPECT_NEAR(z.front(), 35.0, 1e-12);
  // The lid search stops at |ln(height / span)| <= 2 N^2 tol (N = 120, tol = 1e-12: 2.9e-8), so
  // within 7.6e-6 sigma of the lid over the 265 sigma span.
  EXPECT_NEAR(z.back(), 300.0, 1e-5);
  EXPECT_NEAR(T.front(), 13.5, 1e-9);  // the file's T at z0 = 35
  for (double x : nu) EXPECT_TRUE(std::isfinite(x) && x > 0);
  EXPECT_EQ(r.attribute_string("/run", "mode"), "hydro");
  EXPECT_EQ(r.attribute_int("/convergence", "converged"), 1);
  EXPECT_LE(r.attribute_double("/convergence", "final_residual"), 1e-12);
  EXPECT_FALSE(r.read_doubles("/convergence/residual").empty());
  EXPECT_EQ(r.attribute_string("/hydro", "boundary_source"), md);
  // Mass between z0 and the top equals the file's mass above z0 (trapezoid in the mass coordinate).
  const std::vector<double> xi = r.read_doubles("/profiles/xi");
  EXPECT_NEAR((xi.front() - xi.back()) / boundary_from_file(md, 35.0).mass_above, 1.0, 1e-12);
  fs::remove_all(dir);
}

// A backend this build lacks is a bad input naming hydro.backend, before any solving (nothing
// to check in a build with both).
TEST(HydroRun, ABackendNotBuiltIsAnInputError) {
  for (const char* name : {"kinsol", "snes"}) {
    const Scene s = parse_scene(kScene, "s.toml", {{"hydro.backend", name}});
    if (backend_available(hydro_setup(s).strategy.backend)) continue;
    const fs::path dir = temp_dir();
    try {
      run_hydro(s, {(dir / "x.h5").string(), true, true});
      ADD_FAILURE() << name << " ran though not built";
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostics().at(0).key, "hydro.backend") << e.what();
    }
    fs::remove_all(dir);
  }
}

TEST(HydroRun, AFailedSolveLeavesNoFile) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol);
  const fs::path dir = temp_dir();
  const std::string out = (dir / "fail.h5").string();
  const Scene s = parse_scene(kScene, "s.toml",
                              {{"hydro.max_iterations", "1"}, {"hydro.continuation", "none"}, {"hydro.fallback", "none"}});
  EXPECT_THROW(run_hydro(s, {out, true, true}), SolverError);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(dir)) ADD_FAILURE() << "left behind: " << entry.path();
  fs::remove_all(dir);
}

TEST(HydroRun, ClosePackingIsReportedNotWritten) {
  SHAKER_REQUIRE_BACKENDS(BackendKind::kinsol);
  const fs::path dir = temp_dir();
  const std::string out = (dir / "dense.h5").string();
  // A cold, heavy column with the Carnahan-Starling g0 would need nu > 0.64 at the bottom.
  const Scene s = parse_scene(kScene, "s.toml",
                              {{"hydro.boundary_temperature", "0.05"}, {"hydro.mass_above", "3.0"}, {"hydro.restitution_model", "value"},
                               {"hydro.restitution_value", "0.95"}});
  try {
    run_hydro(s, {out, true, true});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).key, "hydro.g0");
  }
  EXPECT_FALSE(fs::exists(out));
  // With the diverging g0 the same data are solvable and stay below close packing.
  const Scene d = parse_scene(kScene, "s.toml",
                              {{"hydro.boundary_temperature", "0.05"}, {"hydro.mass_above", "3.0"}, {"hydro.restitution_model", "value"},
                               {"hydro.restitution_value", "0.95"}, {"hydro.g0", "diverging"}});
  ASSERT_EQ(run_hydro(d, {out, true, true}), 0);
  H5Reader r(out);
  for (double x : r.read_doubles("/profiles/nu")) EXPECT_LT(x, 0.64);
  fs::remove_all(dir);
}
