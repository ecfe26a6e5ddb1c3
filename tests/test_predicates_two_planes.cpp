// End-to-end consistency of the perturbation scheme across the 2D, 3D and cross-plane
// predicates, on small point sets of two parallel planes full of ties (integer grids,
// lattice circles, the same points on both planes). Everything is brute force from the
// predicates alone:
//
//   DT(plane k): triangles abc with orient2d != 0 and every other point m of the plane
//     outside: incircle_sos(a,b,c,m) * orient2d(a,b,c) < 0.
//   DT3: tetrahedra abcd of both planes with orient3d != 0 and every other point e
//     outside: insphere_sos(a,b,c,d,e) * orient3d(a,b,c,d) < 0.
//
// and checks what DESIGN.md and predicates.hpp promise slab3d:
//   (1) every tetrahedron of DT3 has 3 + 1 or 2 + 2 vertices on the two planes;
//   (2) t1: the 3 + 1 tetrahedra with their facet on plane k are exactly one per triangle
//       abc of DT(plane k), with apex the site of the other plane nearest to the
//       circumcentre by nearer_to_circumcenter_sos;
//   (3) t12: the 2 + 2 tetrahedra abcd are exactly the pairs of an edge ab of DT(plane 1)
//       and an edge cd of DT(plane 2) with crossing_excludes_sos(a,b,c,d,e) > 0 for every
//       vertex e opposite ab and crossing_excludes_sos(c,d,a,b,g) > 0 for every g opposite
//       cd (the header's t12 criterion).
#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "predicate_cases.hpp"
#include "strata/geom/predicates.hpp"

namespace geom = strata::geom;
namespace cs = strata::test::cases;
using geom::Point2;
using geom::Point3;
using geom::Rank;

namespace {

struct Site {
  Point2 p;
  Rank r;
  int plane;
  double z;
  Point3 lifted() const { return {p.x, p.y, z}; }
};

using Tri = std::array<int, 3>;
using Tet = std::array<int, 4>;
using Edge = std::pair<int, int>;

// Sites of both planes: distinct positions within a plane, drawn from one pool of grid or
// lattice-circle points (one common exact scaling), so positions repeat across planes.
std::vector<Site> make_sites(cs::Gen& gen) {
  Point2 pool[10];
  gen.make(gen.coin(2) ? cs::Family2::grid : cs::Family2::lattice_circle, pool, 10);
  const double z1 = double(gen.range(-2, 2));
  const double z2 = z1 + (gen.coin(2) ? 1.0 : 3.0);
  std::vector<Site> s;
  for (int plane = 0; plane < 2; ++plane) {
    const int n = gen.range(3, 5);
    std::vector<Point2> pts;
    for (int tries = 0; tries < 40 && static_cast<int>(pts.size()) < n; ++tries) {
      const Point2 q = pool[gen.range(0, 9)];
      if (std::find(pts.begin(), pts.end(), q) == pts.end()) pts.push_back(q);
    }
    std::vector<Rank> idx(pts.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::shuffle(idx.begin(), idx.end(), gen.engine());
    for (std::size_t i = 0; i < pts.size(); ++i)
      s.push_back({pts[i], (static_cast<Rank>(plane) << 32) | idx[i], plane, plane ? z2 : z1});
  }
  return s;
}

int incircle_sos(const std::vector<Site>& s, int a, int b, int c, int d) {
  return geom::incircle_sos(s[a].p, s[a].r, s[b].p, s[b].r, s[c].p, s[c].r, s[d].p, s[d].r);
}

}  // namespace

STRATA_TEST(two_plane_delaunay_matches_the_cross_plane_predicates) {
  cs::Tally tally("two-plane Delaunay consistency");
  cs::Gen gen(41);
  for (std::size_t it = 0, n = cs::count(20000); it < n; ++it) {
    const std::vector<Site> s = make_sites(gen);
    const int m = static_cast<int>(s.size());
    auto d = [&] {
      std::string t;
      for (const Site& x : s)
        t += cs::hex(&x.p, 1) + "@z=" + std::to_string(x.z) + " r" + std::to_string(x.r) + "; ";
      return t;
    };
    // DT of each plane, and the opposite vertices of each edge.
    std::set<Tri> dt2[2];
    std::map<Edge, std::vector<int>> opposite[2];
    for (int a = 0; a < m; ++a)
      for (int b = a + 1; b < m; ++b)
        for (int c = b + 1; c < m; ++c) {
          const int k = s[a].plane;
          if (s[b].plane != k || s[c].plane != k) continue;
          const int o = geom::orient2d(s[a].p, s[b].p, s[c].p);
          if (o == 0) continue;
          bool empty = true;
          for (int q = 0; q < m && empty; ++q)
            if (s[q].plane == k && q != a && q != b && q != c)
              empty = incircle_sos(s, a, b, c, q) * o < 0;
          if (!empty) continue;
          dt2[k].insert({a, b, c});
          opposite[k][{a, b}].push_back(c);
          opposite[k][{a, c}].push_back(b);
          opposite[k][{b, c}].push_back(a);
        }
    // A plane with all its points collinear has no triangles; its DT is not the
    // restriction promised (slab3d handles such planes separately).
    if (dt2[0].empty() || dt2[1].empty()) continue;
    // DT3 by brute force.
    std::set<Tet> t1[2], t12;
    for (int a = 0; a < m; ++a)
      for (int b = a + 1; b < m; ++b)
        for (int c = b + 1; c < m; ++c)
          for (int e = c + 1; e < m; ++e) {
            const Point3 A = s[a].lifted(), B = s[b].lifted(), C = s[c].lifted(), E = s[e].lifted();
            const int o = geom::orient3d(A, B, C, E);
            if (o == 0) continue;
            bool empty = true;
            for (int q = 0; q < m && empty; ++q) {
              if (q == a || q == b || q == c || q == e) continue;
              empty = geom::insphere_sos(A, s[a].r, B, s[b].r, C, s[c].r, E, s[e].r,
                                         s[q].lifted(), s[q].r) * o < 0;
            }
            if (!empty) continue;
            const int on1 = s[a].plane + s[b].plane + s[c].plane + s[e].plane;
            if (on1 == 1 || on1 == 3) {
              t1[on1 == 1 ? 0 : 1].insert({a, b, c, e});
            } else if (on1 == 2) {
              t12.insert({a, b, c, e});
            } else {
              tally.fail([&] { return "(1) flat tetrahedron in DT3: " + d(); });
            }
          }
    // (2) t1 / t2: one tetrahedron per triangle, apex = nearest site of the other plane.
    for (int k = 0; k < 2; ++k) {
      std::set<Tet> expect;
      for (const Tri& t : dt2[k]) {
        int best = -1;
        for (int v = 0; v < m; ++v) {
          if (s[v].plane == k) continue;
          if (best < 0 ||
              geom::nearer_to_circumcenter_sos(s[t[0]].p, s[t[0]].r, s[t[1]].p, s[t[1]].r,
                                               s[t[2]].p, s[t[2]].r, s[v].p, s[v].r,
                                               s[best].p, s[best].r) > 0)
            best = v;
        }
        Tet tet = {t[0], t[1], t[2], best};
        std::sort(tet.begin(), tet.end());
        expect.insert(tet);
      }
      tally.check(expect == t1[k], true, [&] { return "(2) t1 of plane " + std::to_string(k) + ": " + d(); });
    }
    // (3) t12 by the header's criterion.
    std::set<Tet> expect12;
    for (const auto& [ab, opp_ab] : opposite[0])
      for (const auto& [cd, opp_cd] : opposite[1]) {
        const int a = ab.first, b = ab.second, c = cd.first, e = cd.second;
        bool ok = geom::cross_of_differences(s[a].p, s[b].p, s[c].p, s[e].p) != 0;
        for (int x : opp_ab)
          ok = ok && geom::crossing_excludes_sos(s[a].p, s[a].r, s[b].p, s[b].r, s[c].p, s[c].r,
                                                 s[e].p, s[e].r, s[x].p, s[x].r) > 0;
        for (int g : opp_cd)
          ok = ok && geom::crossing_excludes_sos(s[c].p, s[c].r, s[e].p, s[e].r, s[a].p, s[a].r,
                                                 s[b].p, s[b].r, s[g].p, s[g].r) > 0;
        if (!ok) continue;
        Tet tet = {a, b, c, e};
        std::sort(tet.begin(), tet.end());
        expect12.insert(tet);
      }
    tally.check(expect12 == t12, true, [&] { return "(3) t12: " + d(); });
  }
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
}

STRATA_TEST_MAIN()
