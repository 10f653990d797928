// The run loop: a solver advanced from stop to stop of the schedule, measurements at each stop,
// checkpoints at cycle boundaries, on SIGINT/SIGTERM and on a stall, and the result written at the end.
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/interrupt.hpp"
#include "core/lateral_map.hpp"
#include "core/particle_solver.hpp"
#include "core/phase_space.hpp"
#include "core/profile_sampler.hpp"
#include "core/progress.hpp"
#include "core/scene.hpp"
#include "core/stall.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/checkpoint_rules.hpp"
#include "coupling/driver.hpp"
#include "coupling/md_setup.hpp"
#include "coupling/output_writer.hpp"
#include "coupling/schedule.hpp"
#include "coupling/solver_traits.hpp"

namespace shaker {

// While alive, SIGINT and SIGTERM are recorded (core/interrupt.hpp) instead of ending the process;
// a second one exits at once (status 128 + signal) after removing the registered files. The
// previous handlers come back on destruction. The driver holds one for a whole run.
class SignalGuard {
 public:
  SignalGuard();
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  void (*int_)(int);
  void (*term_)(int);
};
int pending_signal();  // the last signal recorded, or 0

template <class Solver>
  requires ParticleSolver<typename Solver::Simulation>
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
      record_.series[kVzCountsSeries].assign(phase_space_.size(), 0.0);
      record_.series[kVxCountsSeries].assign(phase_space_.size(), 0.0);
      lateral_ = LateralGrid::make(scene_.box.width, scene_.sampling.lateral_column_width,
                                   scene_.sampling.lateral_bands, g.nphases);
      for (const char* k : kLateralSeries) record_.series[k].assign(lateral_.size(), 0.0);
    }
    if constexpr (kHybrid) {
      ProfileGrid owners = profile_grid(scene_);
      owners.vdf = false;  // the band's fields per solver are moments (/band/*): no VDF to pay for
      owner_samplers_.assign(2, ProfileSampler(owners));
    }
  }

  void start_fresh() {
    sim_ = std::make_unique<typename Solver::Simulation>(params_, Solver::initial_state(scene_, params_));
  }

  // `source` (the checkpoint's path) is named by every refusal.
  void start_from(Checkpoint cp, const std::string& source) {
    check_checkpoint_solver(cp.solver, Solver::tag(), scene_.scene.mode, source);
    record_.next_stop = cp.record.next_stop;
    record_.wall_seconds = cp.record.wall_seconds;
    record_.series = std::move(cp.record.series);
    record_.ncoll_counts = std::move(cp.record.ncoll_counts);
    check_checkpoint_record(record_,
                            {bed_, kHybrid, static_cast<std::size_t>(sampler_.grid().nz), phase_space_.size(),
                             lateral_.size(), schedule_.size()},
                            source);
    const auto& state = Solver::state_of(cp);
    const double stop_time = record_.next_stop > 0 ? schedule_[static_cast<std::size_t>(record_.next_stop - 1)].time : 0.0;
    check_checkpoint_state(grain_count(state), static_cast<std::size_t>(scene_.grains.count), state.time, stop_time,
                           source);
    sampler_.restore(cp.sampler_raw);
    if constexpr (kHybrid) {
      for (std::size_t k = 0; k < owner_samplers_.size(); ++k) {
        const auto it = record_.series.find(kOwnerSamplerSeries[k]);
        owner_samplers_[k].restore(it->second);
        record_.series.erase(it);
      }
    }
    sim_ = std::make_unique<typename Solver::Simulation>(params_, std::move(Solver::state_of(cp)));
  }

  int execute() {
    const auto t0 = std::chrono::steady_clock::now();
    if constexpr (kHybrid) pilot_reported_ = sim_->pilot().done;  // a resumed run said it already
    const std::string cp_path = checkpoint_path_for(opt_.output);
    const double total = bed_ ? static_cast<double>(scene_.run.transient_cycles + scene_.run.sample_cycles)
                              : scene_.run.duration;
    Progress progress("shaker", total, bed_ ? "cycles" : "mean free times",
                      opt_.quiet ? Progress::Style::quiet : Progress::detect(), stderr);
    sim_->set_collision_observer([this](double z) {
      if (opt_.interrupt_after >= 0 && ++collisions_seen_ == opt_.interrupt_after) g_interrupt_signal.store(SIGINT);
      if (!sampling_) return;
      const auto& g = sampler_.grid();
      const auto k = static_cast<long>(std::floor((z - g.z_min) / g.bin_height));
      if (k >= 0 && k < g.nz) ++record_.ncoll_counts[static_cast<std::size_t>(k)];
    });
    const double wall_before = record_.wall_seconds;  // spent before this process took over
    auto wall = [&] {
      return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    keep_stop_state();
    std::int64_t stops_done = 0;
    // Back to the last stop: its state, its collision counts; next_stop still names the stop
    // the interrupted advance was heading for.
    const auto checkpoint_last_stop = [&] {
      record_.ncoll_counts = ncoll_at_stop_;
      record_.wall_seconds = wall();
      checkpoint(cp_path, stop_state());
    };
    for (auto i = record_.next_stop; i < static_cast<std::int64_t>(schedule_.size()); ++i) {
      const Stop& st = schedule_[static_cast<std::size_t>(i)];
      sampling_ = bed_ && st.cycle >= scene_.run.transient_cycles;  // collisions counted from here on
      ncoll_at_stop_ = record_.ncoll_counts;
      try {
        sim_->advance_to(st.time);
      } catch (const Interrupted&) {
        checkpoint_last_stop();
        std::fprintf(stderr,
                     "\ninterrupted between stops: checkpoint of the last stop written to %s; continue with: "
                     "shaker resume %s\n",
                     cp_path.c_str(), cp_path.c_str());
        return 1;
      } catch (const Stalled& e) {
        // As for an interrupt, the last stop is checkpointed: the state before the stall, kept for
        // inspection (a resume continues the same scene, so it would meet the same stall).
        checkpoint_last_stop();
        std::fprintf(stderr,
                     "\nerror: %s\nthe run cannot progress: the state of the last stop (t = %.17g) is written to %s "
                     "(a resume of it meets the same stall; a run with changed settings starts afresh)\n",
                     e.what(), stop_state_time(), cp_path.c_str());
        return 1;
      }
      measure(st);
      record_.next_stop = i + 1;
      ++stops_done;
      const double done = bed_ ? static_cast<double>(st.cycle) : st.time * omega0_;
      progress.update(done, static_cast<double>(sim_->counters().events));
      if constexpr (kHybrid) report_pilot();
      const bool last = i + 1 == static_cast<std::int64_t>(schedule_.size());
      const bool interrupted = pending_signal() != 0 || (opt_.stop_after >= 0 && stops_done >= opt_.stop_after);
      if (!last) keep_stop_state();
      if (interrupted && !last) {
        record_.wall_seconds = wall();
        checkpoint(cp_path, stop_state());
        std::fprintf(stderr, "\ninterrupted: checkpoint written to %s; continue with: shaker resume %s\n",
                     cp_path.c_str(), cp_path.c_str());
        return 1;
      }
      if (checkpoint_due(st, last, scene_.run.checkpoint_every)) {
        record_.wall_seconds = wall();
        checkpoint(cp_path, stop_state());
      }
    }
    progress.finish(static_cast<double>(sim_->counters().events));
    record_.wall_seconds = wall();
    const auto& c = sim_->counters();
    std::vector<double> band_edges;
    if constexpr (kHybrid) band_edges = {sim_->band_bottom(), sim_->band_top()};
    write_result(opt_.output, opt_.overwrite,
                 {scene_, scene_toml_, record_, sampler_, phase_space_, lateral_,
                  kHybrid ? &owner_samplers_ : nullptr, c.events, band_edges},
                 [&](SchemaWriter& w) {
                   write_counters(w, c);
                   if constexpr (kHybrid) write_band_attributes(w, band_edges, sim_->pilot());
                 });
    std::error_code ec;
    std::filesystem::remove(cp_path, ec);  // the finished result supersedes the checkpoint
    return 0;
  }

 private:
  void push(const std::string& name, double x) { record_.series[name].push_back(x); }

  // Says once, when the automatic band has been placed, where it went (in logs as on a terminal).
  void report_pilot() {
    const auto& pl = sim_->pilot();
    if (pilot_reported_ || !pl.done || scene_.hybrid.band != HybridSection::Band::automatic) return;
    pilot_reported_ = true;
    if (opt_.quiet && pl.found) return;
    if (pl.found)
      std::fprintf(stderr, "\nhybrid: the pilot placed the band at %g-%g sigma\n", sim_->band_bottom(), sim_->band_top());
    else
      std::fprintf(stderr,
                   "\nhybrid: the pilot found no height with fewer than %g collisions per grain per cycle; the band "
                   "is at the lid and the run stays pure MD (hybrid.band_ncoll, docs/hybrid.md §7)\n",
                   scene_.hybrid.band_ncoll);
  }

  using State = typename Solver::State;
  // The MD engine keeps its state() at the last stop through an interrupted advance
  // (md/engine.cpp advance_to); the DSMC and the hybrid change theirs in place, so the run keeps
  // a copy taken at each stop (a small cost beside the steps between two stops).
  static constexpr bool kKeepsStopState = std::is_same_v<Solver, MdSolver>;
  void keep_stop_state() {
    if constexpr (!kKeepsStopState) stop_state_ = sim_->export_state();
  }
  State stop_state() const {
    if constexpr (kKeepsStopState) return sim_->export_state();
    else return *stop_state_;
  }
  double stop_state_time() const {
    const auto i = record_.next_stop;
    return i > 0 ? schedule_[static_cast<std::size_t>(i - 1)].time : 0.0;
  }
  static std::size_t grain_count(const State& s) {
    if constexpr (kHybrid) return s.md.grains.size() + s.dsmc.grains.size();
    else return s.grains.size();
  }

  // The hybrid's per-owner samplers travel in the checkpoint's series (never in the output).
  void checkpoint(const std::string& path, const State& state) {
    if constexpr (kHybrid)
      for (std::size_t k = 0; k < owner_samplers_.size(); ++k)
        record_.series[kOwnerSamplerSeries[k]] = owner_samplers_[k].raw();
    write_checkpoint(path, scene_toml_, state, sampler_.raw(), record_);
    if constexpr (kHybrid)
      for (const char* k : kOwnerSamplerSeries) record_.series.erase(k);
  }

  void measure(const Stop& st) {
    if (st.phase >= 0) {
      const auto block = (st.cycle - scene_.run.transient_cycles) / scene_.run.block_cycles;
      sampler_.add_snapshot(st.phase, static_cast<int>(block), sim_->grains());
      if constexpr (kHybrid) {
        owner_samplers_[0].add_snapshot(st.phase, static_cast<int>(block), sim_->md_grain_states());
        owner_samplers_[1].add_snapshot(st.phase, static_cast<int>(block), sim_->dsmc_grain_states());
      }
      add_phase_space(phase_space_, st.phase, sim_->grains(), record_.series[kVzCountsSeries],
                      record_.series[kVxCountsSeries]);
      auto& m = record_.series;
      add_lateral(lateral_, st.phase, sim_->grains(),
                  {m[kLateralSeries[0]], m[kLateralSeries[1]], m[kLateralSeries[2]], m[kLateralSeries[3]],
                   m[kLateralSeries[4]]});
    }
    if (st.energy) {
      const auto& b = sim_->budget();
      push("energy/time", bed_ ? st.time : st.time * omega0_);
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

  static constexpr bool kHybrid = std::is_same_v<Solver, HybridSolver>;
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
  std::optional<State> stop_state_;              // !kKeepsStopState: the state at the last stop
  std::vector<std::uint64_t> ncoll_at_stop_;     // record_.ncoll_counts at the last stop
  std::int64_t collisions_seen_ = 0;             // for opt_.interrupt_after
  bool sampling_ = false;
  bool pilot_reported_ = false;
  PhaseSpaceGrid phase_space_;
  LateralGrid lateral_;
};

}  // namespace shaker
