// Accumulates the paper's measurements (docs/physics.md §7) from snapshots of the grains taken
// at fixed phases of the cycle, in horizontal slabs, with one-standard-error bars from block
// (batch) averages over cycles. Mergeable across independent replicas.

// What is measured (per phase p and slab k; slab k covers [z_min + k h, z_min + (k+1) h) and a
// grain counts in the slab holding its centre; grains outside the slabs are ignored):
//   nu    = (grains in the slab per snapshot, averaged over the snapshots at phase p) pi/6 / (area h)
//   Tx    = (1/2) <(vx - <vx>)^2 + (vy - <vy>)^2>,  Tz = <(vz - <vz>)^2>,  T = (2 Tx + Tz)/3
//   c_x   = (v_i - <v_i>)/sqrt(2 Tx), i = x, y pooled (each component about its own mean)
//   gamma3 = M3/M2^(3/2), gamma4 = M4/M2^2 - 3 of c_x (M_n central moments, 1/N normalisation)
// Averages <.> are over all grains of that slab and phase in all snapshots (pooled), with the
// 1/N (population) normalisation of the paper's definitions.
//
// Moments: each (block, phase, slab) keeps the count and the running mean and central sums
// M2, M3, M4 (Welford/Terriberry one-sample updates, Pebay's pairwise formulas to combine blocks
// and replicas), for vx and vy, and mean and M2 for vz. This has no cancellation problem for any
// mean flow (unlike raw power sums) and merging is exact up to round-off.
//
// Error bars: blocks (the `block` labels given to add_snapshot, i.e. groups of cycles, in label
// order) are joined into batches of 2^k consecutive blocks, k the largest that leaves at least
// kMinBatches batches (k = 0 with fewer blocks). The plain error of a field is the delete-one-
// batch jackknife of its pooled estimator: with theta_(-b) the estimate from all batches but b
// (the batches that sampled that phase; prefix and suffix sums of the moments make each one
// exact and cheap),
//   se^2 = (n - 1)/n sum_b (theta_(-b) - mean_b theta_(-b))^2.
// For nu with equal snapshots per batch this is exactly std(batch means)/sqrt(n). For the
// nonlinear fields (T, gamma3, gamma4) it is the error of the pooled estimate itself, also in
// sparse slabs where a batch alone holds only a few grains and its own estimate would be biased
// and bounded (sample kurtosis of a few values).
// The dense layer's fluctuations outlive short batches, so consecutive batches are correlated:
// rho, the lag-1 autocorrelation of consecutive pseudo-values (each series about its own mean),
// is pooled over the phases and the slabs within kRhoSlabs, and where it is significant
// (raw rho > 3 / sqrt(pairs pooled)) the error is se sqrt((1 + rho) / (1 - rho)) (the AR(1)
// factor, rho freed of its first-order small-sample bias (1 + 3 rho)/n and at most kRhoMax);
// otherwise se. rho is reported in err_rho. Calibration: docs/validation.md §3.
// Fewer than 2 leave-one-out estimates, or (T, Tx, Tz, gamma3, gamma4) fewer than kMinGrainBatches
// batches (all of them when there are fewer) holding grains of that slab and phase: err = NaN (with all grains in one batch every
// leave-one-out estimate but one would be the same, and the jackknife would claim no error). A field with no (or too few) samples is NaN:
// nu with no snapshot at that phase; T, Tx, Tz with fewer than 2 grains; gamma3/gamma4 also when
// M2 = 0.
//
// VDF (histograms of c_x on nc bins over [-c_max, c_max]): c_x needs the pooled mean and Tx,
// which are only known at the end, and the samples cannot be stored. Method: a self-adjusting
// fine histogram of the raw velocity per (phase, slab, component x/y), re-binned onto c at finish.
//   * Fine bins have width 2^k (integer k >= -30) and are aligned on multiples of 2^k (bin j is
//     [j 2^k, (j+1) 2^k)); the window holds vdf_fine_bins bins starting at the bin of the
//     smallest sample. k is the smallest value for which all samples seen so far (their min and
//     max) fit in the window. When a new sample extends the range, k grows and pairs of aligned
//     bins are summed: this coarsening is exact. The state (k, window, counts) is therefore a pure
//     function of the set of samples, independent of their order: merging replicas gives exactly
//     (bit for bit) the histogram of a single sampler fed all the snapshots.
//   * Resolution: 2^k < 2 (v_max - v_min)/(vdf_fine_bins - 1) (v_min, v_max over all samples of
//     that component). With the default 1024 fine bins and c bins 0.125 wide this is about 10 to
//     20 fine bins per c bin for a Gaussian slab of 1e5 samples per component (the power-of-two
//     width costs up to a factor 2), and about 4 or more if tails reach |c| ~ 8.
//     vdf_resolution() reports it per phase and slab.
//   * Re-binning at finish: c edge e maps to v = <v_i> + e sqrt(2 Tx); the cumulative count F(v)
//     is evaluated with linear interpolation inside the fine bin holding v (uniform density there)
//     and rounded to an integer; the c-bin counts are the differences. The counts are integers,
//     non-negative, and sum exactly to the number of samples with |c| < c_max (exactly all samples
//     when none lies beyond c_max). Stated error: for each component, |count - exact count| of a
//     c bin is at most the count of the fine bin holding its lower edge plus that of the fine bin
//     holding its upper edge (4 fine bins for x and y pooled). In practice each edge is
//     off by about sqrt(n_f/6) (n_f the count of the straddling fine bin: where its samples sit
//     inside it is unknown) plus a bias N |f'| delta^2/8 (delta the fine width) plus <= 1/2 from
//     rounding; with r fine bins per c bin this is a fraction of order 1/sqrt(r) of the c bin's own
//     Poisson noise sqrt(count), and it does not bias the shape (measured: docs/validation.md
//     §3.1). Where Tx is undefined or zero the counts are zero.
// Memory: at most nphases*nz*2*vdf_fine_bins 64-bit counters (25 MB for 5 x 300 x 1024; only
// slabs that received grains allocate theirs) plus 11 doubles per (block, phase, slab) (132 kB
// per block for 5 x 300); independent of the number of samples. raw() stores only the used part
// of each histogram window.
//
// Velocities: a grain with a non-finite position or velocity, or |v_i| >= kMaxSpeed, is skipped
// and counted in skipped(); such a grain means a broken state upstream.
#pragma once
#include <cstdint>
#include <map>
#include <vector>

#include "core/grain.hpp"

namespace shaker {

struct ProfileGrid {
  double z_min = 0.0;      // lower edge of the first slab (sigma)
  double bin_height = 1.0; // sigma
  int nz = 300;            // number of slabs
  int nphases = 5;         // phases sampled per cycle
  double area = 400.0;     // horizontal cross-section of the box (sigma^2): nu = N_bin pi/6 / (area h)
  int nc = 80;             // c_x histogram bins on [-c_max, c_max]
  double c_max = 5.0;
  int vdf_fine_bins = 1024;  // fine velocity bins per (phase, slab, component) behind the c_x VDF
  bool vdf = true;           // false: moments only, no c_x histograms (vdf_counts stay zero)
};

// Fields of /profiles (docs/output.md), each [nphases][nz] flattened row-major (phase major).
struct Profiles {
  std::vector<double> z, phase;  // bin centres; phases are filled in by the caller
  std::vector<double> nu, T, Tx, Tz, gamma3, gamma4;
  std::vector<double> nu_err, T_err, Tx_err, Tz_err, gamma3_err, gamma4_err;
  // Errors of each phase's deviation from the average over the phases (x_ph - mean_ph x), the
  // same jackknife taken batch by batch on the deviation, without the AR(1) factor. The phases'
  // own errors share the layer's slow fluctuations (which move every phase alike), so comparing
  // phases needs these: in the dense layer they are 3-8 times smaller than the *_err.
  std::vector<double> nu_dev_err, T_dev_err, Tx_dev_err, Tz_dev_err, gamma3_dev_err, gamma4_dev_err;
  // How the errors were made (header): batches of err_batch_blocks consecutive blocks, and the
  // lag-1 autocorrelation of consecutive batches behind each field's AR(1) factor, [6][nz] in
  // the order nu, T, Tx, Tz, gamma3, gamma4 (NaN where no error).
  int err_batches = 0, err_batch_blocks = 1;
  std::vector<double> err_rho;
  // The leave-one-out estimates behind the errors, [6][err_batches][nphases][nz] in the field
  // order of err_rho (NaN where a batch had no estimate): the error of any quantity derived from
  // several phases or slabs (a mean over a height window, a slope) is the same jackknife taken on
  // that quantity batch by batch, which keeps the correlations between slabs that share grains.
  std::vector<double> jackknife;
  std::vector<double> c_edges;                 // [nc+1]
  std::vector<std::uint64_t> vdf_counts;       // [nphases][nz][nc]
};

namespace profile_detail {
struct Moments4 {  // running mean and central sums sum (x - mean)^n, n = 2, 3, 4
  double mean = 0.0, m2 = 0.0, m3 = 0.0, m4 = 0.0;
};
struct Moments2 {
  double mean = 0.0, m2 = 0.0;
};
struct Cell {  // one (block, phase, slab)
  double n = 0.0;  // grains (an integer, exact in a double up to 2^53)
  Moments4 x, y;
  Moments2 z;
};
struct Block {
  std::vector<std::uint64_t> snapshots;  // [nphases]
  std::vector<Cell> cells;               // [nphases][nz]
};
struct Hist {  // self-adjusting fine histogram of one velocity component (see the file comment)
  std::uint64_t n = 0;
  double vmin = 0.0, vmax = 0.0;
  int k = 0;              // fine bin width 2^k
  std::int64_t j0 = 0;    // index of the window's first bin: floor(vmin / 2^k)
  std::vector<std::uint64_t> counts;  // [vdf_fine_bins] once n > 0
};
}  // namespace profile_detail

class ProfileSampler {
 public:
  static constexpr std::size_t kMinBatches = 10;  // blocks are joined into batches while this many remain
  static constexpr int kMinGrainBatches = 3;      // batches holding grains a T, T_x, T_z, gamma error needs (all of them when fewer)
  static constexpr int kRhoSlabs = 2;             // slabs either side pooled into a slab's rho
  static constexpr double kRhoMax = 0.9;          // largest rho used (an error factor of 4.4)
  static constexpr double kMaxSpeed = 1048576.0;  // 2^20 sqrt(g sigma): larger |v_i| is skipped

  // Throws std::invalid_argument on a grid with nz, nphases, nc, vdf_fine_bins < 1 (fine bins
  // < 2), or non-positive bin_height, area, c_max.
  explicit ProfileSampler(const ProfileGrid& grid);

  // One snapshot of all grains at phase index `phase` in block `block` (blocks are groups of
  // cycles; the error bars come from the spread between blocks). Throws std::out_of_range for
  // phase outside [0, nphases) or block < 0.
  void add_snapshot(int phase, int block, const std::vector<GrainState>& grains);

  // Pooled estimates over all snapshots, and their standard errors from the block spread.
  // c_x uses the mean and T_x of the bin and phase over all samples; x and y are pooled.
  // Fills z (bin centres), c_edges and every field; leaves `phase` empty for the caller.
  Profiles finish() const;

  // Raw accumulators (for checkpoints and for merging replicas). raw() is a self-describing
  // array of doubles (header with the grid, then blocks, then histograms); restore() replaces
  // this sampler's state with it and throws std::invalid_argument if it is malformed or was made
  // with a different grid. restore(raw()) reproduces the state bit for bit.
  std::vector<double> raw() const;
  void restore(const std::vector<double>& raw);
  // Adds another sampler's samples (same grid, else std::invalid_argument). Blocks with the same
  // label are combined (label replicas' blocks differently to keep them as separate blocks).
  // Equals a single sampler fed all snapshots: histograms exactly, moments up to round-off.
  void merge(const ProfileSampler& other);

  const ProfileGrid& grid() const { return grid_; }

  // Grains skipped for a non-finite position or velocity or |v_i| >= kMaxSpeed.
  std::uint64_t skipped() const { return skipped_; }

  // VDF resolution: fine bins per c_x bin, [nphases][nz], the smaller of the x and y histograms
  // (c bin width times sqrt(2 Tx) over the fine width); NaN where the VDF is empty.
  std::vector<double> vdf_resolution() const;

 private:
  ProfileGrid grid_;
  std::map<int, profile_detail::Block> blocks_;  // by block label
  std::vector<profile_detail::Hist> hists_;      // [nphases][nz][2] (x, y)
  std::uint64_t skipped_ = 0;

  profile_detail::Block& block(int label);
  profile_detail::Cell pooled(int phase, int slab) const;
};

// Periodic-cube time series (/timeseries, docs/output.md), unit mass and diameter, K = 4I/(m sigma^2):
//   T_translational = <|v - <v>|^2>/3
//   T_rotational    = I <|w|^2>/3, I = K/4 (w itself, no mean spin subtracted)
//   a2 = <C^4>/<C^4>_MB - 1 = <C^4>/(15 T^2) - 1 = (3/5) <C^4>/<C^2>^2 - 1,
//        C = |v - <v>| the 3D peculiar speed, T = T_translational (<C^4>_MB = 15 T^2 for m = 1).
// All NaN for an empty list; a2 NaN when T = 0.
struct CubeMoments {
  double T_translational = 0.0;
  double T_rotational = 0.0;
  double a2 = 0.0;
};
CubeMoments cube_moments(const GrainList& grains, double K = 0.4);

}  // namespace shaker
