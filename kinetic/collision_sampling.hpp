// Phase 3 of a DSMC step: the grain-grain collisions of one time step, sampled cell by cell with a
// provable majorant, and executed by core's Walton rule (collide_grains). Method: docs/dsmc.md §2.

// Boltzmann (g0 = 1). In a cell of volume V holding N simulators of weight W the pair collision
// rate is (W pi sigma^2 / V) sum_{pairs} |v_ij| (the |v12 . n| kernel integrated over the
// approaching hemisphere). Candidates are generated at the majorant rate
//     Lambda = N (N - 1) / 2 * W pi / V * g_max
// by a time counter (Bird's no-time-counter in its time-counter form: first candidate at
// u / Lambda, then every 1 / Lambda, with Lambda re-evaluated after each collision), so the
// expected number of candidates is exactly Lambda dt; a candidate (i, j) is accepted with
// probability |v_ij| / g_max and its contact normal is drawn with density |v_ij . n| on the
// approaching hemisphere. N (N - 1) makes the rate unbiased for Poisson-distributed occupancy
// (E[N (N - 1)] = <N>^2), so it stays right in cells with fewer than one simulator on average.
//
// The majorant is provable: g_max = 2 R with R the radius of a ball (centred on the cell's
// velocity bounding box) holding every velocity of the cell, and R is enlarged after each
// collision to cover the new velocities (a collision can move a velocity outside the ball,
// especially for rough grains where spin converts into translation). A candidate whose ratio
// exceeds 1 would be a bug; it is counted (majorant_misses).
//
// Partner choice (Boltzmann): the first simulator i is uniform in the cell; when sub-cells are on,
// the cell is split into transient sub-cells holding about subcell_simulators each, and the
// partner j is uniform among the others in i's sub-cell if it has any, else among the others in
// the cell (Bird, "Molecular Gas Dynamics and the Direct Simulation of Gas Flows", OUP 1994,
// section 11.1). That keeps the rate and cuts the collision separation, i.e. the spurious
// transport across the cell. With sub-cells the partner is never i's previous partner when another
// simulator is available (Bird's rule against repeated collisions): in sub-cells of about two the
// same pair would otherwise collide again and again, and those correlated re-collisions slow
// homogeneous cooling (docs/dsmc_results.md §6).
//
// Enskog (Frezzotti, Phys. Fluids 9, 1329 (1997), doi:10.1063/1.869248; Montanero & Santos,
// PRE 54, 438 (1996), doi:10.1103/PhysRevE.54.438). Simulator i at r_i collides with a simulator
// whose centre is at r_i - sigma n at rate
//     sigma^2 \int dn n(r_i - sigma n) g0(r_i - sigma n / 2) (-v_ij . n) Theta(-v_ij . n).
// Candidates: i uniform in its cell C, n uniform on the sphere, j uniform among the simulators
// (other than i) of the cell C' holding r_i - sigma n; accepted with probability
//     (W N' / V') g0(mid) (-v_ij . n)^+ / M_C,
// N' = number of candidates for j in C', M_C >= that numerator for every choice. The candidate rate
// is N_C / 2 * 4 pi sigma^2 M_C (each pair is reachable from both ends). Both grains are updated
// (momentum conserved in every collision), with n as the contact normal, so the collisional
// transfer of momentum and energy across sigma (the non-ideal pressure p = n T (1 + 2(1+e) nu g0)
// of the Enskog equation of state) comes out of the dynamics.
// M_C = max_{C'} (W N_{C'} / V_{C'}) * max g0 * (R_C + max_{C'} (|c_C - c_{C'}| + R_{C'})) over the
// cells C' within sigma of C, with (c, R) each cell's velocity ball, updated after collisions as
// above. g0 is Carnahan-Starling at the density of the contact point's layer (or cell), capped
// (kinetic/enskog_chi.hpp). Sub-cells are not used in Enskog mode: the displaced cell fixes the
// partner's position to within a cell.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "kinetic/collision_cells.hpp"
#include "kinetic/dsmc_params.hpp"
#include "kinetic/particles.hpp"
#include "kinetic/random.hpp"

namespace shaker::kinetic {

// A cell counts as coarse for the time step when dt exceeds this fraction of its local mean free
// time 1/omega, omega = 4 sqrt(pi) n sigma^2 g0 sqrt(T) (T per degree of freedom), and coarse in
// a direction when its edge exceeds the local mean free path lambda = 1/(sqrt(2) pi n sigma^2 g0)
// times kCoarseCellFraction. See docs/dsmc_results.md §2 for the measured errors behind these values.
inline constexpr double kCoarseStepFraction = 0.5;
inline constexpr double kCoarseCellFraction = 1.0;

// What the collisions of one step did (per simulator; energies are multiplied by the weight
// by the caller).
struct CollisionTally {
  double dissipated = 0.0;
  std::uint64_t collisions = 0;
  std::uint64_t candidates = 0;
  std::uint64_t majorant_misses = 0;
  std::uint64_t subcell_partners = 0;  // partners found in the first simulator's sub-cell
  std::uint64_t chi_capped = 0;        // accepted Enskog collisions whose g0 density was capped
  std::uint64_t coarse_dt_moves = 0;   // simulators in cells coarse for the time step
  std::uint64_t coarse_height_moves = 0;  // ... in cells taller than the local mean free path
  std::uint64_t coarse_width_moves = 0;   // ... in cells wider than the local mean free path
};

class CollisionSampler {
 public:
  explicit CollisionSampler(const DsmcParams& p);

  // All collisions of a step of length dt in the cells of `sorter` (store in canonical order).
  // `observer`, when set, is called with the contact height of every collision.
  void collide(const CellGrid& grid, const CellSorter& sorter, ParticleStore& store, Rng& rng,
               double dt, const std::function<void(double)>& observer, CollisionTally& tally);

 private:
  struct Ball {
    Vec3 c = Vec3::Zero();
    double R = 0.0;
  };
  Ball velocity_ball(const ParticleStore& store, std::uint32_t b, std::uint32_t n) const;
  void diagnose(const CellGrid& grid, const ParticleStore& store, std::uint32_t b, std::uint32_t n,
                int layer, double chi, double dt, CollisionTally& tally) const;
  void boltzmann(const CellGrid& grid, const CellSorter& sorter, ParticleStore& store, Rng& rng,
                 double dt, const std::function<void(double)>& observer, CollisionTally& tally);
  void enskog(const CellGrid& grid, const CellSorter& sorter, ParticleStore& store, Rng& rng,
              double dt, const std::function<void(double)>& observer, CollisionTally& tally);
  // Sub-cells of one cell: fills sub_of_ (local index -> sub-cell), sub_start_, sub_member_.
  int build_subcells(const CellGrid& grid, const ParticleStore& store, std::uint32_t cell,
                     std::uint32_t b, std::uint32_t n);

  DsmcParams p_;
  std::vector<Ball> ball_;           // per cell, valid where the cell is occupied
  std::vector<double> layer_chi_;    // Enskog, layer mode: g0 per layer
  std::vector<std::uint8_t> layer_capped_;
  std::vector<std::uint16_t> sub_of_;
  std::vector<std::uint32_t> sub_start_, sub_member_, sub_fill_;
};

}  // namespace shaker::kinetic
