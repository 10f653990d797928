// The interface every particle solver (md, kinetic, hybrid Simulation) offers the run driver,
// stated once as a concept and checked at compile time where each solver is defined.
#pragma once
#include <concepts>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/energy_budget.hpp"
#include "core/grain.hpp"

namespace shaker {

// A particle solver S runs a fixed set of grains from a state to later times. The contract:
//
// - S(params, state) starts from `state` (its grains at state.time) under `params`; it throws
//   std::invalid_argument when either is invalid (the solver's header says what it checks).
// - advance_to(t), for t >= time(), runs the dynamics up to t. Afterwards every grain is
//   synchronised at t: time() == t, and grains(), the energies, budget() and counters() all
//   describe that one instant. Between two calls nothing is left half-done, so the driver may
//   sample, measure or checkpoint at any stop.
// - Deterministic: the same params, state and sequence of advance_to times give the same
//   results bit for bit (no clock, thread or address dependence).
// - export_state() is everything needed to continue: S(params, s.export_state()) behaves exactly
//   as s would under the same later calls (the checkpoint guarantee).
// - grains() lists every grain at time(); the energies are their sums (kinetic =
//   translational, rotational, potential = gravity times height), weighted where a solver's
//   particle stands for several grains. budget() is the energy booked since the run began
//   (core/energy_budget.hpp), so the energies' change equals injected minus dissipated to
//   round-off. counters() only grow; counters().events counts the solver's events.
// - set_collision_observer(f) has f(z) called, during advance_to, at each grain-grain collision
//   with the height z of the contact point; it replaces any earlier observer.
//
// The associated types are member aliases: S::Params, S::State (what export_state returns and
// the constructor takes) and S::Counters.
template <class S>
concept ParticleSolver =
    requires(S& s, const S& cs, double t, std::function<void(double z)> observer) {
      typename S::Params;
      typename S::State;
      typename S::Counters;
      requires std::constructible_from<S, const typename S::Params&, typename S::State>;
      { s.advance_to(t) } -> std::same_as<void>;
      { cs.time() } -> std::same_as<double>;
      { cs.grains() } -> std::same_as<const std::vector<GrainState>&>;
      { cs.budget() } -> std::same_as<const EnergyBudget&>;
      { cs.counters() } -> std::same_as<const typename S::Counters&>;
      { cs.counters().events } -> std::convertible_to<std::uint64_t>;
      { cs.kinetic_energy() } -> std::same_as<double>;
      { cs.rotational_energy() } -> std::same_as<double>;
      { cs.potential_energy() } -> std::same_as<double>;
      { s.set_collision_observer(std::move(observer)) } -> std::same_as<void>;
      { cs.export_state() } -> std::same_as<typename S::State>;
    };

}  // namespace shaker
