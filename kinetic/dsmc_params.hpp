// Plain, validated parameters of a DSMC run (internal units sigma = m = g = 1), the DSMC's twin of
// md/md_params.hpp. Built by the scene layer (coupling/dsmc_setup) or directly by tests; the DSMC
// code reads nothing else. Defaults are the documented defaults of the [dsmc] scene keys after
// conversion to internal units (see docs/dsmc.md for the reasoning behind each).
#pragma once
#include <cstdint>

#include "core/collision.hpp"
#include "core/plate.hpp"

namespace shaker::kinetic {

enum class Geometry { vibrated_bed, periodic_cube };

// boltzmann: partners in the same cell, rate n sigma^2 |v12 . n| (g0 = 1): the dilute limit.
// enskog: the partner's centre is displaced by sigma along the contact normal and the rate carries
// the contact value g0 of the pair correlation (Carnahan-Starling) at the contact point.
enum class CollisionModel { boltzmann, enskog };

// Where Enskog's g0 takes its density from: the horizontal layer of cells holding the contact
// point (low noise; the vibrated bed is laterally homogeneous on average) or that cell alone.
enum class EnskogDensity { layer, cell };

struct DsmcParams {
  Geometry geometry = Geometry::vibrated_bed;
  double width_x = 20.0;   // periodic in x on [0, width_x)
  double width_y = 20.0;   // periodic in y on [0, width_y)
  double height = 300.0;   // vibrated_bed: lid (centres stay below height - 1/2);
                           // periodic_cube: periodic in z on [0, height)
  double gravity = 1.0;    // 1 for vibrated_bed, 0 for periodic_cube
  Plate plate;             // vibrated_bed only; amplitude 0 = still plate at z = 0
  CollisionParams collision;

  CollisionModel model = CollisionModel::boltzmann;
  EnskogDensity enskog_density = EnskogDensity::layer;

  // Grains represented by one simulator (Bird's F_N). 1 for the vibrated bed (a simulator is a
  // grain); smaller values add simulators (less noise), larger ones remove them (faster).
  double weight = 1.0;

  // Time step (internal units). Steps lie on the grid k * time_step; a call to advance_to that
  // ends between grid points splits that step there.
  double time_step = 0.0072;  // 1/200 of the reference plate period (169 Hz, sigma = 165 um)

  // Collision cells: layers of height cell_height, each split into square columns of side close
  // to cell_width (an integer number per box side); cell_width = 0 (the default) makes each layer
  // one cell spanning the periodic box. vibrated_bed: the layers follow the plate (layer 0 starts
  // at the lowest centre height z_p(t) + 1/2; the top layer is merged with the remainder under the
  // lid). periodic_cube: cell_height is the z edge, and an integer number of layers fits the cube.
  // Why whole layers by default: the bed is laterally homogeneous on average, and Enskog needs
  // partner pools wide enough for molecular chaos: narrow cells make the same few partners collide
  // again and again, whole layers do not (docs/dsmc_results.md §6). Boltzmann keeps its locality
  // with sub-cells.
  double cell_width = 0.0;
  double cell_height = 0.5;
  // vibrated_bed: height of layer 0, the one on the plate, when > 0 (0: cell_height like the
  // others). For convergence studies that hold the layer at the plate fixed while refining the
  // rest (docs/dsmc_results.md §2); not a scene key.
  double first_layer_height = 0.0;

  // Boltzmann partner choice: each cell is split into transient sub-cells holding about this
  // many simulators on average, and the partner is taken from the first simulator's sub-cell when
  // it holds another one (Bird's sub-cells, adaptive). 0 = partner anywhere in the cell.
  double subcell_simulators = 0.0;

  // Resting-on-plate contact mode (as in MD): after a plate impact leaving the grain slower than
  // this (relative to the plate) while the plate holds it (its acceleration above -g), the grain
  // rides with the plate until the plate's downward acceleration exceeds g.
  double rest_speed = 1e-6;

  std::uint64_t seed = 1;  // seeds the generator of a fresh state (see DsmcState::rng)
};

}  // namespace shaker::kinetic
