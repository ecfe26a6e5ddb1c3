// Exact Shamos-Hoey sweep over the segments of one section (see validate.hpp).
//
// Events are the vertices in lexicographic (x, then y) order, which is a sweep by a line
// turned infinitesimally clockwise from vertical, so a vertical segment is swept from its
// lower end to its upper end like any other. A segment runs from its lexicographically
// smaller endpoint lo to the larger hi, and is active from lo until hi. The status holds
// the active segments ordered from below to above; it stays a consistent order as long
// as no two segments have met illegally before the sweep position, and the sweep stops
// at the first illegal meeting it sees, which is no later than the lexicographically
// first one:
//
//  - if that point q is a vertex, the event at q sees it: a segment through q in its
//    interior is found by the point query, two vertices at q are one event group, and
//    the two segments of the vertex at q are tested against each other;
//  - otherwise two segments cross properly at q; of the segments through q, two are
//    neighbours in the status just before q, and they became neighbours (and were tested)
//    at an insertion or a deletion before q.
//
// Legal meetings: two segments of one contour that follow each other share their common
// vertex, and nothing else (no collinear overlap, no "spike").
#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "strata/geom/predicates.hpp"
#include "strata/io/validate.hpp"
#include "sweep_internal.hpp"

namespace strata::io {
namespace {

using geom::Point2;
using Id = std::uint32_t;
constexpr Id kNone = std::numeric_limits<Id>::max();

bool lex_less(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

class Sweep {
 public:
  explicit Sweep(const geom::Section& section) {
    std::size_t total = 0;
    for (const auto& c : section.contours) total += c.points.size();
    if (total >= kNone) throw std::length_error("sweep_section: too many vertices");
    p_.reserve(total);
    cid_.reserve(total);
    start_.reserve(section.contours.size() + 1);
    for (std::size_t c = 0; c < section.contours.size(); ++c) {
      start_.push_back(static_cast<Id>(p_.size()));
      for (const Point2& q : section.contours[c].points) {
        p_.push_back(q);
        cid_.push_back(static_cast<Id>(c));
      }
    }
    start_.push_back(static_cast<Id>(p_.size()));
    lo_.resize(total);
    hi_.resize(total);
    for (Id s = 0; s < total; ++s) {
      const Id t = next(s);
      const bool forward = lex_less(p_[s], p_[t]);
      lo_[s] = forward ? s : t;
      hi_[s] = forward ? t : s;
    }
  }

  SectionSweep run(std::size_t contours, detail::SweepStatus kind) {
    SectionSweep out;
    out.nesting.assign(contours, ContourNesting{});
    if (sweep_events(contours, out.nesting, kind)) {
      out.simple = true;
      return out;
    }
    SegmentRef x{cid_[bad_s_], bad_s_ - start_[cid_[bad_s_]]};
    SegmentRef y{cid_[bad_t_], bad_t_ - start_[cid_[bad_t_]]};
    if (y.contour < x.contour || (y.contour == x.contour && y.vertex < x.vertex)) std::swap(x, y);
    out.first = x;
    out.second = y;
    out.nesting.clear();
    return out;
  }

 private:
  // Runs the events; false (with the pair in bad_s_, bad_t_) at the first illegal meeting.
  // The status is a sorted vector when few segments are ever active at once (the usual
  // case: a few per contour), else a balanced tree; both hold the same order and answer
  // every query alike, so the events decide the same way.
  bool sweep_events(std::size_t contours, std::vector<ContourNesting>& nesting,
                    detail::SweepStatus kind) {
    std::vector<Id> order(p_.size());
    for (Id v = 0; v < order.size(); ++v) order[v] = v;
    std::sort(order.begin(), order.end(), [this](Id a, Id b) {
      if (p_[a] != p_[b]) return lex_less(p_[a], p_[b]);
      return a < b;
    });
    // The most segments active at once (each segment from the event at lo to the one at
    // hi), which bounds the status.
    std::size_t active = 0, most = 0;
    for (Id v : order) {
      const Id in_seg = prev(v);
      active += (lo_[in_seg] == v) + (lo_[v] == v);
      most = std::max(most, active);
      active -= (hi_[in_seg] == v) + (hi_[v] == v);
    }
    if (kind == detail::SweepStatus::Vector ||
        (kind == detail::SweepStatus::Automatic && most <= kVectorStatusMost)) {
      VectorStatus status(this);
      status.reserve(most);
      return run_events(order, contours, nesting, status);
    }
    TreeStatus status(this);
    return run_events(order, contours, nesting, status);
  }

  template <class Status>
  bool run_events(const std::vector<Id>& order, std::size_t contours,
                  std::vector<ContourNesting>& nesting, Status& status) {
    // Orientation of each contour: the turn at its lexicographically smallest vertex,
    // which is convex. (Zero only for a spike there, which the event at it reports
    // before the orientation is used.)
    std::vector<int> orientation(contours, 0);
    std::vector<char> seen(contours, 0);
    for (Id v : order) {
      const Id c = cid_[v];
      if (seen[c]) continue;
      seen[c] = 1;
      orientation[c] = geom::orient2d(p_[prev(v)], p_[v], p_[next(v)]);
    }
    std::fill(seen.begin(), seen.end(), 0);

    for (std::size_t i = 0; i < order.size();) {
      std::size_t j = i + 1;
      while (j < order.size() && p_[order[j]] == p_[order[i]]) ++j;
      const Id v = order[i];
      const Point2 q = p_[v];
      // A segment of v that ends at q is in the status, among those through q.
      const Id in_prev = prev(v);
      const Id member = hi_[in_prev] == v ? in_prev : hi_[v] == v ? v : kNone;
      const auto range = status.equal_range(q, member);
      for (auto it = range.first; it != range.second; ++it)
        if (p_[hi_[status.at(it)]] != q) return fail(status.at(it), v);  // q inside another segment
      if (j - i > 1) return fail(order[i], order[i + 1]);  // two vertices at q
      const Id out_seg = v;
      const Id in_seg = prev(v);
      if (conflict(in_seg, out_seg)) return fail(in_seg, out_seg);

      const Id below = status.before(range.first);
      auto above = status.erase(range.first, range.second);
      Id starts[2];
      int n_starts = 0;
      if (lo_[in_seg] == v) starts[n_starts++] = in_seg;
      if (lo_[out_seg] == v) starts[n_starts++] = out_seg;
      if (n_starts == 2 && below_at_sweep(starts[1], starts[0])) std::swap(starts[0], starts[1]);
      for (int k = 0; k < n_starts; ++k) above = status.insert_before(above, starts[k]);

      const Id c = cid_[v];
      if (!seen[c]) {  // v is the first vertex of its contour: nest it
        seen[c] = 1;
        ContourNesting& nest = nesting[c];
        nest.orientation = orientation[c];
        if (below != kNone) {
          const Id d = cid_[below];
          const bool left_to_right = lo_[below] == below;
          const bool d_inside_above = (orientation[d] > 0) == left_to_right;
          if (d_inside_above) {
            nest.parent = d;
            nest.depth = nesting[d].depth + 1;
          } else {
            nest.parent = nesting[d].parent;
            nest.depth = nesting[d].depth;
          }
        }
      }

      const Id over = status.at_or_none(above);
      if (n_starts == 0) {
        if (below != kNone && over != kNone && conflict(below, over)) return fail(below, over);
      } else {
        if (below != kNone && conflict(below, starts[0])) return fail(below, starts[0]);
        if (over != kNone && conflict(starts[n_starts - 1], over))
          return fail(starts[n_starts - 1], over);
      }
      i = j;
    }
    return true;
  }

  // Order of the status: s below t at the current sweep position, for two active
  // segments that have not met illegally. Decided where the later one starts.
  struct Below {
    const Sweep* w;
    using is_transparent = void;
    bool operator()(Id s, Id t) const { return w->below_at_sweep(s, t); }
    bool operator()(Id s, const Point2& q) const { return w->side(s, q) > 0; }
    bool operator()(const Point2& q, Id s) const { return w->side(s, q) < 0; }
  };

  // The status as a balanced tree (std::set): O(log n) per operation at any size.
  class TreeStatus {
   public:
    using Pos = std::set<Id, Below>::const_iterator;
    explicit TreeStatus(const Sweep* w) : set_(Below{w}) {}
    std::pair<Pos, Pos> equal_range(const Point2& q, Id) const { return set_.equal_range(q); }
    Id at(Pos p) const { return *p; }
    Id at_or_none(Pos p) const { return p == set_.end() ? kNone : *p; }
    Id before(Pos p) const { return p == set_.begin() ? kNone : *std::prev(p); }
    Pos erase(Pos first, Pos last) { return set_.erase(first, last); }
    // Inserts s (where it belongs; `hint` is where it is expected) and returns the position
    // of the element `hint` was at.
    Pos insert_before(Pos hint, Id s) {
      set_.emplace_hint(hint, s);
      return hint;
    }

   private:
    std::set<Id, Below> set_;
  };

  // The status as a sorted vector: cheaper than the tree for a few active segments.
  // Positions are indices; the same order and the same answers as TreeStatus.
  class VectorStatus {
   public:
    using Pos = std::size_t;
    explicit VectorStatus(const Sweep* w) : below_{w} {}
    void reserve(std::size_t n) { v_.reserve(n); }
    // The segments through q (side 0), a contiguous run in a consistent order. When
    // `member` (a segment ending at q, kNone if unknown) is found, the run is grown from
    // it, which asks orient2d only of the two segments just outside; else binary search.
    std::pair<Pos, Pos> equal_range(const Point2& q, Id member) const {
      const auto found = member == kNone ? v_.end() : std::find(v_.begin(), v_.end(), member);
      if (found == v_.end()) {
        const auto r = std::equal_range(v_.begin(), v_.end(), q, below_);
        return {static_cast<Pos>(r.first - v_.begin()), static_cast<Pos>(r.second - v_.begin())};
      }
      Pos first = static_cast<Pos>(found - v_.begin()), last = first + 1;
      while (first > 0 && below_.w->side(v_[first - 1], q) == 0) --first;
      while (last < v_.size() && below_.w->side(v_[last], q) == 0) ++last;
      return {first, last};
    }
    Id at(Pos p) const { return v_[p]; }
    Id at_or_none(Pos p) const { return p == v_.size() ? kNone : v_[p]; }
    Id before(Pos p) const { return p == 0 ? kNone : v_[p - 1]; }
    Pos erase(Pos first, Pos last) {
      v_.erase(v_.begin() + static_cast<std::ptrdiff_t>(first),
               v_.begin() + static_cast<std::ptrdiff_t>(last));
      return first;
    }
    // The sweep inserts a segment starting at q where the segments through q were, so
    // between the run below q and the run above it, which is where the order puts it
    // (the tree checks the hint; here it is asserted).
    Pos insert_before(Pos hint, Id s) {
      assert(hint == 0 || below_(v_[hint - 1], s));
      assert(hint == v_.size() || below_(s, v_[hint]));
      v_.insert(v_.begin() + static_cast<std::ptrdiff_t>(hint), s);
      return hint + 1;
    }

   private:
    Below below_;
    std::vector<Id> v_;
  };

  // The vector status is used when at most this many segments are ever active at once.
  static constexpr std::size_t kVectorStatusMost = 64;

  Id next(Id v) const { return v + 1 == start_[cid_[v] + 1] ? start_[cid_[v]] : v + 1; }
  Id prev(Id v) const { return v == start_[cid_[v]] ? start_[cid_[v] + 1] - 1 : v - 1; }

  // +1 if q lies above the line of s (left of lo -> hi), -1 below, 0 on it. An endpoint
  // of s is on it: the sweep asks that at every event (of the segments ending there),
  // where the float filter of orient2d cannot decide an exact zero.
  //
  // When s is not vertical and q is within its x-range, the line at q.x is within the
  // y-range of s, so a q above (below) that y-range is above (below) the line: the sign of
  // orient2d(lo, hi, q) from comparisons of the coordinates alone. (The sweep asks mostly
  // of neighbours far from q.)
  int side(Id s, const Point2& q) const {
    const Point2& lo = p_[lo_[s]];
    const Point2& hi = p_[hi_[s]];
    if (q == hi || q == lo) return 0;
    if (lo.x < hi.x && lo.x <= q.x && q.x <= hi.x) {
      if (q.y > lo.y && q.y > hi.y) return 1;
      if (q.y < lo.y && q.y < hi.y) return -1;
    }
    return geom::orient2d(lo, hi, q);
  }

  bool below_at_sweep(Id s, Id t) const {
    if (s == t) return false;
    if (lex_less(p_[lo_[s]], p_[lo_[t]])) return !below_at_sweep(t, s);
    // s starts at or after the start of t, where t is active.
    const int o = side(t, p_[lo_[s]]);
    if (o != 0) return o < 0;
    // Same start (or, degenerately, s starts on t): order by direction, then by id.
    const int d = geom::orient2d(p_[lo_[s]], p_[hi_[t]], p_[hi_[s]]);
    if (d != 0) return d < 0;
    return s < t;
  }

  // Do the closed segments s and t meet other than in the one vertex that two
  // consecutive segments of a contour share?
  bool conflict(Id s, Id t) const {
    if (s == t) return false;
    if (cid_[s] == cid_[t] && (next(s) == t || next(t) == s)) {
      const Id shared = next(s) == t ? t : s;
      const Id u = shared == t ? s : t;              // far end of the segment ending at shared
      const Id w = shared == t ? next(t) : next(s);  // far end of the one leaving it
      if (geom::orient2d(p_[u], p_[shared], p_[w]) != 0) return false;
      return lex_less(p_[u], p_[shared]) == lex_less(p_[w], p_[shared]);
    }
    const Point2& a = p_[lo_[s]];
    const Point2& b = p_[hi_[s]];
    const Point2& c = p_[lo_[t]];
    const Point2& d = p_[hi_[t]];
    // Closed segments whose bounding boxes are apart do not meet (a.x <= b.x, c.x <= d.x).
    if (b.x < c.x || d.x < a.x) return false;
    if ((a.y < c.y && a.y < d.y && b.y < c.y && b.y < d.y) ||
        (a.y > c.y && a.y > d.y && b.y > c.y && b.y > d.y))
      return false;
    const int o1 = geom::orient2d(a, b, c);
    const int o2 = geom::orient2d(a, b, d);
    if (o1 == o2 && o1 != 0) return false;
    const int o3 = geom::orient2d(c, d, a);
    const int o4 = geom::orient2d(c, d, b);
    if (o3 == o4 && o3 != 0) return false;
    if (o1 == 0 && o2 == 0) {  // collinear: do the lexicographic intervals overlap?
      const Point2& start = lex_less(a, c) ? c : a;
      const Point2& end = lex_less(b, d) ? b : d;
      return !lex_less(end, start);
    }
    return true;
  }

  bool fail(Id s, Id t) {
    bad_s_ = s;
    bad_t_ = t;
    return false;
  }

  std::vector<Point2> p_;    // all vertices of the section, contour after contour
  std::vector<Id> cid_;      // contour of each vertex
  std::vector<Id> start_;    // first vertex of each contour, and the total at the end
  std::vector<Id> lo_, hi_;  // endpoints of segment s (from vertex s to next(s)), lex order
  Id bad_s_ = kNone, bad_t_ = kNone;
};

}  // namespace

SectionSweep sweep_section(const geom::Section& section) {
  return detail::sweep_section_with(section, detail::SweepStatus::Automatic);
}

SectionSweep detail::sweep_section_with(const geom::Section& section, SweepStatus status) {
  Sweep sweep(section);
  return sweep.run(section.contours.size(), status);
}

}  // namespace strata::io
