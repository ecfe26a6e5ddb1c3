#include "slab_check.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "strata/geom/predicates.hpp"

namespace strata::slab3d {
namespace {

struct SlabPoints {
  const PlaneMesh& lower;
  const PlaneMesh& upper;
  std::uint32_t nl;
  geom::Point3 p(std::uint32_t v) const {
    if (v < nl) return {lower.points[v].x, lower.points[v].y, lower.z};
    const geom::Point2& q = upper.points[v - nl];
    return {q.x, q.y, upper.z};
  }
  geom::Rank rank(std::uint32_t v) const {
    return v < nl ? lower.rank(v) : upper.rank(v - nl);
  }
  bool is_lower(std::uint32_t v) const { return v < nl; }
};

SlabCheck fail(const std::string& what, std::size_t tet) {
  std::ostringstream s;
  s << what << " (tet " << tet << ")";
  return {false, s.str()};
}

std::array<std::uint32_t, 3> face_of(const std::array<std::uint32_t, 4>& v, int k) {
  std::array<std::uint32_t, 3> f{};
  int j = 0;
  for (int i = 0; i < 4; ++i)
    if (i != k) f[j++] = v[i];
  return f;
}

}  // namespace

SlabCheck check_slab_tiling(const PlaneMesh& lower, const PlaneMesh& upper, const SlabTets& g,
                            bool hull_faces_exhaustive) {
  const SlabPoints sp{lower, upper, g.lower_vertices};
  const std::uint32_t total = g.lower_vertices + static_cast<std::uint32_t>(upper.vertex_count());
  if (g.v.size() != g.n.size()) return {false, "array sizes differ"};
  if (lower.triangle_count() == 0 || upper.triangle_count() == 0) {
    return g.v.empty() ? SlabCheck{} : SlabCheck{false, "tets without two triangulated planes"};
  }
  if (g.t1_count != lower.triangle_count() || g.t2_count != upper.triangle_count())
    return {false, "t1/t2 counts differ from the triangle counts"};

  std::vector<char> used(total, 0);
  for (std::size_t t = 0; t < g.v.size(); ++t) {
    const auto& v = g.v[t];
    int below = 0;
    for (std::uint32_t x : v) {
      if (x >= total) return fail("vertex id out of range", t);
      used[x] = 1;
      below += sp.is_lower(x) ? 1 : 0;
    }
    const geom::TetKind want = below == 3 ? geom::TetKind::T1
                               : below == 1 ? geom::TetKind::T2
                               : below == 2 ? geom::TetKind::T12
                                            : geom::TetKind{};
    if (g.kind(t) != want) return fail("kind (its slot range) does not match the planes of the vertices", t);
    if (t < g.t1_count) {
      std::array<std::uint32_t, 3> a{v[0], v[1], v[2]}, b{lower.corner[3 * t], lower.corner[3 * t + 1],
                                                          lower.corner[3 * t + 2]};
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      if (a != b) return fail("t1 facet is not its lower triangle", t);
    } else if (t < g.t1_count + g.t2_count) {
      const std::size_t u = t - g.t1_count;
      std::array<std::uint32_t, 3> a{v[0], v[1], v[2]},
          b{sp.nl + upper.corner[3 * u], sp.nl + upper.corner[3 * u + 1], sp.nl + upper.corner[3 * u + 2]};
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      if (a != b) return fail("t2 facet is not its upper triangle", t);
    }
    if (geom::orient3d(sp.p(v[0]), sp.p(v[1]), sp.p(v[2]), sp.p(v[3])) <= 0)
      return fail("tet not positively oriented (or flat)", t);
  }
  for (std::uint32_t x = 0; x < total; ++x)
    if (!used[x]) return {false, "vertex " + std::to_string(x) + " is in no tet"};

  // Faces: mutual links, opposite sides, empty spheres, planes, hull.
  std::vector<std::pair<std::array<std::uint32_t, 3>, std::uint32_t>> faces;
  faces.reserve(4 * g.v.size());
  for (std::size_t t = 0; t < g.v.size(); ++t) {
    const auto& v = g.v[t];
    for (int k = 0; k < 4; ++k) {
      const auto f = face_of(v, k);
      auto sorted = f;
      std::sort(sorted.begin(), sorted.end());
      faces.push_back({sorted, static_cast<std::uint32_t>(t)});
      const bool in_lower = sp.is_lower(f[0]) && sp.is_lower(f[1]) && sp.is_lower(f[2]);
      const bool in_upper = !sp.is_lower(f[0]) && !sp.is_lower(f[1]) && !sp.is_lower(f[2]);
      const std::int32_t nb = g.n[t][k];
      if ((in_lower || in_upper) != (nb == kPlaneFace))
        return fail("plane face / kPlaneFace mismatch", t);
      const geom::Point3 f0 = sp.p(f[0]), f1 = sp.p(f[1]), f2 = sp.p(f[2]);
      const int side = geom::orient3d(f0, f1, f2, sp.p(v[k]));
      if (nb >= 0) {
        const std::size_t u = static_cast<std::size_t>(nb);
        if (u >= g.v.size()) return fail("neighbour out of range", t);
        int back = -1;
        int shared = 0;
        for (int j = 0; j < 4; ++j) {
          const std::uint32_t x = g.v[u][j];
          if (x == f[0] || x == f[1] || x == f[2]) {
            ++shared;
          } else {
            back = j;
          }
        }
        if (shared != 3 || back < 0) return fail("neighbour does not hold the face", t);
        if (g.n[u][back] != static_cast<std::int32_t>(t)) return fail("neighbour link not mutual", t);
        const std::uint32_t opp = g.v[u][back];
        if (side * geom::orient3d(f0, f1, f2, sp.p(opp)) >= 0)
          return fail("neighbours on the same side of their face", t);
        if (geom::insphere_sos(sp.p(v[0]), sp.rank(v[0]), sp.p(v[1]), sp.rank(v[1]), sp.p(v[2]),
                               sp.rank(v[2]), sp.p(v[3]), sp.rank(v[3]), sp.p(opp),
                               sp.rank(opp)) >= 0)
          return fail("not Delaunay: a neighbour's vertex is inside the sphere", t);
      } else if (nb == kHullFace) {
        if (hull_faces_exhaustive) {
          for (std::uint32_t x = 0; x < total; ++x) {
            if (geom::orient3d(f0, f1, f2, sp.p(x)) * side < 0)
              return fail("a hull face has points on both sides", t);
          }
        }
      } else if (nb != kPlaneFace) {
        return fail("invalid neighbour sentinel", t);
      }
    }
  }
  std::sort(faces.begin(), faces.end());
  for (std::size_t i = 0; i + 2 < faces.size(); ++i) {
    if (faces[i].first == faces[i + 2].first) return fail("a face is held by three tets", faces[i].second);
  }
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const bool pair = (i + 1 < faces.size() && faces[i + 1].first == faces[i].first) ||
                      (i > 0 && faces[i - 1].first == faces[i].first);
    const std::uint32_t t = faces[i].second;
    const auto& v = g.v[t];
    int k = 0;
    for (; k < 4; ++k) {
      auto f = face_of(v, k);
      std::sort(f.begin(), f.end());
      if (f == faces[i].first) break;
    }
    if (pair != (g.n[t][k] >= 0)) return fail("a shared face is not linked (or a linked face is not shared)", t);
  }
  return {};
}

}  // namespace strata::slab3d
