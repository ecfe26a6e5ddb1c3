// Surface checks on meshes whose answers are known by construction, the exact volume
// sign against integer arithmetic, the exact triangle-pair test against a separating-axis
// oracle in 128-bit integers, and the grid search against the O(n^2) brute force.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "check.hpp"
#include "mesh_builders.hpp"
#include "splitmix.hpp"
#include "strata/geom/mesh_checks.hpp"

using strata::geom::Point3;
using strata::geom::SurfaceMesh;
namespace g = strata::geom;
namespace t = strata::test;

namespace {

using Rng = strata::test::SplitMix64;

}  // namespace

// ---- topology on known meshes ---------------------------------------------------------

STRATA_TEST(cube_is_a_closed_oriented_outward_sphere) {
  const SurfaceMesh m = t::cube();
  const g::SurfaceCheck c = g::check_surface(m);
  CHECK(c.closed());
  CHECK(c.manifold());
  CHECK(c.oriented());
  CHECK(c.outward());
  CHECK(!c.self_intersecting());
  CHECK_EQ(c.degenerate_triangles, 0u);
  REQUIRE(c.topology.components.size() == 1u);
  CHECK_EQ(c.topology.components[0].euler, 2);
  CHECK_EQ(c.topology.genus(), 0);
  CHECK_EQ(c.topology.edges, 18u);
  CHECK_EQ(c.volume, 1.0);
  CHECK_EQ(c.area, 6.0);
  CHECK(c.passes());
}

STRATA_TEST(torus_has_genus_one) {
  const SurfaceMesh m = t::torus(3.0, 1.0, 24, 12);
  const g::SurfaceCheck c = g::check_surface(m);
  CHECK(c.passes());
  REQUIRE(c.topology.components.size() == 1u);
  CHECK_EQ(c.topology.components[0].euler, 0);
  CHECK_EQ(c.topology.genus(), 1);
  // Volume of the polyhedral torus approaches 2 pi^2 R r^2 = 59.2 from below.
  CHECK(c.volume > 50.0 && c.volume < 59.3);
}

STRATA_TEST(two_tori_and_a_cube_are_three_components) {
  SurfaceMesh m = t::torus(3.0, 1.0, 16, 8);
  SurfaceMesh far = t::torus(3.0, 1.0, 16, 8);
  for (auto& p : far.vertices) p.x += 20;
  t::append(m, far);
  t::append(m, t::cube(-20, 0, 0, 2));
  const g::SurfaceCheck c = g::check_surface(m);
  CHECK(c.passes());
  REQUIRE(c.topology.components.size() == 3u);
  CHECK_EQ(c.topology.genus(), 2);
  CHECK_EQ(c.topology.euler(), 2);
  CHECK_EQ(c.topology.components[2].genus, 0);
  // Each appended piece is one component, in the order of its triangles.
  const std::size_t torus_triangles = 2 * 16 * 8;
  REQUIRE(c.topology.component_of_triangle.size() == m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const std::uint32_t want = t < torus_triangles ? 0u : t < 2 * torus_triangles ? 1u : 2u;
    CHECK_EQ(c.topology.component_of_triangle[t], want);
  }
}

STRATA_TEST(cube_with_a_missing_triangle_is_not_closed) {
  SurfaceMesh m = t::cube();
  m.triangles.erase(m.triangles.begin() + 3);
  const g::MeshTopology topo = g::analyze_topology(m);
  CHECK(!topo.closed());
  CHECK_EQ(topo.boundary_edges, 3u);
  CHECK(topo.manifold());
  CHECK(topo.oriented());
  CHECK_EQ(topo.genus(), -1);
  CHECK(!g::check_surface(m).passes());
}

STRATA_TEST(cube_with_a_face_removed_is_not_closed) {
  SurfaceMesh m = t::cube();
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);  // the top
  const g::MeshTopology topo = g::analyze_topology(m);
  CHECK(!topo.closed());
  CHECK_EQ(topo.boundary_edges, 4u);
  CHECK(topo.vertex_manifold());  // boundary vertices have a path as link
  CHECK_EQ(topo.components[0].euler, 1);  // a disc
}

STRATA_TEST(two_cubes_sharing_a_vertex_are_not_vertex_manifold) {
  SurfaceMesh m = t::cube(0, 0, 0);
  SurfaceMesh b = t::cube(1, 1, 1);
  t::append(m, b);
  // Make b's corner (1,1,1) (its vertex 0, index 8) the same vertex as a's vertex 6.
  for (auto& tri : m.triangles)
    for (auto& v : tri)
      if (v == 8) v = 6;
  const g::SurfaceCheck c = g::check_surface(m);
  CHECK(c.closed());
  CHECK(c.topology.edge_manifold());
  CHECK(!c.topology.vertex_manifold());
  CHECK_EQ(c.topology.nonmanifold_vertices, 1u);
  CHECK(c.oriented());
  CHECK(!c.self_intersecting());  // they touch only at the shared vertex
  CHECK_EQ(c.topology.components.size(), 1u);
  CHECK(!c.passes());
}

// The vertex-link test against a brute force written here: the link of v (the edge
// opposite v of each triangle at v, undirected) is manifold when it is one cycle or one
// path: connected, no vertex of degree above 2, and 0 or 2 of degree 1. The meshes are
// fans around vertex 0 (closed or open, either orientation per triangle, some with a
// second fan pinched in at a link vertex or at vertex 0) plus random triangles, so links
// of every shape occur: a directed cycle, cycles with a flipped triangle, figure eights,
// two cycles, paths.
namespace {
bool brute_force_link_is_manifold(const SurfaceMesh& m, std::uint32_t v) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& f : m.triangles)
    for (int k = 0; k < 3; ++k)
      if (f[k] == v) edges.emplace_back(f[(k + 1) % 3], f[(k + 2) % 3]);
  if (edges.empty()) return true;
  std::vector<int> degree(m.vertices.size(), 0);
  for (const auto& [a, b] : edges) ++degree[a], ++degree[b];
  std::vector<std::uint32_t> reached = {edges[0].first};  // a search over the link's edges
  std::vector<bool> seen(m.vertices.size(), false);
  seen[edges[0].first] = true;
  for (std::size_t head = 0; head < reached.size(); ++head)
    for (const auto& [a, b] : edges)
      for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}})
        if (from == reached[head] && !seen[to]) {
          seen[to] = true;
          reached.push_back(to);
        }
  int ends = 0;
  for (std::uint32_t x = 0; x < m.vertices.size(); ++x) {
    if (degree[x] == 0) continue;
    if (degree[x] > 2 || !seen[x]) return false;
    if (degree[x] == 1) ++ends;
  }
  return ends == 0 || ends == 2;
}
}  // namespace

STRATA_TEST(vertex_link_test_matches_brute_force_on_fans_and_soups) {
  Rng rng{2026};
  int manifold = 0, nonmanifold = 0, cycles = 0;
  for (int round = 0; round < 3000; ++round) {
    SurfaceMesh m;
    const int nv = 10;
    for (int i = 0; i < nv; ++i) m.vertices.push_back({rng.unit(), rng.unit(), rng.unit()});
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if (rng.below(8) == 0) std::swap(b, c);  // sometimes flipped
      m.triangles.push_back({a, b, c});
    };
    const int k = 2 + rng.below(6);  // a fan of k triangles around vertex 0 over 1..k (+1)
    const bool closed = rng.below(3) != 0;
    for (int i = 0; i < k; ++i) {
      const auto a = static_cast<std::uint32_t>(1 + i);
      const auto b = static_cast<std::uint32_t>(closed ? 1 + (i + 1) % k : 2 + i);
      add(0, a, b);
    }
    if (rng.below(4) == 0) {  // a second fan at vertex 0, sharing link vertex 1 or none
      const std::uint32_t w = rng.below(2) ? 1 : 8;
      add(0, w, 9);
      add(0, 9, 7);
      add(0, 7, w);
    }
    for (int extra = rng.below(3); extra > 0; --extra) {
      const auto a = static_cast<std::uint32_t>(rng.below(nv));
      const auto b = static_cast<std::uint32_t>(rng.below(nv));
      const auto c = static_cast<std::uint32_t>(rng.below(nv));
      if (a != b && b != c && c != a) add(a, b, c);
    }
    std::uint32_t expected = 0;
    for (std::uint32_t v = 0; v < static_cast<std::uint32_t>(nv); ++v)
      if (!brute_force_link_is_manifold(m, v)) ++expected;
    CHECK_EQ(g::analyze_topology(m).nonmanifold_vertices, expected);
    if (brute_force_link_is_manifold(m, 0)) {
      ++manifold;
      if (closed) ++cycles;
    } else {
      ++nonmanifold;
    }
  }
  // Both kinds of link at vertex 0, closed ones among them, occur often.
  CHECK(manifold > 500);
  CHECK(nonmanifold > 500);
  CHECK(cycles > 300);
}

STRATA_TEST(three_triangles_on_one_edge_are_not_edge_manifold) {
  SurfaceMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const g::MeshTopology topo = g::analyze_topology(m);
  CHECK_EQ(topo.nonmanifold_edges, 1u);
  CHECK(!topo.edge_manifold());
  CHECK(!topo.oriented());  // two of them traverse 0 -> 1
}

STRATA_TEST(flipped_triangle_is_not_oriented) {
  SurfaceMesh m = t::cube();
  std::swap(m.triangles[5][1], m.triangles[5][2]);
  const g::SurfaceCheck c = g::check_surface(m);
  CHECK(c.closed());
  CHECK(c.manifold());
  CHECK(!c.oriented());
  CHECK_EQ(c.topology.misoriented_edges, 3u);
  CHECK(!c.passes());
}

STRATA_TEST(inside_out_cube_is_not_outward) {
  SurfaceMesh m = t::cube();
  t::flip_all(m);
  const g::SurfaceCheck c = g::check_surface(m);
  CHECK(c.closed());
  CHECK(c.oriented());
  CHECK(!c.outward());
  CHECK_EQ(c.volume_sign, -1);
  CHECK_EQ(c.volume, -1.0);
  CHECK(!c.passes());
}

STRATA_TEST(cube_with_an_inward_cavity_is_outward) {
  SurfaceMesh m = t::cube(0, 0, 0, 3);
  SurfaceMesh hole = t::cube(1, 1, 1, 1);
  t::flip_all(hole);
  t::append(m, hole);
  const g::SurfaceCheck c = g::check_surface(m);
  CHECK(c.passes());
  CHECK_EQ(c.volume, 26.0);
  CHECK_EQ(c.topology.components.size(), 2u);
}

STRATA_TEST(overlapping_cubes_self_intersect) {
  SurfaceMesh m = t::cube(0, 0, 0);
  t::append(m, t::cube(0.5, 0.25, 0.125));
  const g::SurfaceCheck c = g::check_surface(m, 1000);
  CHECK(c.closed());
  CHECK(c.manifold());
  CHECK(c.self_intersecting());
  for (const auto& [a, b] : c.intersecting_pairs) CHECK(a < 12u && b >= 12u);
  CHECK(!c.passes());
}

STRATA_TEST(cubes_touching_along_a_face_self_intersect) {
  SurfaceMesh m = t::cube(0, 0, 0);
  t::append(m, t::cube(1, 0, 0));  // its own copies of the shared corners
  CHECK(g::check_surface(m).self_intersecting());
  SurfaceMesh apart = t::cube(0, 0, 0);
  t::append(apart, t::cube(1.0000000000000002, 0, 0));  // one ulp apart: no contact
  CHECK(!g::check_surface(apart).self_intersecting());
}

STRATA_TEST(degenerate_and_repeated_index_triangles_are_counted) {
  SurfaceMesh m = t::cube();
  m.vertices.push_back({0.5, 0, 0});  // on the edge 0-1
  m.triangles.push_back({0, 8, 1});   // collinear corners
  m.triangles.push_back({2, 2, 3});   // repeated index
  const g::SurfaceCheck c = g::check_surface(m);
  CHECK_EQ(c.degenerate_triangles, 2u);
  CHECK_EQ(c.topology.index_degenerate_triangles, 1u);
  CHECK(!c.passes());
  CHECK(g::triangle_is_degenerate(m, 12));
  CHECK(!g::triangle_is_degenerate(m, 0));
}

STRATA_TEST(invalid_meshes_throw) {
  SurfaceMesh m = t::cube();
  m.triangles.push_back({0, 1, 8});
  CHECK_THROWS(g::analyze_topology(m));
  CHECK_THROWS(g::check_surface(m));
  SurfaceMesh nan = t::cube();
  nan.vertices[3].x = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS(g::signed_volume_sign(nan));
  CHECK_THROWS(g::self_intersections(nan));
  SurfaceMesh huge = t::cube(0, 0, 0, 0x1p151);
  CHECK_THROWS(g::check_surface(huge));
}

STRATA_TEST(empty_mesh_does_not_pass) {
  const g::SurfaceCheck c = g::check_surface(SurfaceMesh{});
  CHECK(c.closed());
  CHECK(!c.passes());
  CHECK_EQ(c.volume_sign, 0);
}

// ---- exact sign of the volume ---------------------------------------------------------

namespace {
// 6 V in 64-bit integers for small integer coordinates.
std::int64_t six_volume(const SurfaceMesh& m) {
  std::int64_t sum = 0;
  for (const auto& f : m.triangles) {
    const Point3& a = m.vertices[f[0]];
    const Point3& b = m.vertices[f[1]];
    const Point3& c = m.vertices[f[2]];
    const auto ax = static_cast<std::int64_t>(a.x), ay = static_cast<std::int64_t>(a.y),
               az = static_cast<std::int64_t>(a.z);
    const auto bx = static_cast<std::int64_t>(b.x), by = static_cast<std::int64_t>(b.y),
               bz = static_cast<std::int64_t>(b.z);
    const auto cx = static_cast<std::int64_t>(c.x), cy = static_cast<std::int64_t>(c.y),
               cz = static_cast<std::int64_t>(c.z);
    sum += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
  }
  return sum;
}
int sgn(std::int64_t v) { return (v > 0) - (v < 0); }
}  // namespace

STRATA_TEST(volume_sign_is_exact_far_from_the_origin) {
  // Closed meshes on a small integer grid, with vertices moved at random (the mesh may
  // fold: its volume may be of either sign, or zero), then translated by 2^50 (still
  // exact integers). 6V is translation invariant for a closed mesh, so the sign must
  // match the integer one on the untranslated coordinates. In doubles, relative to the
  // origin, the terms are ~2^150 and the sum ~1: rounding would decide nothing.
  Rng rng{7};
  int signs[3] = {0, 0, 0};
  for (int round = 0; round < 300; ++round) {
    SurfaceMesh m = t::torus(3.0, 1.0, 6, 4);
    for (auto& p : m.vertices) p = {double(rng.below(5)), double(rng.below(5)), double(rng.below(3))};
    const int expected = sgn(six_volume(m));
    ++signs[expected + 1];
    SurfaceMesh far = m;
    const double shift[3] = {0x1p50, -0x1p50 + 12, 0x1p49 + 3};
    for (auto& p : far.vertices) p = {p.x + shift[0], p.y + shift[1], p.z + shift[2]};
    CHECK_EQ(g::signed_volume_sign(far), expected);
    CHECK_EQ(g::signed_volume_sign(m), expected);
  }
  CHECK(signs[0] > 0 && signs[2] > 0);  // both signs seen
}

STRATA_TEST(volume_sign_is_exact_for_many_triangles) {
  // 4096 triangles: about 10^5 exact terms, past the accumulator's carry propagation.
  Rng rng{99};
  for (int round = 0; round < 6; ++round) {
    SurfaceMesh m = t::torus(3.0, 1.0, 64, 32);
    for (auto& p : m.vertices) p = {double(rng.below(5)), double(rng.below(5)), double(rng.below(5))};
    const int expected = sgn(six_volume(m));
    for (auto& p : m.vertices) p = {p.x - 0x1p52, p.y + 0x1p51, p.z + 0x1p45};
    CHECK_EQ(g::signed_volume_sign(m), expected);
  }
}

STRATA_TEST(volume_sign_of_a_flat_closed_mesh_is_zero) {
  SurfaceMesh m;
  m.vertices = {{0.1, 0.2, 1e30}, {0.7, 0.2, 1e30}, {0.3, 0.9, 1e30}};
  m.triangles = {{0, 1, 2}, {0, 2, 1}};
  CHECK_EQ(g::signed_volume_sign(m), 0);
}

STRATA_TEST(volume_sign_of_a_tiny_cube_far_away) {
  // Corners ~2^66 (ulp 2^14), side 2^15: the terms of the sum are ~2^200, the volume
  // 2^45, far below the rounding error of the terms.
  SurfaceMesh m = t::cube(1e20, -3e19, 7e18, 0x1p15);
  for (const auto& p : m.vertices) REQUIRE(p.x - 1e20 == 0 || p.x - 1e20 == 0x1p15);
  CHECK_EQ(g::signed_volume_sign(m), 1);
  t::flip_all(m);
  CHECK_EQ(g::signed_volume_sign(m), -1);
}

// ---- the exact triangle pair test against a separating-axis oracle ---------------------

namespace {
__extension__ typedef __int128 i128;
struct V3 {
  i128 x, y, z;
};
V3 sub(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
i128 dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
bool is_zero(const V3& a) { return a.x == 0 && a.y == 0 && a.z == 0; }

// Closed convex planar polygons P and Q (vertices in cyclic order) intersect iff no axis
// among the normals, edge x edge, and normal x own edge separates them strictly.
bool sat_intersect(const std::vector<V3>& P, const std::vector<V3>& Q) {
  std::vector<V3> axes;
  const auto edges = [](const std::vector<V3>& poly) {
    std::vector<V3> e;
    for (std::size_t i = 0; i < poly.size(); ++i) e.push_back(sub(poly[(i + 1) % poly.size()], poly[i]));
    return e;
  };
  const std::vector<V3> eP = edges(P), eQ = edges(Q);
  const V3 nP = cross(eP[0], eP[1]), nQ = cross(eQ[0], eQ[1]);
  axes.push_back(nP);
  axes.push_back(nQ);
  for (const V3& a : eP)
    for (const V3& b : eQ) axes.push_back(cross(a, b));
  for (const V3& a : eP) axes.push_back(cross(nP, a));
  for (const V3& b : eQ) axes.push_back(cross(nQ, b));
  for (const V3& ax : axes) {
    if (is_zero(ax)) continue;
    i128 pmin = dot(ax, P[0]), pmax = pmin, qmin = dot(ax, Q[0]), qmax = qmin;
    for (const V3& p : P) {
      pmin = std::min(pmin, dot(ax, p));
      pmax = std::max(pmax, dot(ax, p));
    }
    for (const V3& q : Q) {
      qmin = std::min(qmin, dot(ax, q));
      qmax = std::max(qmax, dot(ax, q));
    }
    if (pmax < qmin || qmax < pmin) return false;
  }
  return true;
}

V3 iv(const Point3& p) { return {static_cast<i128>(p.x), static_cast<i128>(p.y), static_cast<i128>(p.z)}; }
V3 scale(const V3& p, i128 k) { return {p.x * k, p.y * k, p.z * k}; }
V3 add(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

// Oracle for triangles s, t of m (integer coordinates in [0, 3]): do they meet other than
// in what they share? A n B minus the shared part is non-empty iff B meets the part of A
// at barycentric distance >= 1/M from the shared vertex or edge, for M large enough
// (2^20 is far beyond the denominators that coordinates in [0, 3] produce).
bool oracle(const SurfaceMesh& m, std::uint32_t s, std::uint32_t t) {
  const auto& A = m.triangles[s];
  const auto& B = m.triangles[t];
  const i128 M = i128{1} << 20;
  std::vector<V3> Q;
  for (const auto v : B) Q.push_back(scale(iv(m.vertices[v]), M));
  std::vector<int> shared_pos;
  for (int i = 0; i < 3; ++i)
    if (std::find(B.begin(), B.end(), A[i]) != B.end()) shared_pos.push_back(i);
  const auto P = [&](int i) { return iv(m.vertices[A[i % 3]]); };
  if (shared_pos.empty()) {
    const std::vector<V3> poly = {scale(P(0), M), scale(P(1), M), scale(P(2), M)};
    return sat_intersect(poly, Q);
  }
  if (shared_pos.size() == 1) {
    const int i = shared_pos[0];
    const V3 v = P(i), a1 = P(i + 1), a2 = P(i + 2);
    // conv(v + (a1 - v)/M, a1, a2, v + (a2 - v)/M), times M
    const std::vector<V3> poly = {add(scale(v, M), sub(a1, v)), scale(a1, M), scale(a2, M),
                                  add(scale(v, M), sub(a2, v))};
    return sat_intersect(poly, Q);
  }
  if (shared_pos.size() == 2) {
    const int k = 3 - shared_pos[0] - shared_pos[1];
    const V3 a = P(k), u = P(k + 1), w = P(k + 2);
    // conv(a, u + (a - u)/M, w + (a - w)/M), times M
    const std::vector<V3> poly = {scale(a, M), add(scale(u, M), sub(a, u)), add(scale(w, M), sub(a, w))};
    return sat_intersect(poly, Q);
  }
  return true;
}

bool collinear_int(const SurfaceMesh& m, std::uint32_t t) {
  const auto& f = m.triangles[t];
  return is_zero(cross(sub(iv(m.vertices[f[1]]), iv(m.vertices[f[0]])),
                       sub(iv(m.vertices[f[2]]), iv(m.vertices[f[0]]))));
}
}  // namespace

namespace {
// Random triangle pairs on integer points in [0, 3]^3 (flat: all in the plane z = 2, the
// case of two caps of one section, which the pair test decides in 2D) against the oracle.
void check_pairs_against_oracle(bool flat, std::uint64_t seed) {
  Rng rng{seed};
  int counts[3][2] = {{0, 0}, {0, 0}, {0, 0}};  // [shared][intersect]
  for (int round = 0; round < 25000; ++round) {
    SurfaceMesh m;
    for (int i = 0; i < 6; ++i)
      m.vertices.push_back({double(rng.below(4)), double(rng.below(4)), flat ? 2.0 : double(rng.below(4))});
    const int shared = rng.below(3);
    m.triangles.push_back({0, 1, 2});
    if (shared == 0) m.triangles.push_back({3, 4, 5});
    if (shared == 1) m.triangles.push_back({std::uint32_t(3), std::uint32_t(rng.below(3)), 4});
    if (shared == 2) {
      const std::uint32_t a = std::uint32_t(rng.below(3)), b = (a + 1 + std::uint32_t(rng.below(2))) % 3;
      m.triangles.push_back({b, a, 5});
    }
    if (collinear_int(m, 0) || collinear_int(m, 1)) {
      CHECK(!g::triangles_intersect(m, 0, 1));
      continue;
    }
    // Distinct positions for distinct indices, so "shared" means what it says.
    bool distinct = true;
    for (int i = 0; i < 6 && distinct; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (m.vertices[i] == m.vertices[j]) distinct = false;
    if (!distinct && round % 2 == 0) continue;  // keep half of the coincident cases
    const bool expected = oracle(m, 0, 1);
    const bool got = g::triangles_intersect(m, 0, 1);
    CHECK_EQ(got, expected);
    CHECK_EQ(g::triangles_intersect(m, 1, 0), expected);
    ++counts[shared][expected ? 1 : 0];
  }
  for (int s = 0; s < 3; ++s) CHECK(counts[s][0] > 100 && counts[s][1] > 100);
}
}  // namespace

STRATA_TEST(pair_test_matches_separating_axis_oracle) {
  // Integer points in [0, 3]^3: coplanar, collinear and touching configurations abound.
  check_pairs_against_oracle(false, 42);
}

STRATA_TEST(pair_test_matches_oracle_in_one_plane) { check_pairs_against_oracle(true, 43); }

STRATA_TEST(identical_triangles_intersect) {
  SurfaceMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {1, 2, 0}};
  CHECK(g::triangles_intersect(m, 0, 1));
  CHECK(!g::triangles_intersect(m, 0, 0));
}

// ---- the grid search against the O(n^2) brute force ------------------------------------

namespace {
std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force(const SurfaceMesh& m) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t a = 0; a < m.triangles.size(); ++a)
    for (std::uint32_t b = a + 1; b < m.triangles.size(); ++b)
      if (g::triangles_intersect(m, a, b)) out.emplace_back(a, b);
  return out;
}

// n triangles of size about `size` in the unit cube; corners drawn from a pool of
// `pool` points near the triangle's anchor, so triangles share vertices often.
SurfaceMesh soup(Rng& rng, int n, double size, bool integer_grid) {
  SurfaceMesh m;
  for (int i = 0; i < n; ++i) {
    std::array<std::uint32_t, 3> f{};
    const Point3 anchor{rng.unit(), rng.unit(), rng.unit()};
    for (int k = 0; k < 3; ++k) {
      if (!m.vertices.empty() && rng.below(3) == 0) {
        // reuse a recent vertex: shared corners
        const auto back = static_cast<std::uint32_t>(std::min<std::size_t>(m.vertices.size(), 12));
        f[k] = static_cast<std::uint32_t>(m.vertices.size()) - 1 - static_cast<std::uint32_t>(rng.below(int(back)));
        continue;
      }
      Point3 p{anchor.x + size * rng.unit(), anchor.y + size * rng.unit(), anchor.z + size * rng.unit()};
      if (integer_grid) p = {std::floor(p.x * 16), std::floor(p.y * 16), std::floor(p.z * 16)};
      f[k] = static_cast<std::uint32_t>(m.vertices.size());
      m.vertices.push_back(p);
    }
    m.triangles.push_back(f);
  }
  return m;
}
}  // namespace

STRATA_TEST(grid_search_matches_brute_force_on_soups) {
  Rng rng{2024};
  std::size_t total = 0;
  for (int round = 0; round < 8; ++round) {
    const bool grid = round % 2 == 1;
    const double size = round < 2 ? 0.5 : (round < 5 ? 0.1 : 0.03);
    const SurfaceMesh m = soup(rng, 450, size, grid);
    const auto expected = brute_force(m);
    CHECK(g::self_intersections(m) == expected);
    total += expected.size();
    // A limit returns that many of them, sorted.
    const auto few = g::self_intersections(m, 5);
    const std::size_t want = std::min<std::size_t>(5, expected.size());
    CHECK_EQ(few.size(), want);
    CHECK(std::is_sorted(few.begin(), few.end()));
    for (const auto& p : few) CHECK(std::binary_search(expected.begin(), expected.end(), p));
  }
  CHECK(total > 1000);
}

STRATA_TEST(grid_search_with_one_huge_triangle) {
  Rng rng{5};
  SurfaceMesh m = soup(rng, 400, 0.02, false);
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.push_back({-10, -10, 0.5});
  m.vertices.push_back({10, -10, 0.5});
  m.vertices.push_back({0, 10, 0.5});
  m.triangles.push_back({base, base + 1, base + 2});
  CHECK(g::self_intersections(m) == brute_force(m));
}

STRATA_TEST(closed_surfaces_do_not_self_intersect_until_dented) {
  SurfaceMesh m = t::torus(3.0, 1.0, 24, 12);
  CHECK(g::self_intersections(m).empty());
  CHECK(brute_force(m).empty());
  // Push one vertex of the outer equator through the far side of the tube.
  m.vertices[0].x -= 2.5;
  const auto found = g::self_intersections(m);
  CHECK(!found.empty());
  CHECK(found == brute_force(m));
}

// check_surface() validates its argument once and computes its measures in one pass: the
// same values as the separate functions, bit for bit, on closed surfaces, soups (with
// degenerate and shared-vertex triangles) and meshes far from the origin.
STRATA_TEST(check_surface_measures_equal_the_separate_functions) {
  Rng rng{99};
  std::vector<SurfaceMesh> meshes{t::torus(3.0, 1.0, 24, 12), SurfaceMesh{}};
  for (int round = 0; round < 6; ++round) meshes.push_back(soup(rng, 300, round < 3 ? 0.3 : 0.05, round % 2 == 1));
  SurfaceMesh far = t::torus(3.0, 1.0, 10, 6);
  for (auto& p : far.vertices) p = {p.x + 1e9, p.y - 3e8, p.z + 0.1};
  meshes.push_back(far);
  int degenerate_total = 0;
  for (const SurfaceMesh& m : meshes) {
    const g::SurfaceCheck c = g::check_surface(m, 1000);
    int degenerate = 0;
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) degenerate += g::triangle_is_degenerate(m, t);
    degenerate_total += degenerate;
    CHECK_EQ(c.degenerate_triangles, static_cast<std::size_t>(degenerate));
    CHECK_EQ(c.volume_sign, g::signed_volume_sign(m));
    const double v = g::signed_volume(m), a = g::surface_area(m);
    CHECK(std::memcmp(&c.volume, &v, sizeof v) == 0);
    CHECK(std::memcmp(&c.area, &a, sizeof a) == 0);
    CHECK(c.intersecting_pairs == g::self_intersections(m, 1000));
  }
  CHECK(degenerate_total > 0);
}

STRATA_TEST_MAIN()
