// Convergence of the DSMC: the error of a steady observable of a driven bed against the time step
// and the cell height, with the observed orders from a fit, and the statistical noise against
// simulators per cell. Writes dsmc_convergence.csv, dsmc_convergence.svg and dsmc_noise.csv into
// $DSMC_REPORT_DIR (default: the working directory) for docs/dsmc_results.md §2-3.

// Theory: the symmetric (Strang) splitting makes the time-step error of steady averages second
// order, and the cell-averaged collision partners make the cell-size error second order
// (Hadjiconstantinou, Phys. Fluids 12, 2634 (2000), doi:10.1063/1.1289393; Alexander, Garcia &
// Alder, Phys. Fluids 10, 1540 (1998), doi:10.1063/1.869674; Garcia & Wagner, Phys. Fluids 12,
// 2621 (2000)), both only with enough simulators per cell N_c: with few, a third error mixes with
// the other two (Rader, Gallis, Torczynski & Wagner, Phys. Fluids 18, 077102 (2006), Fourier flow;
// here it grows like the weight). With whole-layer cells N_c is proportional to the layer height,
// so at a fixed weight refining the layers makes that error grow.
//
// The bed: 1875 grains on 25 x 25 sigma^2 (3 per sigma^2), the paper's forcing and grains (walton
// e0 = 0.9, mu = 0.5, beta0 = 0.35), Boltzmann, weight 1/4 (7500 simulators, so N_c ~ 15 even next
// to the plate in 0.25 sigma layers). It is collision dominated: a hot dilute gas under a floating
// layer at about 13 sigma above the plate (nu ~ 0.11, mean free path ~ 1 sigma, mean free time
// ~ 0.2 periods), about 1.9 grain-grain collisions per grain per cycle. (A dilute bed hides the
// order: its errors are mostly below the noise in the asymptotic range; docs/dsmc_results.md §2.2.)
//
// Observable: grain-grain collisions per grain per cycle, counted over the whole run (every step,
// every phase), so its correlation time is that of the layer (a few cycles, not the long flights
// of the few grains flying high). Statistics: R independent replicas per knob value (own seed, own
// random initial state, 30 cycles of relaxation, then the production cycles); the error bar is
// the replica standard error. Steps are incommensurate with the plate period (0.618 periods / m).
//
// Fit: X(h) = X_inf + C h^p by weighted least squares over all values of the knob, the limit X_inf
// a free parameter (no reference run is assumed exact); p is found by profiling chi^2 over p (the
// model is linear in X_inf and C for fixed p), its standard error from chi^2(p) = chi^2_min + 1,
// inflated by sqrt(chi^2_min / dof) when that exceeds 1. The other knob is held at a small value
// (dz = 0.5 sigma for the time-step sweep, dt = 0.019 periods for the cell-height sweep): its own
// error is common to the sweep and goes into X_inf.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Dense>

#include "dsmc_validation_util.hpp"

using namespace shaker;
using namespace shaker::kinetic;
using namespace shaker::kinetic::validation;

namespace {

constexpr double kPhi = 0.6180339887498949;
constexpr double kWidth = 25.0;
constexpr double kGrains = 1875.0;
// Simulator weight: 1/4 here; DSMC_CONVERGENCE_WEIGHT overrides it for the long offline run of
// docs/dsmc_results.md §2.2 (the few-simulator error falls with the weight, the cost grows as 1/weight).
double weight() {
  static const double w = [] {
    const char* e = std::getenv("DSMC_CONVERGENCE_WEIGHT");
    const double v = e ? std::strtod(e, nullptr) : 0.25;
    return v > 0.0 && v <= 1.0 ? v : 0.25;
  }();
  return w;
}
constexpr int kWarmupCycles = 30;

std::string report_path(const std::string& name) {
  const char* dir = std::getenv("DSMC_REPORT_DIR");
  return (dir ? std::string(dir) + "/" : std::string()) + name;
}

double plate_omega() { return 2.0 * std::numbers::pi * 169.0 * std::sqrt(165e-6 / 9.81); }
double plate_period() { return 2.0 * std::numbers::pi / plate_omega(); }

struct Replica {
  double collisions = 0;    // grain-grain collisions per grain per cycle
  double z = 0;             // mean height at phase 0 (for the record)
  double dissipated = 0;    // grain-grain dissipation per grain per cycle (for the record)
  double lambda = 0, tau = 0;  // densest 1-sigma slab at phase 0: mean free path, time (periods)
};

// The bed of a sweep: grains on kWidth x kWidth and the grains per simulator.
struct Bed {
  double grains = kGrains;
  double weight = 0.25;
};

Replica run_bed(const Bed& bed, double dt_periods, double cell_height, int cycles, std::uint64_t seed) {
  DsmcParams p;
  p.width_x = p.width_y = kWidth;
  p.height = 300.0;
  p.plate.amplitude = 3.0;
  p.plate.omega = plate_omega();
  const double period = plate_period();
  p.time_step = dt_periods * period;
  p.cell_height = cell_height;
  p.model = CollisionModel::boltzmann;
  p.weight = bed.weight;
  p.seed = seed;
  const auto n = static_cast<std::size_t>(std::lround(bed.grains / bed.weight));
  const DsmcState s = validation::driven_bed_state(n, kWidth, seed);
  Simulation sim(p, s);
  sim.advance_to(kWarmupCycles * period);
  const double c0 = static_cast<double>(sim.counters().grain_collisions);
  const double d0 = sim.budget().dissipated_grain;
  std::vector<double> hist(300, 0.0), v2(300, 0.0);
  double zsum = 0;
  for (int c = 0; c < cycles; ++c) {
    sim.advance_to(sim.time() + period);
    for (const auto& q : sim.grains()) {
      zsum += q.r.z();
      const int k = static_cast<int>(q.r.z());
      if (k >= 0 && k < 300) {
        hist[static_cast<std::size_t>(k)] += 1;
        v2[static_cast<std::size_t>(k)] += q.v.squaredNorm() / 3.0;
      }
    }
  }
  Replica r;
  const double sims = static_cast<double>(n);
  r.collisions = (static_cast<double>(sim.counters().grain_collisions) - c0) / sims / cycles;
  r.dissipated = (sim.budget().dissipated_grain - d0) / bed.grains / cycles;
  r.z = zsum / sims / cycles;
  std::size_t kmax = 0;
  for (std::size_t k = 0; k < hist.size(); ++k)
    if (hist[k] > hist[kmax]) kmax = k;
  const double dens = bed.weight * hist[kmax] / cycles / (kWidth * kWidth);
  const double T = v2[kmax] / hist[kmax];
  r.lambda = 1.0 / (std::sqrt(2.0) * std::numbers::pi * dens);
  r.tau = 1.0 / (4.0 * std::sqrt(std::numbers::pi) * dens * std::sqrt(T)) / period;
  return r;
}

struct Point {
  double dt = 0, dz = 0;  // periods, sigma
  double weight = 0;
  std::vector<Replica> reps;
  double x = 0, se = 0;   // mean collisions per grain per cycle and its replica standard error
  double z = 0, z_se = 0, diss = 0, diss_se = 0, lambda = 0, tau = 0;
};

Point run_point(const Bed& bed, double dt, double dz, int replicas, int cycles, std::uint64_t seed0) {
  Point pt;
  pt.dt = dt;
  pt.dz = dz;
  pt.weight = bed.weight;
  // The replicas are independent runs (own seed, own initial state): they run on all cores, and the
  // result does not depend on how they are scheduled.
  pt.reps.resize(static_cast<std::size_t>(replicas));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int r; (r = next++) < replicas;)
      pt.reps[static_cast<std::size_t>(r)] = run_bed(bed, dt, dz, cycles, seed0 + static_cast<std::uint64_t>(r));
  };
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, replicas);
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(worker);
  worker();
  for (std::thread& th : pool) th.join();
  std::vector<double> x, z, d, l, t;
  for (const Replica& rep : pt.reps) {
    x.push_back(rep.collisions);
    z.push_back(rep.z);
    d.push_back(rep.dissipated);
    l.push_back(rep.lambda);
    t.push_back(rep.tau);
  }
  pt.x = mean(x);
  pt.se = std_error(x);
  pt.z = mean(z);
  pt.z_se = std_error(z);
  pt.diss = mean(d);
  pt.diss_se = std_error(d);
  pt.lambda = mean(l);
  pt.tau = mean(t);
  return pt;
}

// Weighted least squares of y on k columns basis(p, i, j) (row i, column j), linear in the k
// coefficients for a fixed p, with p profiled over [0.2, 5] in steps of 0.001 (Eigen). The
// standard error of p comes from chi^2(p) <= chi^2_min + s^2, s^2 = max(1, chi^2_min / dof),
// dof = rows - k - 1; the coefficients' covariance is scaled by s^2 likewise.
struct ProfiledFit {
  double p = 0, p_se = 0, chi2 = 0, chi2_p2 = 0;  // chi2_p2: chi^2 with p fixed to 2
  int dof = 0;
  Eigen::VectorXd c;    // coefficients at the best p
  Eigen::MatrixXd cov;  // their covariance, scaled by s^2
};

template <class Basis>
ProfiledFit profiled_fit(const std::vector<double>& y, const std::vector<double>& se, int k, Basis basis) {
  const auto m = static_cast<Eigen::Index>(y.size());
  auto solve = [&](double p, Eigen::VectorXd& c, Eigen::MatrixXd& cov) {
    Eigen::MatrixXd A(m, k);
    Eigen::VectorXd b(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const auto r = static_cast<std::size_t>(i);
      for (int j = 0; j < k; ++j) A(i, j) = basis(p, r, j) / se[r];
      b(i) = y[r] / se[r];
    }
    const Eigen::MatrixXd N = A.transpose() * A;
    cov = N.inverse();
    c = N.ldlt().solve(A.transpose() * b);
    return (A * c - b).squaredNorm();
  };
  ProfiledFit f;
  f.dof = static_cast<int>(m) - k - 1;
  f.chi2 = std::numeric_limits<double>::infinity();
  std::vector<double> ps, chis;
  for (double p = 0.2; p <= 5.0 + 1e-9; p += 0.001) {
    Eigen::VectorXd c;
    Eigen::MatrixXd cov;
    const double chi2 = solve(p, c, cov);
    ps.push_back(p);
    chis.push_back(chi2);
    if (chi2 < f.chi2) {
      f.chi2 = chi2;
      f.p = p;
      f.c = c;
      f.cov = cov;
    }
  }
  const double s2 = std::max(1.0, f.dof > 0 ? f.chi2 / f.dof : 1.0);
  double lo = ps.back(), hi = ps.front();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (chis[i] <= f.chi2 + s2) {
      lo = std::min(lo, ps[i]);
      hi = std::max(hi, ps[i]);
    }
  f.p_se = 0.5 * (hi - lo);
  f.cov *= s2;
  Eigen::VectorXd c2;
  Eigen::MatrixXd cov2;
  f.chi2_p2 = solve(2.0, c2, cov2);
  return f;
}

struct Fit {
  double limit = 0, C = 0, p = 0, p_se = 0, limit_se = 0, chi2 = 0;
  int dof = 0;
};

// X(h) = X_inf + C h^p with X_inf, C, p free.
Fit power_fit(const std::vector<double>& h, const std::vector<double>& y, const std::vector<double>& se) {
  const ProfiledFit pf = profiled_fit(y, se, 2, [&](double p, std::size_t i, int j) {
    return j == 0 ? 1.0 : std::pow(h[i], p);
  });
  Fit f;
  f.p = pf.p;
  f.p_se = pf.p_se;
  f.chi2 = pf.chi2;
  f.dof = pf.dof;
  f.limit = pf.c(0);
  f.C = pf.c(1);
  f.limit_se = std::sqrt(pf.cov(0, 0));
  return f;
}

// A knob's error with the few-simulator term beside it, over sweeps of the knob h at two or more
// weights W: X(h, W) = X_inf + C h^p + D f(h, W). The few-simulator error is the Kac-process
// correlation of the N_c ~ dz / W simulators a layer holds, built up over a step: about
// dt W / dz, so f = W / h for the layer height (dt fixed) and f = W h for the time step (dz
// fixed).
enum class FewTerm { per_height, times_step };
struct JointFit {
  double limit = 0, C = 0, D = 0, D_se = 0, p = 0, p_se = 0, chi2 = 0, chi2_p2 = 0;
  int dof = 0;
};

JointFit joint_fit(const std::vector<double>& h, const std::vector<double>& w, const std::vector<double>& y,
                   const std::vector<double>& se, FewTerm few) {
  const ProfiledFit pf = profiled_fit(y, se, 3, [&](double p, std::size_t i, int j) {
    if (j == 0) return 1.0;
    if (j == 1) return std::pow(h[i], p);
    return few == FewTerm::per_height ? w[i] / h[i] : w[i] * h[i];
  });
  JointFit f;
  f.p = pf.p;
  f.p_se = pf.p_se;
  f.chi2 = pf.chi2;
  f.chi2_p2 = pf.chi2_p2;
  f.dof = pf.dof;
  f.limit = pf.c(0);
  f.C = pf.c(1);
  f.D = pf.c(2);
  f.D_se = std::sqrt(pf.cov(2, 2));
  return f;
}

// Log-log plot of |X(h) - X_inf| against h (in units of the densest layer's mean free time or
// path), with the replica error bars, the fitted C h^p and a slope-2 guide; self-contained SVG.
void write_svg(const std::string& path, const std::vector<std::vector<double>>& xs,
               const std::vector<std::vector<double>>& ys, const std::vector<std::vector<double>>& es,
               const std::vector<std::string>& names, const std::vector<Fit>& fits,
               const std::vector<double>& scale) {
  const double W = 600, H = 440, L = 80, R = 20, T = 20, B = 60;
  const double x0 = std::log10(0.05), x1 = std::log10(5.0), y0 = std::log10(3e-4), y1 = std::log10(0.5);
  auto px = [&](double x) { return L + (std::log10(x) - x0) / (x1 - x0) * (W - L - R); };
  auto py = [&](double y) {
    const double ly = std::clamp(std::log10(std::max(y, 1e-12)), y0, y1);
    return H - B - (ly - y0) / (y1 - y0) * (H - T - B);
  };
  std::ofstream f(path);
  f << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  f << "<rect x='" << L << "' y='" << T << "' width='" << W - L - R << "' height='" << H - T - B
    << "' fill='none' stroke='black'/>\n";
  for (double d : {0.1, 1.0})
    f << "<text x='" << px(d) - 10 << "' y='" << H - B + 16 << "'>" << d << "</text>\n";
  for (double d : {1e-3, 1e-2, 1e-1})
    f << "<text x='" << L - 45 << "' y='" << py(d) + 4 << "'>" << d << "</text>\n";
  f << "<text x='" << L + 10 << "' y='" << H - 15
    << "'>time step / mean free time (o);  layer height / mean free path (s)</text>\n";
  f << "<text x='14' y='" << T + 330 << "' transform='rotate(-90 14," << T + 330
    << ")'>|collisions per grain per cycle - fitted limit|</text>\n";
  const char* colours[] = {"#1f77b4", "#d62728"};
  for (std::size_t s = 0; s < xs.size(); ++s) {
    for (std::size_t i = 0; i < xs[s].size(); ++i) {
      const double e = ys[s][i] - fits[s].limit;
      const double x = px(xs[s][i]), y = py(std::fabs(e));
      const double ylo = py(std::fabs(e) - es[s][i]), yhi = py(std::fabs(e) + es[s][i]);
      f << "<line x1='" << x << "' x2='" << x << "' y1='" << ylo << "' y2='" << yhi << "' stroke='" << colours[s]
        << "'/>\n";
      const char* fill = e > 0 ? "white" : colours[s];  // open symbol: error of the other sign
      if (s == 0)
        f << "<circle cx='" << x << "' cy='" << y << "' r='4' fill='" << fill << "' stroke='" << colours[s] << "'/>\n";
      else
        f << "<rect x='" << x - 4 << "' y='" << y - 4 << "' width='8' height='8' fill='" << fill << "' stroke='"
          << colours[s] << "'/>\n";
    }
    // fitted curve |C| (x * scale)^p
    f << "<polyline fill='none' stroke='" << colours[s] << "' points='";
    const double xa = *std::min_element(xs[s].begin(), xs[s].end()), xb = *std::max_element(xs[s].begin(), xs[s].end());
    for (int k = 0; k <= 40; ++k) {
      const double x = xa * std::pow(xb / xa, k / 40.0);
      f << px(x) << "," << py(std::fabs(fits[s].C) * std::pow(x * scale[s], fits[s].p)) << " ";
    }
    f << "'/>\n";
    char label[240];
    std::snprintf(label, sizeof label, "%s: order %.2f +- %.2f (fit, free limit)", names[s].c_str(), fits[s].p,
                  fits[s].p_se);
    f << "<text x='" << L + 10 << "' y='" << T + 18.0 + 16.0 * static_cast<double>(s) << "' fill='" << colours[s]
      << "'>" << label << "</text>\n";
  }
  // slope-2 guide
  f << "<line x1='" << px(0.1) << "' y1='" << py(1e-3) << "' x2='" << px(1.0) << "' y2='" << py(1e-1)
    << "' stroke='gray' stroke-dasharray='4,3'/>\n<text x='" << px(1.05) << "' y='" << py(0.1)
    << "' fill='gray'>slope 2</text>\n";
  f << "</svg>\n";
}

void csv_point(std::ofstream& csv, const char* knob, const Point& pt, double scaled, const Fit& fit) {
  csv << knob << "," << pt.dt << "," << pt.dz << "," << scaled << "," << pt.reps.size() << "," << pt.x << ","
      << pt.se << "," << pt.x - fit.limit << "," << pt.z << "," << pt.z_se << "," << pt.diss << "," << pt.diss_se
      << "\n";
}

}  // namespace

// The fits themselves: on exact data X = 1.2 - 0.003 h^1.7 (+ D f(h, W)) over the sweeps of the tests they
// return the order, the limit and C or D to round-off (the p grid is 0.001) and chi^2 ~ 0; with
// noise of a known standard error, p stays within 3 of its reported standard errors.
TEST(DsmcConvergence, JointFitRecoversAKnownOrder) {
  {  // the plain power fit likewise, on one sweep without the few-simulator term
    std::vector<double> h, y, se;
    for (double x : {0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0}) {
      h.push_back(x);
      y.push_back(1.2 - 0.003 * std::pow(x, 1.7));
      se.push_back(1e-3);
    }
    const Fit exact = power_fit(h, y, se);
    EXPECT_NEAR(exact.p, 1.7, 1e-9);
    EXPECT_NEAR(exact.limit, 1.2, 1e-9);
    EXPECT_NEAR(exact.C, -0.003, 1e-9);
    EXPECT_LT(exact.chi2, 1e-12);
  }
  for (FewTerm few : {FewTerm::per_height, FewTerm::times_step}) {
    std::vector<double> h, w, y, se;
    for (double weight : {0.25, 0.1})
      for (double x : {0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0}) {
        h.push_back(x);
        w.push_back(weight);
        const double term = few == FewTerm::per_height ? weight / x : weight * x;
        y.push_back(1.2 - 0.003 * std::pow(x, 1.7) + 0.01 * term);
        se.push_back(1e-3);
      }
    const JointFit exact = joint_fit(h, w, y, se, few);
    EXPECT_NEAR(exact.p, 1.7, 1e-9);
    EXPECT_NEAR(exact.limit, 1.2, 1e-9);
    EXPECT_NEAR(exact.D, 0.01, 1e-9);
    EXPECT_LT(exact.chi2, 1e-12);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 1e-3);
    for (double& v : y) v += noise(rng);
    const JointFit noisy = joint_fit(h, w, y, se, few);
    EXPECT_LT(std::fabs(noisy.p - 1.7), 3.0 * noisy.p_se);
    EXPECT_GT(noisy.p_se, 0.0);
  }
}

// Expected: order 2 in both knobs (theory above). Measured (docs/dsmc_results.md §2.2, two
// repetitions): neither single-sweep order reaches 2 over the resolvable range; part of the
// deficit is the few-simulator error (~ dt W / dz, most likely the same pairs meeting again within
// a step's collision phase), the rest the pre-asymptotic range, and 6 replicas give each error
// bar only to about 30%. The asserts follow from these statistics: the time-step order is resolved
// (standard error < 0.4), exceeds 1 by more than 2 standard errors and 2 by less than 3; the
// cell-height order is held by the guard (0.7, 3) with standard error < 0.4. A second time-step
// sweep at 0.4 of the weight, fitted jointly with the first by X = X_inf + C dt^p + E W dt
// (joint_fit), removes the few-simulator part: asserted resolved (standard error < 0.3), within 3
// standard errors of 2 and above 1 by more than 3. The cell-height order 2 is shown by
// CellHeightResolvedBed.
TEST(DsmcConvergence, TimeStepAndCellHeight) {
  const auto wall0 = std::chrono::steady_clock::now();
  const int replicas = 6, cycles = 200;
  const double dz_fixed = 0.5, m_fixed = 32.0;
  const Bed bed{kGrains, weight()};
  // The shared point (dt = phi/32 periods, dz = 0.5) belongs to both sweeps.
  // DSMC_CONVERGENCE_SEED (default 0) shifts every seed: an independent repetition of the whole
  // measurement, to check that the orders scatter by their standard errors.
  const char* seed_env = std::getenv("DSMC_CONVERGENCE_SEED");
  const std::uint64_t shift = seed_env ? 100000 * std::strtoull(seed_env, nullptr, 10) : 0;
  const Point shared = run_point(bed, kPhi / m_fixed, dz_fixed, replicas, cycles, 1000 + shift);
  const double lambda = shared.lambda, tau = shared.tau;
  std::printf("shared point: %.5f +- %.5f collisions per grain per cycle, <z> = %.3f; densest slab: lambda = %.2f "
              "sigma, tau = %.3f periods\n", shared.x, shared.se, shared.z, lambda, tau);
  std::vector<Point> dts, dzs;
  std::uint64_t seed = 2000 + shift;
  for (double m : {4.0, 6.0, 8.0, 12.0, 16.0}) {
    dts.push_back(run_point(bed, kPhi / m, dz_fixed, replicas, cycles, seed));
    seed += 100;
  }
  dts.push_back(shared);
  for (double dz : {0.25, 0.7, 1.0, 1.4, 2.0}) {
    dzs.push_back(run_point(bed, kPhi / m_fixed, dz, replicas, cycles, seed));
    seed += 100;
  }
  dzs.push_back(shared);
  std::sort(dzs.begin(), dzs.end(), [](const Point& a, const Point& b) { return a.dz > b.dz; });
  // The time step once more at 0.4 of the weight: with both sweeps the few-simulator term (about
  // E W dt at the fixed layer height) is fitted beside C dt^p, and p is the order of the
  // splitting proper.
  const Bed fine{kGrains, 0.4 * weight()};
  std::vector<Point> dts_fine;
  for (double m : {4.0, 6.0, 8.0, 12.0, 16.0, 32.0}) {
    dts_fine.push_back(run_point(fine, kPhi / m, dz_fixed, replicas, cycles, seed));
    seed += 100;
  }
  auto series = [](const std::vector<Point>& pts, bool time, std::vector<double>& h, std::vector<double>& y,
                   std::vector<double>& se) {
    for (const Point& pt : pts) {
      h.push_back(time ? pt.dt : pt.dz);
      y.push_back(pt.x);
      se.push_back(pt.se);
    }
  };
  std::vector<double> th, ty, ts, ch, cy, cs;
  series(dts, true, th, ty, ts);
  series(dzs, false, ch, cy, cs);
  const Fit ft = power_fit(th, ty, ts), fc = power_fit(ch, cy, cs);
  for (const Point& pt : dts)
    std::printf("dt = %.4f periods = %.3f tau (dz = %.2f): %.5f +- %.5f, error %+.5f\n", pt.dt, pt.dt / tau, pt.dz,
                pt.x, pt.se, pt.x - ft.limit);
  for (const Point& pt : dzs)
    std::printf("dz = %.2f sigma = %.3f lambda (dt = %.4f): %.5f +- %.5f, error %+.5f\n", pt.dz, pt.dz / lambda, pt.dt,
                pt.x, pt.se, pt.x - fc.limit);
  std::printf("time step:   order %.2f +- %.2f, limit %.5f +- %.5f, chi2 %.2f / %d dof\n", ft.p, ft.p_se, ft.limit,
              ft.limit_se, ft.chi2, ft.dof);
  std::printf("cell height: order %.2f +- %.2f, limit %.5f +- %.5f, chi2 %.2f / %d dof\n", fc.p, fc.p_se, fc.limit,
              fc.limit_se, fc.chi2, fc.dof);
  std::vector<double> jh, jw, jy, js;
  for (const std::vector<Point>* sweep : {&dts, &dts_fine})
    for (const Point& pt : *sweep) {
      jh.push_back(pt.dt);
      jw.push_back(pt.weight);
      jy.push_back(pt.x);
      js.push_back(pt.se);
    }
  const JointFit fj = joint_fit(jh, jw, jy, js, FewTerm::times_step);
  for (const Point& pt : dts_fine)
    std::printf("W = %.2f dt = %.4f periods = %.3f tau: %.5f +- %.5f\n", pt.weight, pt.dt, pt.dt / tau, pt.x, pt.se);
  std::printf("time step, weights %.2f and %.2f jointly: order %.2f +- %.2f, limit %.5f, C %.4f, E %.4f +- %.4f, "
              "chi2 %.2f / %d dof (p = 2: %.2f)\n", weight(), fine.weight, fj.p, fj.p_se, fj.limit, fj.C, fj.D,
              fj.D_se, fj.chi2, fj.dof, fj.chi2_p2);
  std::ofstream csv(report_path("dsmc_convergence.csv"));
  csv << "knob,dt_periods,dz_sigma,value_over_scale,replicas,collisions_per_grain_cycle,se,error_vs_fitted_limit,"
         "z_mean,z_se,dissipated_per_grain_cycle,dissipated_se\n";
  for (const Point& pt : dts) csv_point(csv, "time_step", pt, pt.dt / tau, ft);
  for (const Point& pt : dzs) csv_point(csv, "cell_height", pt, pt.dz / lambda, fc);
  for (const Point& pt : dts_fine) csv_point(csv, "time_step_fine_weight", pt, pt.dt / tau, ft);
  csv << "fit,time_step,order," << ft.p << ",se," << ft.p_se << ",limit," << ft.limit << "," << ft.limit_se
      << ",chi2/dof," << ft.chi2 << "/" << ft.dof << "\n";
  csv << "fit,cell_height,order," << fc.p << ",se," << fc.p_se << ",limit," << fc.limit << "," << fc.limit_se
      << ",chi2/dof," << fc.chi2 << "/" << fc.dof << "\n";
  csv << "fit,time_step_joint,order," << fj.p << ",se," << fj.p_se << ",limit," << fj.limit << ",C," << fj.C
      << ",E," << fj.D << "," << fj.D_se << ",chi2/dof," << fj.chi2 << "/" << fj.dof << ",chi2_p2," << fj.chi2_p2
      << ",fine_weight," << fine.weight << "\n";
  csv << "scale,tau_periods," << tau << ",lambda_sigma," << lambda << ",cycles," << cycles << ",warmup,"
      << kWarmupCycles << ",weight," << weight() << "\n";
  std::vector<double> tx, cx;
  for (double h : th) tx.push_back(h / tau);
  for (double h : ch) cx.push_back(h / lambda);
  write_svg(report_path("dsmc_convergence.svg"), {tx, cx}, {ty, cy}, {ts, cs}, {"time step", "layer height"},
            {ft, fc}, {tau, lambda});
  std::printf("wall %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
  EXPECT_LT(ft.p_se, 0.4);
  EXPECT_GT(ft.p - 1.0, 2.0 * ft.p_se);
  EXPECT_LT(ft.p - 2.0, 3.0 * ft.p_se);
  EXPECT_LT(fj.p_se, 0.3);
  EXPECT_LT(std::fabs(fj.p - 2.0), 3.0 * fj.p_se);
  EXPECT_GT(fj.p - 1.0, 3.0 * fj.p_se);
  EXPECT_LT(fc.p_se, 0.4);
  EXPECT_GT(fc.p, 0.7);
  EXPECT_LT(fc.p, 3.0);
}

// The cell height in a bed whose profile the layers resolve. The bed of TimeStepAndCellHeight
// (3 grains per sigma^2) carries a narrow floating layer: its density peak (nu ~ 0.14, full width
// at half maximum ~ 6 sigma, the tip curved on the scale of the mean free path, 0.86 sigma) is
// resolved only by layers well below 1 sigma (peak nu 0.121, 0.132, 0.138, 0.139 at dz = 2, 1,
// 0.25, 0.125 sigma; docs/dsmc_profiles.png), so over the affordable layers its cell-height error
// is not yet asymptotic (order 1.49 +- 0.08 at weight 0.05; 1.59 +- 0.10 fitted jointly with the
// few-simulator term over weights 1/4 and 0.05). With 2.5 grains per sigma^2 the floating layer
// is a broad hump (peak nu ~ 0.057 at ~20 sigma, full width ~ 18 sigma, mean free path there
// ~ 2 sigma) and 1.17 collisions per grain per cycle.
// Sweep: dz = 0.35 ... 4 sigma (0.17 - 1.9 mean free paths) at dt = phi/32 periods, at two weights
// (1/4 and 1/10), fitted jointly by X = X_inf + C dz^p + D W / dz (joint_fit): the few-simulator
// term is measured, not assumed away, and p is the order of the cell-height error proper.
// Expected: p = 2 (references above); measured in docs/dsmc_results.md §2.1.
// Asserted: the order is resolved (standard error < 0.3), consistent with 2 within 3 standard
// errors, and above 1 by more than 3.
TEST(DsmcConvergence, CellHeightResolvedBed) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double grains = 2.5 * kWidth * kWidth, dt = kPhi / 32.0;
  const int cycles = 200;
  const char* seed_env = std::getenv("DSMC_CONVERGENCE_SEED");
  const std::uint64_t shift = seed_env ? 100000 * std::strtoull(seed_env, nullptr, 10) : 0;
  struct Sweep {
    double weight;
    int replicas;
  };
  const Sweep sweeps[] = {{0.25, 8}, {0.1, 6}};
  const double heights[] = {0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0};
  std::vector<Point> pts;
  std::uint64_t seed = 30000 + shift;
  for (const Sweep& sw : sweeps)
    for (double dz : heights) {
      pts.push_back(run_point(Bed{grains, sw.weight}, dt, dz, sw.replicas, cycles, seed));
      seed += 100;
    }
  std::vector<double> h, w, y, se;
  for (const Point& pt : pts) {
    h.push_back(pt.dz);
    w.push_back(pt.weight);
    y.push_back(pt.x);
    se.push_back(pt.se);
  }
  const JointFit f = joint_fit(h, w, y, se, FewTerm::per_height);
  // the densest 1-sigma slab of the finest point at the smaller weight (the scale of the sweep)
  const Point& ref = pts[std::size(heights)];
  std::ofstream csv(report_path("dsmc_convergence_resolved.csv"));
  csv << "weight,dt_periods,dz_sigma,dz_over_lambda,replicas,collisions_per_grain_cycle,se,few_simulator_term,"
         "cell_height_error,z_mean,z_se,dissipated_per_grain_cycle,dissipated_se\n";
  for (const Point& pt : pts) {
    const double few = f.D * pt.weight / pt.dz;
    std::printf("W = %.2f dz = %.2f sigma = %.3f lambda: %.5f +- %.5f, few-simulator term %+.5f, cell-height "
                "error %+.5f\n", pt.weight, pt.dz, pt.dz / ref.lambda, pt.x, pt.se, few, pt.x - f.limit - few);
    csv << pt.weight << "," << pt.dt << "," << pt.dz << "," << pt.dz / ref.lambda << "," << pt.reps.size() << ","
        << pt.x << "," << pt.se << "," << few << "," << pt.x - f.limit - few << "," << pt.z << "," << pt.z_se << ","
        << pt.diss << "," << pt.diss_se << "\n";
  }
  std::printf("cell height: order %.2f +- %.2f, limit %.5f, C %.5f, D %.5f +- %.5f, chi2 %.2f / %d dof "
              "(p = 2: %.2f); densest slab lambda = %.2f sigma\n", f.p, f.p_se, f.limit, f.C, f.D, f.D_se, f.chi2,
              f.dof, f.chi2_p2, ref.lambda);
  csv << "fit,cell_height_joint,order," << f.p << ",se," << f.p_se << ",limit," << f.limit << ",C," << f.C << ",D,"
      << f.D << "," << f.D_se << ",chi2/dof," << f.chi2 << "/" << f.dof << ",chi2_p2," << f.chi2_p2 << "\n";
  csv << "scale,lambda_sigma," << ref.lambda << ",tau_periods," << ref.tau << ",cycles," << cycles << ",warmup,"
      << kWarmupCycles << ",grains_per_sigma2,2.5\n";
  std::printf("wall %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
  EXPECT_LT(f.p_se, 0.3);
  EXPECT_LT(std::fabs(f.p - 2.0), 3.0 * f.p_se);
  EXPECT_GT(f.p - 1.0, 3.0 * f.p_se);
}

// Noise against simulators per cell: the Haff cooling time t0 fitted in single replicas of a
// Boltzmann cube (e = 0.9) with 1000 cubic cells of half a mean free path, at 1, 3, 10, 30
// simulators per cell (the weight sets how many grains each stands for, the physics is the same).
// Expected: a replica-to-replica scatter falling as 1/sqrt(simulators), and no bias at large
// occupancy. Measured: the rate is unbiased at any occupancy (E[N (N - 1)] = <N>^2), but with one
// or three simulators per cell the same pairs collide again and again, which slows the cooling
// by 3% and 1% (the bias bound below is 5 standard errors plus 4% at 1, 1.5% at 3, 0.5% from 10).
TEST(DsmcConvergence, NoiseAgainstSimulatorsPerCell) {
  const double e = 0.9, t0 = 6.0 / ((1.0 - e * e) * (1.0 + 3.0 * a2_vne(e) / 16.0));
  std::ofstream csv(report_path("dsmc_noise.csv"));
  csv << "simulators_per_cell,simulators,t0_mean,t0_scatter,t0_theory\n";
  std::vector<double> scatter, sims;
  for (double ppc : {1.0, 3.0, 10.0, 30.0}) {
    std::vector<double> fits;
    for (int r = 0; r < 6; ++r) {
      CubeSetup c;
      c.e = e;
      c.simulators = static_cast<std::size_t>(1000 * ppc);
      c.weight = 30.0 / ppc;  // 30000 grains in all
      c.seed = 500 + static_cast<std::uint64_t>(r);
      DsmcParams p = cube_params(c);
      const double n = c.nu * 6.0 / std::numbers::pi;
      const double lambda = 1.0 / (std::sqrt(2.0) * std::numbers::pi * n);
      (void)lambda;
      p.cell_width = p.cell_height = p.width_x / 10.0;
      Simulation sim(p, cube_state(c, p));
      const double omega0 = cube_omega0(c);
      std::vector<double> x, y;
      for (int k = 0; k <= 40; ++k) {
        const double tau = 2.0 * t0 * k / 40;
        sim.advance_to(tau / omega0);
        x.push_back(tau);
        y.push_back(1.0 / std::sqrt(cube_moments(sim.grains()).T_translational) - 1.0);
      }
      fits.push_back(1.0 / slope(x, y));
    }
    const double m = mean(fits), sd = std_error(fits) * std::sqrt(static_cast<double>(fits.size()));
    std::printf("%4.0f simulators per cell (%6.0f): t0 = %.3f, replica scatter %.3f (theory %.3f)\n", ppc,
                1000 * ppc, m, sd, t0);
    csv << ppc << "," << 1000 * ppc << "," << m << "," << sd << "," << t0 << "\n";
    const double bias_allowance = ppc < 2 ? 0.04 : (ppc < 5 ? 0.015 : 0.005);
    EXPECT_NEAR(m, t0, 5.0 * sd / std::sqrt(static_cast<double>(fits.size())) + bias_allowance * t0);
    scatter.push_back(sd);
    sims.push_back(1000 * ppc);
  }
  // scatter * sqrt(simulators) roughly constant (within a factor 2.5 over the range: 6 replicas
  // give each scatter to about 30%; measured ratio 2.0).
  const double first = scatter.front() * std::sqrt(sims.front()), last = scatter.back() * std::sqrt(sims.back());
  EXPECT_LT(std::fabs(std::log(first / last)), std::log(2.5));
}
