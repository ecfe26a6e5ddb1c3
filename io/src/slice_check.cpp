// Slice consistency of a surface mesh against a contour stack (see slice_check.hpp).
//
// Outline: merge vertices with identical coordinates; check that every edge is traversed
// as often in each direction; find, per plane, the first triangle crossing it; for every
// edge lying in a plane, decide from its fan of triangles whether the solid is present on
// each in-plane side; the edges where presence differs are the slice boundary; walk each
// contour along it; then test what touches the plane without area.
#include "strata/io/slice_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <utility>

#include "json.hpp"
#include "strata/geom/predicates.hpp"
#include "strata/io/validate.hpp"

namespace strata::io {
namespace {

using geom::Point2;
using geom::Point3;
using VertexId = std::uint32_t;
constexpr VertexId kNoVertex = SectionSlice::kNoVertex;
constexpr std::size_t kNone = SectionSlice::kNone;

std::string num(double d) { return detail::format_double_shortest(d); }
std::string pt(const Point2& p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }
Point2 xy(const Point3& p) { return {p.x, p.y}; }

// Sign of (b - a) . (d - c), exactly: the cross product of (b - a) with d - c turned by
// +90 degrees (negation is exact).
int dot_sign(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return geom::cross_of_differences(a, b, {-c.y, c.x}, {-d.y, d.x});
}

// q within the tolerance of the line through a and b (a != b), in floating point.
bool near_line(const Point2& a, const Point2& b, const Point2& q) {
  const double m = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y)});
  const double tol = kRefinementTolerance * m + 0x1p-140;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double cross = dx * (q.y - a.y) - dy * (q.x - a.x);
  return std::fabs(cross) <= tol * std::sqrt(dx * dx + dy * dy);
}

// One directed use of an undirected edge (lo < hi) by a triangle.
struct EdgeUse {
  VertexId lo, hi;
  VertexId third;
  std::uint32_t triangle;
  bool forward;  // the triangle traverses lo -> hi
};

// Whether the solid is present on each in-plane side of an edge, or why not decidable.
struct EdgePresence {
  bool left = false;   // left of lo -> hi seen from +z
  bool right = false;
  SliceProblem problem = SliceProblem::None;
  std::string why;
  std::size_t triangle = kNone;
};

class Checker {
 public:
  Checker(const geom::SurfaceMesh& mesh, const geom::ContourStack& stack) : mesh_(mesh), stack_(stack) {}

  SliceCheck run() {
    validate_arguments();
    merge_vertices();
    build_edges();
    SliceCheck out;
    if (find_unpaired_edge(out)) return out;
    sections_.resize(stack_.sections.size());
    for (std::size_t i = 0; i < sections_.size(); ++i) {
      sections_[i].section = i;
      sections_[i].z = stack_.sections[i].z;
    }
    find_crossings();
    classify_plane_edges();
    for (std::size_t i = 0; i < sections_.size(); ++i) check_section(i);
    out.sections = std::move(sections_);
    return out;
  }

 private:
  const geom::SurfaceMesh& mesh_;
  const geom::ContourStack& stack_;
  std::vector<VertexId> rep_;          // representative (smallest index) of equal coordinates
  std::vector<VertexId> sorted_reps_;  // representatives sorted by (z, x, y)
  std::vector<std::int64_t> plane_;    // per vertex: section whose z it has, or -1
  std::vector<std::array<VertexId, 3>> tris_;  // triangles on representatives
  std::vector<std::uint32_t> tri_index_;       // their indices in mesh_
  std::vector<EdgeUse> uses_;                  // sorted by (lo, hi, triangle)
  std::vector<SectionSlice> sections_;
  // Per section: boundary edges (from, to) with the solid on the left, and in-plane
  // edges present on neither side.
  std::vector<std::vector<std::pair<VertexId, VertexId>>> boundary_;
  std::vector<std::vector<std::pair<VertexId, VertexId>>> ridges_;
  std::vector<std::uint8_t> covered_;  // per vertex: endpoint of an in-plane edge with presence
  std::vector<std::uint8_t> used_;     // per vertex: corner of a kept triangle
  std::vector<SectionSweep> sweeps_;   // per section: nesting of its contours

  const Point3& P(VertexId v) const { return mesh_.vertices[v]; }

  void validate_arguments() {
    const std::size_t n = mesh_.vertices.size();
    if (n >= kNoVertex) throw SliceCheckError("check_slices: too many vertices");
    for (std::size_t v = 0; v < n; ++v)
      if (!geom::in_exact_range(mesh_.vertices[v]))
        throw SliceCheckError("check_slices: vertex " + std::to_string(v) +
                              " has a coordinate outside the exact range of the predicates");
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t)
      for (const VertexId v : mesh_.triangles[t])
        if (v >= n)
          throw SliceCheckError("check_slices: triangle " + std::to_string(t) + " has vertex index " +
                                std::to_string(v) + " but the mesh has " + std::to_string(n) + " vertices");
    for (std::size_t i = 0; i < stack_.sections.size(); ++i) {
      const geom::Section& s = stack_.sections[i];
      if (!geom::in_exact_range(s.z) || (i > 0 && !(stack_.sections[i - 1].z < s.z)))
        throw SliceCheckError("check_slices: section " + std::to_string(i) +
                              ": z out of range or not strictly increasing");
      for (std::size_t c = 0; c < s.contours.size(); ++c) {
        const auto& pts = s.contours[c].points;
        if (pts.size() < 3)
          throw SliceCheckError("check_slices: section " + std::to_string(i) + ", contour " + std::to_string(c) +
                                ": fewer than 3 vertices");
        for (std::size_t k = 0; k < pts.size(); ++k)
          if (!geom::in_exact_range(pts[k]) || pts[k] == pts[(k + 1) % pts.size()])
            throw SliceCheckError("check_slices: section " + std::to_string(i) + ", contour " +
                                  std::to_string(c) + ", vertex " + std::to_string(k) +
                                  ": out of range or repeated");
      }
      sweeps_.push_back(sweep_section(s));
      if (!sweeps_.back().simple)
        throw SliceCheckError("check_slices: section " + std::to_string(i) + ": contours " +
                              std::to_string(sweeps_.back().first.contour) + " and " +
                              std::to_string(sweeps_.back().second.contour) + " cross or touch");
    }
  }

  static bool less_zxy(const Point3& a, const Point3& b) {
    if (a.z != b.z) return a.z < b.z;
    if (a.x != b.x) return a.x < b.x;
    return a.y < b.y;
  }

  void merge_vertices() {
    const std::size_t n = mesh_.vertices.size();
    std::vector<VertexId> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](VertexId a, VertexId b) {
      if (less_zxy(P(a), P(b))) return true;
      if (less_zxy(P(b), P(a))) return false;
      return a < b;
    });
    rep_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0 && P(order[i]) == P(order[i - 1])) {
        rep_[order[i]] = rep_[order[i - 1]];
      } else {
        rep_[order[i]] = order[i];
        sorted_reps_.push_back(order[i]);
      }
    }
    plane_.assign(n, -1);
    const auto& secs = stack_.sections;
    for (const VertexId v : sorted_reps_) {
      const auto it = std::lower_bound(secs.begin(), secs.end(), P(v).z,
                                       [](const geom::Section& s, double z) { return s.z < z; });
      if (it != secs.end() && it->z == P(v).z) plane_[v] = it - secs.begin();
    }
  }

  void build_edges() {
    used_.assign(mesh_.vertices.size(), 0);
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
      const auto& tr = mesh_.triangles[t];
      const std::array<VertexId, 3> r{rep_[tr[0]], rep_[tr[1]], rep_[tr[2]]};
      if (r[0] == r[1] || r[1] == r[2] || r[2] == r[0]) continue;
      tris_.push_back(r);
      tri_index_.push_back(static_cast<std::uint32_t>(t));
      for (const VertexId v : r) used_[v] = 1;
    }
    uses_.reserve(3 * tris_.size());
    for (std::size_t k = 0; k < tris_.size(); ++k) {
      const auto& r = tris_[k];
      for (int j = 0; j < 3; ++j) {
        const VertexId a = r[j], b = r[(j + 1) % 3], c = r[(j + 2) % 3];
        uses_.push_back({std::min(a, b), std::max(a, b), c, tri_index_[k], a < b});
      }
    }
    std::sort(uses_.begin(), uses_.end(), [](const EdgeUse& a, const EdgeUse& b) {
      if (a.lo != b.lo) return a.lo < b.lo;
      if (a.hi != b.hi) return a.hi < b.hi;
      return a.triangle < b.triangle;
    });
  }

  template <class F>
  void for_each_edge(F&& f) const {
    for (std::size_t i = 0; i < uses_.size();) {
      std::size_t j = i + 1;
      while (j < uses_.size() && uses_[j].lo == uses_[i].lo && uses_[j].hi == uses_[i].hi) ++j;
      f(i, j);
      i = j;
    }
  }

  bool find_unpaired_edge(SliceCheck& out) const {
    bool found = false;
    for_each_edge([&](std::size_t i, std::size_t j) {
      if (found) return;
      std::size_t fwd = 0;
      for (std::size_t k = i; k < j; ++k) fwd += uses_[k].forward;
      if (2 * fwd == j - i) return;
      found = true;
      out.mesh_problem = SliceProblem::NotClosed;
      out.mesh_edge = {uses_[i].lo, uses_[i].hi};
      out.mesh_message = "the mesh is not closed: edge (" + std::to_string(uses_[i].lo) + ", " +
                         std::to_string(uses_[i].hi) + ") is traversed " + std::to_string(fwd) +
                         " time(s) one way and " + std::to_string(j - i - fwd) +
                         " the other way (first: triangle " + std::to_string(uses_[i].triangle) +
                         "); slice consistency needs a closed, consistently oriented mesh";
    });
    return found;
  }

  void find_crossings() {
    const auto& secs = stack_.sections;
    const std::size_t n = secs.size();
    std::vector<std::size_t> next(n + 1);  // next plane not yet assigned (path-halving)
    std::iota(next.begin(), next.end(), std::size_t{0});
    const auto find = [&](std::size_t i) {
      while (next[i] != i) i = next[i] = next[next[i]];
      return i;
    };
    for (std::size_t k = 0; k < tris_.size(); ++k) {
      const auto& r = tris_[k];
      const double z0 = std::min({P(r[0]).z, P(r[1]).z, P(r[2]).z});
      const double z1 = std::max({P(r[0]).z, P(r[1]).z, P(r[2]).z});
      const std::size_t lo = std::upper_bound(secs.begin(), secs.end(), z0,
                                              [](double z, const geom::Section& s) { return z < s.z; }) -
                             secs.begin();
      const std::size_t hi = std::lower_bound(secs.begin(), secs.end(), z1,
                                              [](const geom::Section& s, double z) { return s.z < z; }) -
                             secs.begin();
      for (std::size_t i = find(lo); i < hi; i = find(i)) {
        SectionSlice& s = sections_[i];
        const bool on = plane_[r[0]] == static_cast<std::int64_t>(i) || plane_[r[1]] == static_cast<std::int64_t>(i) ||
                        plane_[r[2]] == static_cast<std::int64_t>(i);
        s.problem = SliceProblem::CrossingTriangle;
        s.triangle = tri_index_[k];
        s.message = "triangle " + std::to_string(tri_index_[k]) + " crosses the plane (corners strictly above and below it" +
                    (on ? ", one on it" : ", none on it") +
                    "): the slice runs through triangle interiors, which this check does not construct";
        next[i] = i + 1;
      }
    }
  }

  // Presence on both in-plane sides of the edge of uses_[i..j) (both ends on plane `p`).
  EdgePresence presence(std::size_t i, std::size_t j, std::int64_t p) const {
    EdgePresence e;
    const VertexId lo = uses_[i].lo, hi = uses_[i].hi;
    const Point3 &u = P(lo), &v = P(hi);
    const double z = P(lo).z;
    // Angles around the edge (lo -> hi): 0 = left in the plane, pi/2 = up, pi = right,
    // 3pi/2 = down. Extremes of the triangles above and below, and the caps.
    std::size_t amin = kNone, amax = kNone, bmin = kNone, bmax = kNone, lcap = kNone, rcap = kNone;
    const auto fail = [&](std::size_t k, const std::string& why) {
      e.problem = SliceProblem::DegenerateEdge;
      e.triangle = uses_[k].triangle;
      e.why = why;
    };
    // phi(k) < phi(l) for two triangles in the same open half-space: det[v-u; wk-u; wl-u] > 0.
    const auto angle_cmp = [&](std::size_t k, std::size_t l) {
      return geom::orient3d(v, P(uses_[k].third), P(uses_[l].third), u);
    };
    for (std::size_t k = i; k < j; ++k) {
      const VertexId w = uses_[k].third;
      if (plane_[w] == p) {
        const int o = geom::orient2d(xy(u), xy(v), xy(P(w)));
        if (o == 0) {
          fail(k, "triangle " + std::to_string(uses_[k].triangle) + " is degenerate (collinear corners in the plane)");
          return e;
        }
        std::size_t& cap = o > 0 ? lcap : rcap;
        if (cap != kNone) {
          fail(k, "triangles " + std::to_string(uses_[cap].triangle) + " and " + std::to_string(uses_[k].triangle) +
                      " overlap in the plane on one side of an edge");
          return e;
        }
        cap = k;
        continue;
      }
      std::size_t& mn = P(w).z > z ? amin : bmin;
      std::size_t& mx = P(w).z > z ? amax : bmax;
      if (mn == kNone) {
        mn = mx = k;
        continue;
      }
      const int a = angle_cmp(k, mn), b = angle_cmp(k, mx);
      if (a == 0 || b == 0) {
        fail(k, "triangles " + std::to_string(uses_[a == 0 ? mn : mx].triangle) + " and " +
                    std::to_string(uses_[k].triangle) + " lie in one half-plane around an edge");
        return e;
      }
      if (a > 0) mn = k;
      if (b < 0) mx = k;
    }
    const auto fwd = [&](std::size_t k) { return uses_[k].forward; };
    const auto first_of = [](std::size_t a, std::size_t b, std::size_t c) {
      return a != kNone ? a : b != kNone ? b : c;
    };
    // The wedge just before a triangle (in increasing angle) is inside iff the triangle
    // traverses lo -> hi; the wedge just after it iff it traverses hi -> lo.
    const std::size_t after0 = first_of(amin, rcap, bmin);   // first triangle after angle 0
    const std::size_t before0 = first_of(bmax, rcap, amax);  // last before angle 2pi
    const std::size_t afterpi = first_of(bmin, lcap, amin);  // first after angle pi
    const std::size_t beforepi = first_of(amax, lcap, bmax); // last before angle pi
    const auto side = [&](std::size_t cap, std::size_t after, std::size_t before, bool& present) {
      if (after == kNone || before == kNone) {
        fail(cap != kNone ? cap : i, "the triangles around an edge all lie on one side of it in the plane (a flat sheet)");
        return false;
      }
      const bool in_after = fwd(after);     // wedge just past the side direction
      const bool in_before = !fwd(before);  // wedge just short of it
      if (cap != kNone ? (in_after != !fwd(cap) || in_before != fwd(cap)) : in_after != in_before) {
        fail(cap != kNone ? cap : after,
             "the triangles around an edge disagree about the side of the solid (self-intersecting or "
             "inconsistently oriented)");
        return false;
      }
      present = cap != kNone || in_after;
      return true;
    };
    if (!side(lcap, after0, before0, e.left)) return e;
    side(rcap, afterpi, beforepi, e.right);
    return e;
  }

  void classify_plane_edges() {
    boundary_.assign(sections_.size(), {});
    ridges_.assign(sections_.size(), {});
    covered_.assign(mesh_.vertices.size(), 0);
    for_each_edge([&](std::size_t i, std::size_t j) {
      const VertexId lo = uses_[i].lo, hi = uses_[i].hi;
      const std::int64_t p = plane_[lo];
      if (p < 0 || plane_[hi] != p) return;
      SectionSlice& s = sections_[static_cast<std::size_t>(p)];
      if (!s.consistent()) return;
      const EdgePresence e = presence(i, j, p);
      if (e.problem != SliceProblem::None) {
        s.problem = e.problem;
        s.triangle = e.triangle;
        s.edge = {lo, hi};
        s.message = "edge (" + std::to_string(lo) + ", " + std::to_string(hi) + ") " + pt(xy(P(lo))) + "-" +
                    pt(xy(P(hi))) + ": " + e.why;
        return;
      }
      if (e.left || e.right) covered_[lo] = covered_[hi] = 1;
      if (e.left != e.right) {
        boundary_[p].push_back(e.left ? std::make_pair(lo, hi) : std::make_pair(hi, lo));
      } else if (!e.left) {
        ridges_[p].push_back({lo, hi});
      }
    });
  }

  // Closed region bounded by `segs` (from, to): +1 inside, 0 on a segment, -1 outside.
  int locate(const Point2& x, const std::vector<std::pair<VertexId, VertexId>>& segs) const {
    bool inside = false;
    for (const auto& [a, b] : segs) {
      const Point2 p = xy(P(a)), q = xy(P(b));
      const int o = geom::orient2d(p, q, x);
      if (o == 0 && std::min(p.x, q.x) <= x.x && x.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= x.y &&
          x.y <= std::max(p.y, q.y))
        return 0;
      if ((p.y > x.y) != (q.y > x.y) && (o > 0) == (q.y > p.y)) inside = !inside;
    }
    return inside ? 1 : -1;
  }

  void check_section(std::size_t i) {
    SectionSlice& s = sections_[i];
    const geom::Section& sec = stack_.sections[i];
    const std::string head = "section " + std::to_string(i) + " (z=" + num(sec.z) + "): ";
    const auto finish = [&](SliceProblem p, std::string msg) {
      s.problem = p;
      s.message = head + msg;
    };
    // The representatives on this plane: a range of sorted_reps_, sorted by (x, y).
    const auto range = std::equal_range(sorted_reps_.begin(), sorted_reps_.end(), sec.z,
                                        [&](const auto& a, const auto& b) {
                                          if constexpr (std::is_same_v<std::decay_t<decltype(a)>, double>)
                                            return a < P(b).z;
                                          else
                                            return P(a).z < b;
                                        });
    s.plane_vertices = static_cast<std::size_t>(range.second - range.first);
    if (!s.consistent()) {
      s.message = head + s.message;
      return;
    }
    auto& bnd = boundary_[i];
    std::sort(bnd.begin(), bnd.end());
    s.boundary_edges = bnd.size();
    if (!sec.contours.empty() && range.first == range.second)
      return finish(SliceProblem::NoVertexOnPlane,
                    "no mesh vertex lies on this plane (the mesh does not have this section)");
    const auto vertex_at = [&](const Point2& q) -> VertexId {
      const auto it = std::lower_bound(range.first, range.second, q, [&](VertexId v, const Point2& c) {
        return P(v).x != c.x ? P(v).x < c.x : P(v).y < c.y;
      });
      return it != range.second && P(*it).x == q.x && P(*it).y == q.y ? *it : kNoVertex;
    };
    // Contour vertices.
    std::vector<std::vector<VertexId>> cv(sec.contours.size());
    std::vector<VertexId> contour_vertices;
    for (std::size_t c = 0; c < sec.contours.size(); ++c) {
      const auto& pts = sec.contours[c].points;
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const VertexId v = vertex_at(pts[k]);
        if (v == kNoVertex) {
          s.contour = c;
          s.vertex = k;
          s.has_point = true;
          s.point = pts[k];
          return finish(SliceProblem::MissingContourVertex,
                        "contour " + std::to_string(c) + ", vertex " + std::to_string(k) + " " + pt(pts[k]) +
                            " is not a mesh vertex on the plane");
        }
        cv[c].push_back(v);
        contour_vertices.push_back(v);
      }
    }
    std::sort(contour_vertices.begin(), contour_vertices.end());
    const auto is_contour_vertex = [&](VertexId v) {
      return std::binary_search(contour_vertices.begin(), contour_vertices.end(), v);
    };
    // Walk each contour with its region on the left.
    const SectionSweep& sweep = sweeps_[i];
    std::vector<std::uint8_t> taken(bnd.size(), 0);
    for (std::size_t c = 0; c < sec.contours.size(); ++c) {
      const auto& pts = sec.contours[c].points;
      const std::size_t m = pts.size();
      const bool forward = (sweep.nesting[c].orientation > 0) != sweep.nesting[c].hole();
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t ka = forward ? j : (m - j) % m;
        const std::size_t kb = forward ? (j + 1) % m : (2 * m - j - 1) % m;
        const std::size_t segment = forward ? ka : kb;
        const Point2 &A = pts[ka], &B = pts[kb];
        const VertexId vb = cv[c][kb];
        VertexId p = cv[c][ka];
        while (p != vb) {
          const auto first = std::lower_bound(bnd.begin(), bnd.end(), std::make_pair(p, VertexId{0}));
          std::size_t pick = kNone, any = kNone;
          bool exact = false;
          for (auto it = first; it != bnd.end() && it->first == p; ++it) {
            const std::size_t k = static_cast<std::size_t>(it - bnd.begin());
            if (taken[k]) continue;
            if (any == kNone) any = k;
            const VertexId q = it->second;
            if (q == vb) {
              pick = k;
              break;
            }
            if (pick != kNone || is_contour_vertex(q)) continue;
            const Point2 Q = xy(P(q));
            if (dot_sign(xy(P(p)), Q, A, B) <= 0 || dot_sign(Q, B, A, B) <= 0) continue;
            const bool on = geom::orient2d(A, B, Q) == 0;
            if (!on && !near_line(A, B, Q)) continue;
            pick = k;
            exact = on;
          }
          if (pick == kNone) {
            s.contour = c;
            s.segment = segment;
            s.has_point = true;
            s.point = xy(P(p));
            const std::string where = "contour " + std::to_string(c) + ", segment " + std::to_string(segment) + " " +
                                      pt(pts[segment]) + "-" + pt(pts[(segment + 1) % m]) + ": ";
            // The solid on the wrong side: the boundary runs backwards along the segment.
            for (const auto& [q, r] : bnd) {
              if (r != p) continue;
              const Point2 Q = xy(P(q));
              if (q == vb || (!is_contour_vertex(q) && dot_sign(xy(P(p)), Q, A, B) > 0 && dot_sign(Q, B, A, B) > 0 &&
                              (geom::orient2d(A, B, Q) == 0 || near_line(A, B, Q)))) {
                s.edge = {q, p};
                return finish(SliceProblem::BoundaryOffContour,
                              where + "the solid is on the wrong side of the segment (the slice boundary runs "
                                      "along it backwards, into " +
                                  pt(s.point) + ")");
              }
            }
            if (any == kNone)
              return finish(SliceProblem::BoundaryOffContour,
                            where + "the slice boundary stops at " + pt(s.point) +
                                " (no boundary edge goes on along the segment with the region on its side: a "
                                "piece of the slice is missing, or the solid is on the wrong side)");
            s.edge = {p, bnd[any].second};
            return finish(SliceProblem::BoundaryOffContour, where + "the slice boundary leaves the segment at " +
                                                                pt(s.point) + ", towards " +
                                                                pt(xy(P(bnd[any].second))));
          }
          taken[pick] = 1;
          p = bnd[pick].second;
          if (p != vb) {
            ++s.refinement_points;
            if (!exact) ++s.rounded_points;
          }
        }
      }
    }
    for (std::size_t k = 0; k < bnd.size(); ++k) {
      if (taken[k]) continue;
      const auto [a, b] = bnd[k];
      s.edge = {a, b};
      s.has_point = true;
      s.point = xy(P(a));
      return finish(SliceProblem::ExtraBoundary, "the slice boundary edge " + pt(xy(P(a))) + "-" + pt(xy(P(b))) +
                                                     " (mesh vertices " + std::to_string(a) + ", " +
                                                     std::to_string(b) +
                                                     ") lies on no contour segment: a hole in the slice, a part "
                                                     "sticking out of the region, or a contour missing");
    }
    // What touches the plane without area must lie in the closed region.
    for (auto it = range.first; it != range.second; ++it) {
      const VertexId v = *it;
      if (!used_[v] || covered_[v]) continue;
      if (locate(xy(P(v)), bnd) < 0) {
        s.has_point = true;
        s.point = xy(P(v));
        s.edge = {v, kNoVertex};
        return finish(SliceProblem::TouchesOutside, "mesh vertex " + std::to_string(v) + " " + pt(s.point) +
                                                        " touches the plane outside the region");
      }
    }
    for (const auto& [a, b] : ridges_[i]) {
      const Point2 pa = xy(P(a)), pb = xy(P(b));
      bool out = locate(pa, bnd) < 0 || locate(pb, bnd) < 0;
      for (std::size_t k = 0; !out && k < bnd.size(); ++k) {
        const Point2 p = xy(P(bnd[k].first)), q = xy(P(bnd[k].second));
        out = geom::orient2d(pa, pb, p) * geom::orient2d(pa, pb, q) < 0 &&
              geom::orient2d(p, q, pa) * geom::orient2d(p, q, pb) < 0;
      }
      if (out) {
        s.edge = {a, b};
        s.has_point = true;
        s.point = pa;
        return finish(SliceProblem::TouchesOutside, "the mesh edge " + pt(pa) + "-" + pt(pb) +
                                                        " touches the plane (no area on either side) outside the "
                                                        "region");
      }
    }
  }
};

}  // namespace

const char* slice_problem_name(SliceProblem p) {
  switch (p) {
    case SliceProblem::None: return "none";
    case SliceProblem::NotClosed: return "not_closed";
    case SliceProblem::CrossingTriangle: return "crossing_triangle";
    case SliceProblem::NoVertexOnPlane: return "no_vertex_on_plane";
    case SliceProblem::DegenerateEdge: return "degenerate_edge";
    case SliceProblem::MissingContourVertex: return "missing_contour_vertex";
    case SliceProblem::BoundaryOffContour: return "boundary_off_contour";
    case SliceProblem::ExtraBoundary: return "extra_boundary";
    case SliceProblem::TouchesOutside: return "touches_outside";
  }
  return "unknown";
}

std::string SliceCheck::first_problem() const {
  if (mesh_problem != SliceProblem::None) return mesh_message;
  for (const SectionSlice& s : sections)
    if (!s.consistent()) return s.message;
  return {};
}

SliceCheck check_slices(const geom::SurfaceMesh& mesh, const geom::ContourStack& stack) {
  return Checker(mesh, stack).run();
}

}  // namespace strata::io
