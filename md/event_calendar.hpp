// The event calendar: a calendar queue (after G. Paul, J. Comput. Phys. 221, 615 (2007)) holding
// at most one pending event per grain, with O(1) insert, erase and pop-min on average.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace shaker::md {

struct CalendarNode {
  double key = 0.0;
  std::int32_t qnext = -1, qprev = -1, qwhere = -2;
};

// Why this structure. The engine keeps exactly one pending event per grain, invalidated lazily, so
// the queue holds ~N entries and each executed event does one pop and one to three reschedules. A
// binary heap costs O(log N) cache-missing steps per operation. Here time is cut into buckets of
// width w: bucket b of the current "year" holds the events in [t0 + b w, t0 + (b+1) w) as an
// unsorted doubly linked list (O(1) insert/erase); events beyond the year wait in an overflow list.
// Only the current bucket is ordered, as a small binary heap, so pop-min touches a handful of
// entries. w is chosen so that a bucket holds about `kPerBucket` events (from the initial spread of
// event times, then from the measured event rate at each year roll-over, when all buckets are empty
// and changing w is free).
//
// Determinism: the pop order is exactly ascending (time, id) whatever w and the bucket count are,
// since bucket indices are a monotone function of time and the current bucket is a heap keyed on
// (time, id). So tuning never changes a run.
//
// Memory layout: the per-id fields (key, qnext, qprev, qwhere) live in the caller's per-grain
// record (any Node type with those members), so that an event touches one cache line for the
// grain's whole bookkeeping instead of one per array.
template <class Node = CalendarNode>
class EventCalendar {
 public:
  static constexpr double kPerBucket = 8.0;

  // Empties the queue for ids 0..n-1 whose nodes are nodes[0..n-1] (kept by the caller, which
  // must not move them while attached); the first events are expected soon after `now`.
  void reset(Node* nodes, int n, double now) {
    n_ = n;
    node_ = nodes;
    for (int i = 0; i < n; ++i) {
      node_[i].qnext = -1;
      node_[i].qprev = -1;
      node_[i].qwhere = kNowhere;
    }
    nb_ = 64;
    while (2 * nb_ < n) nb_ *= 2;  // a year of about n / 2 buckets x kPerBucket events
    head_.assign(nb_ + 1, -1);
    heap_.clear();
    size_ = 0;
    t0_ = now;
    cur_ = 0;
    set_width(1.0);
    year_pops_ = 0;
    year_start_ = now;
  }

  // The caller's node array moved (it grew to n ids); the queue's contents are unchanged.
  void rebind(Node* nodes, int n) {
    node_ = nodes;
    n_ = n;
  }

  // Bulk start after reset: every node's key holds its event time (infinity for none). Picks the
  // width from the spread of the times and inserts them all once.
  void build(double now) {
    std::vector<double> ts;
    ts.reserve(static_cast<std::size_t>(n_));
    for (int i = 0; i < n_; ++i)
      if (std::isfinite(node_[i].key)) ts.push_back(node_[i].key - now);
    double w = 1.0;
    if (!ts.empty()) w = width_from_spread(ts);
    set_width(w);
    t0_ = now;
    cur_ = 0;
    year_start_ = now;
    for (int i = 0; i < n_; ++i)
      if (std::isfinite(node_[i].key)) insert(i, node_[i].key);
  }

 private:
  // A width giving about kPerBucket events per bucket near the start, from the 65th earliest
  // event time (or the median when many events are at `now`). ts is reordered.
  static double width_from_spread(std::vector<double>& ts) {
    const std::size_t k = std::min<std::size_t>(ts.size() - 1, 64);
    std::nth_element(ts.begin(), ts.begin() + static_cast<std::ptrdiff_t>(k), ts.end());
    double span = ts[k];
    if (!(span > 0.0) || !std::isfinite(span)) {
      // Many events at `now`: fall back on the median spread.
      const std::size_t m = ts.size() / 2;
      std::nth_element(ts.begin(), ts.begin() + static_cast<std::ptrdiff_t>(m), ts.end());
      span = ts[m] > 0.0 && std::isfinite(ts[m]) ? ts[m] * static_cast<double>(k + 1) /
                                                       static_cast<double>(ts.size())
                                                 : 1.0;
    }
    const double w = kPerBucket * span / static_cast<double>(k + 1);
    return w > 0.0 && std::isfinite(w) ? w : 1.0;
  }

 public:

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  double time_of(int id) const { return node_[id].key; }
  bool queued(int id) const { return node_[id].qwhere != kNowhere; }

  // Schedules id at t (replacing a pending event of id). t = infinity unschedules.
  void schedule(int id, double t) {
    if (node_[id].qwhere != kNowhere) {
      const int b = node_[id].qwhere;
      if (b >= 0 && std::isfinite(t) && bucket_of(t) == b) {
        node_[id].key = t;  // same list: nothing to move
        return;
      }
      erase(id);
    }
    if (!std::isfinite(t)) return;
    insert(id, t);
  }

  void erase(int id) {
    const int b = node_[id].qwhere;
    if (b == kNowhere) return;
    if (b == kHeapCode) {
      heap_erase(static_cast<std::size_t>(node_[id].qnext));
    } else {
      unlink(id, b);
    }
    node_[id].qwhere = kNowhere;
    --size_;
  }

  // Earliest pending (time, id); the queue must not be empty.
  int top() {
    while (heap_.empty()) advance_bucket();
    return heap_.front().id;
  }
  double top_time() {
    while (heap_.empty()) advance_bucket();
    return heap_.front().t;
  }
  // Id at the top of the current bucket's heap without advancing the calendar, or -1 (a
  // prefetch hint).
  int peek_heap() const { return heap_.empty() ? -1 : heap_.front().id; }

  void pop() {
    const int id = top();
    heap_erase(0);
    node_[id].qwhere = kNowhere;
    --size_;
    ++year_pops_;
    last_pop_ = node_[id].key;
  }

  double bucket_width() const { return w_; }
  int bucket_count() const { return nb_; }
  std::size_t heap_size() const { return heap_.size(); }
  std::size_t bytes() const {  // not counting the nodes, which the caller owns
    return head_.capacity() * sizeof(int) + heap_.capacity() * sizeof(Entry);
  }

 private:
  static constexpr int kNowhere = -2;
  static constexpr int kHeapCode = -1;
  struct Entry {
    double t;
    int id;
  };
  static bool less(const Entry& a, const Entry& b) {
    return a.t < b.t || (a.t == b.t && a.id < b.id);
  }

  void set_width(double w) {
    w_ = w;
    inv_w_ = 1.0 / w;
  }

  // Bucket of time t in the current year: cur_ .. nb_-1, or nb_ (overflow). Events before the
  // current bucket (only possible for a time equal to the current time after a clamp) join it.
  int bucket_of(double t) const {
    const double d = (t - t0_) * inv_w_;
    if (!(d < static_cast<double>(nb_))) return nb_;
    const int b = d > 0.0 ? static_cast<int>(d) : 0;
    return b > cur_ ? b : cur_;
  }

  void insert(int id, double t) {
    node_[id].key = t;
    ++size_;
    const int b = bucket_of(t);
    if (b == cur_) {
      node_[id].qwhere = kHeapCode;
      heap_push(id, t);
    } else {
      link(id, b);
    }
  }

  void link(int id, int b) {
    Node& nd = node_[id];
    nd.qwhere = b;
    nd.qprev = -1;
    nd.qnext = head_[b];
    if (head_[b] >= 0) node_[head_[b]].qprev = id;
    head_[b] = id;
  }
  void unlink(int id, int b) {
    const Node& nd = node_[id];
    if (nd.qprev >= 0)
      node_[nd.qprev].qnext = nd.qnext;
    else
      head_[b] = nd.qnext;
    if (nd.qnext >= 0) node_[nd.qnext].qprev = nd.qprev;
  }

  // Heap of the current bucket; a heap item's qnext holds its heap position.
  void heap_push(int id, double t) {
    heap_.push_back({t, id});
    sift_up(heap_.size() - 1);
  }
  void heap_erase(std::size_t pos) {
    const std::size_t last = heap_.size() - 1;
    if (pos != last) {
      heap_[pos] = heap_[last];
      node_[heap_[pos].id].qnext = static_cast<int>(pos);
      heap_.pop_back();
      if (pos > 0 && less(heap_[pos], heap_[(pos - 1) / 2]))
        sift_up(pos);
      else
        sift_down(pos);
    } else {
      heap_.pop_back();
    }
  }
  void sift_up(std::size_t pos) {
    const Entry e = heap_[pos];
    while (pos > 0) {
      const std::size_t parent = (pos - 1) / 2;
      if (!less(e, heap_[parent])) break;
      heap_[pos] = heap_[parent];
      node_[heap_[pos].id].qnext = static_cast<int>(pos);
      pos = parent;
    }
    heap_[pos] = e;
    node_[e.id].qnext = static_cast<int>(pos);
  }
  void sift_down(std::size_t pos) {
    const Entry e = heap_[pos];
    const std::size_t n = heap_.size();
    for (;;) {
      std::size_t child = 2 * pos + 1;
      if (child >= n) break;
      if (child + 1 < n && less(heap_[child + 1], heap_[child])) ++child;
      if (!less(heap_[child], e)) break;
      heap_[pos] = heap_[child];
      node_[heap_[pos].id].qnext = static_cast<int>(pos);
      pos = child;
    }
    heap_[pos] = e;
    node_[e.id].qnext = static_cast<int>(pos);
  }

  // Makes bucket cur_ the heap (the list becomes heap entries).
  void load_current() {
    for (int id = head_[cur_]; id >= 0;) {
      const int nx = node_[id].qnext;
      node_[id].qwhere = kHeapCode;
      heap_.push_back({node_[id].key, id});
      id = nx;
    }
    head_[cur_] = -1;
    std::make_heap(heap_.begin(), heap_.end(), [](const Entry& a, const Entry& b) {
      return less(b, a);
    });
    for (std::size_t k = 0; k < heap_.size(); ++k) node_[heap_[k].id].qnext = static_cast<int>(k);
  }

  void advance_bucket() {
    ++cur_;
    if (cur_ >= nb_) {
      new_year();
      return;
    }
    if (head_[cur_] >= 0) load_current();
  }

  // All buckets are empty: start a new year at the earliest overflow event, with a width from
  // the event rate just measured.
  void new_year() {
    double w = w_;
    const double span = last_pop_ - year_start_;
    if (year_pops_ >= 64 && span > 0.0) {
      const double rate = static_cast<double>(year_pops_) / span;
      w = std::clamp(kPerBucket / rate, 0.125 * w_, 8.0 * w_);
    }
    double tmin = std::numeric_limits<double>::infinity();
    for (int id = head_[nb_]; id >= 0; id = node_[id].qnext) tmin = std::min(tmin, node_[id].key);
    rebuild(std::isfinite(tmin) ? tmin : t0_ + static_cast<double>(nb_) * w_, w);
  }

  // Re-buckets every pending event for a year starting at `start` with width w.
  void rebuild(double start, double w) {
    std::vector<int> ids;
    ids.reserve(size_);
    for (const Entry& e : heap_) ids.push_back(e.id);
    for (int b = 0; b <= nb_; ++b) {
      for (int id = head_[b]; id >= 0; id = node_[id].qnext) ids.push_back(id);
      head_[b] = -1;
    }
    heap_.clear();
    t0_ = start;
    cur_ = 0;
    set_width(w > 0.0 && std::isfinite(w) ? w : 1.0);
    year_pops_ = 0;
    year_start_ = start;
    size_ = 0;
    for (int id : ids) insert(id, node_[id].key);
  }

  int n_ = 0;
  Node* node_ = nullptr;
  std::vector<int> head_;  // nb_ buckets + overflow
  std::vector<Entry> heap_;
  std::size_t size_ = 0;
  double t0_ = 0.0, w_ = 1.0, inv_w_ = 1.0;
  int nb_ = 64, cur_ = 0;
  std::uint64_t year_pops_ = 0;
  double year_start_ = 0.0, last_pop_ = 0.0;
};

}  // namespace shaker::md
