// Collision sampling per cell (Boltzmann with sub-cells, Enskog with the displaced partner) on the
// shared Walton rule.
#include "kinetic/collision_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/collision.hpp"
#include "kinetic/enskog_chi.hpp"

namespace shaker::kinetic {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr int kMaxSubcellsPerEdge = 64;   // and at most kMaxSubcells in all
constexpr int kMaxSubcells = 65535;

double volume_fraction(double weight, double count, double volume) {
  return weight * count * (kPi / 6.0) / volume;
}

}  // namespace

CollisionSampler::CollisionSampler(const DsmcParams& p) : p_(p) {}

CollisionSampler::Ball CollisionSampler::velocity_ball(const ParticleStore& store, std::uint32_t b,
                                                       std::uint32_t n) const {
  Vec3 lo = store.p[b].v, hi = lo;
  for (std::uint32_t k = b + 1; k < b + n; ++k) {
    lo = lo.cwiseMin(store.p[k].v);
    hi = hi.cwiseMax(store.p[k].v);
  }
  Ball ball;
  ball.c = 0.5 * (lo + hi);
  double r2 = 0.0;
  for (std::uint32_t k = b; k < b + n; ++k) r2 = std::max(r2, (store.p[k].v - ball.c).squaredNorm());
  // Rounding guard: the bound must hold for the computed |v_i - v_j| as well.
  ball.R = std::sqrt(r2) * (1.0 + 1e-12);
  return ball;
}

void CollisionSampler::diagnose(const CellGrid& grid, const ParticleStore& store, std::uint32_t b,
                                std::uint32_t n, int layer, double chi, double dt,
                                CollisionTally& tally) const {
  if (n < 2) return;
  Vec3 mean = Vec3::Zero();
  for (std::uint32_t k = b; k < b + n; ++k) mean += store.p[k].v;
  mean /= static_cast<double>(n);
  double s2 = 0.0;
  for (std::uint32_t k = b; k < b + n; ++k) s2 += (store.p[k].v - mean).squaredNorm();
  const double T = s2 / (3.0 * static_cast<double>(n - 1));
  const double dens = p_.weight * static_cast<double>(n) / grid.cell_volume(layer);
  const double omega = 4.0 * std::sqrt(kPi) * dens * chi * std::sqrt(T);
  const double lambda = 1.0 / (std::sqrt(2.0) * kPi * dens * chi);
  if (omega * dt > kCoarseStepFraction) tally.coarse_dt_moves += n;
  if (grid.layer_height(layer) > kCoarseCellFraction * lambda) tally.coarse_height_moves += n;
  if (std::max(grid.dx(), grid.dy()) > kCoarseCellFraction * lambda) tally.coarse_width_moves += n;
}

void CollisionSampler::collide(const CellGrid& grid, const CellSorter& sorter, ParticleStore& store,
                               Rng& rng, double dt, const std::function<void(double)>& observer,
                               CollisionTally& tally) {
  if (p_.model == CollisionModel::boltzmann)
    boltzmann(grid, sorter, store, rng, dt, observer, tally);
  else
    enskog(grid, sorter, store, rng, dt, observer, tally);
}

int CollisionSampler::build_subcells(const CellGrid& grid, const ParticleStore& store,
                                     std::uint32_t cell, std::uint32_t b, std::uint32_t n) {
  const int layer = grid.layer_of_cell(cell);
  const std::uint32_t col = cell % grid.columns();
  const double hx = grid.dx(), hy = grid.dy(), hz = grid.layer_height(layer);
  const double x0 = static_cast<double>(col % static_cast<std::uint32_t>(grid.nx())) * hx;
  const double y0 = static_cast<double>(col / static_cast<std::uint32_t>(grid.nx())) * hy;
  const double z0 = grid.layer_bottom(layer);
  // Sub-cell edge for the target occupancy; at least one sub-cell per axis, at most 64, and at
  // most kMaxSubcells in all (the largest count is halved until they fit).
  const double edge = std::cbrt(hx * hy * hz * p_.subcell_simulators / static_cast<double>(n));
  auto per_axis = [&](double h) {
    return std::clamp(static_cast<int>(std::lround(h / edge)), 1, kMaxSubcellsPerEdge);
  };
  int kx = per_axis(hx), ky = per_axis(hy), kz = per_axis(hz);
  while (kx * ky * kz > kMaxSubcells) {
    int& big = kx >= ky && kx >= kz ? kx : (ky >= kz ? ky : kz);
    big = (big + 1) / 2;
  }
  const int nsub = kx * ky * kz;
  if (nsub < 2) return 1;
  sub_of_.resize(n);
  sub_start_.assign(static_cast<std::size_t>(nsub) + 1, 0);
  sub_member_.resize(n);
  auto sub_index = [](double u, int k) {
    const int i = static_cast<int>(std::floor(u * k));
    return std::clamp(i, 0, k - 1);
  };
  for (std::uint32_t m = 0; m < n; ++m) {
    const Vec3& r = store.p[b + m].r;
    const int s = sub_index((r.x() - x0) / hx, kx) +
                  kx * (sub_index((r.y() - y0) / hy, ky) + ky * sub_index((r.z() - z0) / hz, kz));
    sub_of_[m] = static_cast<std::uint16_t>(s);
    ++sub_start_[static_cast<std::size_t>(s) + 1];
  }
  for (int s = 0; s < nsub; ++s) sub_start_[static_cast<std::size_t>(s) + 1] += sub_start_[static_cast<std::size_t>(s)];
  sub_fill_.assign(sub_start_.begin(), sub_start_.end() - 1);
  for (std::uint32_t m = 0; m < n; ++m) sub_member_[sub_fill_[sub_of_[m]]++] = m;
  return nsub;
}

void CollisionSampler::boltzmann(const CellGrid& grid, const CellSorter& sorter, ParticleStore& store,
                                 Rng& rng, double dt, const std::function<void(double)>& observer,
                                 CollisionTally& tally) {
  const CollisionParams& cp = p_.collision;
  const bool use_sub = p_.subcell_simulators > 0.0;
  const std::uint32_t nc = grid.cell_count();
  for (std::uint32_t cell = 0; cell < nc; ++cell) {
    const std::uint32_t n = sorter.count(cell);
    if (n < 2) continue;
    const std::uint32_t b = sorter.start(cell);
    const int layer = grid.layer_of_cell(cell);
    diagnose(grid, store, b, n, layer, 1.0, dt, tally);
    Ball ball = velocity_ball(store, b, n);
    double gmax = 2.0 * ball.R;
    if (!(gmax > 0.0)) continue;  // all velocities equal: nothing can collide
    const double rate_per_g =
        0.5 * static_cast<double>(n) * static_cast<double>(n - 1) * p_.weight * kPi /
        grid.cell_volume(layer);
    const int nsub = (use_sub && n >= 3) ? build_subcells(grid, store, cell, b, n) : 1;
    double lambda = rate_per_g * gmax;
    for (double t = rng.uniform() / lambda; t < dt; t += 1.0 / lambda) {
      ++tally.candidates;
      const std::uint32_t li = rng.below(n);
      const std::uint32_t last = store.p[b + li].last;
      std::uint32_t lj = n;
      const std::uint32_t s = nsub > 1 ? sub_of_[li] : 0;
      const std::uint32_t ns = nsub > 1 ? sub_start_[s + 1] - sub_start_[s] : 0;
      if (ns >= 2) {
        // The others of i's sub-cell, skipping i's previous partner (no immediate re-collision:
        // in a sub-cell of two the pair would otherwise collide again and again).
        std::uint32_t k = rng.below(ns - 1);
        if (sub_member_[sub_start_[s] + k] == li) k = ns - 1;
        lj = sub_member_[sub_start_[s] + k];
        if (store.p[b + lj].id == last) {
          if (ns >= 3) {
            std::uint32_t k2 = rng.below(ns - 2);
            for (std::uint32_t m = 0; m < ns; ++m) {
              const std::uint32_t c = sub_member_[sub_start_[s] + m];
              if (c == li || store.p[b + c].id == last) continue;
              if (k2-- == 0) {
                lj = c;
                break;
              }
            }
          } else {
            lj = n;  // only the previous partner here: take one from the cell
          }
        }
        if (lj != n) ++tally.subcell_partners;
      }
      if (lj == n) {
        lj = rng.below(n - 1);
        if (lj >= li) ++lj;
        if (use_sub && store.p[b + lj].id == last && n >= 3) {
          const std::uint32_t lo = std::min(li, lj), hi = std::max(li, lj);
          lj = rng.below(n - 2);  // others of the cell except i and its previous partner
          if (lj >= lo) ++lj;
          if (lj >= hi) ++lj;
        }
      }
      Particle& pi = store.p[b + li];
      Particle& pj = store.p[b + lj];
      const Vec3 g = pi.v - pj.v;
      const double g2 = g.squaredNorm();
      const double u = rng.uniform() * gmax;
      if (g2 > gmax * gmax) ++tally.majorant_misses;
      if (!(u * u < g2)) continue;
      const double gn = std::sqrt(g2);
      const Vec3 nrm = kernel_normal(rng, g / gn);
      const ImpactOutcome o = collide_grains(cp, nrm, pi.v, pj.v, store.w_at(b + li), store.w_at(b + lj));
      tally.dissipated += o.energy_loss;
      ++tally.collisions;
      pi.last = pj.id;
      pj.last = pi.id;
      if (observer) observer(0.5 * (pi.r.z() + pj.r.z()));
      const double r2 = std::max((pi.v - ball.c).squaredNorm(), (pj.v - ball.c).squaredNorm());
      if (r2 > ball.R * ball.R) {
        ball.R = std::sqrt(r2) * (1.0 + 1e-12);
        gmax = 2.0 * ball.R;
        lambda = rate_per_g * gmax;
      }
    }
  }
}

void CollisionSampler::enskog(const CellGrid& grid, const CellSorter& sorter, ParticleStore& store,
                              Rng& rng, double dt, const std::function<void(double)>& observer,
                              CollisionTally& tally) {
  const CollisionParams& cp = p_.collision;
  const std::uint32_t nc = grid.cell_count();
  const std::uint32_t ncols = grid.columns();
  const int nz = grid.layers();
  const bool layer_mode = p_.enskog_density == EnskogDensity::layer;

  // g0 per layer (layer mode) and velocity balls of all occupied cells.
  layer_chi_.assign(static_cast<std::size_t>(nz), 1.0);
  layer_capped_.assign(static_cast<std::size_t>(nz), 0);
  for (int k = 0; k < nz; ++k) {
    const double nu = volume_fraction(p_.weight, sorter.layer_count(grid, k), grid.layer_volume(k));
    layer_chi_[static_cast<std::size_t>(k)] = carnahan_starling_chi(nu);
    layer_capped_[static_cast<std::size_t>(k)] = nu > kChiMaxVolumeFraction;
  }
  ball_.resize(nc);
  for (std::uint32_t cell = 0; cell < nc; ++cell) {
    const std::uint32_t n = sorter.count(cell);
    if (n > 0) ball_[cell] = velocity_ball(store, sorter.start(cell), n);
  }
  auto cell_chi = [&](std::uint32_t cell, bool& capped) {
    if (layer_mode) {
      const auto k = static_cast<std::size_t>(grid.layer_of_cell(cell));
      capped = layer_capped_[k] != 0;
      return layer_chi_[k];
    }
    const double nu = volume_fraction(p_.weight, sorter.count(cell), grid.cell_volume(grid.layer_of_cell(cell)));
    capped = nu > kChiMaxVolumeFraction;
    return carnahan_starling_chi(nu);
  };

  // Neighbourhood of a cell: every cell a point within sigma of it can fall in.
  const int mx = static_cast<int>(std::ceil(1.0 / grid.dx()));
  const int my = static_cast<int>(std::ceil(1.0 / grid.dy()));
  const int mz = static_cast<int>(std::ceil(1.0 / grid.min_layer_height()));
  const int nx = grid.nx(), ny = grid.ny();
  const bool all_x = 2 * mx + 1 >= nx, all_y = 2 * my + 1 >= ny;
  const bool all_z = grid.periodic_z() && 2 * mz + 1 >= nz;

  for (std::uint32_t cell = 0; cell < nc; ++cell) {
    const std::uint32_t n = sorter.count(cell);
    if (n == 0) continue;
    const std::uint32_t b = sorter.start(cell);
    const int layer = grid.layer_of_cell(cell);
    const int ix = static_cast<int>(cell % ncols) % nx, iy = static_cast<int>(cell % ncols) / nx;
    Ball& home = ball_[cell];

    // Majorant over the neighbourhood.
    double dmax = 0.0, chimax = 1.0, smax = 0.0;
    bool dummy;
    const int z_lo = all_z ? 0 : layer - mz, z_hi = all_z ? nz - 1 : layer + mz;
    for (int kz = z_lo; kz <= z_hi; ++kz) {
      int lz = kz;
      if (grid.periodic_z()) lz = ((kz % nz) + nz) % nz;
      else if (kz < 0 || kz >= nz) continue;
      // Layer mode: the contact point's layer may hold no candidate partner cell of this
      // neighbourhood and still have a g0 above 1, so every layer in range enters.
      if (layer_mode) chimax = std::max(chimax, layer_chi_[static_cast<std::size_t>(lz)]);
      const int y_lo = all_y ? 0 : iy - my, y_hi = all_y ? ny - 1 : iy + my;
      for (int ky = y_lo; ky <= y_hi; ++ky) {
        const int ly = ((ky % ny) + ny) % ny;
        const int x_lo = all_x ? 0 : ix - mx, x_hi = all_x ? nx - 1 : ix + mx;
        for (int kx = x_lo; kx <= x_hi; ++kx) {
          const int lxx = ((kx % nx) + nx) % nx;
          const std::uint32_t nb = static_cast<std::uint32_t>(lz) * ncols +
                                   static_cast<std::uint32_t>(ly) * static_cast<std::uint32_t>(nx) +
                                   static_cast<std::uint32_t>(lxx);
          const std::uint32_t cn = sorter.count(nb);
          if (cn == 0) continue;
          dmax = std::max(dmax, p_.weight * static_cast<double>(cn) / grid.cell_volume(lz));
          if (!layer_mode) chimax = std::max(chimax, cell_chi(nb, dummy));
          smax = std::max(smax, (home.c - ball_[nb].c).norm() + ball_[nb].R);
        }
      }
    }
    bool capped_here;
    diagnose(grid, store, b, n, layer, cell_chi(cell, capped_here), dt, tally);
    double G = home.R + smax;
    double M = dmax * chimax * G;
    if (!(M > 0.0)) continue;
    const double rate_per_M = 0.5 * static_cast<double>(n) * 4.0 * kPi;
    double lambda = rate_per_M * M;
    for (double t = rng.uniform() / lambda; t < dt; t += 1.0 / lambda) {
      ++tally.candidates;
      const std::uint32_t li = rng.below(n);
      const Vec3 nrm = rng.sphere();
      Particle& pi = store.p[b + li];
      std::uint32_t other;
      if (!grid.locate(pi.r.x() - nrm.x(), pi.r.y() - nrm.y(), pi.r.z() - nrm.z(), other)) continue;
      const std::uint32_t on = sorter.count(other);
      const std::uint32_t neff = other == cell ? on - 1 : on;
      if (neff == 0) continue;
      std::uint32_t lj = rng.below(neff);
      if (other == cell && lj >= li) ++lj;
      const std::uint32_t jj = sorter.start(other) + lj;
      Particle& pj = store.p[jj];
      const double vn = (pi.v - pj.v).dot(nrm);
      const double u = rng.uniform();
      if (!(vn < 0.0)) continue;
      // g0 at the contact point r_i - n/2.
      bool capped = false;
      double chi;
      if (layer_mode) {
        const auto k = static_cast<std::size_t>(grid.layer_at(pi.r.z() - 0.5 * nrm.z()));
        chi = layer_chi_[k];
        capped = layer_capped_[k] != 0;
      } else {
        std::uint32_t mid;
        if (!grid.locate(pi.r.x() - 0.5 * nrm.x(), pi.r.y() - 0.5 * nrm.y(), pi.r.z() - 0.5 * nrm.z(), mid))
          mid = cell;
        chi = cell_chi(mid, capped);
      }
      const double num = p_.weight * static_cast<double>(neff) / grid.cell_volume(grid.layer_of_cell(other)) *
                         chi * (-vn);
      if (num > M) ++tally.majorant_misses;
      if (!(u * M < num)) continue;
      const ImpactOutcome o = collide_grains(cp, nrm, pi.v, pj.v, store.w_at(b + li), store.w_at(jj));
      tally.dissipated += o.energy_loss;
      ++tally.collisions;
      if (capped) ++tally.chi_capped;
      if (observer) observer(pi.r.z() - 0.5 * nrm.z());
      // Keep the bound: enlarge the two balls and this cell's majorant.
      Ball& there = ball_[other];
      const double ri = (pi.v - home.c).norm();
      if (ri > home.R) home.R = ri * (1.0 + 1e-12);
      const double rj = (pj.v - there.c).norm();
      if (rj > there.R) there.R = rj * (1.0 + 1e-12);
      smax = std::max(smax, (home.c - there.c).norm() + there.R);
      if (other == cell) smax = std::max(smax, home.R);
      const double G_new = home.R + smax;
      if (G_new > G) {
        G = G_new;
        M = dmax * chimax * G;
        lambda = rate_per_M * M;
      }
    }
  }
}

}  // namespace shaker::kinetic
