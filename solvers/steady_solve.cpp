// Solution strategy for the steady column (see steady_solve.hpp; docs/hydro.md §4).

// Continuation in the restitution starts from e = 1, where both closures have Gamma = 0 and
// mu_D = 0, so that T = T0 is the exact solution; e is then lowered with an adaptive step
// (grown by 1.5 after a success, halved after a failure). Continuation in the mass starts from a
// column 1/1000 as heavy (dilute, nearly isothermal) and multiplies the mass by up to 4 per step.
// Pseudo-transient continuation (Kelley & Keyes, SIAM J. Numer. Anal. 35, 508 (1998),
// doi:10.1137/S0036142996304796) solves R(u) - (u - u_old)/dtau = 0 on the flux rows (the
// Dirichlet row stays algebraic; the rows are scaled by their Jacobian diagonal, so this is local
// time stepping), grows dtau by the ratio of successive residual norms (switched evolution
// relaxation, at least doubling while the residual falls) and ends with a plain Newton solve.
#include "solvers/steady_solve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>

#include "core/interrupt.hpp"

namespace shaker::hydro {

std::size_t SolveRecord::stage_index(const std::string& name) {
  for (std::size_t i = 0; i < stage_names.size(); ++i)
    if (stage_names[i] == name) return i;
  stage_names.push_back(name);
  return stage_names.size() - 1;
}

void SolveRecord::append(const std::string& stage_name, const SolveResult& r) {
  const auto k = static_cast<std::uint64_t>(stage_index(stage_name));
  for (double x : r.history) {
    residuals.push_back(x);
    stage_of.push_back(k);
  }
  newton_iterations += r.iterations;
  ++solves;
  residual = r.residual;
}

namespace {

// Relative error of the column's height above z_bottom that a solution at the lid may have.
constexpr double kMaxTopError = 1e-3;

std::string sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2e", x);
  return b;
}

}  // namespace

std::string SolveRecord::history_text() const {
  std::ostringstream o;
  for (std::size_t k = 0; k < stage_names.size(); ++k) {
    std::vector<double> r;
    for (std::size_t i = 0; i < residuals.size(); ++i)
      if (stage_of[i] == k) r.push_back(residuals[i]);
    o << "\n  " << stage_names[k] << ": ";
    if (k < notes.size()) o << notes[k] << "; ";
    o << r.size() << " residuals";
    if (!r.empty()) {
      o << ":";
      const std::size_t show = 6;
      for (std::size_t i = 0; i < r.size(); ++i) {
        if (r.size() > 2 * show && i == show) {
          o << " ...";
          i = r.size() - show;
        }
        o << " " << sci(r[i]);
      }
    }
  }
  return o.str();
}

namespace {

// R(u) - (u - u_old)/dtau on all rows but the Dirichlet one (the last).
class PseudoTransient final : public BandSystem {
 public:
  PseudoTransient(const SteadyModel& m, const std::vector<double>& u_old, double dtau)
      : m_(m), u_old_(u_old), dtau_(dtau) {}
  int size() const override { return m_.size(); }
  int half_bandwidth() const override { return m_.half_bandwidth(); }
  bool residual(const double* u, double* r) const override {
    if (!m_.residual(u, r)) return false;
    for (int i = 0; i + 1 < size(); ++i) r[i] -= (u[i] - u_old_[static_cast<std::size_t>(i)]) / dtau_;
    return true;
  }
  bool jacobian(const double* u, BandMatrix& J) const override {
    if (!m_.jacobian(u, J)) return false;
    for (int i = 0; i + 1 < size(); ++i) J.at(i, i) -= 1.0 / dtau_;
    return true;
  }

 private:
  const SteadyModel& m_;
  const std::vector<double>& u_old_;
  double dtau_;
};

class Strategy {
 public:
  Strategy(const StrategySettings& s, SolveRecord& rec) : s_(s), rec_(rec), backend_(make_backend(s.backend)) {}

  bool newton(const BandSystem& sys, std::vector<double>& u, const std::string& stage, SolveSettings st) {
    throw_if_interrupted();  // SIGINT/SIGTERM: seen between solves (the backends are C code)
    std::vector<double> trial = u;
    const SolveResult r = backend_->solve(sys, trial, st);
    rec_.append(stage, r);
    last_message_ = r.message;
    if (r.converged) u = std::move(trial);
    return r.converged;
  }
  bool newton(const SteadyModel& m, std::vector<double>& u, const std::string& stage) {
    return newton(m, u, stage, s_.newton);
  }

  void note(const std::string& stage, const std::string& text) {
    const std::size_t k = rec_.stage_index(stage);
    if (rec_.notes.size() <= k) rec_.notes.resize(k + 1);
    rec_.notes[k] = text;
  }

  bool restitution_continuation(const ModelParams& p, std::vector<double>& u) {
    const std::string stage = "continuation in restitution";
    const double target = p.closure.restitution;
    if (target >= 1.0) {
      note(stage, "skipped (elastic)");
      return false;
    }
    ModelParams q = p;
    q.closure.restitution = 1.0;
    std::vector<double> v = SteadyModel(q).initial_guess();  // exact at e = 1
    double e = 1.0, step = 0.25 * (1.0 - target);
    for (int k = 0; k < s_.max_continuation_solves; ++k) {
      const double next = std::max(target, e - step);
      q.closure.restitution = next;
      std::vector<double> w = v;
      if (newton(SteadyModel(q), w, stage)) {
        v = std::move(w);
        e = next;
        if (e <= target) {
          u = v;
          note(stage, "converged after " + std::to_string(k + 1) + " solves");
          return true;
        }
        step *= 1.5;
      } else {
        step *= 0.5;
        if (step < 1e-4 * (1.0 - target)) {
          note(stage, "failed at e = " + std::to_string(next) + " (step too small; " + last_message_ + ")");
          return false;
        }
      }
    }
    note(stage, "failed: solve limit reached at e = " + std::to_string(e));
    return false;
  }

  bool mass_continuation(const ModelParams& p, std::vector<double>& u) {
    const std::string stage = "continuation in mass";
    ModelParams q = p;
    const double target = p.mass;
    double m = target * 1e-3, factor = 4.0;
    q.mass = m;
    q.top_load = p.top_load * m / target;
    std::vector<double> v = SteadyModel(q).initial_guess();
    bool have = false;
    for (int k = 0; k < s_.max_continuation_solves; ++k) {
      const double next = have ? std::min(target, m * factor) : m;
      q.mass = next;
      q.top_load = p.top_load * next / target;
      std::vector<double> w = v;
      if (newton(SteadyModel(q), w, stage)) {
        v = std::move(w);
        m = next;
        have = true;
        if (m >= target) {
          u = v;
          note(stage, "converged after " + std::to_string(k + 1) + " solves");
          return true;
        }
        factor = std::min(4.0, factor * factor);
      } else {
        if (!have) {
          note(stage, "failed: even the light column does not converge (" + last_message_ + ")");
          return false;
        }
        factor = std::sqrt(factor);
        if (factor < 1.0 + 1e-4) {
          note(stage, "failed at mass " + sci(next) + " (step too small; " + last_message_ + ")");
          return false;
        }
      }
    }
    note(stage, "failed: solve limit reached at mass " + sci(m));
    return false;
  }

  bool pseudo_transient(const ModelParams& p, std::vector<double>& u) {
    const std::string stage = "pseudo-transient";
    const SteadyModel model(p);
    std::vector<double> v = model.initial_guess(), r(v.size());
    if (!model.residual(v.data(), r.data())) {
      note(stage, "failed: the isothermal start is outside the model's domain");
      return false;
    }
    double rnorm = max_norm(r), dtau = 0.1;  // in units of the scaled Jacobian's diagonal (~1)
    SolveSettings inner = s_.newton;
    inner.tolerance = std::max(s_.newton.tolerance, 1e-10);
    inner.max_iterations = std::min(s_.newton.max_iterations, 20);
    const auto k_stage = static_cast<std::uint64_t>(rec_.stage_index(stage));
    for (int step = 0; step < s_.max_pseudo_steps; ++step) {
      const std::vector<double> old = v;
      std::vector<double> w = v;
      if (!newton(PseudoTransient(model, old, dtau), w, stage + " step", inner)) {
        dtau *= 0.25;
        if (dtau < 1e-14) {
          note(stage, "failed: pseudo time step underflow after " + std::to_string(step) + " steps");
          return false;
        }
        continue;
      }
      v = std::move(w);
      if (!model.residual(v.data(), r.data())) return false;
      const double rnew = max_norm(r);
      rec_.residuals.push_back(rnew);
      rec_.stage_of.push_back(k_stage);
      // SER growth, at least doubling while the residual does not grow (a slowly falling
      // residual would otherwise keep dtau small for ever), halving when it grows.
      const double ratio = rnorm / std::max(rnew, 1e-300);
      dtau *= ratio >= 1.0 ? std::clamp(2.0 * ratio, 2.0, 10.0) : 0.5;
      rnorm = rnew;
      if (rnorm <= s_.newton.tolerance || rnorm < 1e-3 || dtau > 1e8) {
        std::vector<double> t = v;
        if (newton(model, t, stage)) {
          u = t;
          note(stage, "converged after " + std::to_string(step + 1) + " pseudo time steps");
          return true;
        }
      }
    }
    note(stage, "failed: " + std::to_string(s_.max_pseudo_steps) + " pseudo time steps (hydro.max_pseudo_steps) without convergence");
    return false;
  }

 private:
  const StrategySettings& s_;
  SolveRecord& rec_;
  std::unique_ptr<NonlinearBackend> backend_;
  std::string last_message_;
};

std::string describe_failure(const ModelParams& p, const StrategySettings& s, const SolveRecord& rec) {
  std::ostringstream o;
  o << "hydro: the steady solver did not converge (backend " << to_string(s.backend) << ", tolerance "
    << sci(s.newton.tolerance) << ", max_iterations " << s.newton.max_iterations << "; T0 = " << p.bottom_temperature
    << ", mass above z0 = " << p.mass << ", e = " << p.closure.restitution << "). Residual history (max-norm of the "
    << "scaled residual):" << rec.history_text();
  double best = std::numeric_limits<double>::infinity();
  for (double r : rec.residuals) best = std::min(best, r);
  if (best > s.newton.tolerance && best < 1e3 * s.newton.tolerance)
    o << "\n  The residual stalls at " << sci(best) << ", just above the tolerance: the tolerance is probably below the "
      << "round-off level of the scaled residual, about 1e-16 |ln T| (allowed in practice: hydro.tolerance >= 1e-14).";
  return o.str();
}

}  // namespace

SolveRecord solve_column(const ModelParams& p, const StrategySettings& s, std::vector<double>& u) {
  const SteadyModel model(p);
  if (u.size() != static_cast<std::size_t>(p.points)) u = model.initial_guess();
  SolveRecord rec;
  Strategy st(s, rec);
  std::vector<double> v = u;
  auto done = [&](const std::string& stage) {
    rec.converged = true;
    rec.stage = stage;
    std::vector<double> r(v.size());
    model.residual(v.data(), r.data());
    rec.residual = max_norm(r);
    u = v;
    return rec;
  };
  if (st.newton(model, v, "newton")) {
    st.note("newton", "converged");
    return done("newton");
  }
  st.note("newton", "failed");
  v = u;
  const bool any = s.continuation == ContinuationKind::automatic;
  if ((any || s.continuation == ContinuationKind::restitution) && st.restitution_continuation(p, v))
    return done("continuation in restitution");
  if ((any || s.continuation == ContinuationKind::mass) && st.mass_continuation(p, v)) return done("continuation in mass");
  if (s.pseudo_transient && st.pseudo_transient(p, v)) return done("pseudo-transient");
  throw SolverError(describe_failure(p, s, rec), rec);
}

namespace {

// Warm start on a new grid: ln T interpolated linearly in ln xi from a solution on another grid,
// extrapolated linearly beyond its ends (above the top the dilute column has d ln T / d ln xi
// nearly constant).
std::vector<double> transfer(const ModelParams& from, const std::vector<double>& u, const ModelParams& to) {
  const SteadyModel ma(from), mb(to);
  const std::vector<double>& xa = ma.xi();
  const std::vector<double>& xb = mb.xi();
  std::vector<double> la(xa.size()), out(xb.size());
  for (std::size_t i = 0; i < xa.size(); ++i) la[i] = std::log(xa[i]);
  for (std::size_t k = 0; k < xb.size(); ++k) {
    const double l = std::log(xb[k]);
    std::size_t i = static_cast<std::size_t>(std::upper_bound(la.begin(), la.end(), l) - la.begin());
    i = std::clamp<std::size_t>(i, 1, la.size() - 1);
    const double w = (l - la[i - 1]) / (la[i] - la[i - 1]);
    out[k] = (1.0 - w) * u[i - 1] + w * u[i];
  }
  out.back() = std::log(to.bottom_temperature);
  return out;
}

}  // namespace

LidSolution solve_to_lid(const ModelParams& p, double z_top, const StrategySettings& s) {
  if (!(z_top > p.z_bottom)) throw std::invalid_argument("steady model: the top must lie above the bottom");
  const double span = z_top - p.z_bottom;
  const double l_min = std::log(1e-12), l_max = std::log(1e6);
  // First estimate of l = ln(xi_top / M) from the dilute column without cooling, where T rises as
  // T0 (xi_b/xi)^r with r = mu*/(kappa* - mu*) (r = 0: isothermal): span = (T0/r)((xi_b/xi_t)^r - 1).
  const ReducedCoefficients dc = dilute_coefficients(p.closure);
  const double r = dc.kappa_star > dc.mu_star ? std::min(5.0, dc.mu_star / (dc.kappa_star - dc.mu_star)) : 5.0;
  const double x = span / p.bottom_temperature;
  const double log_ratio = r > 1e-8 ? std::log1p(r * x) / r : x;  // ln(xi_b / xi_t)
  double l0 = log_ratio > 700.0 ? -log_ratio : -std::log(std::expm1(log_ratio));
  l0 = std::clamp(l0, l_min, l_max);

  SolveRecord total;
  struct Point {
    double l, f;
    std::vector<double> u;
    ModelParams q;
  };
  auto merge = [&](const SolveRecord& rec) {
    for (std::size_t i = 0; i < rec.residuals.size(); ++i) {
      total.residuals.push_back(rec.residuals[i]);
      total.stage_of.push_back(total.stage_index(rec.stage_names[static_cast<std::size_t>(rec.stage_of[i])]));
    }
    for (std::size_t k = 0; k < rec.notes.size(); ++k) {
      const std::size_t j = total.stage_index(rec.stage_names[k]);
      if (total.notes.size() <= j) total.notes.resize(j + 1);
      if (!rec.notes[k].empty()) total.notes[j] = rec.notes[k];
    }
    total.newton_iterations += rec.newton_iterations;
    total.solves += rec.solves;
    total.residual = rec.residual;
    total.stage = rec.stage;
  };
  auto eval = [&](double l, const Point* near) -> Point {
    Point pt;
    pt.l = l;
    pt.q = p;
    pt.q.top_load = p.mass * std::exp(l);
    if (near) pt.u = transfer(near->q, near->u, pt.q);
    ++total.lid_iterations;
    try {
      merge(solve_column(pt.q, s, pt.u));
    } catch (const SolverError& e) {
      merge(e.record());
      throw SolverError(std::string(e.what()) + "\n  (while placing the top at z_top = " + std::to_string(z_top) +
                            ", top load " + sci(pt.q.top_load) + ")",
                        total);
    }
    // ln of the column height over the wanted one: nearly linear in l (the top of a dilute column
    // sits a few scale heights above the level where the load is xi_top).
    pt.f = std::log((SteadyModel(pt.q).top_height(pt.u) - p.z_bottom) / span);
    return pt;
  };
  auto finish = [&](const Point& pt, bool at_lid) {
    // The result must meet its own target: a column that stops short of (or overshoots) z_top
    // is not a solution at the lid, whatever the residual says.
    if (at_lid && !(std::abs(pt.f) <= kMaxTopError)) {
      throw SolverError("hydro: the column top lies at " + std::to_string(p.z_bottom + span * std::exp(pt.f)) +
                            " sigma, not at z_top = " + std::to_string(z_top) + " (relative error " + sci(std::expm1(pt.f)) +
                            " of the height above z_bottom, allowed " + sci(kMaxTopError) +
                            "): not written; fewer hydro.grid_points or a smaller hydro.tolerance",
                        total);
    }
    LidSolution out;
    out.params = pt.q;
    out.u = pt.u;
    out.record = total;
    out.record.converged = true;
    out.at_lid = at_lid;
    std::vector<double> res(out.u.size());
    SteadyModel(out.params).residual(out.u.data(), res.data());
    out.record.residual = max_norm(res);
    return out;
  };

  // f(l) = ln((z(top) - z0)/(z_top - z0)) decreases with l. Secant steps (at most 3 in l) until the root is
  // bracketed, then Illinois-modified regula falsi.
  // Relative height error to aim for: what the inner tolerance allows (smooth modes of the
  // solution are accurate to about 0.2 N^2 tol), but not below 1e-10.
  const double n2 = static_cast<double>(p.points) * static_cast<double>(p.points);
  // On a fine grid with a loose tolerance that would accept a column far from the lid: the aim is
  // capped well inside kMaxTopError, which the result must meet.
  const double ztol = std::min(0.1 * kMaxTopError, std::max(1e-10, 2.0 * n2 * s.newton.tolerance));
  Point a = eval(l0, nullptr);
  if (std::abs(a.f) <= ztol) return finish(a, true);
  if (a.f < 0.0 && a.l <= l_min) return finish(a, false);
  Point b = eval(std::clamp(a.l + (a.f > 0.0 ? 0.5 : -0.5), l_min, l_max), &a);
  for (int it = 0; it < 60 && (a.f > 0.0) == (b.f > 0.0); ++it) {
    if (std::abs(b.f) <= ztol) return finish(b, true);
    if (b.f < 0.0 && b.l <= l_min) return finish(b, false);
    if (b.f > 0.0 && b.l >= l_max)
      throw SolverError("hydro: cannot place the top at z_top: even a top load of 1e6 times the mass leaves the column taller", total);
    double step = (b.f != a.f) ? -b.f * (b.l - a.l) / (b.f - a.f) : (b.f > 0.0 ? 1.0 : -1.0);
    // The secant must move in the direction that lowers |f|, by at least 0.1 and at most 3.
    const double dir = b.f > 0.0 ? 1.0 : -1.0;
    if (!(step * dir > 0.0)) step = dir;
    step = dir * std::clamp(std::abs(step), 0.1, 3.0);
    Point c = eval(std::clamp(b.l + step, l_min, l_max), &b);
    a = std::move(b);
    b = std::move(c);
  }
  if ((a.f > 0.0) == (b.f > 0.0)) throw SolverError("hydro: the top could not be bracketed at z_top = " + std::to_string(z_top), total);
  if (a.l > b.l) std::swap(a, b);  // now f(a) > 0 > f(b)
  Point best = std::abs(a.f) < std::abs(b.f) ? a : b;
  double fa = a.f, fb = b.f;
  int side = 0;
  for (int it = 0; it < 100 && std::abs(best.f) > ztol && b.l - a.l > 1e-13; ++it) {
    double l = (fa == fb) ? 0.5 * (a.l + b.l) : b.l - fb * (b.l - a.l) / (fb - fa);
    if (!(l > a.l && l < b.l)) l = 0.5 * (a.l + b.l);
    Point c = eval(l, std::abs(l - a.l) < std::abs(l - b.l) ? &a : &b);
    if (std::abs(c.f) < std::abs(best.f)) best = c;
    if (c.f >= 0.0) {
      a = std::move(c);
      fa = a.f;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = std::move(c);
      fb = b.f;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  if (std::abs(best.f) > std::max(1e-7, 100.0 * ztol))
    throw SolverError("hydro: the top could not be placed at z_top = " + std::to_string(z_top) + " (closest: " +
                          std::to_string(p.z_bottom + span * std::exp(best.f)) + ")",
                      total);
  return finish(best, true);
}

}  // namespace shaker::hydro
