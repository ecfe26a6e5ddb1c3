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
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>

#include "strata/geom/predicates.hpp"
#include "strata/io/validate.hpp"

namespace strata::io {
namespace {

using geom::Point2;
using Id = std::uint32_t;
constexpr Id kNone = std::numeric_limits<Id>::max();

bool lex_less(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

class Sweep {
 public:
  explicit Sweep(const geom::Section& section) : status_(Below{this}) {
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

  SectionSweep run(std::size_t contours) {
    SectionSweep out;
    out.nesting.assign(contours, ContourNesting{});
    if (sweep_events(contours, out.nesting)) {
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
  bool sweep_events(std::size_t contours, std::vector<ContourNesting>& nesting) {
    std::vector<Id> order(p_.size());
    for (Id v = 0; v < order.size(); ++v) order[v] = v;
    std::sort(order.begin(), order.end(), [this](Id a, Id b) {
      if (p_[a] != p_[b]) return lex_less(p_[a], p_[b]);
      return a < b;
    });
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
      auto range = status_.equal_range(q);
      for (auto it = range.first; it != range.second; ++it)
        if (p_[hi_[*it]] != q) return fail(*it, v);        // q inside another segment
      if (j - i > 1) return fail(order[i], order[i + 1]);  // two vertices at q
      const Id out_seg = v;
      const Id in_seg = prev(v);
      if (conflict(in_seg, out_seg)) return fail(in_seg, out_seg);

      const Id below = range.first == status_.begin() ? kNone : *std::prev(range.first);
      const auto above = range.second;
      status_.erase(range.first, range.second);
      Id starts[2];
      int n_starts = 0;
      if (lo_[in_seg] == v) starts[n_starts++] = in_seg;
      if (lo_[out_seg] == v) starts[n_starts++] = out_seg;
      if (n_starts == 2 && below_at_sweep(starts[1], starts[0])) std::swap(starts[0], starts[1]);
      for (int k = 0; k < n_starts; ++k) status_.emplace_hint(above, starts[k]);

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

      if (n_starts == 0) {
        if (below != kNone && above != status_.end() && conflict(below, *above))
          return fail(below, *above);
      } else {
        if (below != kNone && conflict(below, starts[0])) return fail(below, starts[0]);
        if (above != status_.end() && conflict(starts[n_starts - 1], *above))
          return fail(starts[n_starts - 1], *above);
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

  Id next(Id v) const { return v + 1 == start_[cid_[v] + 1] ? start_[cid_[v]] : v + 1; }
  Id prev(Id v) const { return v == start_[cid_[v]] ? start_[cid_[v] + 1] - 1 : v - 1; }

  // +1 if q lies above the line of s (left of lo -> hi), -1 below, 0 on it. An endpoint
  // of s is on it: the sweep asks that at every event (of the segments ending there),
  // where the float filter of orient2d cannot decide an exact zero.
  int side(Id s, const Point2& q) const {
    const Point2& lo = p_[lo_[s]];
    const Point2& hi = p_[hi_[s]];
    if (q == hi || q == lo) return 0;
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
  std::set<Id, Below> status_;
  Id bad_s_ = kNone, bad_t_ = kNone;
};

}  // namespace

SectionSweep sweep_section(const geom::Section& section) {
  Sweep sweep(section);
  return sweep.run(section.contours.size());
}

}  // namespace strata::io
