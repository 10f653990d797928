// Collision cells (columns x layers, the layers following the plate) and the canonical sort.
#include "kinetic/collision_cells.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>


namespace shaker::kinetic {

int cells_along(double length, double target) {
  const double n = std::round(length / target);
  return n < 1.0 ? 1 : static_cast<int>(std::min(n, 1e9));
}

CellGrid::CellGrid(const DsmcParams& p)
    : bed_(p.geometry == Geometry::vibrated_bed),
      periodic_z_(!bed_),
      lx_(p.width_x),
      ly_(p.width_y),
      height_(p.height),
      plate_(p.plate) {
  if (!(p.cell_width >= 0.0) || !(p.cell_height > 0.0) || !std::isfinite(p.cell_width) ||
      !std::isfinite(p.cell_height))
    throw std::invalid_argument("DSMC cell sizes must be finite, cell_height > 0, cell_width >= 0");
  nx_ = p.cell_width > 0.0 ? cells_along(lx_, p.cell_width) : 1;
  ny_ = p.cell_width > 0.0 ? cells_along(ly_, p.cell_width) : 1;
  dx_ = lx_ / nx_;
  dy_ = ly_ / ny_;
  if (!(p.first_layer_height >= 0.0) || !std::isfinite(p.first_layer_height))
    throw std::invalid_argument("DSMC first_layer_height must be finite and >= 0");
  if (bed_) {
    dz_ = p.cell_height;
    h0_ = p.first_layer_height;
    // Most layers when the plate is at its lowest: centres span [-A + 1/2, height - 1/2].
    const double span = height_ - 1.0 + std::fabs(plate_.amplitude);
    nz_max_ = std::max(1, static_cast<int>(std::floor(span / dz_)) + (h0_ > 0.0 && h0_ < dz_ ? 1 : 0));
  } else {
    nz_max_ = cells_along(height_, p.cell_height);
    dz_ = height_ / nz_max_;
  }
  inv_dx_ = 1.0 / dx_;
  inv_dy_ = 1.0 / dy_;
  inv_dz_ = 1.0 / dz_;
  const double cells = static_cast<double>(nx_) * ny_ * nz_max_;
  if (cells > 2147483647.0) throw std::invalid_argument("DSMC grid has more than 2^31 cells");
  ncols_ = static_cast<std::uint32_t>(nx_) * static_cast<std::uint32_t>(ny_);
  ncells_ = ncols_ * static_cast<std::uint32_t>(nz_max_);
  set_time(0.0);
}

void CellGrid::set_time(double t) {
  if (!bed_) {
    zbase_ = 0.0;
    ztop_ = height_;
    nz_active_ = nz_max_;
    top_height_ = dz_;
    return;
  }
  zbase_ = plate_.z(t) + 0.5;
  ztop_ = height_ - 0.5;
  const double span = ztop_ - zbase_;
  if (h0_ > 0.0) {
    // layer 0 of height h0, then layers of dz; the top one takes the remainder (all of the span
    // when it is no taller than h0)
    nz_active_ = std::clamp(1 + static_cast<int>(std::floor((span - h0_) / dz_)), 1, nz_max_);
    top_height_ = nz_active_ == 1 ? span : span - h0_ - (nz_active_ - 2) * dz_;
    return;
  }
  nz_active_ = std::clamp(static_cast<int>(std::floor(span / dz_)), 1, nz_max_);
  top_height_ = span - (nz_active_ - 1) * dz_;
}

bool CellGrid::locate(double x, double y, double z, std::uint32_t& cell) const {
  x = wrap_periodic(x, lx_);
  y = wrap_periodic(y, ly_);
  if (periodic_z_) {
    z = wrap_periodic(z, height_);
  } else if (!(z >= zbase_ && z <= ztop_)) {
    return false;
  }
  cell = static_cast<std::uint32_t>(layer_of(z)) * ncols_ + column_of(x, y);
  return true;
}

void CellSorter::sort(const CellGrid& grid, ParticleStore& store) {
  const std::size_t n = store.size();
  const std::uint32_t nc = grid.cell_count();
  start_.assign(static_cast<std::size_t>(nc) + 1, 0);
  key_.resize(n);
  dest_.resize(n);
  if (pos_.size() != n) {  // first sort: where each identity sits in the store
    pos_.resize(n);
    for (std::size_t k = 0; k < n; ++k) pos_[store.p[k].id] = static_cast<std::uint32_t>(k);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t c = grid.index(store.p[k].r);
    key_[k] = c;
    ++start_[c + 1];
  }
  for (std::uint32_t c = 0; c < nc; ++c) start_[c + 1] += start_[c];
  // A stable counting sort by cell of the simulators taken in identity order gives the canonical
  // order (cell, identity) directly, whatever order the store was in.
  next_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t id = 0; id < n; ++id) {
    const std::uint32_t k = pos_[id];
    dest_[k] = next_[key_[k]]++;
  }
  // Move the records: sequential reads, writes to a few streams (one per destination region).
  scratch_.p.resize(n);
  scratch_.w.resize(store.w.size());
  for (std::size_t k = 0; k < n; ++k) scratch_.p[dest_[k]] = store.p[k];
  if (!store.w.empty())
    for (std::size_t k = 0; k < n; ++k) scratch_.w[dest_[k]] = store.w[k];
  std::swap(store.p, scratch_.p);
  std::swap(store.w, scratch_.w);
  for (std::size_t m = 0; m < n; ++m) pos_[store.p[m].id] = static_cast<std::uint32_t>(m);
}

}  // namespace shaker::kinetic
