// The paper's reference case in `dsmc` mode (Enskog) beside the pure-MD reference, on one scene:
// both solvers run the driver's schedule (transient cycles, then snapshots at the sampled phases
// into core's ProfileSampler), and the program prints the speed-against-accuracy table of
// docs/dsmc_results.md §4: profiles at a few heights, gamma4 averaged over the steady region, wall times.
// Not a test (its output is a measurement, not a pass/fail): run it by hand.

// Usage: dsmc_reference_case SCENE.toml [OUT_PREFIX] [--set KEY=VALUE]... [--dsmc KEY=VALUE]...
//   --dsmc keys: collision=boltzmann|enskog, time_step (periods), cell_height, cell_width (sigma),
//   subcell_simulators, weight. Writes OUT_PREFIX_md.h5 and OUT_PREFIX_dsmc.h5 (/profiles as the
//   driver writes them) when OUT_PREFIX is given.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "core/hdf5_file.hpp"
#include "core/profile_sampler.hpp"
#include "core/scene.hpp"
#include "coupling/driver.hpp"
#include "coupling/dsmc_setup.hpp"
#include "coupling/md_setup.hpp"
#include "md/simulation.hpp"

using namespace shaker;

namespace {


struct Outcome {
  Profiles prof;
  double wall = 0;
  double events = 0;
  std::vector<double> ncoll;  // collisions per grain per cycle by bin
};

template <class Sim>
Outcome run(const Scene& s, Sim& sim, double period, double collision_weight) {
  ProfileSampler sampler(profile_grid(s));
  const auto& grid = sampler.grid();
  std::vector<double> counts(static_cast<std::size_t>(grid.nz), 0.0);
  bool sampling = false;
  sim.set_collision_observer([&](double z) {
    if (!sampling) return;
    const auto k = static_cast<long>(std::floor((z - grid.z_min) / grid.bin_height));
    if (k >= 0 && k < grid.nz) counts[static_cast<std::size_t>(k)] += collision_weight;
  });
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t tc = s.run.transient_cycles, sc = s.run.sample_cycles;
  sim.advance_to(static_cast<double>(tc) * period);
  sampling = true;
  for (std::int64_t c = tc; c < tc + sc; ++c) {
    for (std::size_t ph = 0; ph < s.sampling.phases.size(); ++ph) {
      sim.advance_to((static_cast<double>(c) + s.sampling.phases[ph]) * period);
      sampler.add_snapshot(static_cast<int>(ph), static_cast<int>((c - tc) / s.run.block_cycles), sim.grains());
    }
  }
  sim.advance_to(static_cast<double>(tc + sc) * period);
  Outcome o;
  o.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.events = static_cast<double>(sim.counters().events);
  o.prof = sampler.finish();
  o.prof.phase = s.sampling.phases;
  const auto np = static_cast<std::size_t>(grid.nphases), nz = static_cast<std::size_t>(grid.nz);
  o.ncoll.assign(nz, NAN);
  for (std::size_t k = 0; k < nz; ++k) {
    double nu = 0;
    for (std::size_t p = 0; p < np; ++p) nu += o.prof.nu[p * nz + k] / static_cast<double>(np);
    const double grains = nu * grid.area * grid.bin_height / (std::numbers::pi / 6.0);
    if (grains > 0) o.ncoll[k] = 2.0 * counts[k] / (grains * static_cast<double>(sc));
  }
  return o;
}

void write(const std::string& path, const Scene& s, const std::string& toml, const std::string& mode,
           const Outcome& o) {
  H5Writer w(path, true);
  w.attribute("/scene", "toml", toml);
  w.attribute("/run", "mode", mode);
  w.attribute("/run", "wall_seconds", o.wall);
  w.attribute("/run", "events", static_cast<std::int64_t>(o.events));
  w.attribute("/run", "grains", static_cast<std::int64_t>(s.grains.count));
  const auto np = o.prof.phase.size(), nz = o.prof.z.size();
  const std::vector<std::size_t> d2{np, nz};
  w.write("/profiles/z", o.prof.z);
  w.write("/profiles/phase", o.prof.phase);
  w.write("/profiles/nu", o.prof.nu, d2);
  w.write("/profiles/T", o.prof.T, d2);
  w.write("/profiles/Tx", o.prof.Tx, d2);
  w.write("/profiles/Tz", o.prof.Tz, d2);
  w.write("/profiles/gamma3", o.prof.gamma3, d2);
  w.write("/profiles/gamma4", o.prof.gamma4, d2);
  w.write("/profiles/nu_err", o.prof.nu_err, d2);
  w.write("/profiles/T_err", o.prof.T_err, d2);
  w.write("/profiles/Tx_err", o.prof.Tx_err, d2);
  w.write("/profiles/Tz_err", o.prof.Tz_err, d2);
  w.write("/profiles/gamma3_err", o.prof.gamma3_err, d2);
  w.write("/profiles/gamma4_err", o.prof.gamma4_err, d2);
  w.write("/profiles/ncoll", o.ncoll);
  w.write("/vdf/c_edges", o.prof.c_edges);
  w.write("/vdf/counts", o.prof.vdf_counts, {np, nz, o.prof.c_edges.size() - 1});
  w.commit();
}

// Phase average of a field at bin k, with the standard error of that average.
void phase_mean(const std::vector<double>& f, const std::vector<double>& fe, std::size_t np, std::size_t nz,
                std::size_t k, double& m, double& e) {
  m = 0;
  e = 0;
  for (std::size_t p = 0; p < np; ++p) {
    m += f[p * nz + k] / static_cast<double>(np);
    e += fe[p * nz + k] * fe[p * nz + k] / static_cast<double>(np * np);
  }
  e = std::sqrt(e);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: dsmc_reference_case SCENE.toml [OUT_PREFIX] [--set K=V]... [--dsmc K=V]...\n");
    return 2;
  }
  std::vector<Override> over;
  DsmcSection knobs;
  knobs.collision = DsmcSection::Collision::enskog;
  std::string prefix;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--set" && i + 1 < argc) {
      over.push_back(parse_override(argv[++i]));
    } else if (a == "--dsmc" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
      if (k == "collision") knobs.collision = v == "boltzmann" ? DsmcSection::Collision::boltzmann : DsmcSection::Collision::enskog;
      else if (k == "time_step") knobs.time_step = std::atof(v.c_str());
      else if (k == "cell_height") knobs.cell_height = std::atof(v.c_str());
      else if (k == "cell_width") knobs.cell_width = std::atof(v.c_str());
      else if (k == "subcell_simulators") knobs.subcell_simulators = std::atof(v.c_str());
      else if (k == "weight") knobs.weight = std::atof(v.c_str());
      else { std::fprintf(stderr, "unknown --dsmc key %s\n", k.c_str()); return 2; }
    } else {
      prefix = a;
    }
  }
  const Scene s = load_scene(argv[1], over);
  const std::string toml = to_toml(s);
  const md::MDParams mp = md_params(s);
  const double period = 2.0 * std::numbers::pi / mp.plate.omega;

  Outcome md_out, ds_out;
  kinetic::Counters dc;
  {
    md::Simulation sim(mp, md_initial_state(s, mp));
    md_out = run(s, sim, period, 1.0);
  }
  {
    Scene sd = s;
    sd.dsmc = knobs;  // the --dsmc knobs (Enskog unless told) replace the scene's [dsmc]
    const kinetic::DsmcParams dp = dsmc_params(sd);
    kinetic::Simulation sim(dp, dsmc_initial_state(s, dp));
    ds_out = run(s, sim, period, dp.weight);
    dc = sim.counters();
    const auto& pt = sim.phase_times();
    std::printf("DSMC %s: dt = %.4g periods, cells %g (width, 0 = layer) x %g sigma; phases: flight %.2f s, "
                "sort %.2f s, collide %.2f s; coarse dt %.3f, coarse height %.3f of simulator-steps; "
                "majorant misses %llu, g0 capped %llu\n",
                knobs.collision == DsmcSection::Collision::enskog ? "enskog" : "boltzmann",
                dp.time_step / period, dp.cell_width, dp.cell_height, pt.flight, pt.sort, pt.collide,
                static_cast<double>(dc.coarse_dt_moves) / static_cast<double>(dc.moves),
                static_cast<double>(dc.coarse_height_moves) / static_cast<double>(dc.moves),
                static_cast<unsigned long long>(dc.majorant_misses), static_cast<unsigned long long>(dc.chi_capped));
  }
  if (!prefix.empty()) {
    write(prefix + "_md.h5", s, toml, "md", md_out);
    write(prefix + "_dsmc.h5", s, toml, "dsmc", ds_out);
  }
  const auto np = md_out.prof.phase.size(), nz = md_out.prof.z.size();
  std::printf("\n| z (sigma) | nu MD | nu DSMC | T MD | T DSMC | Tz/Tx MD | Tz/Tx DSMC | gamma4 MD | gamma4 DSMC | N_coll MD | N_coll DSMC |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (double zq : {5.5, 10.5, 15.5, 20.5, 30.5, 40.5, 60.5, 80.5, 100.5}) {
    std::size_t k = 0;
    while (k + 1 < nz && md_out.prof.z[k] < zq) ++k;
    double a, ae, b, be, ta, tae, tb, tbe, xa, xae, xb, xbe, za, zae, zb, zbe, ga, gae, gb, gbe;
    phase_mean(md_out.prof.nu, md_out.prof.nu_err, np, nz, k, a, ae);
    phase_mean(ds_out.prof.nu, ds_out.prof.nu_err, np, nz, k, b, be);
    phase_mean(md_out.prof.T, md_out.prof.T_err, np, nz, k, ta, tae);
    phase_mean(ds_out.prof.T, ds_out.prof.T_err, np, nz, k, tb, tbe);
    phase_mean(md_out.prof.Tx, md_out.prof.Tx_err, np, nz, k, xa, xae);
    phase_mean(ds_out.prof.Tx, ds_out.prof.Tx_err, np, nz, k, xb, xbe);
    phase_mean(md_out.prof.Tz, md_out.prof.Tz_err, np, nz, k, za, zae);
    phase_mean(ds_out.prof.Tz, ds_out.prof.Tz_err, np, nz, k, zb, zbe);
    phase_mean(md_out.prof.gamma4, md_out.prof.gamma4_err, np, nz, k, ga, gae);
    phase_mean(ds_out.prof.gamma4, ds_out.prof.gamma4_err, np, nz, k, gb, gbe);
    std::printf("| %.1f | %.2e ± %.1e | %.2e ± %.1e | %.2f ± %.2f | %.2f ± %.2f | %.2f | %.2f | %.3f ± %.3f | %.3f ± %.3f | %.2f | %.2f |\n",
                md_out.prof.z[k], a, ae, b, be, ta, tae, tb, tbe, za / xa, zb / xb, ga, gae, gb, gbe, md_out.ncoll[k],
                ds_out.ncoll[k]);
  }
  // gamma4 over the steady region: z >= 35 sigma (the paper's steady region, section III) up to
  // where the time-averaged nu of MD falls below 1e-5; bins weighted by 1/err^2.
  auto steady_gamma4 = [&](const Outcome& o, double& m, double& e) {
    double sw = 0, acc = 0;
    for (std::size_t k = 0; k < nz; ++k) {
      if (md_out.prof.z[k] < 35.0) continue;
      double nu, nue, g, ge;
      phase_mean(md_out.prof.nu, md_out.prof.nu_err, np, nz, k, nu, nue);
      if (!(nu > 1e-5)) continue;
      phase_mean(o.prof.gamma4, o.prof.gamma4_err, np, nz, k, g, ge);
      if (!std::isfinite(g) || !std::isfinite(ge) || ge <= 0) continue;
      sw += 1.0 / (ge * ge);
      acc += g / (ge * ge);
    }
    m = acc / sw;
    e = 1.0 / std::sqrt(sw);
  };
  double gm, gme, gd, gde;
  steady_gamma4(md_out, gm, gme);
  steady_gamma4(ds_out, gd, gde);
  std::printf("\nsteady region (z >= 35): gamma4 MD %.3f ± %.3f, DSMC %.3f ± %.3f\n", gm, gme, gd, gde);
  std::printf("wall: MD %.1f s (%.3g events), DSMC %.1f s (%.3g simulator moves, %.3g collisions)\n", md_out.wall,
              md_out.events, ds_out.wall, static_cast<double>(dc.moves), static_cast<double>(dc.grain_collisions));
  return 0;
}
