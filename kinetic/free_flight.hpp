// Phase 1 of a DSMC step: exact free flight of one simulator over [t0, t1] with the plate, the lid
// and the periodic sides (docs/physics.md §3). Gravity gives a parabola; the plate contact is
// found by core's plate_contact_search (the same provably-earliest search MD uses) and executed
// by core's collide_plate; the lid is elastic and smooth; a grain that stops on the plate rides
// with it (the resting mode, as in MD) until the plate pulls away faster than g.
#pragma once
#include <cstdint>

#include "core/collision.hpp"
#include "core/plate.hpp"
#include "kinetic/exact_sum.hpp"
#include "kinetic/particles.hpp"
#include "kinetic/periodic_wrap.hpp"

namespace shaker::kinetic {

struct FlightContext {
  double width_x = 20.0, width_y = 20.0;
  double height = 300.0;  // lid: centres stay at or below height - 1/2
  double gravity = 1.0;
  Plate plate;
  CollisionParams collision;
  double rest_speed = 1e-6;
};

// What the flights of one step did (per simulator; the caller multiplies energies by the weight).
struct FlightTally {
  ExactSum injected;          // work of the plate (impacts and riding)
  ExactSum dissipated_plate;  // lost at plate impacts (plate frame)
  std::uint64_t plate_collisions = 0;
  std::uint64_t lid_collisions = 0;
  std::uint64_t rest_starts = 0;
  std::uint64_t impact_caps = 0;       // flights that hit kMaxImpactsPerFlight (then rest)
  std::uint64_t search_iterations = 0; // plate_contact_search bound evaluations
};

// More plate impacts than this within one flight means an inelastic-collapse sequence on a
// plate that holds the grain: the grain is put into the resting mode (counted in impact_caps).
inline constexpr int kMaxImpactsPerFlight = 10000;

// Sign of the grain's acceleration relative to the plate, -g - a_p(t), computed with the same
// expression as plate_contact_search's second derivative so that the two always agree on whether
// a touching, co-moving grain stays ("holds": the value is negative) or separates.
double plate_gap_curvature(const Plate& plate, double g, double t);

// The earliest time >= t at which a grain riding on the plate leaves it
// (plate_gap_curvature >= 0), or +infinity when the plate never pulls away faster than g.
double plate_departure_time(const Plate& plate, double g, double t);

// Vibrated bed: flies p (and its angular velocity w, null for smooth grains) from t0 to t1 and
// wraps x, y into the box. Accumulates the plate's work and losses into tally.
void fly_bed(const FlightContext& c, Particle& p, Vec3* w, double t0, double t1, FlightTally& tally);

// Periodic cube: straight flight over dt, wrapped into [0, L)^3.
void fly_cube(Particle& p, double dt, double lx, double ly, double lz);

}  // namespace shaker::kinetic
