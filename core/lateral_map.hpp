// Lateral map of a vibrated bed: grain counts and sums of v_z, v_x, v_y and v_x^2 + v_y^2 per
// (phase, height band, column iy, column ix), columns of about sampling.lateral_column_width across the periodic x-y
// box, so a run shows whether the bed stays laterally uniform or a mean flow (convection rolls,
// standing patterns) develops. Stored flat as doubles so the driver's checkpoint carries them
// like its other series.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/grain.hpp"

namespace shaker {

struct LateralGrid {
  double width = 1.0;         // box side W (sigma), periodic in x and y on [0, W)
  int nc = 1;                 // columns per side: floor(W / wanted column width), at least 1
  int nphases = 1;
  std::vector<double> band_edges = {0.0, 1.0};  // sigma above the plate's mean position, increasing

  // nc from the wanted column width; the column width used is W / nc.
  static LateralGrid make(double width, double wanted_column_width, std::vector<double> band_edges, int nphases) {
    LateralGrid g;
    g.width = width;
    g.nc = std::max(1, static_cast<int>(std::floor(width / wanted_column_width)));
    g.nphases = nphases;
    g.band_edges = std::move(band_edges);
    return g;
  }
  double column_width() const { return width / nc; }
  int nbands() const { return static_cast<int>(band_edges.size()) - 1; }
  std::size_t size() const {
    return static_cast<std::size_t>(nphases) * static_cast<std::size_t>(nbands()) * static_cast<std::size_t>(nc) *
           static_cast<std::size_t>(nc);
  }
  // Column of a periodic coordinate: x / W scaled to nc columns, wrapped, so x = W (and any
  // periodic image) falls in the same column as x - W: x = W is column 0, x slightly below 0 is nc - 1.
  int column(double x) const {
    const auto i = static_cast<long>(std::floor(x / width * nc));
    const long n = nc;
    return static_cast<int>(((i % n) + n) % n);
  }
  // Band of a height, or -1 outside [band_edges.front(), band_edges.back()).
  int band(double z) const {
    const auto it = std::upper_bound(band_edges.begin(), band_edges.end(), z);
    const auto b = static_cast<long>(it - band_edges.begin()) - 1;
    return b >= 0 && b < nbands() ? static_cast<int>(b) : -1;
  }
};

// The maps one run accumulates, each flat [nphases][nbands][nc (iy)][nc (ix)]. The horizontal
// sums give each column's mean flow and horizontal temperature, T_x = vh2/(2n) - (vx^2 + vy^2)/(2n^2),
// so the kurtosis that a mixture of laterally different columns adds to the pooled c_x
// distribution can be told from the local one (studies/reference/lateral.py).
struct LateralSums {
  std::vector<double>& counts;
  std::vector<double>& vz_sum;
  std::vector<double>& vx_sum;
  std::vector<double>& vy_sum;
  std::vector<double>& vh2_sum;  // sum of v_x^2 + v_y^2
};

// Adds one snapshot at `phase`: the number of grains whose centre is in each column and band, and
// the sums of their velocities. Grains outside all bands are ignored.
inline void add_lateral(const LateralGrid& g, int phase, const std::vector<GrainState>& grains, LateralSums m) {
  const auto nc = static_cast<std::size_t>(g.nc);
  const auto nb = static_cast<std::size_t>(g.nbands());
  for (const auto& gr : grains) {
    const int b = g.band(gr.r.z());
    if (b < 0) continue;
    const std::size_t i =
        ((static_cast<std::size_t>(phase) * nb + static_cast<std::size_t>(b)) * nc + static_cast<std::size_t>(g.column(gr.r.y()))) * nc +
        static_cast<std::size_t>(g.column(gr.r.x()));
    m.counts[i] += 1.0;
    m.vz_sum[i] += gr.v.z();
    m.vx_sum[i] += gr.v.x();
    m.vy_sum[i] += gr.v.y();
    m.vh2_sum[i] += gr.v.x() * gr.v.x() + gr.v.y() * gr.v.y();
  }
}

}  // namespace shaker
