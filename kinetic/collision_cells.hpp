// Phase 2 of a DSMC step: the collision cells and the sort of the simulators into them
// (docs/dsmc.md §1).

// Cells are columns (nx x ny, periodic) times layers. In the vibrated bed the layers follow the
// plate: layer 0 starts at z_p(t) + 1/2, the lowest height a centre can have, so no cell is cut by
// the plate and every cell's volume is the volume its simulators' centres can occupy; the top
// layer takes the remainder under the lid (its height is between one and two cell heights). In the
// periodic cube the layers are fixed slabs.
//
// The sort leaves the store in the canonical order: by cell index (layer-major), then by identity.
// That order is a pure function of the positions and the time, so an object rebuilt from an
// exported state stores (and therefore flies and collides) its simulators in exactly the same
// order as the one that exported it.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "kinetic/dsmc_params.hpp"
#include "kinetic/particles.hpp"
#include "kinetic/periodic_wrap.hpp"

namespace shaker::kinetic {

// Cells of side close to `target` along a periodic side of `length`: round(length / target), at
// least 1 (the DSMC's columns; the hybrid band's cross-collision cells use the same rule).
int cells_along(double length, double target);

class CellGrid {
 public:
  // Throws std::invalid_argument for non-positive sizes or more than 2^31 cells.
  explicit CellGrid(const DsmcParams& p);

  // Places the layers for time t (vibrated bed: relative to the plate then).
  void set_time(double t);

  std::uint32_t cell_count() const { return ncells_; }  // allocated (maximum) number of cells
  std::uint32_t columns() const { return ncols_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int layers() const { return nz_active_; }            // layers in use at the current time
  double dx() const { return dx_; }
  double dy() const { return dy_; }
  double dz() const { return dz_; }                    // nominal layer height
  bool periodic_z() const { return periodic_z_; }

  // Cell of a centre inside the domain (clamped to the grid at the edges).
  std::uint32_t index(const Vec3& r) const {
    return static_cast<std::uint32_t>(layer_of(r.z())) * ncols_ + column_of(r.x(), r.y());
  }
  std::uint32_t column_of(double x, double y) const {
    return static_cast<std::uint32_t>(clamp_index(x * inv_dx_, nx_)) +
           static_cast<std::uint32_t>(clamp_index(y * inv_dy_, ny_)) * static_cast<std::uint32_t>(nx_);
  }
  int layer_of(double z) const {
    const double u = z - zbase_;
    if (h0_ > 0.0) return u < h0_ ? 0 : clamp_index(1.0 + (u - h0_) * inv_dz_, nz_active_);
    return clamp_index(u * inv_dz_, nz_active_);
  }
  // Layer of a height that may lie outside the box (wrapped when z is periodic, else clamped).
  int layer_at(double z) const { return layer_of(periodic_z_ ? wrap_periodic(z, height_) : z); }

  // A point that may lie outside the box (Enskog's displaced partner): wraps the periodic
  // directions; returns false when the point is not a possible centre position (vibrated bed:
  // below z_p(t) + 1/2 or above the lid's height - 1/2).
  bool locate(double x, double y, double z, std::uint32_t& cell) const;

  int layer_of_cell(std::uint32_t c) const { return static_cast<int>(c / ncols_); }
  double layer_bottom(int k) const { return h0_ > 0.0 && k > 0 ? zbase_ + h0_ + (k - 1) * dz_ : zbase_ + k * dz_; }
  double layer_height(int k) const {
    if (k == nz_active_ - 1) return top_height_;
    return k == 0 && h0_ > 0.0 ? h0_ : dz_;
  }
  double min_layer_height() const { return h0_ > 0.0 ? std::min(h0_, dz_) : dz_; }
  double cell_volume(int k) const { return dx_ * dy_ * layer_height(k); }
  double layer_volume(int k) const { return cell_volume(k) * ncols_; }

 private:
  static int clamp_index(double u, int n) {
    if (!(u >= 0.0)) return 0;  // also NaN
    const double f = std::floor(u);
    return f >= n ? n - 1 : static_cast<int>(f);
  }

  bool bed_;
  bool periodic_z_;
  double lx_, ly_, height_;
  Plate plate_;
  int nx_, ny_, nz_max_;
  std::uint32_t ncols_, ncells_;
  double dx_, dy_, dz_;
  double h0_ = 0.0;  // vibrated_bed: height of layer 0 when > 0 (DsmcParams::first_layer_height)
  double inv_dx_, inv_dy_, inv_dz_;  // multiplications instead of divisions in the hot path
  double zbase_ = 0.0, ztop_ = 0.0;  // accessible range of centres at the current time
  int nz_active_ = 1;
  double top_height_ = 0.0;
};

// Per-step sort into cells. After sort(), start(c) .. start(c + 1) is cell c's range in the store.
// The store's identities must be 0 .. size-1 (each once); the sorter keeps a map identity ->
// position between calls, so the store must not be reordered by anyone else.
class CellSorter {
 public:
  void sort(const CellGrid& grid, ParticleStore& store);
  std::uint32_t start(std::uint32_t c) const { return start_[c]; }
  std::uint32_t count(std::uint32_t c) const { return start_[c + 1] - start_[c]; }
  std::uint32_t layer_count(const CellGrid& grid, int k) const {
    return start_[static_cast<std::uint32_t>(k + 1) * grid.columns()] -
           start_[static_cast<std::uint32_t>(k) * grid.columns()];
  }

 private:
  std::vector<std::uint32_t> start_;  // [cells + 1]
  std::vector<std::uint32_t> key_;    // cell of each simulator (store order)
  std::vector<std::uint32_t> dest_;   // its slot after the sort
  std::vector<std::uint32_t> pos_;    // store position of each identity (kept across sorts)
  std::vector<std::uint32_t> next_;
  ParticleStore scratch_;
};

}  // namespace shaker::kinetic
