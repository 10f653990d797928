// Simulation: the public face of the MD, a thin owner of the engine variant the scene needs.
#include "md/simulation.hpp"

#include <utility>

#include "core/particle_solver.hpp"
#include "md/engine.hpp"

namespace shaker::md {

static_assert(ParticleSolver<Simulation>);

struct Simulation::Impl {
  std::unique_ptr<FullEngine> engine;
  double K = 0.4;
  double g = 0.0;
};

Simulation::Simulation(const MDParams& params, MDState state) : impl_(std::make_unique<Impl>()) {
  impl_->engine = make_engine(params, std::move(state));
  impl_->K = params.collision.K;
  impl_->g = params.geometry == Geometry::vibrated_bed ? params.gravity : 0.0;
}

Simulation::~Simulation() = default;

void Simulation::advance_to(double t) { impl_->engine->advance_to(t); }

double Simulation::time() const { return impl_->engine->state().time; }

const std::vector<GrainState>& Simulation::grains() const {
  return impl_->engine->state().grains;
}

const EnergyBudget& Simulation::budget() const { return impl_->engine->state().budget; }

const Counters& Simulation::counters() const { return impl_->engine->state().counters; }

double Simulation::kinetic_energy() const {
  double e = 0.0;
  for (const GrainState& g : grains()) e += 0.5 * g.v.squaredNorm();
  return e;
}

double Simulation::rotational_energy() const {
  double e = 0.0;
  for (const GrainState& g : grains()) e += impl_->K / 8.0 * g.w.squaredNorm();
  return e;
}

double Simulation::potential_energy() const {
  double e = 0.0;
  for (const GrainState& g : grains()) e += impl_->g * g.r.z();
  return e;
}

IncrementalEngine& Simulation::incremental() { return impl_->engine->incremental(); }

void Simulation::set_collision_observer(std::function<void(double z)> observer) {
  impl_->engine->set_collision_observer(std::move(observer));
}

MDState Simulation::export_state() const { return impl_->engine->state(); }

}  // namespace shaker::md
