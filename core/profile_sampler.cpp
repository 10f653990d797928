// Slab/phase profiles, block error bars and c_x histograms (method and error in the header).
#include "core/profile_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace shaker {

using profile_detail::Block;
using profile_detail::Cell;
using profile_detail::Hist;
using profile_detail::Moments2;
using profile_detail::Moments4;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMinExp = -30;               // finest fine-bin width 2^-30
constexpr double kRawMagic = 1397244747.0;  // "SHAK"
constexpr double kRawVersion = 1.0;
constexpr std::size_t kCellDoubles = 11;

// --- moments -------------------------------------------------------------------------------

// One-sample update (Terriberry): n1 samples before, n = n1 + 1 after.
inline void add_sample(Moments4& m, double v, double n1) {
  const double n = n1 + 1.0;
  const double d = v - m.mean;
  const double dn = d / n;
  const double dn2 = dn * dn;
  const double t1 = d * dn * n1;
  m.mean += dn;
  m.m4 += t1 * dn2 * (n * n - 3.0 * n + 3.0) + 6.0 * dn2 * m.m2 - 4.0 * dn * m.m3;
  m.m3 += t1 * dn * (n - 2.0) - 3.0 * dn * m.m2;
  m.m2 += t1;
}

inline void add_sample(Moments2& m, double v, double n1) {
  const double n = n1 + 1.0;
  const double d = v - m.mean;
  const double dn = d / n;
  m.mean += dn;
  m.m2 += d * dn * n1;
}

// Pairwise combination (Pebay 2008): a holds na samples, b holds nb, n = na + nb > 0.
void combine(Moments4& a, const Moments4& b, double na, double nb) {
  const double n = na + nb;
  const double d = b.mean - a.mean;
  const double d2 = d * d;
  const double m4 = a.m4 + b.m4 + d2 * d2 * na * nb * (na * na - na * nb + nb * nb) / (n * n * n) +
                    6.0 * d2 * (na * na * b.m2 + nb * nb * a.m2) / (n * n) +
                    4.0 * d * (na * b.m3 - nb * a.m3) / n;
  const double m3 = a.m3 + b.m3 + d * d2 * na * nb * (na - nb) / (n * n) +
                    3.0 * d * (na * b.m2 - nb * a.m2) / n;
  a.m2 = a.m2 + b.m2 + d2 * na * nb / n;
  a.m3 = m3;
  a.m4 = m4;
  a.mean = a.mean + d * nb / n;
}

void combine(Moments2& a, const Moments2& b, double na, double nb) {
  const double n = na + nb;
  const double d = b.mean - a.mean;
  a.m2 = a.m2 + b.m2 + d * d * na * nb / n;
  a.mean = a.mean + d * nb / n;
}

void combine(Cell& a, const Cell& b) {
  if (b.n == 0.0) return;
  if (a.n == 0.0) {
    a = b;
    return;
  }
  combine(a.x, b.x, a.n, b.n);
  combine(a.y, b.y, a.n, b.n);
  combine(a.z, b.z, a.n, b.n);
  a.n += b.n;
}

struct CellFields {
  double Tx = kNaN, Tz = kNaN, T = kNaN, g3 = kNaN, g4 = kNaN;
};

CellFields fields(const Cell& c) {
  CellFields f;
  if (c.n < 2.0) return f;
  const double n2 = 2.0 * c.n;
  f.Tx = (c.x.m2 + c.y.m2) / n2;
  f.Tz = c.z.m2 / c.n;
  f.T = (2.0 * f.Tx + f.Tz) / 3.0;
  if (f.Tx > 0.0) {
    const double m3 = (c.x.m3 + c.y.m3) / n2;
    const double m4 = (c.x.m4 + c.y.m4) / n2;
    f.g3 = m3 / (f.Tx * std::sqrt(f.Tx));
    f.g4 = m4 / (f.Tx * f.Tx) - 3.0;
  }
  return f;
}

// Delete-one-batch jackknife of a pooled estimator (header comment): the estimates theta_(-b)
// from all batches but b, added in batch order (NaN where undefined, which also breaks the chain
// of consecutive pairs), give the standard error and the lag-1 sums of the pseudo-values.
class Jackknife {
 public:
  void add(double theta_minus_b) { t_.push_back(std::isfinite(theta_minus_b) ? theta_minus_b : kNaN); }
  const std::vector<double>& values() const { return t_; }  // the leave-one-out estimates, in batch order
  double error() const {
    const auto [m, n] = mean();
    if (n < 2) return kNaN;
    double ss = 0.0;
    for (const double t : t_)
      if (std::isfinite(t)) ss += (t - m) * (t - m);
    return std::sqrt((n - 1.0) / n * ss);
  }
  // Adds sum d_b d_{b+1} over consecutive pairs, sum d_b^2 and the number of pairs to c1, c0 and
  // pairs, d_b the deviation of theta_(-b) from its mean (the pseudo-values' deviations up to a
  // factor -(n - 1), which cancels in rho = c1 / c0).
  void add_lag1(double& c1, double& c0, double& pairs) const {
    const auto [m, n] = mean();
    if (n < 2) return;
    for (std::size_t i = 0; i < t_.size(); ++i) {
      if (!std::isfinite(t_[i])) continue;
      const double d = t_[i] - m;
      c0 += d * d;
      if (i + 1 < t_.size() && std::isfinite(t_[i + 1])) {
        c1 += d * (t_[i + 1] - m);
        pairs += 1.0;
      }
    }
  }

 private:
  std::pair<double, double> mean() const {
    double sum = 0.0, n = 0.0;
    for (const double t : t_)
      if (std::isfinite(t)) sum += t, n += 1.0;
    return {n > 0.0 ? sum / n : kNaN, n};
  }
  std::vector<double> t_;
};

// --- self-adjusting fine histogram -----------------------------------------------------------

// Index of the width-2^k bin holding v (exact: ldexp is exact and |v| < 2^20, k >= -30).
inline std::int64_t fine_index(double v, int k) {
  return static_cast<std::int64_t>(std::floor(std::ldexp(v, -k)));
}

// Smallest k' >= k for which [vmin, vmax] fits in nfine aligned bins of width 2^k'.
int fitting_exponent(double vmin, double vmax, int k, std::int64_t nfine) {
  while (fine_index(vmax, k) - fine_index(vmin, k) > nfine - 1) ++k;
  return k;
}

// Re-expresses h at exponent k2 >= h.k with window starting at j02 (pure summation of aligned
// bins and a shift: exact).
void regrid(Hist& h, int k2, std::int64_t j02) {
  if (k2 == h.k && j02 == h.j0) return;
  std::vector<std::uint64_t> out(h.counts.size(), 0);
  const int shift = k2 - h.k;
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    if (h.counts[i] == 0) continue;
    const std::int64_t j = h.j0 + static_cast<std::int64_t>(i);
    const std::int64_t j2 = shift >= 63 ? (j < 0 ? -1 : 0) : (j >> shift);  // floor division
    out[static_cast<std::size_t>(j2 - j02)] += h.counts[i];
  }
  h.counts.swap(out);
  h.k = k2;
  h.j0 = j02;
}

// Makes h able to hold the range [lo, hi] (h non-empty).
void extend(Hist& h, double lo, double hi, std::int64_t nfine) {
  if (lo >= h.vmin && hi <= h.vmax) return;
  const double vmin = std::min(lo, h.vmin), vmax = std::max(hi, h.vmax);
  const int k2 = fitting_exponent(vmin, vmax, h.k, nfine);
  regrid(h, k2, fine_index(vmin, k2));
  h.vmin = vmin;
  h.vmax = vmax;
}

void hist_add(Hist& h, double v, std::int64_t nfine) {
  if (h.n == 0) {
    h.counts.assign(static_cast<std::size_t>(nfine), 0);
    h.vmin = h.vmax = v;
    h.k = kMinExp;
    h.j0 = fine_index(v, h.k);
  } else {
    extend(h, v, v, nfine);
  }
  ++h.counts[static_cast<std::size_t>(fine_index(v, h.k) - h.j0)];
  ++h.n;
}

void hist_merge(Hist& a, const Hist& b, std::int64_t nfine) {
  if (b.n == 0) return;
  if (a.n == 0) {
    a = b;
    return;
  }
  // Union state: the exponent is the smallest >= both that fits the union range.
  const double vmin = std::min(a.vmin, b.vmin), vmax = std::max(a.vmax, b.vmax);
  const int k2 = fitting_exponent(vmin, vmax, std::max(a.k, b.k), nfine);
  const std::int64_t j02 = fine_index(vmin, k2);
  Hist bb = b;
  regrid(a, k2, j02);
  regrid(bb, k2, j02);
  for (std::size_t i = 0; i < a.counts.size(); ++i) a.counts[i] += bb.counts[i];
  a.vmin = vmin;
  a.vmax = vmax;
  a.n += b.n;
}

// Adds h re-binned onto c = (v - mean)/s, nc bins on [-c_max, c_max], into out[0..nc).
void rebin_onto_c(const Hist& h, double mean, double s, int nc, double c_max, std::uint64_t* out) {
  if (h.n == 0) return;
  const std::size_t len = h.counts.size();
  std::vector<double> cum(len + 1, 0.0);
  for (std::size_t i = 0; i < len; ++i) cum[i + 1] = cum[i] + static_cast<double>(h.counts[i]);
  const double total = cum[len];
  auto F = [&](double v) {  // samples below v, linear inside a fine bin
    const double u = std::ldexp(v, -h.k) - static_cast<double>(h.j0);
    if (!(u > 0.0)) return 0.0;
    if (u >= static_cast<double>(len)) return total;
    const double fi = std::floor(u);
    const auto i = static_cast<std::size_t>(fi);
    return cum[i] + (u - fi) * static_cast<double>(h.counts[i]);
  };
  const double dc = 2.0 * c_max / nc;
  auto cum_at = [&](int m) {
    const double e = -c_max + m * dc;
    return static_cast<std::uint64_t>(std::llround(F(mean + s * e)));
  };
  std::uint64_t prev = cum_at(0);
  for (int m = 0; m < nc; ++m) {
    const std::uint64_t cur = cum_at(m + 1);
    out[m] += cur - prev;  // F is non-decreasing, so is its rounding
    prev = cur;
  }
}

bool same_grid(const ProfileGrid& a, const ProfileGrid& b) {
  return a.z_min == b.z_min && a.bin_height == b.bin_height && a.nz == b.nz &&
         a.nphases == b.nphases && a.area == b.area && a.nc == b.nc && a.c_max == b.c_max &&
         a.vdf_fine_bins == b.vdf_fine_bins;
}

[[noreturn]] void bad_raw(const std::string& what) {
  throw std::invalid_argument("ProfileSampler::restore: " + what);
}

}  // namespace

// --- ProfileSampler --------------------------------------------------------------------------

ProfileSampler::ProfileSampler(const ProfileGrid& grid) : grid_(grid) {
  if (grid.nz < 1 || grid.nphases < 1 || grid.nc < 1 || grid.vdf_fine_bins < 2)
    throw std::invalid_argument("ProfileGrid: nz, nphases, nc must be >= 1, vdf_fine_bins >= 2");
  if (!(grid.bin_height > 0.0) || !(grid.area > 0.0) || !(grid.c_max > 0.0) ||
      !std::isfinite(grid.z_min) || !std::isfinite(grid.bin_height) || !std::isfinite(grid.area) ||
      !std::isfinite(grid.c_max))
    throw std::invalid_argument("ProfileGrid: bin_height, area, c_max must be finite and > 0");
  hists_.resize(static_cast<std::size_t>(grid.nphases) * static_cast<std::size_t>(grid.nz) * 2);
}

Block& ProfileSampler::block(int label) {
  auto it = blocks_.find(label);
  if (it == blocks_.end()) {
    Block b;
    b.snapshots.assign(static_cast<std::size_t>(grid_.nphases), 0);
    b.cells.resize(static_cast<std::size_t>(grid_.nphases) * static_cast<std::size_t>(grid_.nz));
    it = blocks_.emplace(label, std::move(b)).first;
  }
  return it->second;
}

void ProfileSampler::add_snapshot(int phase, int block_label,
                                  const std::vector<GrainState>& grains) {
  if (phase < 0 || phase >= grid_.nphases)
    throw std::out_of_range("ProfileSampler::add_snapshot: phase index " + std::to_string(phase) +
                            " outside [0, " + std::to_string(grid_.nphases) + ")");
  if (block_label < 0)
    throw std::out_of_range("ProfileSampler::add_snapshot: negative block " +
                            std::to_string(block_label));
  Block& b = block(block_label);
  ++b.snapshots[static_cast<std::size_t>(phase)];
  const std::size_t row = static_cast<std::size_t>(phase) * static_cast<std::size_t>(grid_.nz);
  const auto nfine = static_cast<std::int64_t>(grid_.vdf_fine_bins);
  const double inv_h = 1.0 / grid_.bin_height;
  for (const GrainState& g : grains) {
    const bool finite = g.r.allFinite() && g.v.allFinite();
    if (!finite || std::abs(g.v.x()) >= kMaxSpeed || std::abs(g.v.y()) >= kMaxSpeed ||
        std::abs(g.v.z()) >= kMaxSpeed) {
      ++skipped_;
      continue;
    }
    const double t = (g.r.z() - grid_.z_min) * inv_h;
    if (!(t >= 0.0) || t >= static_cast<double>(grid_.nz)) continue;
    auto k = static_cast<std::size_t>(t);
    // Guard the rounding of (z - z_min)/h against the slab edges themselves.
    const double lo = grid_.z_min + static_cast<double>(k) * grid_.bin_height;
    if (g.r.z() < lo) {
      if (k == 0) continue;
      --k;
    } else if (g.r.z() >= lo + grid_.bin_height) {
      if (k + 1 >= static_cast<std::size_t>(grid_.nz)) continue;
      ++k;
    }
    Cell& c = b.cells[row + k];
    add_sample(c.x, g.v.x(), c.n);
    add_sample(c.y, g.v.y(), c.n);
    add_sample(c.z, g.v.z(), c.n);
    c.n += 1.0;
    if (!grid_.vdf) continue;
    const std::size_t hi = 2 * (row + k);
    hist_add(hists_[hi], g.v.x(), nfine);
    hist_add(hists_[hi + 1], g.v.y(), nfine);
  }
}

Cell ProfileSampler::pooled(int phase, int slab) const {
  const std::size_t idx = static_cast<std::size_t>(phase) * static_cast<std::size_t>(grid_.nz) +
                          static_cast<std::size_t>(slab);
  Cell total;
  for (const auto& [label, b] : blocks_) combine(total, b.cells[idx]);
  return total;
}

Profiles ProfileSampler::finish() const {
  const int np = grid_.nphases, nz = grid_.nz, nc = grid_.nc;
  const std::size_t nf = static_cast<std::size_t>(np) * static_cast<std::size_t>(nz);
  Profiles p;
  p.z.resize(static_cast<std::size_t>(nz));
  for (int k = 0; k < nz; ++k)
    p.z[static_cast<std::size_t>(k)] = grid_.z_min + (k + 0.5) * grid_.bin_height;
  for (auto* f : {&p.nu, &p.T, &p.Tx, &p.Tz, &p.gamma3, &p.gamma4, &p.nu_err, &p.T_err,
                  &p.Tx_err, &p.Tz_err, &p.gamma3_err, &p.gamma4_err, &p.nu_dev_err, &p.T_dev_err,
                  &p.Tx_dev_err, &p.Tz_dev_err, &p.gamma3_dev_err, &p.gamma4_dev_err})
    f->assign(nf, kNaN);
  p.c_edges.resize(static_cast<std::size_t>(nc) + 1);
  const double dc = 2.0 * grid_.c_max / nc;
  for (int m = 0; m <= nc; ++m) p.c_edges[static_cast<std::size_t>(m)] = -grid_.c_max + m * dc;
  p.vdf_counts.assign(nf * static_cast<std::size_t>(nc), 0);
  const double nu_unit = std::numbers::pi / 6.0 / (grid_.area * grid_.bin_height);

  // Batches for the error bars: runs of 2^level consecutive blocks, the longest runs that still
  // leave kMinBatches batches (all blocks as they are when there are fewer).
  std::vector<const Block*> order;
  for (const auto& [label, b] : blocks_) order.push_back(&b);
  int level = 0;
  while ((order.size() + (std::size_t{2} << level) - 1) / (std::size_t{2} << level) >= kMinBatches) ++level;
  const std::size_t span = std::size_t{1} << level;
  std::vector<Block> batches;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i % span == 0)
      batches.push_back(Block{std::vector<std::uint64_t>(static_cast<std::size_t>(np), 0), std::vector<Cell>(nf)});
    Block& t = batches.back();
    for (std::size_t ph = 0; ph < static_cast<std::size_t>(np); ++ph) t.snapshots[ph] += order[i]->snapshots[ph];
    for (std::size_t c = 0; c < nf; ++c) combine(t.cells[c], order[i]->cells[c]);
  }
  p.err_batch_blocks = static_cast<int>(span);
  p.err_batches = static_cast<int>(batches.size());
  // Per field, phase and slab the batch estimates; the lag-1 sums are pooled over phases.
  constexpr int kFields = 6;  // nu, T, Tx, Tz, gamma3, gamma4 (the order of Profiles::err_rho)
  std::vector<Jackknife> se(static_cast<std::size_t>(kFields) * nf);
  std::vector<Cell> pre(batches.size() + 1), suf(batches.size() + 1);
  std::vector<int> grain_batches(nf, 0);  // batches holding grains, per phase and slab
  std::vector<double> c1(static_cast<std::size_t>(kFields * nz), 0.0), c0(c1), pairs(c1);
  p.jackknife.assign(static_cast<std::size_t>(kFields) * batches.size() * nf, kNaN);
  const auto loo = [&](int q, std::size_t b, std::size_t idx) -> double& {
    return p.jackknife[(static_cast<std::size_t>(q) * batches.size() + b) * nf + idx];
  };

  for (int ph = 0; ph < np; ++ph) {
    double snaps = 0.0;
    for (const auto& [label, b] : blocks_)
      snaps += static_cast<double>(b.snapshots[static_cast<std::size_t>(ph)]);
    for (int k = 0; k < nz; ++k) {
      const std::size_t idx = static_cast<std::size_t>(ph) * static_cast<std::size_t>(nz) +
                              static_cast<std::size_t>(k);
      const Cell total = pooled(ph, k);
      if (snaps > 0.0) p.nu[idx] = total.n / snaps * nu_unit;
      const CellFields f = fields(total);
      p.Tx[idx] = f.Tx;
      p.Tz[idx] = f.Tz;
      p.T[idx] = f.T;
      p.gamma3[idx] = f.g3;
      p.gamma4[idx] = f.g4;

      // Leave-one-out estimates from prefix and suffix sums of the batches' moments.
      Jackknife* e = &se[static_cast<std::size_t>(kFields) * idx];
      const std::size_t nb = batches.size();
      pre[0] = Cell{};
      for (std::size_t b = 0; b < nb; ++b) {
        pre[b + 1] = pre[b];
        combine(pre[b + 1], batches[b].cells[idx]);
      }
      suf[nb] = Cell{};
      for (std::size_t b = nb; b-- > 0;) {
        suf[b] = batches[b].cells[idx];
        combine(suf[b], suf[b + 1]);
      }
      for (std::size_t b = 0; b < nb; ++b) {
        const double s_b = static_cast<double>(batches[b].snapshots[static_cast<std::size_t>(ph)]);
        if (!(s_b > 0.0)) continue;  // this phase was not sampled in that batch: no data to leave out
        const Cell& c = batches[b].cells[idx];
        if (c.n > 0.0) ++grain_batches[idx];
        e[0].add(snaps - s_b > 0.0 ? (total.n - c.n) / (snaps - s_b) * nu_unit : kNaN);
        Cell rest = pre[b];
        combine(rest, suf[b + 1]);
        const CellFields fb = fields(rest);
        e[1].add(fb.T);
        e[2].add(fb.Tx);
        e[3].add(fb.Tz);
        e[4].add(fb.g3);
        e[5].add(fb.g4);
        for (int q = 0; q < kFields; ++q) loo(q, b, idx) = e[q].values().back();
      }
      for (int q = 0; q < kFields; ++q)
        e[q].add_lag1(c1[static_cast<std::size_t>(q * nz + k)], c0[static_cast<std::size_t>(q * nz + k)],
                      pairs[static_cast<std::size_t>(q * nz + k)]);

      if (std::isfinite(f.Tx) && f.Tx > 0.0) {
        const double s = std::sqrt(2.0 * f.Tx);
        std::uint64_t* out = &p.vdf_counts[idx * static_cast<std::size_t>(nc)];
        rebin_onto_c(hists_[2 * idx], total.x.mean, s, nc, grid_.c_max, out);
        rebin_onto_c(hists_[2 * idx + 1], total.y.mean, s, nc, grid_.c_max, out);
      }
    }
  }
  // Batches that are still correlated: the AR(1) factor sqrt((1 + rho) / (1 - rho)) from the
  // lag-1 autocorrelation of consecutive pseudo-values, pooled over the phases and the slabs
  // within kRhoSlabs (which share the layer's slow fluctuations), applied where it is significant
  // (raw rho > 3 / sqrt(pairs), three standard errors of rho for uncorrelated batches). Each
  // series is taken about its own mean, which biases the raw estimate low by (1 + 3 rho) / n for
  // n batches (Marriott & Pope 1954, doi:10.1093/biomet/41.3-4.390); that is undone to first
  // order, and rho is kept at most kRhoMax.
  p.err_rho.assign(static_cast<std::size_t>(kFields * nz), kNaN);
  std::vector<double>* errs[kFields] = {&p.nu_err, &p.T_err, &p.Tx_err, &p.Tz_err, &p.gamma3_err, &p.gamma4_err};
  const double nbat = static_cast<double>(batches.size());
  const int min_grain_batches = std::min<int>(kMinGrainBatches, static_cast<int>(batches.size()));
  const auto slot = [nz](int ph, int k) {
    return static_cast<std::size_t>(ph) * static_cast<std::size_t>(nz) + static_cast<std::size_t>(k);
  };
  const auto jackknife = [&se](int q, std::size_t idx) -> const Jackknife& {
    return se[static_cast<std::size_t>(kFields) * idx + static_cast<std::size_t>(q)];
  };
  // nu always has an error; the other fields only where grains were seen in enough batches.
  const auto has_error = [&](int q, std::size_t idx) { return q == 0 || grain_batches[idx] >= min_grain_batches; };
  for (int q = 0; q < kFields; ++q) {
    for (int k = 0; k < nz; ++k) {
      double s1 = 0.0, s0 = 0.0, sp = 0.0;
      for (int j = std::max(0, k - kRhoSlabs); j <= std::min(nz - 1, k + kRhoSlabs); ++j) {
        const std::size_t qj = static_cast<std::size_t>(q * nz + j);
        s1 += c1[qj];
        s0 += c0[qj];
        sp += pairs[qj];
      }
      const double raw = s0 > 0.0 && sp > 0.0 ? s1 / s0 : kNaN;
      const double rho = std::isfinite(raw) ? std::min(nbat > 3.0 ? (nbat * raw + 1.0) / (nbat - 3.0) : raw, kRhoMax) : kNaN;
      const bool correlated = std::isfinite(raw) && raw > 3.0 / std::sqrt(sp);
      const double factor = correlated ? std::sqrt((1.0 + rho) / (1.0 - rho)) : 1.0;
      for (int ph = 0; ph < np; ++ph) {
        const std::size_t idx = slot(ph, k);
        (*errs[q])[idx] = has_error(q, idx) ? jackknife(q, idx).error() * factor : kNaN;
      }
      p.err_rho[static_cast<std::size_t>(q * nz + k)] = rho;
    }
  }
  // Errors of the deviations from the phase average: batch b's leave-one-out deviation of phase ph
  // is theta_ph(-b) - mean over phases of theta(-b), so what moves every phase alike cancels
  // batch by batch. Needs every phase's estimate from the same batches (a phase missing from a
  // batch, possible only in a run's last partial block, leaves the slab without these errors).
  std::vector<double>* devs[kFields] = {&p.nu_dev_err, &p.T_dev_err, &p.Tx_dev_err, &p.Tz_dev_err, &p.gamma3_dev_err, &p.gamma4_dev_err};
  std::vector<double> mean_b(batches.size());
  for (int q = 0; q < kFields; ++q) {
    for (int k = 0; k < nz; ++k) {
      const auto at = [&](int ph) -> const std::vector<double>& { return jackknife(q, slot(ph, k)).values(); };
      bool aligned = true;
      for (int ph = 0; ph < np; ++ph) aligned = aligned && at(ph).size() == batches.size();
      if (!aligned || np < 2) continue;
      for (std::size_t b = 0; b < batches.size(); ++b) {
        double m = 0.0;
        for (int ph = 0; ph < np; ++ph) m += at(ph)[b];  // NaN if any phase has none: skipped below
        mean_b[b] = m / np;
      }
      for (int ph = 0; ph < np; ++ph) {
        const std::size_t idx = slot(ph, k);
        if (!has_error(q, idx)) continue;
        Jackknife d;
        for (std::size_t b = 0; b < batches.size(); ++b) d.add(at(ph)[b] - mean_b[b]);
        (*devs[q])[idx] = d.error();
      }
    }
  }
  return p;
}

std::vector<double> ProfileSampler::vdf_resolution() const {
  const std::size_t nf =
      static_cast<std::size_t>(grid_.nphases) * static_cast<std::size_t>(grid_.nz);
  std::vector<double> res(nf, kNaN);
  const double dc = 2.0 * grid_.c_max / grid_.nc;
  for (int ph = 0; ph < grid_.nphases; ++ph) {
    for (int k = 0; k < grid_.nz; ++k) {
      const std::size_t idx = static_cast<std::size_t>(ph) * static_cast<std::size_t>(grid_.nz) +
                              static_cast<std::size_t>(k);
      const CellFields f = fields(pooled(ph, k));
      if (!(std::isfinite(f.Tx) && f.Tx > 0.0)) continue;
      const int kmax = std::max(hists_[2 * idx].k, hists_[2 * idx + 1].k);
      res[idx] = dc * std::sqrt(2.0 * f.Tx) / std::ldexp(1.0, kmax);
    }
  }
  return res;
}

void ProfileSampler::merge(const ProfileSampler& other) {
  if (&other == this) {
    const ProfileSampler copy = other;
    merge(copy);
    return;
  }
  if (!same_grid(grid_, other.grid_) || grid_.vdf != other.grid_.vdf)
    throw std::invalid_argument("ProfileSampler::merge: the samplers have different grids");
  for (const auto& [label, ob] : other.blocks_) {
    Block& b = block(label);
    for (std::size_t i = 0; i < b.snapshots.size(); ++i) b.snapshots[i] += ob.snapshots[i];
    for (std::size_t i = 0; i < b.cells.size(); ++i) combine(b.cells[i], ob.cells[i]);
  }
  const auto nfine = static_cast<std::int64_t>(grid_.vdf_fine_bins);
  for (std::size_t i = 0; i < hists_.size(); ++i) hist_merge(hists_[i], other.hists_[i], nfine);
  skipped_ += other.skipped_;
}

// Layout: [magic, version, nphases, nz, nc, c_max, z_min, bin_height, area, vdf_fine_bins,
// skipped, nblocks], then per block [label, snapshots[nphases], cells[nphases*nz][11] as
// (n, x.mean, x.m2, x.m3, x.m4, y.mean, y.m2, y.m3, y.m4, z.mean, z.m2)], then per histogram
// (phase, slab, component) either [0] (empty) or [n, vmin, vmax, k, j0, len, counts[len]] with
// len the used part of the window. Integers are exact in doubles (all < 2^53).
std::vector<double> ProfileSampler::raw() const {
  std::vector<double> r = {kRawMagic,
                           kRawVersion,
                           static_cast<double>(grid_.nphases),
                           static_cast<double>(grid_.nz),
                           static_cast<double>(grid_.nc),
                           grid_.c_max,
                           grid_.z_min,
                           grid_.bin_height,
                           grid_.area,
                           static_cast<double>(grid_.vdf_fine_bins),
                           static_cast<double>(skipped_),
                           static_cast<double>(blocks_.size())};
  for (const auto& [label, b] : blocks_) {
    r.push_back(label);
    for (std::uint64_t s : b.snapshots) r.push_back(static_cast<double>(s));
    for (const Cell& c : b.cells) {
      r.insert(r.end(), {c.n, c.x.mean, c.x.m2, c.x.m3, c.x.m4, c.y.mean, c.y.m2, c.y.m3, c.y.m4,
                         c.z.mean, c.z.m2});
    }
  }
  for (const Hist& h : hists_) {
    if (h.n == 0) {
      r.push_back(0.0);
      continue;
    }
    std::size_t len = h.counts.size();
    while (len > 0 && h.counts[len - 1] == 0) --len;
    r.insert(r.end(), {static_cast<double>(h.n), h.vmin, h.vmax, static_cast<double>(h.k),
                       static_cast<double>(h.j0), static_cast<double>(len)});
    for (std::size_t i = 0; i < len; ++i) r.push_back(static_cast<double>(h.counts[i]));
  }
  return r;
}

void ProfileSampler::restore(const std::vector<double>& r) {
  std::size_t pos = 0;
  auto next = [&]() {
    if (pos >= r.size()) bad_raw("truncated array");
    return r[pos++];
  };
  auto next_count = [&](double max) {  // a non-negative integer <= max
    const double v = next();
    if (!(v >= 0.0 && v <= max && v == std::floor(v))) bad_raw("bad integer field");
    return v;
  };
  if (next() != kRawMagic) bad_raw("not a ProfileSampler state");
  if (next() != kRawVersion) bad_raw("unknown version");
  ProfileGrid g = grid_;
  g.nphases = static_cast<int>(next_count(1e9));
  g.nz = static_cast<int>(next_count(1e9));
  g.nc = static_cast<int>(next_count(1e9));
  g.c_max = next();
  g.z_min = next();
  g.bin_height = next();
  g.area = next();
  g.vdf_fine_bins = static_cast<int>(next_count(1e9));
  if (!same_grid(g, grid_)) bad_raw("state was made with a different grid");
  constexpr double kMaxInt = 9007199254740992.0;  // 2^53
  const auto skipped = static_cast<std::uint64_t>(next_count(kMaxInt));
  const auto nblocks = static_cast<std::size_t>(next_count(kMaxInt));
  const std::size_t ncell = static_cast<std::size_t>(g.nphases) * static_cast<std::size_t>(g.nz);
  std::map<int, Block> blocks;
  for (std::size_t ib = 0; ib < nblocks; ++ib) {
    const auto label = static_cast<int>(next_count(std::numeric_limits<int>::max()));
    if (blocks.count(label)) bad_raw("duplicate block label");
    Block b;
    b.snapshots.resize(static_cast<std::size_t>(g.nphases));
    for (auto& s : b.snapshots) s = static_cast<std::uint64_t>(next_count(kMaxInt));
    b.cells.resize(ncell);
    if (r.size() - pos < ncell * kCellDoubles) bad_raw("truncated array");
    for (Cell& c : b.cells) {
      c.n = next_count(kMaxInt);
      c.x = {next(), next(), next(), next()};
      c.y = {next(), next(), next(), next()};
      c.z = {next(), next()};
    }
    blocks.emplace(label, std::move(b));
  }
  std::vector<Hist> hists(ncell * 2);
  const auto nfine = static_cast<std::size_t>(g.vdf_fine_bins);
  for (Hist& h : hists) {
    h.n = static_cast<std::uint64_t>(next_count(kMaxInt));
    if (h.n == 0) continue;
    h.vmin = next();
    h.vmax = next();
    const double k = next();
    if (!(k >= kMinExp && k <= 1100 && k == std::floor(k))) bad_raw("bad histogram exponent");
    h.k = static_cast<int>(k);
    const double j0 = next();
    if (!(std::abs(j0) < kMaxInt && j0 == std::floor(j0))) bad_raw("bad histogram window");
    h.j0 = static_cast<std::int64_t>(j0);
    const auto len = static_cast<std::size_t>(next_count(static_cast<double>(nfine)));
    h.counts.assign(nfine, 0);
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < len; ++i) {
      h.counts[i] = static_cast<std::uint64_t>(next_count(kMaxInt));
      sum += h.counts[i];
    }
    if (sum != h.n) bad_raw("histogram counts do not add up");
    if (!(h.vmin <= h.vmax) || std::abs(h.vmin) >= kMaxSpeed || std::abs(h.vmax) >= kMaxSpeed ||
        fine_index(h.vmin, h.k) != h.j0 ||
        fine_index(h.vmax, h.k) - h.j0 >= static_cast<std::int64_t>(nfine))
      bad_raw("inconsistent histogram window");
  }
  if (pos != r.size()) bad_raw("trailing data");
  blocks_ = std::move(blocks);
  hists_ = std::move(hists);
  skipped_ = skipped;
}

// --- periodic cube ---------------------------------------------------------------------------

CubeMoments cube_moments(const GrainList& grains, double K) {
  CubeMoments m{kNaN, kNaN, kNaN};
  if (grains.empty()) return m;
  const double n = static_cast<double>(grains.size());
  Vec3 mean = Vec3::Zero();
  for (const GrainState& g : grains) mean += g.v;
  mean /= n;
  double c2 = 0.0, c4 = 0.0, w2 = 0.0;
  for (const GrainState& g : grains) {
    const double s = (g.v - mean).squaredNorm();
    c2 += s;
    c4 += s * s;
    w2 += g.w.squaredNorm();
  }
  c2 /= n;
  c4 /= n;
  w2 /= n;
  m.T_translational = c2 / 3.0;
  m.T_rotational = (K / 4.0) * w2 / 3.0;
  if (c2 > 0.0) m.a2 = c4 / (15.0 * m.T_translational * m.T_translational) - 1.0;
  return m;
}

}  // namespace shaker
