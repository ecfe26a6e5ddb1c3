// Brute-force checks of the input rules of strata on a contour stack, with the exact
// predicate orient2d and exact coordinate comparisons only: every pair of segments whose
// bounding boxes meet is tested (O(n^2) in the worst case, a sweep over x in practice). Used by the
// phantom tests; slow on purpose, independent of the library's own validation.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "strata/geom/contours.hpp"
#include "strata/geom/predicates.hpp"

namespace strata::test {

struct Seg {
  geom::Point2 a, b;
  std::size_t contour, index;  // segment index = index of its first vertex
};

inline bool on_closed_segment_if_collinear(const geom::Point2& a, const geom::Point2& b,
                                           const geom::Point2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

/// Do the closed segments ab and cd share a point? Exact.
inline bool segments_meet(const geom::Point2& a, const geom::Point2& b, const geom::Point2& c,
                          const geom::Point2& d) {
  const int o1 = geom::orient2d(a, b, c), o2 = geom::orient2d(a, b, d);
  const int o3 = geom::orient2d(c, d, a), o4 = geom::orient2d(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && on_closed_segment_if_collinear(a, b, c)) return true;
  if (o2 == 0 && on_closed_segment_if_collinear(a, b, d)) return true;
  if (o3 == 0 && on_closed_segment_if_collinear(c, d, a)) return true;
  if (o4 == 0 && on_closed_segment_if_collinear(c, d, b)) return true;
  return false;
}

/// Is p strictly inside the polygon c (p must not lie on its boundary)? Crossing number
/// of the ray to +x, half-open in y, each crossing decided by orient2d.
inline bool inside_polygon(const geom::Contour& c, const geom::Point2& p) {
  bool in = false;
  const std::size_t n = c.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const geom::Point2& u = c.points[i];
    const geom::Point2& v = c.points[(i + 1) % n];
    if ((u.y > p.y) == (v.y > p.y)) continue;
    const int o = geom::orient2d(u, v, p);
    if ((v.y > u.y) ? o > 0 : o < 0) in = !in;
  }
  return in;
}

/// Exact orientation of a simple polygon: +1 counter-clockwise, -1 clockwise (the turn
/// at its lowest, then leftmost vertex, which is convex).
inline int polygon_orientation(const geom::Contour& c) {
  const std::size_t n = c.points.size();
  std::size_t k = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const auto& p = c.points[i];
    const auto& q = c.points[k];
    if (p.y < q.y || (p.y == q.y && p.x < q.x)) k = i;
  }
  return geom::orient2d(c.points[(k + n - 1) % n], c.points[k], c.points[(k + 1) % n]);
}

/// Nesting depth of each contour of a section (how many others contain it). Requires
/// the contours not to touch.
inline std::vector<int> nesting_depths(const geom::Section& s) {
  std::vector<int> depth(s.contours.size(), 0);
  for (std::size_t a = 0; a < s.contours.size(); ++a) {
    for (std::size_t b = 0; b < s.contours.size(); ++b) {
      if (a != b && inside_polygon(s.contours[b], s.contours[a].points[0])) ++depth[a];
    }
  }
  return depth;
}

/// Checks every input rule: z strictly increasing, coordinates in the exact range,
/// contours with >= 3 vertices and not all collinear (non-zero area), simple, not
/// touching each other, and oriented NUAGES-style (even depth clockwise, odd ccw).
/// Returns "" if all hold, else what failed first.
inline std::string check_stack_rules(const geom::ContourStack& st) {
  for (std::size_t i = 0; i < st.sections.size(); ++i) {
    const geom::Section& s = st.sections[i];
    const std::string at = "section " + std::to_string(i) + ": ";
    if (!geom::in_exact_range(s.z)) return at + "z out of range";
    if (i > 0 && !(s.z > st.sections[i - 1].z)) return at + "z not increasing";
    std::vector<Seg> segs;
    for (std::size_t c = 0; c < s.contours.size(); ++c) {
      const auto& pts = s.contours[c].points;
      const std::string cat = at + "contour " + std::to_string(c) + ": ";
      if (pts.size() < 3) return cat + "fewer than 3 vertices";
      for (const auto& p : pts)  // first, so that no predicate sees an out-of-range point
        if (!geom::in_exact_range(p)) return cat + "coordinate out of range";
      bool area = false;
      for (const auto& p : pts)
        if (geom::orient2d(pts[0], pts[1], p) != 0) area = true;
      if (!area) return cat + "all vertices collinear (zero area)";
      for (std::size_t k = 0; k < pts.size(); ++k) {
        segs.push_back({pts[k], pts[(k + 1) % pts.size()], c, k});
        if (pts[k] == pts[(k + 1) % pts.size()]) return cat + "repeated vertex";
      }
    }
    // All pairs whose bounding boxes meet: sorted by left end, each segment is paired
    // with the following ones until their left end passes its right end.
    std::sort(segs.begin(), segs.end(), [](const Seg& u, const Seg& v) {
      return std::min(u.a.x, u.b.x) < std::min(v.a.x, v.b.x);
    });
    for (std::size_t x = 0; x < segs.size(); ++x) {
      const Seg& p = segs[x];
      const double pxh = std::max(p.a.x, p.b.x);
      const double pyl = std::min(p.a.y, p.b.y), pyh = std::max(p.a.y, p.b.y);
      for (std::size_t y = x + 1; y < segs.size(); ++y) {
        const Seg& q = segs[y];
        if (std::min(q.a.x, q.b.x) > pxh) break;
        if (std::max(q.a.y, q.b.y) < pyl || std::min(q.a.y, q.b.y) > pyh) continue;
        const std::string where = at + "segments " + std::to_string(p.contour) + ":" +
                                  std::to_string(p.index) + " and " + std::to_string(q.contour) +
                                  ":" + std::to_string(q.index);
        if (p.contour == q.contour) {
          const std::size_t n = s.contours[p.contour].points.size();
          const geom::Point2 *shared = nullptr, *pa = nullptr, *qb = nullptr;
          if ((p.index + 1) % n == q.index) {
            shared = &p.b, pa = &p.a, qb = &q.b;
          } else if ((q.index + 1) % n == p.index) {
            shared = &q.b, pa = &q.a, qb = &p.b;
          }
          if (shared != nullptr) {
            // Adjacent: they share one vertex; they must not fold back over each other.
            if (n == 3) continue;  // a triangle with non-zero area is simple
            if (geom::orient2d(*pa, *shared, *qb) == 0) {
              const bool back = (pa->x != shared->x) ? ((pa->x < shared->x) == (qb->x < shared->x))
                                                     : ((pa->y < shared->y) == (qb->y < shared->y));
              if (back) return where + " fold back";
            }
            continue;
          }
        }
        if (segments_meet(p.a, p.b, q.a, q.b)) {
          return where + (p.contour == q.contour ? " cross (not simple)" : " touch or cross");
        }
      }
    }
    const std::vector<int> depth = nesting_depths(s);
    for (std::size_t c = 0; c < s.contours.size(); ++c) {
      const int want = depth[c] % 2 == 0 ? -1 : 1;
      if (polygon_orientation(s.contours[c]) != want) {
        return at + "contour " + std::to_string(c) + " at depth " + std::to_string(depth[c]) +
               " wrongly oriented";
      }
    }
  }
  return "";
}

/// Area of the even-odd region of a section from depths and absolute polygon areas
/// (double shoelace; independent of the orientation the generator chose).
inline double region_area(const geom::Section& s) {
  const std::vector<int> depth = nesting_depths(s);
  double total = 0.0;
  for (std::size_t c = 0; c < s.contours.size(); ++c) {
    const auto& pts = s.contours[c].points;
    double twice = 0.0;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const auto& a = pts[k];
      const auto& b = pts[(k + 1) % pts.size()];
      twice += a.x * b.y - b.x * a.y;
    }
    const double area = 0.5 * (twice < 0 ? -twice : twice);
    total += depth[c] % 2 == 0 ? area : -area;
  }
  return total;
}

/// Trapezoid rule over [z_first, z_last] from the region areas (independent of any
/// reconstruction): approximates the volume between the planes.
inline double trapezoid_sum(const geom::ContourStack& st) {
  double v = 0.0;
  for (std::size_t i = 0; i + 1 < st.sections.size(); ++i) {
    v += 0.5 * (region_area(st.sections[i]) + region_area(st.sections[i + 1])) *
         (st.sections[i + 1].z - st.sections[i].z);
  }
  return v;
}

}  // namespace strata::test
