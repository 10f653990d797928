// The event loop of the MD: one pending event per grain (lazily invalidated through per-grain
// stamps), predicted from exact free flight, executed with the shared Walton rule, for the
// vibrated bed (gravity, plate, lid, resting mode) or the periodic cube, rough or smooth.
#include "md/engine.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/collision.hpp"
#include "core/interrupt.hpp"
#include "core/plate.hpp"
#include "core/stall.hpp"
#include "md/cell_grid.hpp"
#include "md/event_calendar.hpp"
#include "md/free_flight.hpp"
#include "md/huge_page_allocator.hpp"
#include "md/rest_contact.hpp"
#include "md/state_check.hpp"

namespace shaker::md {
namespace {

constexpr double kRepairTol = 1e-12;      // penetrations beyond this are counted as repairs
constexpr double kRestHorizon = 1.0;      // free-resting pair searches look this far at most
constexpr double kStackReach = 1e-7;      // resting grains this close above a woken one wake too
constexpr std::uint16_t kResting = 1;
constexpr std::uint16_t kGone = 2;  // removed by remove(); unlinked and unscheduled until compaction
// The stall bound (docs/physics.md §5): the loop makes no progress when more than kStallFloor +
// kStallPerGrain × N events pass while the clock moves by less than kStallWindow of itself (of 1
// near t = 0). An honest grain takes part in few events in so short a time (at one instant: at
// most 12 touching neighbours, 3 face crossings, plate, lid, detach, rest crossing, a recheck,
// each perhaps twice through stale predictions), far below 100; a Zeno sequence repeats the same
// few pairs without end, at one instant or creeping by ulps, and reaches the bound after a fixed
// count of events, not after minutes.
constexpr std::uint64_t kStallPerGrain = 100;
constexpr std::uint64_t kStallFloor = 10'000;
constexpr double kStallWindow = 1e-9;
constexpr std::size_t kStallSample = 1'000;  // events past the bound recorded for the message

enum EventType : std::uint8_t {
  kNone,
  kCollide,    // with ev.partner (valid while its stamp is unchanged)
  kCross,      // leaves its cell through face (axis, dir)
  kLid,        // reflects off the lid
  kPlate,      // impact on the plate
  kDetach,     // a resting grain leaves the plate (plate acceleration < -g)
  kRestCross,  // a resting grain changes z cell with the plate
  kRecheck,    // a search horizon was reached: predict again
};

// Memory layout. An event of a random grain touches its Body and its Slot (one cache line each)
// and the Bodies of its neighbours (one line each); everything else a scan or a calendar
// operation needs is in those two records. This matters more than arithmetic: a dilute gas of
// 1e5 grains spends most of its time waiting for memory (see bench_md).

// What a neighbour scan reads.
struct alignas(64) Body {
  double x, y, z;     // at time t; a resting grain stores its height above the plate in z
  double vx, vy, vz;  // at time t; zero while resting
  double t;           // the time the state refers to (per-grain local clock)
  std::int32_t cnext;  // next grain in the same cell
  std::uint32_t flags;
};
static_assert(sizeof(Body) == 64);

// The grain's own bookkeeping: its calendar node, its pending event, the best contact its scans
// found (which is the partner of a kCollide event), its stamp and its cell.
struct alignas(64) Slot {
  double key = 0.0;  // calendar node: event time and links
  std::int32_t qnext = -1, qprev = -1, qwhere = -2;
  std::uint8_t type = kNone;
  std::uint8_t axis = 0;
  std::int8_t dir = 0;
  std::uint8_t horizon = 0;  // the scan met resting grains: the next crossing scans everything
  double cand_t = kInf;      // best contact of the last scans, with
  std::int32_t partner = -1; // its partner and
  std::uint32_t partner_stamp = 0;  // the partner's stamp then (valid while unchanged)
  std::uint32_t stamp = 0;   // changes whenever this grain's trajectory changes
  std::int32_t cprev = -1;   // previous grain in the same cell
  std::uint16_t ix = 0, iy = 0, iz = 0;
};
static_assert(sizeof(Slot) == 64);

struct Candidate {
  double t = kInf;
  std::int32_t partner = -1;
};

struct Kin {
  double x, y, z, vx, vy, vz;
};

struct Spin {
  double x = 0.0, y = 0.0, z = 0.0;
};

struct RestingNeighbour {
  int j;
  double sx, sy, sz;
};

// Invariant that makes one event per grain enough (as in Donev, Torquato & Stillinger, J. Comput.
// Phys. 202, 737 (2005)): for every pair of neighbouring grains, the earlier of their two pending
// events is no later than their next contact. A prediction of grain i scans all its neighbours, so
// it establishes this for every pair containing i; a trajectory change of j re-predicts j; an
// event of k whose partner changed since the prediction (stamp mismatch) is stale and is turned
// into a re-prediction when popped. Cell crossings do not change a trajectory, so after one only
// the 9 newly adjacent cells are scanned and the best contact found so far is kept (when its
// partner is unchanged).
//
// Resting grains (vibrated bed) move with the plate and predict no contacts themselves; every
// change that puts a resting grain next to a free grain (rest start, a resting grain changing
// cell) re-predicts those free grains, whose scans search the pair with awake_resting_contact.
template <bool kBed, bool kRough>
class EngineT final : public FullEngine {
 public:
  EngineT(const MDParams& p, MDState s) : p_(p), state_(std::move(s)) {
    validate_params(p_);
    normalise_state(p_, state_);
    state_.grains.shrink_to_fit();  // the caller's growth slack would stay for the whole run
    state_.last_collision.shrink_to_fit();
    state_.resting.shrink_to_fit();
    grid_ = CellGrid(p_, default_layout(p_, state_.grains.size()));
    if (grid_.x().n > 65535 || grid_.y().n > 65535 || grid_.z().n > 65535)
      throw std::invalid_argument("MD: box too large for the cell grid (more than 65535 cells)");
    validate_state(p_, state_, kRough);
    g_ = kBed ? p_.gravity : 0.0;
    plate_ = p_.plate;
    moving_plate_ = kBed && plate_.amplitude > 0.0 && plate_.omega > 0.0;
    if (!moving_plate_) plate_ = Plate{};  // still plate at z = 0
    detaches_ = moving_plate_ && plate_.max_accel() > g_;
    detach_level_ = detaches_ ? g_ / plate_.max_accel() : 2.0;
    pos_scale_ = std::max({p_.width_x, p_.width_y, p_.height, 1.0});
    elastic_ = p_.collision;
    elastic_.e0 = 1.0;
    elastic_.law = RestitutionLaw::constant;
    rebuild();
    check_initial_overlaps();
    predict_all();
  }

  void advance_to(double t) override {
    if (!(t >= now_))
      throw std::invalid_argument("MD advance_to: time " + std::to_string(t) +
                                  " is before the current time " + std::to_string(now_));
    // An interrupt or a stall inside the advance leaves state() at this stop: grains, resting
    // flags and time change only in sync_all; the live tallies are put back here.
    const EnergyBudget budget = state_.budget;
    const Counters counters = state_.counters;
    last_collision_at_stop_ = state_.last_collision;
    auto roll_back = [&] {
      state_.budget = budget;
      state_.counters = counters;
      state_.last_collision.swap(last_collision_at_stop_);
    };
    try {
      run_until(t);
    } catch (const Interrupted&) {
      roll_back();
      throw;
    } catch (const Stalled&) {
      roll_back();
      throw;
    }
    now_ = t;
    sync_all(t);
    if (gone_count_ > 0) compact();
    rebuild();
    predict_all();
  }

  // ------------------------------------------------ incremental changes (coupling/hybrid)
  void run_to(double t) override {
    if (!(t >= now_))
      throw std::invalid_argument("MD run_to: time " + std::to_string(t) + " is before the current time " +
                                  std::to_string(now_));
    run_until(t);
    now_ = t;
  }
  std::size_t external_count() const override { return int_of_.size(); }
  bool present(std::size_t ext) const override { return ext < int_of_.size() && int_of_[ext] >= 0; }
  GrainState grain_now(std::size_t ext) const override { return state_at(internal(ext), now_); }
  bool resting_now(std::size_t ext) const override { return (body_[internal(ext)].flags & kResting) != 0; }
  void free_grains_above(double z, std::vector<std::size_t>& ext, std::vector<GrainState>& states) const override {
    ext.clear();
    states.clear();
    for (std::size_t e = 0; e < int_of_.size(); ++e) {
      const int i = int_of_[e];
      if (i < 0 || (body_[i].flags & kResting) || kin_free(body_[i], now_).z < z) continue;
      ext.push_back(e);
      states.push_back(state_at(i, now_));
    }
  }
  bool clear_at(const Vec3& r) const override {
    const CellAxis &X = grid_.x(), &Y = grid_.y(), &Z = grid_.z();
    bool clear = true;
    for_cells_at(X.locate(r.x()), Y.locate(r.y()), Z.locate(r.z()), -1, 0,
                 [&](int c, double sx, double sy, double sz) {
                   for (int j = head_[c]; j >= 0 && clear; j = body_[j].cnext) {
                     const Kin kj = kin(j, now_);
                     const double dx = r.x() - kj.x + sx, dy = r.y() - kj.y + sy, dz = r.z() - kj.z + sz;
                     clear = dx * dx + dy * dy + dz * dz >= 1.0;
                   }
                 });
    return clear;
  }
  GrainState remove(std::size_t ext) override {
    const int i = internal(ext);
    if (body_[i].flags & kResting) throw std::invalid_argument("MD remove: grain " + std::to_string(ext) + " is resting");
    const GrainState g = grain_now(ext);
    queue_.erase(i);
    unlink(i);
    ++slot_[i].stamp;  // events naming i as their partner are stale now
    slot_[i].type = kNone;
    body_[i].flags |= kGone;
    int_of_[ext] = -1;
    ++gone_count_;
    return g;
  }
  std::size_t insert(const GrainState& g) override {
    const Vec3& r = g.r;
    const bool inside = r.x() >= 0.0 && r.x() < p_.width_x && r.y() >= 0.0 && r.y() < p_.width_y &&
                        (kBed ? r.z() >= plate_.z(now_) + 0.5 && r.z() <= p_.height - 0.5
                              : r.z() >= 0.0 && r.z() < p_.height);
    if (!inside || !g.r.allFinite() || !g.v.allFinite() || !g.w.allFinite())
      throw std::invalid_argument("MD insert: grain outside the box or not finite");
    const int k = static_cast<int>(body_.size());
    const std::size_t ext = state_.grains.size();
    body_.push_back(Body{});
    slot_.push_back(Slot{});  // not queued
    queue_.rebind(slot_.data(), static_cast<int>(slot_.size()));  // the slots may have moved
    if constexpr (kRough) spin_.push_back(Spin{});
    state_.grains.push_back(g);
    state_.last_collision.push_back(-std::numeric_limits<double>::infinity());
    state_.resting.push_back(0);
    ext_.push_back(static_cast<int>(ext));
    int_of_.push_back(k);
    place(k, g, false);
    predict(k, now_);  // its scan sees every neighbour, which keeps the one-event invariant
    return ext;
  }
  void set_motion(std::size_t ext, const Vec3& v, const Vec3& w) override {
    const int i = internal(ext);
    if (body_[i].flags & kResting) throw std::invalid_argument("MD set_motion: grain " + std::to_string(ext) + " is resting");
    sync(i, now_);
    Body& b = body_[i];
    b.vx = v.x();
    b.vy = v.y();
    b.vz = v.z();
    if constexpr (kRough) spin_[i] = {w.x(), w.y(), w.z()};
    ++slot_[i].stamp;
    predict(i, now_);
  }

  const MDState& state() const override { return state_; }
  int internal(std::size_t ext) const {
    if (!present(ext)) throw std::invalid_argument("MD: no grain with index " + std::to_string(ext));
    return int_of_[ext];
  }
  void set_collision_observer(std::function<void(double)> o) override { observer_ = std::move(o); }

  EngineStats stats() const override {
    EngineStats s = stats_;
    s.grains = body_.size() - gone_count_;
    s.cells = grid_.count();
    s.bytes = body_.capacity() * sizeof(Body) + slot_.capacity() * sizeof(Slot) +
              spin_.capacity() * sizeof(Spin) + head_.capacity() * sizeof(int) +
              occ_.capacity() * sizeof(std::uint64_t) +
              queue_.bytes() + state_.grains.capacity() * sizeof(GrainState) +
              state_.last_collision.capacity() * sizeof(double) + state_.resting.capacity() +
              ext_.capacity() * sizeof(int) + int_of_.capacity() * sizeof(int);
    return s;
  }

  bool step() override {
    if (queue_.empty()) return false;
    const double t = queue_.top_time();
    const int i = queue_.top();
    queue_.pop();
    advance_clock(t, i);
    execute(i);
    return true;
  }
  double now() const override { return now_; }
  double next_event_time() override { return queue_.empty() ? kInf : queue_.top_time(); }
  const EnergyBudget& live_budget() const override { return state_.budget; }
  const Counters& live_counters() const override { return state_.counters; }
  void set_plate_impulse_error(double f) override { impulse_error_ = f; }

  OverlapReport overlaps() const override {
    OverlapReport r;
    const int n = static_cast<int>(body_.size());
    for (int i = 0; i < n; ++i) {
      if (body_[i].flags & kGone) continue;
      const Kin ki = kin(i, now_);
      if constexpr (kBed) {
        const double depth = plate_.z(now_) + 0.5 - ki.z;
        if (depth > r.plate) {
          r.plate = depth;
          r.k = ext_[i];
        }
      }
      for_block(i, [&](int c, double sx, double sy, double sz) {
        for (int j = head_[c]; j >= 0; j = body_[j].cnext) {
          if (j <= i) continue;
          const Kin kj = kin(j, now_);
          const double dx = ki.x - kj.x + sx, dy = ki.y - kj.y + sy, dz = ki.z - kj.z + sz;
          const double ov = 1.0 - std::sqrt(dx * dx + dy * dy + dz * dz);
          if (ov > r.pair) {
            r.pair = ov;
            r.i = ext_[i];  // reported by input index
            r.j = ext_[j];
          }
        }
      });
    }
    return r;
  }

  double total_energy_now() const override {
    // Resting grains at their last accounting time, so that E - E(0) = injected - dissipated at
    // every step (the plate's work on them is booked when they are synchronised).
    double e = 0.0;
    const int n = static_cast<int>(body_.size());
    for (int i = 0; i < n; ++i) {
      const Body& b = body_[i];
      if (b.flags & kGone) continue;
      const Kin k = kin(i, (b.flags & kResting) ? b.t : now_);
      e += 0.5 * (k.vx * k.vx + k.vy * k.vy + k.vz * k.vz) + g_ * k.z;
      if constexpr (kRough) e += rot_energy(i);
    }
    return e;
  }

 private:
  // ---------------------------------------------------------------- kinematics
  Kin kin(int i, double t) const {
    const Body& b = body_[i];
    if constexpr (kBed) {
      if (b.flags & kResting) return {b.x, b.y, plate_.z(t) + b.z, 0.0, 0.0, plate_.vz(t)};
    }
    return kin_free(b, t);
  }
  Kin kin_free(const Body& b, double t) const {
    const double dt = t - b.t;
    if constexpr (kBed) {
      return {b.x + b.vx * dt, b.y + b.vy * dt, b.z + dt * (b.vz - 0.5 * g_ * dt),
              b.vx,            b.vy,            b.vz - g_ * dt};
    } else {
      return {b.x + b.vx * dt, b.y + b.vy * dt, b.z + b.vz * dt, b.vx, b.vy, b.vz};
    }
  }
  double rot_energy(int i) const {
    const Spin& w = spin_[i];
    return p_.collision.K / 8.0 * (w.x * w.x + w.y * w.y + w.z * w.z);
  }
  double resting_energy(const Body& b, double t) const {
    const double v = plate_.vz(t);
    return 0.5 * v * v + g_ * (plate_.z(t) + b.z);
  }

  // Brings grain i's stored state to time t. For a resting grain this books the plate's work.
  void sync(int i, double t) {
    Body& b = body_[i];
    if constexpr (kBed) {
      if (b.flags & kResting) {
        state_.budget.injected += resting_energy(b, t) - resting_energy(b, b.t);
        b.t = t;
        return;
      }
    }
    const Kin k = kin_free(b, t);
    b.x = k.x;
    b.y = k.y;
    b.z = k.z;
    b.vz = k.vz;
    b.t = t;
  }

  // ---------------------------------------------------------------- cells
  int cell_of(int i) const { return grid_.index(slot_[i].ix, slot_[i].iy, slot_[i].iz); }
  void link(int i) {
    const int c = cell_of(i);
    slot_[i].cprev = -1;
    body_[i].cnext = head_[c];
    if (head_[c] >= 0)
      slot_[head_[c]].cprev = i;
    else
      occ_[static_cast<std::size_t>(c) >> 6] |= std::uint64_t{1} << (c & 63);
    head_[c] = i;
  }
  void unlink(int i) {
    const int prev = slot_[i].cprev, next = body_[i].cnext;
    if (prev >= 0) {
      body_[prev].cnext = next;
    } else {
      const int c = cell_of(i);
      head_[c] = next;
      if (next < 0) occ_[static_cast<std::size_t>(c) >> 6] &= ~(std::uint64_t{1} << (c & 63));
    }
    if (next >= 0) slot_[next].cprev = prev;
  }

  // Calls f(cell, shift x, y, z) for the occupied cells of the 3x3x3 block around cell
  // (ix, iy, iz) (axis < 0), or of the layer of it that became adjacent after a move along `axis`
  // by `dir`. Empty cells are skipped through the occupancy bitmap, which stays in cache where the
  // cell heads do not (at nu = 0.1 four cells in five are empty).
  template <class F>
  [[gnu::always_inline]] void for_cells(int i, int axis, int dir, F&& f) const {
    const Slot& b = slot_[i];
    for_cells_at(b.ix, b.iy, b.iz, axis, dir, f);
  }
  template <class F>
  [[gnu::always_inline]] void for_cells_at(int bix, int biy, int biz, int axis, int dir, F&& f) const {
    struct {
      int ix, iy, iz;
    } b{bix, biy, biz};
    const CellAxis &X = grid_.x(), &Y = grid_.y(), &Z = grid_.z();
    int lo[3] = {0, 0, 0}, hi[3] = {3, 3, 3};
    if (axis >= 0) {
      lo[axis] = dir + 1;
      hi[axis] = dir + 2;
    }
    const int* nx = &X.nbr[3 * b.ix];
    const double* shx = &X.shift[3 * b.ix];
    for (int dz = lo[2]; dz < hi[2]; ++dz) {
      const int kz = Z.nbr[3 * b.iz + dz];
      if (kz < 0) continue;
      const double sz = Z.shift[3 * b.iz + dz];
      for (int dy = lo[1]; dy < hi[1]; ++dy) {
        const int row = (kz * Y.n + Y.nbr[3 * b.iy + dy]) * X.n;
        const double sy = Y.shift[3 * b.iy + dy];
        for (int dx = lo[0]; dx < hi[0]; ++dx) {
          const int c = row + nx[dx];
          if (occupied(c)) f(c, shx[dx], sy, sz);
        }
      }
    }
  }
  template <class F>
  void for_block(int i, F&& f) const {
    for_cells(i, -1, 0, f);
  }
  template <class F>
  void for_new_layer(int i, int axis, int dir, F&& f) const {
    for_cells(i, axis, dir, f);
  }
  bool occupied(int c) const { return (occ_[static_cast<std::size_t>(c) >> 6] >> (c & 63)) & 1u; }
  // Occupancy of cells c, c+1, c+2 (bits 0..2).
  unsigned occupied3(int c) const {
    const std::size_t w = static_cast<std::size_t>(c) >> 6;
    const unsigned b = static_cast<unsigned>(c & 63);
    std::uint64_t bits = occ_[w] >> b;
    if (b > 61) bits |= occ_[w + 1] << (64 - b);
    return static_cast<unsigned>(bits & 7u);
  }

  // Scans, for grain i with state k at `now`, the block (axis < 0) or the new layer after a
  // crossing. In three passes, so that the cache misses overlap instead of forming a chain:
  // the occupied cells (from the bitmap, row by row: three x-adjacent cells share a row), then
  // their heads, whose first grains are prefetched, then the pair tests.
  void scan_neighbours(int i, int axis, int dir, const Kin& k, double now, Candidate& best) {
    const Slot& b = slot_[i];
    const CellAxis &X = grid_.x(), &Y = grid_.y(), &Z = grid_.z();
    int zlo = 0, zhi = 3, ylo = 0, yhi = 3, xlo = 0, xhi = 3;
    if (axis == 2) zlo = dir + 1, zhi = dir + 2;
    if (axis == 1) ylo = dir + 1, yhi = dir + 2;
    if (axis == 0) xlo = dir + 1, xhi = dir + 2;
    const int* nx = &X.nbr[3 * b.ix];
    const double* shx = &X.shift[3 * b.ix];
    const bool contiguous = xlo == 0 && xhi == 3 && nx[0] + 1 == nx[1] && nx[1] + 1 == nx[2];
    struct Hit {
      int c;
      double sx, sy, sz;
    };
    Hit hits[27];
    int nh = 0;
    for (int dz = zlo; dz < zhi; ++dz) {
      const int kz = Z.nbr[3 * b.iz + dz];
      if (kz < 0) continue;
      const double sz = Z.shift[3 * b.iz + dz];
      for (int dy = ylo; dy < yhi; ++dy) {
        const int row = (kz * Y.n + Y.nbr[3 * b.iy + dy]) * X.n;
        const double sy = Y.shift[3 * b.iy + dy];
        if (contiguous) {
          unsigned bits = occupied3(row + nx[0]);
          while (bits) {
            const int dx = __builtin_ctz(bits);
            bits &= bits - 1;
            hits[nh++] = {row + nx[dx], shx[dx], sy, sz};
          }
        } else {
          for (int dx = xlo; dx < xhi; ++dx) {
            const int c = row + nx[dx];
            if (occupied(c)) hits[nh++] = {c, shx[dx], sy, sz};
          }
        }
      }
    }
    int first[27];
    for (int h = 0; h < nh; ++h) {
      first[h] = head_[hits[h].c];
      __builtin_prefetch(&body_[first[h]]);
    }
    for (int h = 0; h < nh; ++h)
      scan_cell(first[h], hits[h].sx, hits[h].sy, hits[h].sz, i, k, now, best);
  }

  // ---------------------------------------------------------------- prediction
  // Scans the grains of a cell (first grain j0, image shift s) for the earliest contact with
  // grain i (state k at `now`). The pair test is written without data-dependent branches: in a
  // dilute gas half the pairs separate and most of the rest miss, at random, so branches would
  // mispredict often.
  [[gnu::always_inline]] void scan_cell(int j0, double sx, double sy, double sz, int i,
                                        const Kin& k, double now, Candidate& best) {
    for (int j = j0; j >= 0; j = body_[j].cnext) {
      const Body& b = body_[j];
      if constexpr (kBed) {
        if (b.flags & kResting) {
          if (j != i) resting_scratch_.push_back({j, sx, sy, sz});
          continue;
        }
      }
      const Kin kj = kin_free(b, now);
      const double rx = k.x - kj.x + sx, ry = k.y - kj.y + sy, rz = k.z - kj.z + sz;
      const double vx = k.vx - kj.vx, vy = k.vy - kj.vy, vz = k.vz - kj.vz;
      const double bb = rx * vx + ry * vy + rz * vz;
      const double r2 = rx * rx + ry * ry + rz * rz;
      const double a = vx * vx + vy * vy + vz * vz;
      const double cc = r2 - 1.0;
      const double d = bb * bb - a * cc;
      // Same decisions as pair_contact_time (free_flight.hpp): approaching, then overlap -> now,
      // else the cancellation-free root.
      const bool hit = approaching(bb, a, r2) && (cc <= 0.0 || d >= 0.0) && j != i;
      const double root = cc <= 0.0 ? 0.0 : cc / (std::sqrt(std::max(d, 0.0)) - bb);
      const double tc = hit ? now + root : kInf;
      if (tc < best.t) {
        best.t = tc;
        best.partner = j;
      }
    }
  }

  // Re-predicts grain i at time `now`. axis >= 0: i just crossed a face along axis (direction
  // dir) and only the newly adjacent cells need a scan, if the kept candidate is still valid.
  void predict(int i, double now, int axis = -1, int dir = 0) {
    if constexpr (kBed) {
      if (body_[i].flags & kResting) {
        predict_resting(i, now);
        return;
      }
    }
    const Body& b = body_[i];
    Slot& sl = slot_[i];
    const Kin k = kin_free(b, now);
    Candidate best;
    bool partial = false;
    if (axis >= 0) {
      partial = !sl.horizon && (sl.partner < 0 || slot_[sl.partner].stamp == sl.partner_stamp);
      if (partial) best = {sl.cand_t, sl.partner};
    }
    if constexpr (kBed) resting_scratch_.clear();
    ++(partial ? stats_.partial_scans : stats_.full_scans);
    scan_neighbours(i, partial ? axis : -1, dir, k, now, best);
    sl.cand_t = best.t;
    sl.partner = best.partner;
    sl.partner_stamp = best.partner >= 0 ? slot_[best.partner].stamp : 0;

    std::uint8_t type = best.partner >= 0 ? kCollide : kNone;
    std::uint8_t ax_out = 0;
    std::int8_t dir_out = 0;
    double te = best.t;
    // Cell faces (and the lid, the top face of the top layer in the vibrated bed).
    const CellAxis &X = grid_.x(), &Y = grid_.y(), &Z = grid_.z();
    auto take_face = [&](double t, int ax, int d, std::uint8_t ty) {
      if (t < te) {
        te = t;
        type = ty;
        ax_out = static_cast<std::uint8_t>(ax);
        dir_out = static_cast<std::int8_t>(d);
      }
    };
    {
      const double tx = std::max(now, linear_crossing(b.x, b.vx, b.t, X.lo(sl.ix), X.hi(sl.ix)));
      take_face(tx, 0, b.vx > 0.0 ? 1 : -1, kCross);
      const double ty = std::max(now, linear_crossing(b.y, b.vy, b.t, Y.lo(sl.iy), Y.hi(sl.iy)));
      take_face(ty, 1, b.vy > 0.0 ? 1 : -1, kCross);
      if constexpr (kBed) {
        const ZCrossing zc = parabola_crossing(b.z, b.vz, b.t, g_, now, Z.lo(sl.iz),
                                               Z.hi(sl.iz), sl.iz > 0, true);
        if (zc.dir != 0)
          take_face(zc.t, 2, zc.dir, (zc.dir > 0 && sl.iz + 1 == Z.n) ? kLid : kCross);
      } else {
        const double tz =
            std::max(now, linear_crossing(b.z, b.vz, b.t, Z.lo(sl.iz), Z.hi(sl.iz)));
        take_face(tz, 2, b.vz > 0.0 ? 1 : -1, kCross);
      }
    }
    std::uint8_t horizon = 0;
    if constexpr (kBed) {
      if (sl.iz < grid_.plate_layers()) {
        const PlateSearchResult r = plate_contact_search(plate_, g_, now, k.z, k.vz, 0.5, te);
        if (r.status == PlateSearchStatus::contact && r.t < te) {
          te = r.t;
          type = kPlate;
        } else if (r.status == PlateSearchStatus::iteration_cap && r.t < te) {
          te = r.t;
          type = kRecheck;
        }
      }
      horizon = resting_scratch_.empty() ? 0 : 1;
      for (const RestingNeighbour& rn : resting_scratch_) {
        const int j = rn.j;
        // Up to the first of: our own next event, the search cap, and j's detachment (after
        // which j is free and predicts the pair itself). j's cell changes leave its motion alone.
        double h = std::min(te, now + kRestHorizon);
        if (slot_[j].type == kDetach && (bulk_ || queue_.queued(j)))
          h = std::min(h, slot_[j].key);
        if (!(h >= now)) continue;
        const Body& bj = body_[j];
        const RestContact rc =
            awake_resting_contact(plate_, g_, now, k.x, k.y, k.z, k.vx, k.vy, k.vz, bj.x, bj.y,
                                  bj.z, rn.sx, rn.sy, rn.sz, h);
        if (rc.status == RestContact::contact && rc.t < te) {
          // The candidate now names the resting partner; with `horizon` set it is not reused
          // by a partial scan.
          te = rc.t;
          type = kCollide;
          sl.cand_t = rc.t;
          sl.partner = j;
          sl.partner_stamp = slot_[j].stamp;
        } else if (rc.status == RestContact::recheck && rc.t < te) {
          te = rc.t;
          type = kRecheck;
        } else if (rc.status == RestContact::none && h == now + kRestHorizon && h < te) {
          te = h;  // searched only this far: look again from there
          type = kRecheck;
        }
      }
    }
    sl.type = type;
    sl.axis = ax_out;
    sl.dir = dir_out;
    sl.horizon = horizon;
    schedule(i, te);
  }
  void schedule(int i, double t) {
    if (bulk_)
      slot_[i].key = t;  // predict_all inserts everything at once
    else
      queue_.schedule(i, t);
  }

  // A resting grain: its detachment and its z-cell changes with the plate (closed form).
  void predict_resting(int i, double now) {
    const Body& b = body_[i];
    Slot& sl = slot_[i];
    std::uint8_t type = kNone;
    std::int8_t dir = 0;
    double te = kInf;
    if (detaches_) {
      te = detach_time(now);
      type = kDetach;
    }
    if (moving_plate_) {
      const CellAxis& Z = grid_.z();
      const double A = plate_.amplitude;
      if (sl.iz + 1 < Z.n) {
        const double t = next_sine_level(plate_.omega, now, (Z.hi(sl.iz) - b.z) / A, true);
        if (t < te) {
          te = t;
          type = kRestCross;
          dir = 1;
        }
      }
      if (sl.iz > 0) {
        const double t = next_sine_level(plate_.omega, now, (Z.lo(sl.iz) - b.z) / A, false);
        if (t < te) {
          te = t;
          type = kRestCross;
          dir = -1;
        }
      }
    }
    sl.type = type;
    sl.axis = 2;
    sl.dir = dir;
    sl.horizon = 0;
    sl.cand_t = kInf;
    sl.partner = -1;
    sl.partner_stamp = 0;
    schedule(i, te);
  }

  // Next time after `now` at which the plate's acceleration falls through -g. Nudged forward
  // until az <= -g holds in floating point, so the plate search at detachment sees the gap
  // opening (otherwise the grain would be caught again at once and ride a whole extra cycle).
  double detach_time(double now) const {
    double t = next_sine_level(plate_.omega, now, detach_level_, true);
    for (int k = 0; k < 64 && plate_.az(t) > -g_; ++k) t = std::nextafter(t, kInf);
    double step = 1e-15 * std::max(1.0, std::fabs(t));
    while (plate_.az(t) > -g_) {
      t += step;
      step *= 2.0;
    }
    return t;
  }

  void predict_all() {
    const int n = static_cast<int>(body_.size());
    queue_.reset(slot_.data(), n, now_);
    // Resting grains first, so that free grains' searches know when their resting neighbours
    // detach (their times are in the slots' keys during the bulk pass).
    bulk_ = true;
    for (int i = 0; i < n; ++i)
      if (body_[i].flags & kResting) predict(i, now_);
    for (int i = 0; i < n; ++i)
      if (!(body_[i].flags & kResting)) predict(i, now_);
    bulk_ = false;
    queue_.build(now_);
  }

  // Re-predicts the free grains in grain i's block (i's motion changed in a way their scans
  // cannot see: it started resting).
  void repredict_free_block(int i, double now) {
    for_block(i, [&](int c, double, double, double) {
      for (int j = head_[c]; j >= 0; j = body_[j].cnext)
        if (j != i && !(body_[j].flags & kResting)) predict(j, now);
    });
  }

  // ---------------------------------------------------------------- execution
  void advance_clock(double t, int i) {
    if (t - stall_from_ <= stall_width_) {
      if (++same_time_events_ > kStallFloor + kStallPerGrain * body_.size()) note_stall(i);
    } else {
      restart_stall_window(t);
    }
    now_ = t;
  }
  void restart_stall_window(double t) {
    same_time_events_ = 0;
    stall_from_ = t;
    stall_width_ = kStallWindow * std::max(1.0, std::fabs(t));
    stall_sample_.clear();
  }

  // Past the bound: records which grains the instant's events name, then throws Stalled with
  // the time, the grains most often named, their events and the models in force.
  void note_stall(int i) {
    stall_sample_.push_back({i, slot_[i].type});
    if (stall_sample_.size() < kStallSample) return;
    throw Stalled(stall_message());
  }

  std::string stall_message() const {
    struct Tally {
      int i;
      int events;
      std::uint32_t types;  // bit per EventType
    };
    std::vector<Tally> tally;
    for (const auto& [i, type] : stall_sample_) {
      auto it = std::find_if(tally.begin(), tally.end(), [&](const Tally& x) { return x.i == i; });
      if (it == tally.end()) it = tally.insert(tally.end(), {i, 0, 0u});
      ++it->events;
      it->types |= 1u << type;
    }
    std::sort(tally.begin(), tally.end(), [](const Tally& a, const Tally& b) {
      return a.events != b.events ? a.events > b.events : a.i < b.i;
    });
    static constexpr const char* kNames[] = {"none", "collision", "cell crossing", "lid", "plate",
                                             "detach", "rest crossing", "recheck"};
    std::ostringstream m;
    m.precision(17);
    m << "MD: no progress at t = " << now_ << ": " << same_time_events_ << " events since t = " << stall_from_
      << " (the bound is " << kStallFloor << " + " << kStallPerGrain << " per grain while the clock moves by less than "
      << std::setprecision(3) << kStallWindow << " of itself, docs/physics.md §5); of the last "
      << stall_sample_.size() << ", " << tally.size() << " grain(s) take part:";
    m.precision(6);
    for (std::size_t k = 0; k < tally.size() && k < 6; ++k) {
      const Tally& x = tally[k];
      const Kin q = kin(x.i, now_);
      m << "\n  grain " << ext_[x.i] << " (x, y, z = " << q.x << ", " << q.y << ", " << q.z
        << "; v_z = " << q.vz << (body_[x.i].flags & kResting ? "; resting" : "") << "): " << x.events << " events (";
      const char* sep = "";
      for (int ty = 0; ty < 8; ++ty)
        if (x.types & (1u << ty)) {
          m << sep << kNames[ty];
          sep = ", ";
        }
      m << ")";
    }
    int resting = 0;
    for (const Body& b : body_) resting += (b.flags & kResting) ? 1 : 0;
    m << "\n  models: restitution " << (p_.collision.law == RestitutionLaw::walton ? "walton" : "constant")
      << " e0 = " << p_.collision.e0 << ", mu = " << p_.collision.mu << "; TC model t_c = " << p_.tc
      << " (md.collapse_time); resting on the plate below " << p_.rest_speed << " (md.rest_speed), "
      << resting << " of " << body_.size() << " grains resting; plate "
      << (moving_plate_ ? "moving" : "still");
    return m.str();
  }

  void run_until(double t_end) {
    std::uint32_t poll = 0;
    while (!queue_.empty()) {
      const double t = queue_.top_time();
      if (t > t_end) break;
      if ((++poll & 4095u) == 0) throw_if_interrupted();  // SIGINT/SIGTERM seen within a few thousand events
      const int i = queue_.top();
      queue_.pop();
      // The next event's records are requested while this one executes (memory latency, not
      // arithmetic, bounds the loop). A hint only: later insertions may pre-empt that event.
      // (Prefetching deeper, the cell heads of the next event and the records of the one after,
      // measured no faster.)
      const int n1 = queue_.peek_heap();
      if (n1 >= 0) {
        __builtin_prefetch(&body_[n1]);
        __builtin_prefetch(&slot_[n1]);
      }
      advance_clock(t, i);
      execute(i);
    }
  }

  void execute(int i) {
    const Slot& e = slot_[i];
    const double t = now_;
    Counters& cnt = state_.counters;
    switch (e.type) {
      case kCollide: {
        const int j = e.partner;
        if (slot_[j].stamp != e.partner_stamp) {
          ++stats_.stale_events;
          predict(i, t);
          return;
        }
        ++cnt.events;
        if constexpr (kBed) {
          if (body_[j].flags & kResting) {
            hit_resting(i, j, t);
            return;
          }
        }
        collide(i, j, t);
        return;
      }
      case kCross:
        ++cnt.events;
        cross(i, e.axis, e.dir, t);
        return;
      case kLid:
        ++cnt.events;
        lid(i, t);
        return;
      case kPlate:
        ++cnt.events;
        plate_impact(i, t);
        return;
      case kDetach:
        ++cnt.events;
        detach(i, t);
        return;
      case kRestCross:
        ++cnt.events;
        rest_cross(i, e.dir, t);
        return;
      case kRecheck:
        ++cnt.events;
        ++stats_.rechecks;
        predict(i, t);
        return;
      default:
        return;
    }
  }

  // Penetration that round-off alone explains at time t for an approach speed v: the contact
  // length tolerance plus what the time resolution (a few ulps of t, which grow with t) and the
  // positions' own ulps allow. Impacts deeper than this are counted as repairs.
  double resolution(double t, double v) const {
    const double ulp_t = std::nextafter(std::fabs(t), kInf) - std::fabs(t);
    return kRepairTol + 4.0 * ulp_t * v + 8.0 * std::numeric_limits<double>::epsilon() * pos_scale_;
  }

  double wrap_delta(double d, const CellAxis& a) const {
    if (!a.periodic) return d;
    if (d > 0.5 * a.period) return d + (-a.period);
    if (d < -0.5 * a.period) return d + a.period;
    return d;
  }

  // Free-free impact at t.
  void collide(int i, int j, double t) {
    sync(i, t);
    sync(j, t);
    Body& a = body_[i];
    Body& b = body_[j];
    const double dx = wrap_delta(a.x - b.x, grid_.x());
    const double dy = wrap_delta(a.y - b.y, grid_.y());
    const double dz = wrap_delta(a.z - b.z, grid_.z());
    const double wx = a.vx - b.vx, wy = a.vy - b.vy, wz = a.vz - b.vz;
    const double bb = dx * wx + dy * wy + dz * wz;
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (!approaching(bb, wx * wx + wy * wy + wz * wz, r2)) {
      predict(i, t);  // grazing at execution: no impulse (the same test as the prediction)
      return;
    }
    if (r2 < 1.0 && 1.0 - std::sqrt(r2) > resolution(t, std::sqrt(wx * wx + wy * wy + wz * wz))) {
      ++state_.counters.repairs;
      ++stats_.pair_repairs;
    }
    const double inv = 1.0 / std::sqrt(r2);
    const Vec3 n(dx * inv, dy * inv, dz * inv);
    Vec3 v1(a.vx, a.vy, a.vz), v2(b.vx, b.vy, b.vz);
    double& last_i = state_.last_collision[ext_[i]];
    double& last_j = state_.last_collision[ext_[j]];
    const bool tc_elastic = p_.tc > 0.0 && (t - last_i < p_.tc || t - last_j < p_.tc);
    const CollisionParams& cp = tc_elastic ? elastic_ : p_.collision;
    ImpactOutcome out;
    if constexpr (kRough) {
      Vec3 w1(spin_[i].x, spin_[i].y, spin_[i].z), w2(spin_[j].x, spin_[j].y, spin_[j].z);
      out = collide_grains(cp, n, v1, v2, &w1, &w2);
      spin_[i] = {w1.x(), w1.y(), w1.z()};
      spin_[j] = {w2.x(), w2.y(), w2.z()};
    } else {
      out = collide_grains(cp, n, v1, v2, nullptr, nullptr);
    }
    a.vx = v1.x();
    a.vy = v1.y();
    a.vz = v1.z();
    b.vx = v2.x();
    b.vy = v2.y();
    b.vz = v2.z();
    state_.budget.dissipated_grain += out.energy_loss;
    ++state_.counters.grain_collisions;
    if (tc_elastic) ++state_.counters.tc_elastic;
    last_i = t;
    last_j = t;
    ++slot_[i].stamp;
    ++slot_[j].stamp;
    if (observer_) observer_(a.z - 0.5 * dz);
    predict(i, t);
    predict(j, t);
  }

  void cross(int i, int axis, int dir, double t) {
    Body& b = body_[i];
    Slot& sl = slot_[i];
    unlink(i);
    if (axis == 0) {
      int k = sl.ix + dir;
      if (k >= grid_.x().n) {
        k = 0;
        b.x -= p_.width_x;
      } else if (k < 0) {
        k = grid_.x().n - 1;
        b.x += p_.width_x;
      }
      sl.ix = static_cast<std::uint16_t>(k);
    } else if (axis == 1) {
      int k = sl.iy + dir;
      if (k >= grid_.y().n) {
        k = 0;
        b.y -= p_.width_y;
      } else if (k < 0) {
        k = grid_.y().n - 1;
        b.y += p_.width_y;
      }
      sl.iy = static_cast<std::uint16_t>(k);
    } else {
      int k = sl.iz + dir;
      if constexpr (!kBed) {
        if (k >= grid_.z().n) {
          k = 0;
          b.z -= p_.height;
        } else if (k < 0) {
          k = grid_.z().n - 1;
          b.z += p_.height;
        }
      }
      sl.iz = static_cast<std::uint16_t>(std::clamp(k, 0, grid_.z().n - 1));
    }
    link(i);
    ++state_.counters.cell_crossings;
    predict(i, t, axis, dir);
  }

  void lid(int i, double t) {
    sync(i, t);
    Body& b = body_[i];
    if (b.vz > 0.0) b.vz = -b.vz;
    ++state_.counters.lid_collisions;
    ++slot_[i].stamp;
    predict(i, t);
  }

  // ------------------------------------------------ plate, resting mode (vibrated bed only)
  // The plate's work is booked on its own, as the impulse times the plate's velocity at the
  // impact (as the DSMC's plate_work), and the loss from the rule: the budget then closes only if
  // the grain's lab-frame energy change really is work minus loss (docs/physics.md §6).
  void plate_impact(int i, double t) {
    sync(i, t);
    Body& b = body_[i];
    const double zp = plate_.z(t), vp = plate_.vz(t);
    const double depth = zp + 0.5 - b.z;
    if (depth > 0.0) {
      b.z = zp + 0.5;  // a hair below the surface: put it back, booking the lift as injected
      state_.budget.injected += g_ * depth;
      // Round-off here includes the plate's phase error, which grows with omega t.
      const double tol = plate_gap_tolerance(plate_, g_, t, b.z, b.vz, 0.5, t);
      if (depth > tol + resolution(t, std::fabs(b.vz - vp))) {
        ++state_.counters.repairs;
        ++stats_.plate_repairs;
      }
    }
    const double vz_before = b.vz;
    const double rel = b.vz - vp;
    double loss = 0.0;
    if ((rel >= 0.0 || -rel < p_.rest_speed) && plate_.az(t) > -g_) {
      loss = 0.5 * (b.vx * b.vx + b.vy * b.vy + rel * rel);
      if constexpr (kRough) loss += rot_energy(i);
      start_resting(i, t, 0.5);  // the grain now moves with the plate: dv_z = vp - vz_before
      book_plate(vp * (vp - vz_before), loss);
      ++state_.counters.plate_collisions;
      return;
    }
    if (rel < 0.0) {
      Vec3 v(b.vx, b.vy, b.vz);
      ImpactOutcome out;
      if constexpr (kRough) {
        Vec3 w(spin_[i].x, spin_[i].y, spin_[i].z);
        out = collide_plate(p_.collision, vp, v, &w);
        spin_[i] = {w.x(), w.y(), w.z()};
      } else {
        out = collide_plate(p_.collision, vp, v, nullptr);
      }
      if (impulse_error_ != 0.0) {  // test hook: a wrong impulse, the rule's loss still booked
        const Vec3 v0(b.vx, b.vy, b.vz);
        v = v0 + (1.0 + impulse_error_) * (v - v0);
      }
      b.vx = v.x();
      b.vy = v.y();
      b.vz = v.z();
      loss = out.energy_loss;
      ++state_.counters.plate_collisions;
    }
    book_plate(vp * (b.vz - vz_before), loss);
    ++slot_[i].stamp;
    predict(i, t);
  }
  void book_plate(double work, double loss) {
    state_.budget.dissipated_plate += loss;
    state_.budget.injected += work;
  }

  // Grain i (synchronised at t) starts riding with the plate at height c above it.
  void start_resting(int i, double t, double c) {
    Body& b = body_[i];
    b.z = c;
    b.vx = b.vy = b.vz = 0.0;
    b.t = t;
    b.flags |= kResting;
    if constexpr (kRough) spin_[i] = Spin{};
    ++slot_[i].stamp;
    ++state_.counters.rest_starts;
    predict_resting(i, t);
    repredict_free_block(i, t);
  }

  void detach(int i, double t) {
    sync(i, t);
    make_free(i, t);
    predict(i, t);
  }
  // A resting grain (booked up to t) continues as a free grain with the plate's velocity.
  void make_free(int i, double t) {
    Body& b = body_[i];
    const Kin k = kin(i, t);
    b.x = k.x;
    b.y = k.y;
    b.z = k.z;
    b.vx = b.vy = 0.0;
    b.vz = k.vz;
    b.t = t;
    b.flags = static_cast<std::uint16_t>(b.flags & ~kResting);
    ++slot_[i].stamp;
  }

  void rest_cross(int i, int dir, double t) {
    Slot& sl = slot_[i];
    unlink(i);
    sl.iz = static_cast<std::uint16_t>(std::clamp(sl.iz + dir, 0, grid_.z().n - 1));
    link(i);
    ++state_.counters.cell_crossings;
    predict_resting(i, t);
    // The free grains of the newly adjacent layer have never seen i.
    for_new_layer(i, 2, dir, [&](int c, double, double, double) {
      for (int j = head_[c]; j >= 0; j = body_[j].cnext)
        if (!(body_[j].flags & kResting)) predict(j, t);
    });
  }

  // Free grain i reaches resting grain j. A slow landing from above makes i rest on j (the
  // stacked form of the resting mode); anything else wakes j (and the resting grains it
  // carries) and is an ordinary impact with j moving at the plate's velocity.
  void hit_resting(int i, int j, double t) {
    sync(i, t);
    sync(j, t);
    const Kin ki = kin(i, t), kj = kin(j, t);
    const double dx = wrap_delta(ki.x - kj.x, grid_.x());
    const double dy = wrap_delta(ki.y - kj.y, grid_.y());
    const double dz = ki.z - kj.z;
    const double wx = ki.vx - kj.vx, wy = ki.vy - kj.vy, wz = ki.vz - kj.vz;
    const double bb = dx * wx + dy * wy + dz * wz;
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (!approaching(bb, wx * wx + wy * wy + wz * wz, r2)) {
      predict(i, t);
      return;
    }
    const double r = std::sqrt(r2);
    const double un = bb / r;
    if (-un < p_.rest_speed && dz > 0.0 && plate_.az(t) > -g_) {
      if (r2 < 1.0 && 1.0 - r > resolution(t, std::sqrt(wx * wx + wy * wy + wz * wz))) {
        ++state_.counters.repairs;
        ++stats_.pair_repairs;
      }
      const double vp = plate_.vz(t);
      const Body& b = body_[i];
      const double vz_before = b.vz;
      double loss = 0.5 * (b.vx * b.vx + b.vy * b.vy + (b.vz - vp) * (b.vz - vp));
      if constexpr (kRough) loss += rot_energy(i);
      const double zp = plate_.z(t);
      const double c = b.z - zp;
      ++state_.counters.grain_collisions;
      state_.last_collision[ext_[i]] = t;
      if (observer_) observer_(ki.z - 0.5 * dz);
      start_resting(i, t, c);
      // i now moves with j, that is with the plate: the plate's work through j, booked as at
      // the plate (the grain's lab-frame change is this work minus the loss).
      state_.budget.dissipated_grain += loss;
      state_.budget.injected += vp * (vp - vz_before);
      return;
    }
    wake(j, t);
    collide(i, j, t);
  }

  // Wakes resting grain j and, transitively, the resting grains lying on it.
  void wake(int j, double t) {
    std::vector<int>& todo = wake_scratch_;
    todo.clear();
    todo.push_back(j);
    std::vector<int> woken;
    while (!todo.empty()) {
      const int k = todo.back();
      todo.pop_back();
      if (!(body_[k].flags & kResting)) continue;
      sync(k, t);
      make_free(k, t);
      ++stats_.wakes;
      woken.push_back(k);
      const Body& bk = body_[k];
      for_block(k, [&](int c, double sx, double sy, double sz) {
        for (int m = head_[c]; m >= 0; m = body_[m].cnext) {
          const Body& bm = body_[m];
          if (m == k || !(bm.flags & kResting)) continue;
          const double zm = plate_.z(t) + bm.z;
          const double dx = bm.x - bk.x - sx, dy = bm.y - bk.y - sy, dz = zm - bk.z - sz;
          const double reach = 1.0 + kStackReach;
          if (dz > 0.0 && dx * dx + dy * dy + dz * dz < reach * reach) todo.push_back(m);
        }
      });
    }
    for (int k : woken)
      if (k != j) predict(k, t);
  }

  // ---------------------------------------------------------------- (re)building
  // Internal order of the grains: by cell (counting sort, ties by input index), so that the
  // grains a neighbour scan reads sit together in memory. A pure function of the state, so a
  // resumed run orders its grains exactly like the run that wrote the checkpoint.
  void order_by_cell() {
    const int n = static_cast<int>(state_.grains.size());
    const CellAxis &X = grid_.x(), &Y = grid_.y(), &Z = grid_.z();
    std::vector<int> cell(n);
    std::vector<int> count(grid_.count() + 1, 0);
    for (int i = 0; i < n; ++i) {
      const Vec3& r = state_.grains[i].r;
      cell[i] = grid_.index(X.locate(r.x()), Y.locate(r.y()), Z.locate(r.z()));
      ++count[cell[i] + 1];
    }
    for (int c = 0; c < grid_.count(); ++c) count[c + 1] += count[c];
    ext_.assign(n, 0);
    for (int i = 0; i < n; ++i) ext_[count[cell[i]]++] = i;
    int_of_.assign(n, 0);
    for (int i = 0; i < n; ++i) int_of_[ext_[i]] = i;
  }

  // Drops the removed grains from the state; the others keep their order.
  void compact() {
    std::size_t w = 0;
    for (std::size_t e = 0; e < state_.grains.size(); ++e) {
      if (int_of_[e] < 0) continue;
      state_.grains[w] = state_.grains[e];
      state_.last_collision[w] = state_.last_collision[e];
      state_.resting[w] = state_.resting[e];
      ++w;
    }
    state_.grains.resize(w);
    state_.last_collision.resize(w);
    state_.resting.resize(w);
    gone_count_ = 0;
  }

  void rebuild() {
    const int n = static_cast<int>(state_.grains.size());
    now_ = state_.time;
    restart_stall_window(now_);
    order_by_cell();
    body_.assign(n, Body{});
    if constexpr (kRough) spin_.assign(n, Spin{});
    slot_.assign(n, Slot{});
    head_.assign(grid_.count(), -1);
    occ_.assign((static_cast<std::size_t>(grid_.count()) + 63) / 64, 0);
    for (int i = 0; i < n; ++i) place(i, state_.grains[ext_[i]], state_.resting[ext_[i]] != 0);
  }

  // Fills grain i's records from gs at now_ (resting: on the plate, its height kept relative to
  // it) and links it into its cell. Its event is not predicted here.
  void place(int i, const GrainState& gs, bool resting) {
    const CellAxis &X = grid_.x(), &Y = grid_.y(), &Z = grid_.z();
    Body& b = body_[i];
    b.x = gs.r.x();
    b.y = gs.r.y();
    b.z = gs.r.z();
    b.vx = gs.v.x();
    b.vy = gs.v.y();
    b.vz = gs.v.z();
    b.t = now_;
    b.flags = 0;
    b.cnext = -1;
    Slot& sl = slot_[i];
    sl.ix = static_cast<std::uint16_t>(X.locate(b.x));
    sl.iy = static_cast<std::uint16_t>(Y.locate(b.y));
    sl.iz = static_cast<std::uint16_t>(Z.locate(b.z));
    if constexpr (kBed) {
      if (resting) {
        b.flags = kResting;
        b.z = gs.r.z() - plate_.z(now_);
        b.vx = b.vy = b.vz = 0.0;
      }
    }
    if constexpr (kRough) spin_[i] = {gs.w.x(), gs.w.y(), gs.w.z()};
    link(i);
  }

  void check_initial_overlaps() const {
    const OverlapReport r = overlaps();
    if (r.pair > kOverlapTolerance) {
      std::ostringstream m;
      m.precision(17);
      m << "MD initial state: grains " << r.i << " and " << r.j << " overlap (distance "
        << 1.0 - r.pair << " < 1 - " << kOverlapTolerance << ")";
      throw std::invalid_argument(m.str());
    }
  }

  void sync_all(double t) {
    const int n = static_cast<int>(body_.size());
    for (int i = 0; i < n; ++i) {
      if (body_[i].flags & kGone) continue;
      sync(i, t);
      state_.grains[ext_[i]] = state_at(i, t);
      state_.resting[ext_[i]] = (body_[i].flags & kResting) ? 1 : 0;
    }
    state_.time = t;
  }
  // Grain i's state at t as the outside sees it (positions wrapped into the periodic box).
  GrainState state_at(int i, double t) const {
    const Kin k = kin(i, t);
    GrainState g;
    g.r = Vec3(wrap_into(k.x, p_.width_x), wrap_into(k.y, p_.width_y), kBed ? k.z : wrap_into(k.z, p_.height));
    g.v = Vec3(k.vx, k.vy, k.vz);
    if constexpr (kRough) g.w = Vec3(spin_[i].x, spin_[i].y, spin_[i].z);
    return g;
  }
  static double wrap_into(double x, double L) {
    if (x < 0.0) x += L;
    if (x >= L) x -= L;
    if (!(x >= 0.0 && x < L)) x = 0.0;  // -tiny + L rounds to L, L - L = 0: stay in [0, L)
    return x;
  }

  MDParams p_;
  MDState state_;
  CellGrid grid_;
  Plate plate_;
  double g_ = 0.0;
  bool moving_plate_ = false, detaches_ = false;
  double detach_level_ = 2.0;
  double pos_scale_ = 1.0;  // largest coordinate magnitude of the box
  CollisionParams elastic_;
  double now_ = 0.0;
  bool bulk_ = false;  // predict_all: predictions store their times, the calendar is built after
  std::uint64_t same_time_events_ = 0;  // since the stall window began at stall_from_
  double stall_from_ = 0.0, stall_width_ = 0.0;
  std::vector<std::pair<int, std::uint8_t>> stall_sample_;  // past the stall bound: (grain, event type)

  std::vector<double> last_collision_at_stop_;  // state_.last_collision when advance_to began
  std::vector<int> ext_;  // internal index -> index in state_ (grains sorted by cell)
  std::vector<int> int_of_;  // index in state_ -> internal index, -1 once removed
  std::size_t gone_count_ = 0;
  template <class T>
  using Array = std::vector<T, HugePageAllocator<T>>;
  Array<Body> body_;
  Array<Slot> slot_;
  std::vector<Spin> spin_;
  Array<int> head_;
  std::vector<std::uint64_t> occ_;  // occupancy bitmap of the cells
  EventCalendar<Slot> queue_;
  std::vector<RestingNeighbour> resting_scratch_;
  std::vector<int> wake_scratch_;
  std::function<void(double)> observer_;
  EngineStats stats_;
  double impulse_error_ = 0.0;  // test hook only (EngineProbe::set_plate_impulse_error)
};

}  // namespace

std::unique_ptr<FullEngine> make_engine(const MDParams& params, MDState state) {
  const bool rough = params.collision.rough();
  if (params.geometry == Geometry::vibrated_bed) {
    if (rough) return std::make_unique<EngineT<true, true>>(params, std::move(state));
    return std::make_unique<EngineT<true, false>>(params, std::move(state));
  }
  if (rough) return std::make_unique<EngineT<false, true>>(params, std::move(state));
  return std::make_unique<EngineT<false, false>>(params, std::move(state));
}

}  // namespace shaker::md
