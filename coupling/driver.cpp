// The run driver: a fixed schedule of stops (sample phases, energy points, cycle boundaries),
// the solver (MD or DSMC, through a small traits struct) advanced from stop to stop, measurements taken at stops, checkpoints at cycle
// boundaries, and the result written atomically at the end.
#include "coupling/driver.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <type_traits>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/lateral_map.hpp"
#include "core/phase_space.hpp"
#include "core/profile_sampler.hpp"
#include "core/progress.hpp"
#include "core/version.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/dsmc_setup.hpp"
#include "coupling/hybrid.hpp"
#include "coupling/hybrid_setup.hpp"
#include "coupling/md_setup.hpp"
#include "solvers/hydro_run.hpp"

namespace shaker {

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

struct Stop {
  double time;             // internal units
  std::int64_t cycle;      // vibrated_bed: cycle index; periodic_cube: point index
  int phase = -1;          // index of a sampled phase, or -1
  bool energy = false;     // record the energy budget
  bool boundary = false;   // start of a cycle (checkpoint opportunity)
};

// The whole schedule of a run, computed from the scene alone (so resume rebuilds it identically).
std::vector<Stop> make_schedule(const Scene& s, double plate_omega, double cube_omega0) {
  std::vector<Stop> out;
  if (s.scene.geometry == GeometryKind::vibrated_bed) {
    const double period = 2.0 * std::numbers::pi / plate_omega;
    const std::int64_t cycles = s.run.transient_cycles + s.run.sample_cycles;
    const auto ne = s.sampling.energy_points_per_cycle;
    for (std::int64_t c = 0; c < cycles; ++c) {
      // Fractions of the cycle at which something happens, merged.
      std::vector<Stop> in_cycle;
      in_cycle.push_back({0.0, c, -1, false, true});
      for (std::int64_t k = 0; k < ne; ++k) {
        in_cycle.push_back({static_cast<double>(k) / static_cast<double>(ne), c, -1, true, false});
      }
      if (c >= s.run.transient_cycles) {
        for (std::size_t i = 0; i < s.sampling.phases.size(); ++i)
          in_cycle.push_back({s.sampling.phases[i], c, static_cast<int>(i), false, false});
      }
      std::stable_sort(in_cycle.begin(), in_cycle.end(), [](const Stop& a, const Stop& b) { return a.time < b.time; });
      for (const Stop& x : in_cycle) {
        if (!out.empty() && out.back().cycle == c && std::abs(out.back().time - (static_cast<double>(c) + x.time) * period) < 1e-12 * period) {
          Stop& y = out.back();
          y.energy |= x.energy;
          y.boundary |= x.boundary;
          if (x.phase >= 0) y.phase = x.phase;
        } else {
          Stop z = x;
          z.time = (static_cast<double>(c) + x.time) * period;
          out.push_back(z);
        }
      }
    }
    out.push_back({static_cast<double>(cycles) * period, cycles, -1, true, true});
  } else {
    const auto np = s.sampling.timeseries_points;
    for (std::int64_t k = 0; k < np; ++k) {
      const double tau = s.run.duration * static_cast<double>(k) / static_cast<double>(np - 1);
      out.push_back({tau / cube_omega0, k, -1, true, k % std::max<std::int64_t>(1, np / 10) == 0});
    }
  }
  return out;
}


// What the driver needs of a solver beyond the shared interface of md::Simulation and
// kinetic::Simulation (advance_to, grains, budget, counters, energies, collision observer,
// export_state): its parameters, initial state, cube time scale, checkpoint state and the
// solver-specific /run attributes.
struct MdSolver {
  using Simulation = md::Simulation;
  using Params = md::MDParams;
  using State = md::MDState;
  static Params params(const Scene& s) { return md_params(s); }
  static double cube_omega0(const Scene& s) { return cube_collision_frequency(s); }
  static State initial_state(const Scene& s, const Params& p) { return md_initial_state(s, p); }
  static const char* tag() { return "md"; }
  static State& state_of(Checkpoint& cp) { return cp.state; }
  static void write_counters(H5Writer& w, const md::Counters& c) {
    w.attribute("/run", "events", static_cast<std::int64_t>(c.events));
    w.attribute("/run", "collisions", static_cast<std::int64_t>(c.grain_collisions));
    w.attribute("/run", "plate_collisions", static_cast<std::int64_t>(c.plate_collisions));
    w.attribute("/run", "lid_collisions", static_cast<std::int64_t>(c.lid_collisions));
    w.attribute("/run", "cell_crossings", static_cast<std::int64_t>(c.cell_crossings));
    w.attribute("/run", "tc_elastic", static_cast<std::int64_t>(c.tc_elastic));
    w.attribute("/run", "rest_starts", static_cast<std::int64_t>(c.rest_starts));
    w.attribute("/run", "repairs", static_cast<std::int64_t>(c.repairs));
  }
};

struct DsmcSolver {
  using Simulation = kinetic::Simulation;
  using Params = kinetic::DsmcParams;
  using State = kinetic::DsmcState;
  static Params params(const Scene& s) { return dsmc_params(s); }
  static double cube_omega0(const Scene& s) { return dsmc_cube_collision_frequency(s); }
  static State initial_state(const Scene& s, const Params& p) { return dsmc_initial_state(s, p); }
  static const char* tag() { return "dsmc"; }
  static State& state_of(Checkpoint& cp) { return cp.dsmc_state; }
  // Weight 1 (scene_check): simulator events are grain events. docs/output.md lists the meanings.
  static void write_counters(H5Writer& w, const kinetic::Counters& c) {
    auto put = [&](const char* name, std::uint64_t x) { w.attribute("/run", name, static_cast<std::int64_t>(x)); };
    put("events", c.events);
    put("collisions", c.grain_collisions);
    put("plate_collisions", c.plate_collisions);
    put("lid_collisions", c.lid_collisions);
    put("rest_starts", c.rest_starts);
    put("steps", c.steps);
    put("moves", c.moves);
    put("candidates", c.candidates);
    put("majorant_misses", c.majorant_misses);
    put("subcell_partners", c.subcell_partners);
    put("chi_capped", c.chi_capped);
    put("impact_caps", c.impact_caps);
    put("coarse_dt_moves", c.coarse_dt_moves);
    put("coarse_height_moves", c.coarse_height_moves);
    put("coarse_width_moves", c.coarse_width_moves);
  }
};

// MD near the plate, DSMC above (coupling/hybrid.hpp); its setup in coupling/hybrid_setup.hpp.
struct HybridSolver {
  using Simulation = hybrid::Simulation;
  using Params = hybrid::HybridParams;
  using State = hybrid::HybridState;
  static Params params(const Scene& s) { return hybrid_params(s); }
  static double cube_omega0(const Scene& s) { return cube_collision_frequency(s); }  // (no cube hybrid)
  static State initial_state(const Scene& s, const Params& p) { return hybrid_initial_state(s, p); }
  static const char* tag() { return "hybrid"; }
  static State& state_of(Checkpoint& cp) { return cp.hybrid_state; }
  static void write_counters(H5Writer& w, const hybrid::Counters& c) {
    auto put = [&](const char* name, std::uint64_t x) { w.attribute("/run", name, static_cast<std::int64_t>(x)); };
    put("events", c.events);
    put("collisions", c.grain_collisions);  // MD + DSMC + the band's MD-DSMC collisions
    put("md_events", c.md.events);
    put("md_collisions", c.md.grain_collisions);
    put("plate_collisions", c.md.plate_collisions + c.dsmc.plate_collisions);
    put("lid_collisions", c.md.lid_collisions + c.dsmc.lid_collisions);
    put("cell_crossings", c.md.cell_crossings);
    put("tc_elastic", c.md.tc_elastic);
    put("rest_starts", c.md.rest_starts + c.dsmc.rest_starts);
    put("repairs", c.md.repairs);
    put("dsmc_events", c.dsmc.events);
    put("dsmc_collisions", c.dsmc.grain_collisions);
    put("dsmc_steps", c.dsmc.steps);
    put("majorant_misses", c.dsmc.majorant_misses);
    put("band_exchanges", c.band.exchanges);
    put("band_to_dsmc", c.band.to_dsmc);
    put("band_to_md", c.band.to_md);
    put("band_cross_collisions", c.band.cross_collisions);
    put("band_cross_candidates", c.band.cross_candidates);
    put("band_displaced", c.band.displaced);
    put("band_refused", c.band.refused);
  }
};

template <class Solver>
class Run {
 public:
  Run(Scene scene, std::string scene_toml, const RunOptions& opt)
      : scene_(std::move(scene)), scene_toml_(std::move(scene_toml)), opt_(opt), params_(Solver::params(scene_)),
        bed_(scene_.scene.geometry == GeometryKind::vibrated_bed),
        omega0_(bed_ ? 1.0 : Solver::cube_omega0(scene_)),
        schedule_(make_schedule(scene_, md_params(scene_).plate.omega, omega0_)), sampler_(profile_grid(scene_)) {
    record_.output_path = opt.output;
    record_.overwrite = opt.overwrite;
    record_.ncoll_counts.assign(static_cast<std::size_t>(sampler_.grid().nz), 0);
    const ProfileGrid& g = sampler_.grid();
    phase_space_ = {g.z_min, g.bin_height, g.nz, g.nphases, static_cast<int>(scene_.sampling.phase_space_bins),
                    scene_.sampling.phase_space_vmax};
    if (bed_) {
      record_.series[kVzCounts].assign(phase_space_.size(), 0.0);
      record_.series[kVxCounts].assign(phase_space_.size(), 0.0);
      lateral_ = LateralGrid::make(scene_.box.width, scene_.sampling.lateral_column_width,
                                   scene_.sampling.lateral_bands, g.nphases);
      for (const char* k : kLatSeries) record_.series[k].assign(lateral_.size(), 0.0);
    }
    if constexpr (kHybrid) owner_samplers_.assign(2, ProfileSampler(profile_grid(scene_)));
  }

  void start_fresh() {
    sim_ = std::make_unique<typename Solver::Simulation>(params_, Solver::initial_state(scene_, params_));
  }

  void start_from(Checkpoint cp) {
    if (cp.solver != Solver::tag())
      throw InputError(opt_.output, "", "checkpoint of solver \"" + cp.solver + "\" does not match its scene (mode \"" +
                                            to_string(scene_.scene.mode) + "\")");
    record_.next_stop = cp.record.next_stop;
    record_.wall_seconds = cp.record.wall_seconds;
    record_.series = std::move(cp.record.series);
    record_.ncoll_counts = std::move(cp.record.ncoll_counts);
    auto series_size = [&](const char* name) {
      const auto it = record_.series.find(name);
      return it == record_.series.end() ? std::size_t{0} : it->second.size();
    };
    const bool maps_ok =
        !bed_ || (series_size(kVzCounts) == phase_space_.size() && series_size(kVxCounts) == phase_space_.size() &&
                  std::all_of(std::begin(kLatSeries), std::end(kLatSeries),
                              [&](const char* k) { return series_size(k) == lateral_.size(); }));
    if (bed_ && std::any_of(std::begin(kLatSeries), std::end(kLatSeries), [&](const char* k) { return series_size(k) == 0; }))
      throw InputError(opt_.output, "", "checkpoint has no lateral map (written by a shaker older than "
                                        "/lateral): run the scene again from the start");
    if (record_.ncoll_counts.size() != static_cast<std::size_t>(sampler_.grid().nz) || !maps_ok ||
        record_.next_stop < 0 || record_.next_stop > static_cast<std::int64_t>(schedule_.size()))
      throw InputError(opt_.output, "", "checkpoint does not match its scene");
    sampler_.restore(cp.sampler_raw);
    if constexpr (kHybrid) {
      for (std::size_t k = 0; k < owner_samplers_.size(); ++k) {
        const auto it = record_.series.find(kOwnerRaw[k]);
        if (it == record_.series.end()) throw InputError(opt_.output, "", "checkpoint has no band fields: run the scene again");
        owner_samplers_[k].restore(it->second);
        record_.series.erase(it);
      }
    }
    sim_ = std::make_unique<typename Solver::Simulation>(params_, std::move(Solver::state_of(cp)));
  }

  int execute() {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string cp_path = checkpoint_path_for(opt_.output);
    const double total = bed_ ? static_cast<double>(scene_.run.transient_cycles + scene_.run.sample_cycles)
                              : scene_.run.duration;
    Progress progress("shaker", total, bed_ ? "cycles" : "mean free times",
                      opt_.quiet ? Progress::Style::quiet : Progress::detect(), stderr);
    sim_->set_collision_observer([this](double z) {
      if (!sampling_) return;
      const auto& g = sampler_.grid();
      const auto k = static_cast<long>(std::floor((z - g.z_min) / g.bin_height));
      if (k >= 0 && k < g.nz) ++record_.ncoll_counts[static_cast<std::size_t>(k)];
    });
    const double wall_before = record_.wall_seconds;  // spent before this process took over
    auto wall = [&] {
      return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    auto handler_int = std::signal(SIGINT, on_signal);
    auto handler_term = std::signal(SIGTERM, on_signal);
    struct Restore {
      void (*a)(int);
      void (*b)(int);
      ~Restore() {
        std::signal(SIGINT, a);
        std::signal(SIGTERM, b);
      }
    } restore{handler_int, handler_term};

    std::int64_t stops_done = 0;
    for (auto i = record_.next_stop; i < static_cast<std::int64_t>(schedule_.size()); ++i) {
      const Stop& st = schedule_[static_cast<std::size_t>(i)];
      sampling_ = bed_ && st.cycle >= scene_.run.transient_cycles;  // collisions counted from here on
      sim_->advance_to(st.time);
      measure(st);
      record_.next_stop = i + 1;
      ++stops_done;
      const double done = bed_ ? static_cast<double>(st.cycle) : st.time * omega0_;
      progress.update(done, static_cast<double>(sim_->counters().events));
      const bool last = i + 1 == static_cast<std::int64_t>(schedule_.size());
      const bool interrupted = g_signal.load() != 0 || (opt_.stop_after >= 0 && stops_done >= opt_.stop_after);
      if (interrupted && !last) {
        record_.wall_seconds = wall();
        checkpoint(cp_path);
        std::fprintf(stderr, "\ninterrupted: checkpoint written to %s; continue with: shaker resume %s\n",
                     cp_path.c_str(), cp_path.c_str());
        return 1;
      }
      const auto every = scene_.run.checkpoint_every;
      if (!last && st.boundary && every > 0 && st.cycle > 0 && st.cycle % every == 0) {
        record_.wall_seconds = wall();
        checkpoint(cp_path);
      }
    }
    progress.finish(static_cast<double>(sim_->counters().events));
    record_.wall_seconds = wall();
    write_output();
    std::error_code ec;
    std::filesystem::remove(cp_path, ec);  // the finished result supersedes the checkpoint
    return 0;
  }

 private:
  void push(const std::string& name, double x) { record_.series[name].push_back(x); }

  // The hybrid's per-owner samplers travel in the checkpoint's series (never in the output).
  void checkpoint(const std::string& path) {
    if constexpr (kHybrid)
      for (std::size_t k = 0; k < owner_samplers_.size(); ++k) record_.series[kOwnerRaw[k]] = owner_samplers_[k].raw();
    write_checkpoint(path, scene_toml_, sim_->export_state(), sampler_.raw(), record_);
    if constexpr (kHybrid)
      for (const char* k : kOwnerRaw) record_.series.erase(k);
  }

  void measure(const Stop& st) {
    if (st.phase >= 0) {
      const auto block = (st.cycle - scene_.run.transient_cycles) / scene_.run.block_cycles;
      sampler_.add_snapshot(st.phase, static_cast<int>(block), sim_->grains());
      if constexpr (kHybrid) {
        owner_samplers_[0].add_snapshot(st.phase, static_cast<int>(block), sim_->md_grain_states());
        owner_samplers_[1].add_snapshot(st.phase, static_cast<int>(block), sim_->dsmc_grain_states());
      }
      add_phase_space(phase_space_, st.phase, sim_->grains(), record_.series[kVzCounts], record_.series[kVxCounts]);
      auto& m = record_.series;
      add_lateral(lateral_, st.phase, sim_->grains(),
                  {m[kLatSeries[0]], m[kLatSeries[1]], m[kLatSeries[2]], m[kLatSeries[3]], m[kLatSeries[4]]});
    }
    if (st.energy) {
      const auto& b = sim_->budget();
      push(bed_ ? "energy/time" : "energy/time", bed_ ? st.time : st.time * omega0_);
      push("energy/kinetic", sim_->kinetic_energy());
      push("energy/rotational", sim_->rotational_energy());
      push("energy/potential", sim_->potential_energy());
      push("energy/injected", b.injected);
      push("energy/dissipated", b.dissipated_grain + b.dissipated_plate + b.dissipated_lid);
      push("energy/dissipated_grain", b.dissipated_grain);
      push("energy/dissipated_plate", b.dissipated_plate);
      if (!bed_) {
        const CubeMoments m = cube_moments(sim_->grains(), scene_.collision().K);
        push("timeseries/time", st.time * omega0_);
        push("timeseries/T_translational", m.T_translational);
        push("timeseries/T_rotational", m.T_rotational);
        push("timeseries/a2", m.a2);
      }
    }
  }

  void write_output() {
    H5Writer w(opt_.output, opt_.overwrite);
    w.attribute("/scene", "toml", scene_toml_);
    const auto& c = sim_->counters();
    w.attribute("/run", "mode", std::string(to_string(scene_.scene.mode)));
    w.attribute("/run", "geometry", std::string(to_string(scene_.scene.geometry)));
    w.attribute("/run", "version", version());
    w.attribute("/run", "seed", static_cast<std::int64_t>(scene_.scene.seed));
    w.attribute("/run", "wall_seconds", record_.wall_seconds);
    Solver::write_counters(w, c);
    w.attribute("/run", "events_per_second",
                record_.wall_seconds > 0 ? static_cast<double>(c.events) / record_.wall_seconds : 0.0);
    w.attribute("/run", "grains", static_cast<std::int64_t>(scene_.grains.count));
    w.attribute("/run", "time_unit_seconds", bed_ ? std::sqrt(scene_.grains.diameter / scene_.scene.gravity) : 0.0);
    for (const auto& [name, v] : record_.series)
      if (name.rfind("phase_space/", 0) != 0 && name.rfind("lateral/", 0) != 0)
        w.write("/" + name, v);  // those are written shaped below
    if (bed_) {
      Profiles p = sampler_.finish();
      const auto np = static_cast<std::size_t>(sampler_.grid().nphases), nz = static_cast<std::size_t>(sampler_.grid().nz);
      w.write("/profiles/z", p.z);
      w.write("/profiles/phase", scene_.sampling.phases);
      const std::vector<std::size_t> d2{np, nz};
      w.write("/profiles/nu", p.nu, d2);
      w.write("/profiles/T", p.T, d2);
      w.write("/profiles/Tx", p.Tx, d2);
      w.write("/profiles/Tz", p.Tz, d2);
      w.write("/profiles/gamma3", p.gamma3, d2);
      w.write("/profiles/gamma4", p.gamma4, d2);
      w.write("/profiles/nu_err", p.nu_err, d2);
      w.write("/profiles/T_err", p.T_err, d2);
      w.write("/profiles/Tx_err", p.Tx_err, d2);
      w.write("/profiles/Tz_err", p.Tz_err, d2);
      w.write("/profiles/gamma3_err", p.gamma3_err, d2);
      w.write("/profiles/gamma4_err", p.gamma4_err, d2);
      // Errors of the deviations from the phase average, for comparing phases (docs/output.md).
      w.write("/profiles/nu_dev_err", p.nu_dev_err, d2);
      w.write("/profiles/T_dev_err", p.T_dev_err, d2);
      w.write("/profiles/Tx_dev_err", p.Tx_dev_err, d2);
      w.write("/profiles/Tz_dev_err", p.Tz_dev_err, d2);
      w.write("/profiles/gamma3_dev_err", p.gamma3_dev_err, d2);
      w.write("/profiles/gamma4_dev_err", p.gamma4_dev_err, d2);
      // How the errors were made (docs/output.md): batch length and count, and each field's
      // lag-1 autocorrelation of consecutive batches behind its AR(1) factor.
      w.write("/profiles/err_rho", p.err_rho, {6, nz});
      w.attribute("/profiles", "err_rho_fields", "nu T Tx Tz gamma3 gamma4");
      w.attribute("/profiles", "err_batch_cycles", static_cast<std::int64_t>(p.err_batch_blocks * scene_.run.block_cycles));
      w.attribute("/profiles", "err_batches", static_cast<std::int64_t>(p.err_batches));
      // The leave-one-out estimates behind the errors, for the errors of derived quantities.
      w.write("/profiles/jackknife", p.jackknife, {6, static_cast<std::size_t>(p.err_batches), np, nz});
      // (z, v) histograms: counts of grains per phase, slab and velocity bin over all sampled cycles.
      const std::vector<std::size_t> d3{np, nz, static_cast<std::size_t>(phase_space_.nv)};
      w.write("/phase_space/v_edges", phase_space_.v_edges());
      w.write("/phase_space/vz_counts", record_.series.at(kVzCounts), d3);
      w.write("/phase_space/vx_counts", record_.series.at(kVxCounts), d3);
      // Lateral map: grains per phase, height band and column (iy, ix) over all sampled cycles,
      // with the sums of their v_z, v_x, v_y and v_x^2 + v_y^2.
      const auto nb = static_cast<std::size_t>(lateral_.nbands()), ncol = static_cast<std::size_t>(lateral_.nc);
      const std::vector<std::size_t> d4{np, nb, ncol, ncol};
      w.write("/lateral/band_edges", lateral_.band_edges);
      w.write("/lateral/column_width", std::vector<double>{lateral_.column_width()});
      for (const char* k : kLatSeries) w.write(std::string("/") + k, record_.series.at(k), d4);
      w.write("/vdf/c_edges", p.c_edges);
      w.write("/vdf/counts", p.vdf_counts, {np, nz, static_cast<std::size_t>(sampler_.grid().nc)});
      // N_coll(z): collisions per grain per cycle = 2 x collisions in the bin / (mean grains in
      // the bin x cycles), the mean occupancy taken over all sampled phases.
      std::vector<double> ncoll(nz, NAN);
      const double cycles = static_cast<double>(scene_.run.sample_cycles);
      const double per_grain_volume = std::numbers::pi / 6.0;
      for (std::size_t k = 0; k < nz; ++k) {
        double nu_mean = 0;
        for (std::size_t ph = 0; ph < np; ++ph) nu_mean += p.nu[ph * nz + k] / static_cast<double>(np);
        const double grains = nu_mean * sampler_.grid().area * sampler_.grid().bin_height / per_grain_volume;
        if (grains > 0) ncoll[k] = 2.0 * static_cast<double>(record_.ncoll_counts[k]) / (grains * cycles);
      }
      w.write("/profiles/ncoll", ncoll);
      if constexpr (kHybrid) {
        // The band's fields from each solver: the profiles of the grains each one held at the
        // sampled instants (nu adds up to /profiles/nu).
        w.write("/band/edges", std::vector<double>{scene_.hybrid.band_bottom, scene_.hybrid.band_top});
        const char* owner[2] = {"md", "dsmc"};
        for (std::size_t k = 0; k < 2; ++k) {
          const Profiles q = owner_samplers_[k].finish();
          const std::string o = owner[k];
          w.write("/band/nu_" + o, q.nu, d2);
          w.write("/band/T_" + o, q.T, d2);
          w.write("/band/Tx_" + o, q.Tx, d2);
          w.write("/band/Tz_" + o, q.Tz, d2);
          w.write("/band/nu_" + o + "_err", q.nu_err, d2);
          w.write("/band/T_" + o + "_err", q.T_err, d2);
        }
      }
      w.write("/profiles/ncoll_counts", record_.ncoll_counts);
    }
    w.commit();
  }

  static constexpr bool kHybrid = std::is_same_v<Solver, HybridSolver>;
  static constexpr const char* kOwnerRaw[2] = {"band_sampler/md", "band_sampler/dsmc"};
  std::vector<ProfileSampler> owner_samplers_;  // hybrid: the grains each solver holds
  Scene scene_;
  std::string scene_toml_;
  RunOptions opt_;
  typename Solver::Params params_;
  bool bed_;
  double omega0_;
  std::vector<Stop> schedule_;
  ProfileSampler sampler_;
  RunRecord record_;
  std::unique_ptr<typename Solver::Simulation> sim_;
  bool sampling_ = false;
  PhaseSpaceGrid phase_space_;
  static constexpr const char* kVzCounts = "phase_space/vz_counts";
  static constexpr const char* kVxCounts = "phase_space/vx_counts";
  LateralGrid lateral_;
  // in LateralSums order
  static constexpr const char* kLatSeries[] = {"lateral/counts", "lateral/vz_sum", "lateral/vx_sum", "lateral/vy_sum",
                                               "lateral/vh2_sum"};
};

}  // namespace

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

std::string checkpoint_path_for(const std::string& output) {
  std::string base = output;
  if (base.size() > 3 && base.compare(base.size() - 3, 3, ".h5") == 0) base.resize(base.size() - 3);
  return base + ".checkpoint.h5";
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
  if (checkpoint_path_for(opt.output) != checkpoint_path &&
      std::filesystem::exists(checkpoint_path_for(opt.output)) &&
      !std::filesystem::equivalent(checkpoint_path_for(opt.output), checkpoint_path)) {
    // A different run's checkpoint would be overwritten: refuse.
    throw InputError(checkpoint_path_for(opt.output), "", "another checkpoint exists for this output");
  }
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
