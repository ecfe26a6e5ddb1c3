// analyze_topology() against a brute-force oracle written independently: edges from a
// std::map of every triangle's three edges, components by repeated relaxation of labels,
// vertex links from a scan of every triangle. On random soups (few vertices, so repeated,
// flipped, index-degenerate and non-manifold triangles are common) and on closed surfaces
// (cubes, tori) damaged by removing, duplicating, flipping and gluing triangles.
#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "check.hpp"
#include "mesh_builders.hpp"
#include "splitmix.hpp"
#include "strata/geom/mesh_checks.hpp"

using strata::geom::SurfaceMesh;
namespace g = strata::geom;
namespace t = strata::test;

namespace {

using Rng = strata::test::SplitMix64;

bool proper(const std::array<std::uint32_t, 3>& f) {
  return f[0] != f[1] && f[1] != f[2] && f[0] != f[2];
}

// The link of v (one undirected edge per proper triangle at v) is one cycle or one path:
// every link vertex of degree <= 2, the link connected, and 0 or 2 vertices of degree 1.
bool oracle_link_ok(const SurfaceMesh& m, std::uint32_t v) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& f : m.triangles) {
    if (!proper(f)) continue;
    for (int k = 0; k < 3; ++k)
      if (f[k] == v) edges.push_back({f[(k + 1) % 3], f[(k + 2) % 3]});
  }
  std::map<std::uint32_t, int> degree;
  for (const auto& [a, b] : edges) {
    ++degree[a];
    ++degree[b];
  }
  int ends = 0;
  for (const auto& [x, d] : degree) {
    if (d > 2) return false;
    ends += d == 1;
  }
  // connected: grow from the first edge's end until nothing changes
  std::map<std::uint32_t, bool> reached;
  reached[edges.front().first] = true;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [a, b] : edges)
      if (reached[a] != reached[b]) {
        reached[a] = reached[b] = true;
        changed = true;
      }
  }
  for (const auto& [x, d] : degree)
    if (!reached[x]) return false;
  return ends == 0 || ends == 2;
}

void check_against_oracle(const SurfaceMesh& m) {
  const g::MeshTopology topo = g::analyze_topology(m);
  const std::size_t nv = m.vertices.size();
  // components: label = smallest vertex reachable through proper triangles
  std::vector<std::uint32_t> label(nv);
  for (std::uint32_t v = 0; v < nv; ++v) label[v] = v;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& f : m.triangles) {
      if (!proper(f)) continue;
      const std::uint32_t low = std::min({label[f[0]], label[f[1]], label[f[2]]});
      for (const auto v : f)
        if (label[v] != low) {
          label[v] = low;
          changed = true;
        }
    }
  }
  std::map<std::uint32_t, std::uint32_t> comp_of_label;  // in order of first triangle
  std::vector<std::uint32_t> comp_of_tri(m.triangles.size(), g::MeshTopology::kNoComponent);
  std::size_t degenerate = 0;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const auto& f = m.triangles[i];
    if (!proper(f)) {
      ++degenerate;
      continue;
    }
    const auto found = comp_of_label.find(label[f[0]]);
    const auto c = found != comp_of_label.end() ? found->second
                                                : static_cast<std::uint32_t>(comp_of_label.size());
    if (found == comp_of_label.end()) comp_of_label[label[f[0]]] = c;
    comp_of_tri[i] = c;
  }
  const std::size_t nc = comp_of_label.size();
  std::vector<std::size_t> c_tris(nc, 0), c_verts(nc, 0), c_edges(nc, 0);
  std::vector<bool> c_bad(nc, false);
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    if (comp_of_tri[i] != g::MeshTopology::kNoComponent) ++c_tris[comp_of_tri[i]];
  std::vector<bool> used(nv, false);
  for (const auto& f : m.triangles)
    if (proper(f))
      for (const auto v : f) used[v] = true;
  std::size_t used_count = 0, bad_vertices = 0;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    ++used_count;
    const std::uint32_t c = comp_of_label.at(label[v]);
    ++c_verts[c];
    if (!oracle_link_ok(m, v)) {
      ++bad_vertices;
      c_bad[c] = true;
    }
  }
  // edges: (lo, hi) -> (uses, uses traversing lo -> hi)
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<int, int>> edges;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> edge_comp;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const auto& f = m.triangles[i];
    if (!proper(f)) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = f[k], b = f[(k + 1) % 3];
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      ++e.first;
      e.second += a < b;
      edge_comp[{std::min(a, b), std::max(a, b)}] = comp_of_tri[i];
    }
  }
  std::size_t boundary = 0, nonmanifold = 0, misoriented = 0;
  for (const auto& [key, use] : edges) {
    const std::uint32_t c = edge_comp.at(key);
    ++c_edges[c];
    if (use.first == 1) ++boundary, c_bad[c] = true;
    if (use.first > 2) ++nonmanifold, c_bad[c] = true;
    if (use.second > 1 || use.first - use.second > 1) ++misoriented, c_bad[c] = true;
  }
  CHECK_EQ(topo.triangles, m.triangles.size());
  CHECK_EQ(topo.index_degenerate_triangles, degenerate);
  CHECK_EQ(topo.used_vertices, used_count);
  CHECK_EQ(topo.edges, edges.size());
  CHECK_EQ(topo.boundary_edges, boundary);
  CHECK_EQ(topo.nonmanifold_edges, nonmanifold);
  CHECK_EQ(topo.misoriented_edges, misoriented);
  CHECK_EQ(topo.nonmanifold_vertices, bad_vertices);
  CHECK(topo.component_of_triangle == comp_of_tri);
  REQUIRE(topo.components.size() == nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const g::ComponentTopology& k = topo.components[c];
    CHECK_EQ(k.triangles, c_tris[c]);
    CHECK_EQ(k.vertices, c_verts[c]);
    CHECK_EQ(k.edges, c_edges[c]);
    const std::int64_t euler = static_cast<std::int64_t>(c_verts[c]) -
                               static_cast<std::int64_t>(c_edges[c]) +
                               static_cast<std::int64_t>(c_tris[c]);
    CHECK_EQ(k.euler, euler);
    CHECK_EQ(k.closed_orientable_manifold, !c_bad[c]);
    CHECK_EQ(k.genus, c_bad[c] ? -1 : (2 - euler) / 2);
    const auto first = std::find(comp_of_tri.begin(), comp_of_tri.end(), c) - comp_of_tri.begin();
    CHECK_EQ(k.first_triangle, static_cast<std::uint32_t>(first));
  }
}

}  // namespace

STRATA_TEST(topology_matches_oracle_on_random_soups) {
  Rng rng{77};
  std::size_t with_bad_vertex = 0, with_good_component = 0;
  for (int round = 0; round < 2000; ++round) {
    SurfaceMesh m;
    const std::size_t nv = 3 + rng.index(10);
    m.vertices.assign(nv, {0, 0, 0});
    const std::size_t nt = 1 + rng.index(14);
    for (std::size_t i = 0; i < nt; ++i)
      m.triangles.push_back({rng.index(nv), rng.index(nv), rng.index(nv)});
    check_against_oracle(m);
    const g::MeshTopology topo = g::analyze_topology(m);
    with_bad_vertex += topo.nonmanifold_vertices > 0;
    for (const auto& c : topo.components) with_good_component += c.closed_orientable_manifold;
  }
  CHECK(with_bad_vertex > 200);
  CHECK(with_good_component > 20);  // a few soups hold a closed oriented piece (tetrahedra)
}

STRATA_TEST(topology_matches_oracle_on_damaged_closed_surfaces) {
  Rng rng{2027};
  std::size_t closed = 0, open = 0;
  for (int round = 0; round < 400; ++round) {
    SurfaceMesh m = t::torus(3, 1, 4 + static_cast<int>(rng.index(5)), 3 + static_cast<int>(rng.index(4)));
    if (rng.index(2)) t::append(m, t::cube(10, 0, 0));
    if (rng.index(3) == 0) t::flip_all(m);
    const std::size_t damage = rng.index(4);
    for (std::size_t d = 0; d < damage; ++d) {
      const std::size_t i = rng.index(m.triangles.size());
      switch (rng.index(5)) {
        case 0: m.triangles.erase(m.triangles.begin() + static_cast<std::ptrdiff_t>(i)); break;
        case 1: m.triangles.push_back(m.triangles[i]); break;
        case 2: std::swap(m.triangles[i][1], m.triangles[i][2]); break;
        case 3: m.triangles[i][rng.index(3)] = rng.index(m.vertices.size()); break;  // glue
        default: {  // a vertex of one triangle replaced by one far away: pinches
          const std::uint32_t from = m.triangles[i][0];
          const std::uint32_t to = m.triangles[rng.index(m.triangles.size())][1];
          for (auto& f : m.triangles)
            for (auto& v : f)
              if (v == from) v = to;
        }
      }
    }
    check_against_oracle(m);
    (g::analyze_topology(m).closed() ? closed : open) += 1;
  }
  CHECK(closed > 50);
  CHECK(open > 50);
}

STRATA_TEST_MAIN()
