// mode = "hydro" (see hydro_run.hpp): scene -> boundary data -> effective restitution -> steady
// column with its top at z_top -> checks -> HDF5 file (docs/hydro.md lists the layout).
#include "solvers/hydro_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/version.hpp"
#include "solvers/effective_restitution.hpp"

namespace shaker::hydro {

namespace {

std::string num(double x) { return format_number(x); }

ClosureParams closure_of(const HydroSection& h) {
  ClosureParams c;
  c.kind = h.closure == HydroSection::Closure::garzo_dufty ? ClosureKind::garzo_dufty : ClosureKind::jenkins_richman;
  c.g0 = h.g0 == HydroSection::G0::carnahan_starling ? G0Kind::carnahan_starling : G0Kind::diverging;
  c.theory = h.theory == HydroSection::Theory::enskog ? KineticTheory::enskog : KineticTheory::boltzmann;
  c.nu_max = h.max_volume_fraction;
  return c;
}

ContinuationKind continuation_of(HydroSection::Continuation c) {
  switch (c) {
    case HydroSection::Continuation::automatic: return ContinuationKind::automatic;
    case HydroSection::Continuation::none: return ContinuationKind::none;
    case HydroSection::Continuation::restitution: return ContinuationKind::restitution;
    case HydroSection::Continuation::mass: return ContinuationKind::mass;
  }
  return ContinuationKind::automatic;
}

// The boundary data should come from the same grains: say so when the particle run's scene differs.
void warn_if_other_grains(const Scene& scene, const std::string& path) {
  Scene other;
  try {
    H5Reader f(path);
    other = parse_scene(f.attribute_string("/scene", "toml"), path + ":/scene");
  } catch (const std::exception&) {
    return;  // no readable scene in the file: nothing to compare
  }
  const GrainsSection &a = scene.grains, &b = other.grains;
  std::string diff;
  auto cmp = [&](const char* key, double x, double y) {
    if (x != y) diff += std::string(diff.empty() ? "" : ", ") + key + " " + num(y) + " (scene: " + num(x) + ")";
  };
  cmp("grains.restitution", a.restitution, b.restitution);
  cmp("grains.friction", a.friction, b.friction);
  cmp("grains.tangential_restitution", a.tangential_restitution, b.tangential_restitution);
  cmp("grains.diameter", a.diameter, b.diameter);
  cmp("scene.gravity", scene.scene.gravity, other.scene.gravity);
  if (a.restitution_law != b.restitution_law) diff += std::string(diff.empty() ? "" : ", ") + "grains.restitution_law";
  if (!diff.empty())
    std::fprintf(stderr, "warning: %s was run with other grains: %s\n", path.c_str(), diff.c_str());
}

}  // namespace

BoundaryData boundary_from_file(const std::string& path, double z0) {
  const std::string key = "hydro.boundary_file";
  H5Reader f(path);
  auto bad = [&](const std::string& what) { throw InputError(path, key, what); };
  for (const char* name : {"/profiles/z", "/profiles/nu", "/profiles/T"})
    if (!f.has(name)) bad(std::string("no ") + name + " (allowed: the output of an md run of a vibrated_bed scene)");
  const std::vector<double> z = f.read_doubles("/profiles/z");
  std::vector<std::size_t> dn, dt;
  const std::vector<double> nu = f.read_doubles("/profiles/nu", &dn);
  const std::vector<double> T = f.read_doubles("/profiles/T", &dt);
  const std::size_t nz = z.size();
  if (nz < 2 || dn.size() != 2 || dn != dt || dn[1] != nz) bad("/profiles/nu and /profiles/T are not [phases, bins] over /profiles/z");
  const std::size_t np = dn[0];
  const double h = z[1] - z[0];
  if (!(h > 0.0)) bad("/profiles/z is not increasing");
  // Time averages: the mean over the sampled phases (empty slabs have nu = 0 and T = NaN).
  std::vector<double> nu_m(nz, 0.0), T_m(nz, NAN), spread(nz, 0.0);
  for (std::size_t k = 0; k < nz; ++k) {
    double sn = 0, sT = 0, lo = INFINITY, hi = -INFINITY;
    std::size_t cn = 0, cT = 0;
    for (std::size_t p = 0; p < np; ++p) {
      const double a = nu[p * nz + k], b = T[p * nz + k];
      if (std::isfinite(a)) {
        sn += a;
        ++cn;
      }
      if (std::isfinite(b)) {
        sT += b;
        ++cT;
        lo = std::min(lo, b);
        hi = std::max(hi, b);
      }
    }
    nu_m[k] = cn ? sn / static_cast<double>(cn) : 0.0;
    if (cT == np && cT > 0) {
      T_m[k] = sT / static_cast<double>(cT);
      spread[k] = (hi - lo) / T_m[k];
    }
  }
  const double zmax = z.back() + 0.5 * h;
  if (!(z0 >= z.front() && z0 <= z.back()))
    bad("hydro.z_bottom = " + num(z0) + " is outside the file's profile (allowed " + num(z.front()) + " <= z_bottom <= " +
        num(z.back()) + ", the bin centres)");
  std::size_t k = static_cast<std::size_t>(std::floor((z0 - z.front()) / h));
  if (k + 1 >= nz) k = nz - 2;
  const double w = (z0 - z[k]) / h;
  const double T0 = (1.0 - w) * T_m[k] + w * T_m[k + 1];
  if (!std::isfinite(T0) || !(T0 > 0.0))
    bad("no temperature at z_bottom = " + num(z0) + " (empty slabs in some phase; allowed a height where every sampled phase has grains)");
  double mass = 0.0;
  for (std::size_t j = 0; j < nz; ++j) {
    const double a = std::max(z[j] - 0.5 * h, z0), b = std::min(z[j] + 0.5 * h, zmax);
    if (b > a) mass += 6.0 * nu_m[j] / 3.14159265358979323846 * (b - a);
  }
  if (!(mass > 0.0)) bad("no grains above z_bottom = " + num(z0));
  BoundaryData out;
  out.z0 = z0;
  out.temperature = T0;
  out.mass_above = mass;
  out.source = path;
  const double sp = std::max(spread[k], spread[k + 1]);
  if (sp > 0.1)
    std::fprintf(stderr, "warning: %s: T varies by %.0f%% over the cycle at z = %g: z_bottom is not in the steady region\n",
                 path.c_str(), 100.0 * sp, z0);
  return out;
}

HydroSetup hydro_setup(const Scene& scene) {
  const HydroSection& h = scene.hydro;
  HydroSetup s;
  if (h.boundary_file.empty()) {
    s.boundary = {h.z_bottom, h.boundary_temperature, h.mass_above, "scene"};
  } else {
    s.boundary = boundary_from_file(h.boundary_file, h.z_bottom);
    warn_if_other_grains(scene, h.boundary_file);
  }
  ClosureParams c = closure_of(h);
  switch (h.restitution_model) {
    case HydroSection::RestitutionModel::walton_average: {
      const WaltonAverage a = walton_effective_restitution(scene.collision(), s.boundary.temperature);
      s.effective_restitution = a.restitution;
      s.restitution_note = "Walton rule (e0 = " + num(scene.grains.restitution) + ", " + to_string(scene.grains.restitution_law) +
                           ", mu = " + num(scene.grains.friction) + ", beta0 = " + num(scene.grains.tangential_restitution) +
                           ") averaged at T = " + num(s.boundary.temperature) + ", T_rot/T_tr = " + num(a.rotational_ratio);
      break;
    }
    case HydroSection::RestitutionModel::normal:
      s.effective_restitution = scene.grains.restitution;
      s.restitution_note = "grains.restitution (friction ignored)";
      break;
    case HydroSection::RestitutionModel::value:
      s.effective_restitution = h.restitution_value;
      s.restitution_note = "hydro.restitution_value";
      break;
    case HydroSection::RestitutionModel::cooling_run: {
      const CoolingCalibration cal = restitution_from_cooling_run(h.cooling_file);
      s.effective_restitution = cal.restitution;
      s.restitution_note = "Haff fit of " + h.cooling_file + " (t0 = " + num(cal.t0) + " tau0 from t = " + num(cal.fit_from) +
                           ", " + std::to_string(cal.points) + " points)";
      break;
    }
  }
  if (!(s.effective_restitution > 0.0 && s.effective_restitution <= 1.0))
    throw InputError(scene.file, "hydro.restitution_model",
                     "effective restitution out of range (got " + num(s.effective_restitution) + " from " + s.restitution_note +
                         ", allowed 0 < e <= 1)");
  c.restitution = s.effective_restitution;
  // The dilute top of the column needs kappa* > mu* for a heat-flux-free boundary (section 5 of
  // docs/hydro.md); Garzo-Dufty's first-Sonine coefficients cross below e of about 0.18.
  if (c.kind == ClosureKind::garzo_dufty) {
    const ReducedCoefficients r = dilute_coefficients(c);
    if (!(r.kappa_star > r.mu_star)) {
      ClosureParams b = c;
      double lo = 0.0, hi = 1.0;  // kappa* - mu* < 0 at lo, > 0 at hi
      for (int it = 0; it < 60; ++it) {
        b.restitution = 0.5 * (lo + hi);
        const ReducedCoefficients m = dilute_coefficients(b);
        (m.kappa_star > m.mu_star ? hi : lo) = b.restitution;
      }
      throw InputError(scene.file, "hydro.restitution_model",
                       "effective restitution outside the Garzo-Dufty closure's range (got e = " + num(c.restitution) + " from " +
                           s.restitution_note + ": its dilute kappa* <= mu*, so no column can have zero heat flux at the top; "
                           "allowed e > " + num(hi) + ", or closure = \"jenkins_richman\")");
    }
  }
  // The mass must fit between z0 and z_top below close packing.
  const double fits = 6.0 / 3.14159265358979323846 * h.max_volume_fraction * (h.z_top - s.boundary.z0);
  if (s.boundary.mass_above > fits)
    throw InputError(scene.file, h.boundary_file.empty() ? "hydro.mass_above" : "hydro.z_top",
                     "the mass above z0 does not fit below z_top (given " + num(s.boundary.mass_above) + " grains per sigma^2 between " +
                         num(s.boundary.z0) + " and " + num(h.z_top) + ", allowed at most " + num(fits) +
                         " = n at max_volume_fraction times the height)");
  s.model.closure = c;
  s.model.mass = s.boundary.mass_above;
  s.model.bottom_temperature = s.boundary.temperature;
  s.model.z_bottom = s.boundary.z0;
  s.model.points = static_cast<int>(h.grid_points);
  s.z_top = h.z_top;
  s.strategy.backend = h.backend == HydroSection::Backend::kinsol ? BackendKind::kinsol : BackendKind::snes;
  s.strategy.newton.tolerance = h.tolerance;
  s.strategy.newton.max_iterations = static_cast<int>(h.max_iterations);
  s.strategy.newton.linear =
      h.linear_solver == HydroSection::LinearSolver::direct ? LinearSolverKind::direct : LinearSolverKind::krylov;
  s.strategy.continuation = continuation_of(h.continuation);
  s.strategy.pseudo_transient = h.fallback == HydroSection::Fallback::pseudo_transient;
  s.strategy.max_pseudo_steps = static_cast<int>(h.max_pseudo_steps);
  if (!backend_available(s.strategy.backend))
    throw InputError(scene.file, "hydro.backend",
                     std::string("not part of this build (given \"") + to_string(s.strategy.backend) +
                         "\", allowed: a backend enabled at configure time, SHAKER_WITH_SUNDIALS / SHAKER_WITH_PETSC)");
  return s;
}

int run_hydro(const Scene& scene, const HydroOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  const HydroSetup setup = hydro_setup(scene);
  const LidSolution sol = solve_to_lid(setup.model, setup.z_top, setup.strategy);
  const SteadyModel model(sol.params);
  const Profile pr = model.profile(sol.u);

  // A converged profile must still be a physical one, and never reaches the file with NaNs.
  const HydroSection& h = scene.hydro;
  for (std::size_t i = 0; i < pr.nu.size(); ++i) {
    if (pr.nu[i] > h.max_volume_fraction)
      throw InputError(scene.file, "hydro.g0",
                       "the boundary data need nu = " + num(pr.nu[i]) + " at z = " + num(pr.z[i]) + ", above close packing (allowed nu <= "
                       "hydro.max_volume_fraction = " + num(h.max_volume_fraction) + "; use g0 = \"diverging\", a hotter or lighter "
                       "boundary, or a higher z_bottom)");
  }
  for (const auto* v : {&pr.z, &pr.xi, &pr.nu, &pr.T, &pr.p, &pr.q, &pr.kappa, &pr.mu, &pr.cooling, &pr.knudsen, &pr.mean_free_path})
    for (double x : *v)
      if (!std::isfinite(x)) throw std::runtime_error("hydro: the converged profile has non-finite values (not written)");

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  H5Writer w(opt.output, opt.overwrite);
  w.attribute("/scene", "toml", to_toml(scene));
  w.attribute("/run", "mode", std::string("hydro"));
  w.attribute("/run", "geometry", std::string(to_string(scene.scene.geometry)));
  w.attribute("/run", "version", version());
  w.attribute("/run", "seed", static_cast<std::int64_t>(scene.scene.seed));
  w.attribute("/run", "wall_seconds", wall);
  w.attribute("/run", "grains", static_cast<std::int64_t>(scene.grains.count));
  const std::size_t nz = pr.z.size();
  w.write("/profiles/z", pr.z);
  w.write("/profiles/nu", pr.nu, {1, nz});
  w.write("/profiles/T", pr.T, {1, nz});
  w.write("/profiles/xi", pr.xi);
  w.write("/profiles/p", pr.p);
  w.write("/profiles/q", pr.q);
  w.write("/profiles/kappa", pr.kappa);
  w.write("/profiles/mu", pr.mu);
  w.write("/profiles/cooling", pr.cooling);
  w.write("/profiles/knudsen", pr.knudsen);
  w.write("/profiles/mean_free_path", pr.mean_free_path);
  w.attribute("/hydro", "closure", std::string(to_string(h.closure)));
  w.attribute("/hydro", "g0", std::string(to_string(h.g0)));
  w.attribute("/hydro", "theory", std::string(to_string(h.theory)));
  w.attribute("/hydro", "restitution_model", std::string(to_string(h.restitution_model)));
  w.attribute("/hydro", "effective_restitution", setup.effective_restitution);
  w.attribute("/hydro", "restitution_note", setup.restitution_note);
  w.attribute("/hydro", "boundary_source", setup.boundary.source);
  w.attribute("/hydro", "z_bottom", setup.boundary.z0);
  w.attribute("/hydro", "boundary_temperature", setup.boundary.temperature);
  w.attribute("/hydro", "mass_above", setup.boundary.mass_above);
  w.attribute("/hydro", "z_top", setup.z_top);
  w.attribute("/hydro", "z_top_solution", pr.z_top);
  w.attribute("/hydro", "top_at_lid", static_cast<std::int64_t>(sol.at_lid ? 1 : 0));
  w.attribute("/hydro", "top_load", sol.params.top_load);
  w.attribute("/hydro", "bottom_heat_flux", pr.bottom_heat_flux);
  const SolveRecord& rec = sol.record;
  w.write("/convergence/residual", rec.residuals);
  w.write("/convergence/stage", rec.stage_of);
  std::string stages;
  for (std::size_t k = 0; k < rec.stage_names.size(); ++k)
    stages += (k ? "; " : "") + std::to_string(k) + ": " + rec.stage_names[k];
  w.attribute("/convergence", "stages", stages);
  w.attribute("/convergence", "backend", std::string(to_string(h.backend)));
  w.attribute("/convergence", "linear_solver", std::string(to_string(h.linear_solver)));
  w.attribute("/convergence", "tolerance", h.tolerance);
  w.attribute("/convergence", "converged", static_cast<std::int64_t>(1));
  w.attribute("/convergence", "final_stage", rec.stage);
  w.attribute("/convergence", "final_residual", rec.residual);
  w.attribute("/convergence", "newton_iterations", static_cast<std::int64_t>(rec.newton_iterations));
  w.attribute("/convergence", "solves", static_cast<std::int64_t>(rec.solves));
  w.attribute("/convergence", "lid_iterations", static_cast<std::int64_t>(rec.lid_iterations));
  w.commit();
  if (!opt.quiet) {
    std::fprintf(stderr,
                 "hydro: converged (%s, %s closure, e_eff = %.4f): %d Newton iterations in %d solves, residual %.1e; "
                 "z = %.1f..%.1f, q(z0) = %.4g; wrote %s\n",
                 to_string(h.backend), to_string(h.closure), setup.effective_restitution, rec.newton_iterations, rec.solves,
                 rec.residual, pr.z.front(), pr.z_top, pr.bottom_heat_flux, opt.output.c_str());
  }
  return 0;
}

}  // namespace shaker::hydro
