// Self-intersection of a triangulated surface: an exact triangle-triangle test built on
// orient3d / orient2d, and a uniform grid on bounding boxes to find the candidate pairs.
//
// The exact test rests on two facts about closed proper triangles A and B:
// - If they intersect, every extreme point of the convex set A n B lies on an edge of A
//   or of B (a point interior to both could be moved along A n B in both directions).
//   So A and B meet iff an edge of one meets the other triangle.
// - If they share exactly the vertex v, they meet beyond v iff the edge of A opposite v
//   meets B or the edge of B opposite v meets A. For take p != v in A n B and follow the
//   ray from v through p to where it leaves A n B, at q != v. There it leaves A or B;
//   say A. A ray from the corner v of A leaves A on the opposite edge (at its end, if it
//   runs along a side), so q lies on that edge, and q is in B.
// Sharing an edge uw, they meet outside it iff they are coplanar and on the same side of
// the line uw.
//
// Coplanar cases are decided in 2D after dropping the coordinate along which the
// triangle's normal has a non-zero component (an exact orient2d test), which maps the
// plane affinely onto the coordinate plane and so preserves every incidence.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "mesh_checks_internal.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/geom/predicates.hpp"

namespace strata::geom {
namespace {

// Projection onto a coordinate plane: 0 drops z, 1 drops x, 2 drops y.
Point2 project(const Point3& p, int axis) {
  switch (axis) {
    case 0: return {p.x, p.y};
    case 1: return {p.y, p.z};
    default: return {p.z, p.x};
  }
}

// An axis along which triangle abc projects to a proper triangle, or -1 if abc is
// degenerate (its corners collinear).
int good_axis(const Point3& a, const Point3& b, const Point3& c) {
  for (int axis = 0; axis < 3; ++axis)
    if (orient2d(project(a, axis), project(b, axis), project(c, axis)) != 0) return axis;
  return -1;
}

// Closed segments pq and rs of the plane.
bool on_segment_collinear(const Point2& p, const Point2& q, const Point2& x) {
  return std::min(p.x, q.x) <= x.x && x.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= x.y &&
         x.y <= std::max(p.y, q.y);
}

bool segments_meet_2d(const Point2& p, const Point2& q, const Point2& r, const Point2& s) {
  const int o1 = orient2d(p, q, r), o2 = orient2d(p, q, s);
  const int o3 = orient2d(r, s, p), o4 = orient2d(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && on_segment_collinear(p, q, r)) return true;
  if (o2 == 0 && on_segment_collinear(p, q, s)) return true;
  if (o3 == 0 && on_segment_collinear(r, s, p)) return true;
  if (o4 == 0 && on_segment_collinear(r, s, q)) return true;
  return false;
}

bool in_closed_triangle_2d(const Point2& a, const Point2& b, const Point2& c, const Point2& p) {
  const int o = orient2d(a, b, c);
  return orient2d(a, b, p) * o >= 0 && orient2d(b, c, p) * o >= 0 && orient2d(c, a, p) * o >= 0;
}

// Closed segment pq against the closed proper triangle abc; `axis` is good_axis(a, b, c).
bool segment_meets_triangle(const Point3& p, const Point3& q, const Point3& a, const Point3& b,
                            const Point3& c, int axis) {
  const int sp = orient3d(a, b, c, p);
  const int sq = orient3d(a, b, c, q);
  if (sp * sq > 0) return false;
  if (sp == 0 && sq == 0) {
    const Point2 p2 = project(p, axis), q2 = project(q, axis);
    const Point2 a2 = project(a, axis), b2 = project(b, axis), c2 = project(c, axis);
    return in_closed_triangle_2d(a2, b2, c2, p2) || in_closed_triangle_2d(a2, b2, c2, q2) ||
           segments_meet_2d(p2, q2, a2, b2) || segments_meet_2d(p2, q2, b2, c2) ||
           segments_meet_2d(p2, q2, c2, a2);
  }
  // The line pq crosses the plane of abc in one point, within the segment; it lies in the
  // closed triangle iff the three orientations do not take both strict signs.
  const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  const bool pos = s1 > 0 || s2 > 0 || s3 > 0;
  const bool neg = s1 < 0 || s2 < 0 || s3 < 0;
  return !(pos && neg);
}

struct Tri {
  std::array<std::uint32_t, 3> v;
  std::array<const Point3*, 3> p;
  int axis;
};

Tri make_tri(const SurfaceMesh& m, std::uint32_t t) {
  Tri r;
  r.v = m.triangles[t];
  for (int k = 0; k < 3; ++k) r.p[k] = &m.vertices[r.v[k]];
  r.axis = good_axis(*r.p[0], *r.p[1], *r.p[2]);
  return r;
}

// All three corners of `t` strictly on one side of the plane of `o`.
bool strictly_one_side(const Tri& t, const Tri& o) {
  const int s0 = orient3d(*o.p[0], *o.p[1], *o.p[2], *t.p[0]);
  if (s0 == 0) return false;
  return orient3d(*o.p[0], *o.p[1], *o.p[2], *t.p[1]) == s0 &&
         orient3d(*o.p[0], *o.p[1], *o.p[2], *t.p[2]) == s0;
}

bool edges_meet(const Tri& a, const Tri& b) {
  for (int k = 0; k < 3; ++k)
    if (segment_meets_triangle(*a.p[k], *a.p[(k + 1) % 3], *b.p[0], *b.p[1], *b.p[2], b.axis))
      return true;
  return false;
}

// Both triangles in one plane z = h (the caps of one section: the common coplanar case
// on reconstructed surfaces), decided in 2D straight away, with the same incidence tests
// the 3D path ends in. Their xy projection is proper (axis 0).
bool same_height(const Tri& A, const Tri& B) {
  const double h = A.p[0]->z;
  return A.p[1]->z == h && A.p[2]->z == h && B.p[0]->z == h && B.p[1]->z == h && B.p[2]->z == h;
}

// The closed segment pq meets the closed proper triangle abc (all in the plane).
bool segment_meets_triangle_2d(const Point2& p, const Point2& q, const Point2& a, const Point2& b,
                               const Point2& c) {
  return in_closed_triangle_2d(a, b, c, p) || in_closed_triangle_2d(a, b, c, q) ||
         segments_meet_2d(p, q, a, b) || segments_meet_2d(p, q, b, c) || segments_meet_2d(p, q, c, a);
}

// B lies strictly outside the line of an edge of A (A on the other side): disjoint.
bool edge_separates_2d(const Point2* a, const Point2* b) {
  const int o = orient2d(a[0], a[1], a[2]);
  for (int k = 0; k < 3; ++k) {
    const Point2& p = a[k];
    const Point2& q = a[(k + 1) % 3];
    if (orient2d(p, q, b[0]) * o < 0 && orient2d(p, q, b[1]) * o < 0 && orient2d(p, q, b[2]) * o < 0)
      return true;
  }
  return false;
}

bool intersect_same_height(const Tri& A, const Tri& B, int shared, const int* ia, const int* ib) {
  Point2 a[3], b[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = {A.p[k]->x, A.p[k]->y};
    b[k] = {B.p[k]->x, B.p[k]->y};
  }
  if (shared == 0) {
    if (edge_separates_2d(a, b) || edge_separates_2d(b, a)) return false;
    for (int k = 0; k < 3; ++k)
      if (segment_meets_triangle_2d(a[k], a[(k + 1) % 3], b[0], b[1], b[2]) ||
          segment_meets_triangle_2d(b[k], b[(k + 1) % 3], a[0], a[1], a[2]))
        return true;
    return false;
  }
  if (shared == 2) {  // on the same side of the shared edge uw
    const Point2& u = a[ia[0]];
    const Point2& w = a[ia[1]];
    return orient2d(u, w, a[3 - ia[0] - ia[1]]) == orient2d(u, w, b[3 - ib[0] - ib[1]]);
  }
  // One shared vertex (see the top of the file): an opposite edge meets the other triangle.
  const int i = ia[0], j = ib[0];
  return segment_meets_triangle_2d(a[(i + 1) % 3], a[(i + 2) % 3], b[0], b[1], b[2]) ||
         segment_meets_triangle_2d(b[(j + 1) % 3], b[(j + 2) % 3], a[0], a[1], a[2]);
}

bool intersect(const Tri& A, const Tri& B) {
  if (A.axis < 0 || B.axis < 0) return false;
  int shared = 0;
  int ia[3], ib[3];  // positions of the shared vertices in A and in B
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (A.v[i] == B.v[j]) {
        ia[shared] = i;
        ib[shared] = j;
        ++shared;
      }
  if (shared == 3) return true;  // the same triangle twice
  if (same_height(A, B)) return intersect_same_height(A, B, shared, ia, ib);
  if (shared == 0) {
    if (strictly_one_side(A, B) || strictly_one_side(B, A)) return false;
    return edges_meet(A, B) || edges_meet(B, A);
  }
  if (shared == 2) {
    const Point3& u = *A.p[ia[0]];
    const Point3& w = *A.p[ia[1]];
    const Point3& a = *A.p[3 - ia[0] - ia[1]];
    const Point3& b = *B.p[3 - ib[0] - ib[1]];
    if (orient3d(u, w, a, b) != 0) return false;  // the planes meet in the line uw only
    const int axis = A.axis;
    const Point2 u2 = project(u, axis), w2 = project(w, axis);
    return orient2d(u2, w2, project(a, axis)) == orient2d(u2, w2, project(b, axis));
  }
  // One shared vertex v = A[i] = B[j].
  const int i = ia[0], j = ib[0];
  const Point3& v = *A.p[i];
  const Point3& a1 = *A.p[(i + 1) % 3];
  const Point3& a2 = *A.p[(i + 2) % 3];
  const Point3& b1 = *B.p[(j + 1) % 3];
  const Point3& b2 = *B.p[(j + 2) % 3];
  // Quick exit: the far corners of one triangle strictly on one side of the other's plane.
  const int s1 = orient3d(v, b1, b2, a1), s2 = orient3d(v, b1, b2, a2);
  if (s1 != 0 && s1 == s2) return false;
  const int t1 = orient3d(v, a1, a2, b1), t2 = orient3d(v, a1, a2, b2);
  if (t1 != 0 && t1 == t2) return false;
  return segment_meets_triangle(a1, a2, v, b1, b2, B.axis) ||
         segment_meets_triangle(b1, b2, v, a1, a2, A.axis);
}

struct Box {
  double lo[3], hi[3];
};

Box box_of(const Tri& t) {
  Box b;
  for (int k = 0; k < 3; ++k) {
    const auto coord = [&](int corner) {
      const Point3& p = *t.p[corner];
      return k == 0 ? p.x : (k == 1 ? p.y : p.z);
    };
    b.lo[k] = std::min({coord(0), coord(1), coord(2)});
    b.hi[k] = std::max({coord(0), coord(1), coord(2)});
  }
  return b;
}

bool boxes_overlap(const Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

}  // namespace

bool triangle_is_degenerate(const SurfaceMesh& mesh, std::uint32_t t) {
  if (t >= mesh.triangles.size()) throw MeshCheckError("triangle index out of range");
  for (const auto v : mesh.triangles[t])
    if (v >= mesh.vertices.size()) throw MeshCheckError("vertex index out of range");
  const auto& f = mesh.triangles[t];
  return good_axis(mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]) < 0;
}

bool triangles_intersect(const SurfaceMesh& mesh, std::uint32_t s, std::uint32_t t) {
  if (s >= mesh.triangles.size() || t >= mesh.triangles.size())
    throw MeshCheckError("triangle index out of range");
  for (const std::uint32_t x : {s, t})
    for (const auto v : mesh.triangles[x]) {
      if (v >= mesh.vertices.size()) throw MeshCheckError("vertex index out of range");
      if (!in_exact_range(mesh.vertices[v]))
        throw MeshCheckError("vertex " + std::to_string(v) + " is outside the exact range");
    }
  if (s == t) return false;
  return intersect(make_tri(mesh, s), make_tri(mesh, t));
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> self_intersections(const SurfaceMesh& mesh,
                                                                        std::size_t max_pairs) {
  detail::require_valid_indices(mesh);
  detail::require_exact_range(mesh);
  return detail::self_intersections_checked(mesh, max_pairs);
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> detail::self_intersections_checked(
    const SurfaceMesh& mesh, std::size_t max_pairs) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> found;
  if (max_pairs == 0) return found;

  std::vector<Tri> tris;
  std::vector<Box> boxes;
  std::vector<std::uint32_t> ids;  // triangle index of tris[k]
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    Tri tri = make_tri(mesh, t);
    if (tri.axis < 0) continue;  // degenerate: reported separately
    boxes.push_back(box_of(tri));
    tris.push_back(tri);
    ids.push_back(t);
  }
  const std::size_t n = tris.size();
  if (n < 2) return found;

  // Grid: origin at the lower corner of all boxes, cubic cells of side h. Cell indices
  // come from a rounded but monotone function of the coordinate, so two overlapping boxes
  // always share a cell; each candidate pair is examined only in the first cell they
  // share (the cell of the lower corner of the boxes' intersection).
  double origin[3], extent[3];
  for (int k = 0; k < 3; ++k) {
    double lo = boxes[0].lo[k], hi = boxes[0].hi[k];
    for (const Box& b : boxes) {
      lo = std::min(lo, b.lo[k]);
      hi = std::max(hi, b.hi[k]);
    }
    origin[k] = lo;
    extent[k] = hi - lo;
  }
  double mean = 0.0;
  for (const Box& b : boxes)
    mean += std::max({b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]});
  mean /= static_cast<double>(n);
  double h = mean > 0 ? mean : 1.0;
  const double max_extent = std::max({extent[0], extent[1], extent[2]});
  if (!(h > 0) || !std::isfinite(h)) h = 1.0;

  constexpr std::uint64_t kMaxCellsPerAxis = std::uint64_t{1} << 20;
  const std::uint64_t entry_budget = 16 * static_cast<std::uint64_t>(n) + 1024;
  std::uint64_t dims[3];
  const auto cell = [&](double x, int k) -> std::uint64_t {
    const double c = std::floor((x - origin[k]) / h);
    if (!(c > 0)) return 0;
    const auto ci = static_cast<std::uint64_t>(std::min(c, 4.0e18));
    return std::min(ci, dims[k] - 1);
  };
  std::uint64_t total = 0;
  for (;;) {
    bool fits = true;
    for (int k = 0; k < 3; ++k) {
      const double d = std::floor(extent[k] / h) + 1;
      if (!(d <= static_cast<double>(kMaxCellsPerAxis))) fits = false;
      dims[k] = fits ? static_cast<std::uint64_t>(d) : 1;
    }
    if (fits) {
      total = 0;
      for (const Box& b : boxes) {
        std::uint64_t cells = 1;
        for (int k = 0; k < 3; ++k) cells *= cell(b.hi[k], k) - cell(b.lo[k], k) + 1;
        total += cells;
        if (total > entry_budget) break;
      }
      if (total <= entry_budget) break;
    }
    if (h > max_extent) {  // one cell holds everything: cannot get coarser
      for (int k = 0; k < 3; ++k) dims[k] = 1;
      total = n;
      break;
    }
    h *= 2;
  }

  // Cell ranges of every box (dims[k] <= 2^20, so a cell index fits 32 bits).
  struct CellRange {
    std::uint32_t lo[3], hi[3];
  };
  std::vector<CellRange> ranges(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      ranges[i].lo[k] = static_cast<std::uint32_t>(cell(boxes[i].lo[k], k));
      ranges[i].hi[k] = static_cast<std::uint32_t>(cell(boxes[i].hi[k], k));
    }

  struct Entry {
    std::uint64_t cell;
    std::uint32_t tri;  // index into tris
  };
  std::vector<Entry> entries;
  entries.reserve(total);
  const auto key = [&](std::uint64_t x, std::uint64_t y, std::uint64_t z) {
    return x + dims[0] * (y + dims[1] * z);
  };
  for (std::uint32_t i = 0; i < n; ++i) {
    const CellRange& r = ranges[i];
    for (std::uint64_t z = r.lo[2]; z <= r.hi[2]; ++z)
      for (std::uint64_t y = r.lo[1]; y <= r.hi[1]; ++y)
        for (std::uint64_t x = r.lo[0]; x <= r.hi[0]; ++x) entries.push_back({key(x, y, z), i});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.tri < b.tri;
  });

  for (std::size_t s = 0; s < entries.size() && found.size() < max_pairs;) {
    std::size_t e = s;
    while (e < entries.size() && entries[e].cell == entries[s].cell) ++e;
    for (std::size_t i = s; i < e && found.size() < max_pairs; ++i) {
      const std::uint32_t a = entries[i].tri;
      for (std::size_t j = i + 1; j < e && found.size() < max_pairs; ++j) {
        const std::uint32_t b = entries[j].tri;
        if (!boxes_overlap(boxes[a], boxes[b])) continue;
        // Examine the pair only in the lowest cell the two boxes share; cell() is
        // monotone, so that is the cell of the larger lower corner.
        const CellRange& ra = ranges[a];
        const CellRange& rb = ranges[b];
        const std::uint64_t first = key(std::max(ra.lo[0], rb.lo[0]), std::max(ra.lo[1], rb.lo[1]),
                                        std::max(ra.lo[2], rb.lo[2]));
        if (first != entries[s].cell) continue;
        if (intersect(tris[a], tris[b])) found.emplace_back(std::min(ids[a], ids[b]), std::max(ids[a], ids[b]));
      }
    }
    s = e;
  }
  std::sort(found.begin(), found.end());
  return found;
}

SurfaceCheck check_surface(const SurfaceMesh& mesh, std::size_t max_pairs) {
  SurfaceCheck r;
  r.topology = analyze_topology(mesh);  // validates the indices
  detail::require_exact_range(mesh);
  // What triangle_is_degenerate(), signed_volume_sign(), signed_volume(), surface_area()
  // and self_intersections() return, without validating the arguments again.
  for (const auto& f : mesh.triangles)
    if (good_axis(mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]) < 0)
      ++r.degenerate_triangles;
  const detail::VolumeArea measures = detail::volume_and_area_checked(mesh);
  r.volume_sign = measures.sign;
  r.volume = measures.volume;
  r.area = measures.area;
  r.intersecting_pairs = detail::self_intersections_checked(mesh, max_pairs);
  return r;
}

}  // namespace strata::geom
