// Combinatorial checks of a surface: edges, vertex links, orientation, components.
#include <algorithm>
#include <numeric>
#include <string>

#include "link_cycle.hpp"
#include "mesh_checks_internal.hpp"
#include "strata/geom/mesh_checks.hpp"

namespace strata::geom {

namespace detail {

void require_valid_indices(const SurfaceMesh& mesh) {
  const std::size_t n = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (const auto v : mesh.triangles[t])
      if (v >= n)
        throw MeshCheckError("triangle " + std::to_string(t) + " refers to vertex " +
                             std::to_string(v) + " but the mesh has " + std::to_string(n));
}

void require_exact_range(const SurfaceMesh& mesh) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!in_exact_range(mesh.vertices[i]))
      throw MeshCheckError("vertex " + std::to_string(i) +
                           " has a coordinate outside the exact range (zero or 2^-150 <= |c| < 2^150)");
}

}  // namespace detail

namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) { reset(n); }
  /// n singletons again (keeps the capacity).
  void reset(std::size_t n) {
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), 0u);
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (b < a) std::swap(a, b);
    parent_[b] = a;  // the smaller index is the root: deterministic
  }

 private:
  std::vector<std::uint32_t> parent_;
};

bool index_degenerate(const std::array<std::uint32_t, 3>& f) {
  return f[0] == f[1] || f[1] == f[2] || f[2] == f[0];
}

// Scratch space of the link tests, reused from vertex to vertex.
struct LinkScratch {
  std::vector<std::uint32_t> ids, degree;
  UnionFind uf{0};
};

// Is the link of a vertex (its n edges (a, b), one per incident triangle) a single cycle
// or a single path? (The caller first tries the fast test for the common case, a closed
// disk around the vertex: the edges, as the triangles orient them, form one directed
// cycle; this is the general test.)
bool link_is_one_fan(const std::array<std::uint32_t, 2>* link, std::size_t n_edges, LinkScratch& w) {
  w.ids.clear();
  for (std::size_t k = 0; k < n_edges; ++k) {
    const auto [a, b] = link[k];
    w.ids.push_back(a);
    w.ids.push_back(b);
  }
  std::sort(w.ids.begin(), w.ids.end());
  w.ids.erase(std::unique(w.ids.begin(), w.ids.end()), w.ids.end());
  const auto local = [&](std::uint32_t v) {
    return static_cast<std::uint32_t>(std::lower_bound(w.ids.begin(), w.ids.end(), v) - w.ids.begin());
  };
  const std::size_t n = w.ids.size();
  w.degree.assign(n, 0);
  w.uf.reset(n);
  for (std::size_t k = 0; k < n_edges; ++k) {
    const auto la = local(link[k][0]), lb = local(link[k][1]);
    ++w.degree[la];
    ++w.degree[lb];
    w.uf.unite(la, lb);
  }
  std::size_t ends = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (w.degree[i] > 2) return false;
    if (w.degree[i] == 1) ++ends;
    if (w.uf.find(i) != 0) return false;
  }
  return ends == 0 || ends == 2;
}

}  // namespace

std::int64_t MeshTopology::euler() const {
  std::int64_t sum = 0;
  for (const auto& c : components) sum += c.euler;
  return sum;
}

std::int64_t MeshTopology::genus() const {
  std::int64_t sum = 0;
  for (const auto& c : components) {
    if (c.genus < 0) return -1;
    sum += c.genus;
  }
  return sum;
}

MeshTopology analyze_topology(const SurfaceMesh& mesh) {
  detail::require_valid_indices(mesh);
  const auto& tris = mesh.triangles;
  const std::size_t nv = mesh.vertices.size();
  MeshTopology topo;
  topo.triangles = tris.size();

  // Vertex links (CSR): for every proper triangle (u, v, w), the edge (v, w) in the link
  // of u, (w, u) in that of v, (u, v) in that of w; each link in triangle order.
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (const auto& f : tris) {
    if (index_degenerate(f)) {
      ++topo.index_degenerate_triangles;
      continue;
    }
    for (const auto v : f) ++start[v + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  // Later passes skip the index-degenerate triangles; usually there are none to test for.
  const bool any_index_degenerate = topo.index_degenerate_triangles > 0;
  const auto improper = [any_index_degenerate](const std::array<std::uint32_t, 3>& f) {
    return any_index_degenerate && index_degenerate(f);
  };
  std::vector<std::array<std::uint32_t, 2>> links(start[nv]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const auto& f : tris) {
      if (improper(f)) continue;
      links[fill[f[0]]++] = {f[1], f[2]};
      links[fill[f[1]]++] = {f[2], f[0]};
      links[fill[f[2]]++] = {f[0], f[1]};
    }
  }

  // Components: union of the vertices of every proper triangle, numbered in the order of
  // their first triangles.
  UnionFind uf(nv);
  for (const auto& f : tris) {
    if (improper(f)) continue;
    uf.unite(f[0], f[1]);
    uf.unite(f[1], f[2]);
  }
  constexpr std::uint32_t kNone = MeshTopology::kNoComponent;
  std::vector<std::uint32_t> comp_of_root(nv, kNone);
  std::vector<std::uint32_t> comp_of_tri(tris.size(), kNone);
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (improper(tris[t])) continue;
    const std::uint32_t r = uf.find(tris[t][0]);
    if (comp_of_root[r] == kNone) {
      comp_of_root[r] = static_cast<std::uint32_t>(topo.components.size());
      ComponentTopology c;
      c.first_triangle = static_cast<std::uint32_t>(t);
      topo.components.push_back(c);
    }
    comp_of_tri[t] = comp_of_root[r];
    ++topo.components[comp_of_tri[t]].triangles;
  }
  std::vector<bool> comp_bad(topo.components.size(), false);

  // Per used vertex v: its link, and the undirected edges (v, w) with w > v (so every edge
  // once, at its smaller end). The triangles using edge (v, w) are those of v's link
  // edges with w as an end: (w, x) when the triangle traverses v -> w, (x, w) when it
  // traverses w -> v.
  LinkScratch scratch;
  struct EdgeEnd {
    std::uint32_t w;
    bool forward;  // the triangle traverses v -> w
  };
  std::vector<EdgeEnd> ends;
  for (std::size_t vi = 0; vi < nv; ++vi) {
    const auto v = static_cast<std::uint32_t>(vi);
    const std::uint32_t first = start[v], n = start[v + 1] - first;
    if (n == 0) continue;
    const std::uint32_t c = comp_of_root[uf.find(v)];
    ComponentTopology& comp = topo.components[c];
    ++topo.used_vertices;
    ++comp.vertices;
    const std::array<std::uint32_t, 2>* const link = links.data() + first;
    if (detail::edges_form_one_directed_cycle(link, n)) {
      // One directed cycle: each link vertex w is the head of one link edge and the tail
      // of another, so (v, w) is in exactly two triangles, traversed once each way.
      std::uint32_t higher = 0;
      for (std::uint32_t k = 0; k < n; ++k) higher += link[k][0] > v;
      topo.edges += higher;
      comp.edges += higher;
      continue;
    }
    if (!link_is_one_fan(link, n, scratch)) {
      ++topo.nonmanifold_vertices;
      comp_bad[c] = true;
    }
    ends.clear();
    for (std::uint32_t k = 0; k < n; ++k) {
      if (link[k][0] > v) ends.push_back({link[k][0], true});
      if (link[k][1] > v) ends.push_back({link[k][1], false});
    }
    std::sort(ends.begin(), ends.end(), [](const EdgeEnd& x, const EdgeEnd& y) { return x.w < y.w; });
    for (std::size_t i = 0; i < ends.size();) {
      std::size_t j = i;
      std::size_t forward = 0;
      for (; j < ends.size() && ends[j].w == ends[i].w; ++j) forward += ends[j].forward;
      const std::size_t count = j - i;
      ++topo.edges;
      ++comp.edges;
      if (count == 1) {
        ++topo.boundary_edges;
        comp_bad[c] = true;
      } else if (count > 2) {
        ++topo.nonmanifold_edges;
        comp_bad[c] = true;
      }
      if (forward > 1 || count - forward > 1) {
        ++topo.misoriented_edges;
        comp_bad[c] = true;
      }
      i = j;
    }
  }

  for (std::size_t c = 0; c < topo.components.size(); ++c) {
    ComponentTopology& comp = topo.components[c];
    comp.euler = static_cast<std::int64_t>(comp.vertices) - static_cast<std::int64_t>(comp.edges) +
                 static_cast<std::int64_t>(comp.triangles);
    comp.closed_orientable_manifold = !comp_bad[c];
    comp.genus = comp.closed_orientable_manifold ? (2 - comp.euler) / 2 : -1;
  }
  topo.component_of_triangle = std::move(comp_of_tri);
  return topo;
}

}  // namespace strata::geom
