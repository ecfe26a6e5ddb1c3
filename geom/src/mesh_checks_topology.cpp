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

// Is the link of a vertex (its edges (a, b), one per incident triangle) a single cycle or
// a single path? First the fast test for the common case, a closed disk around the
// vertex: the edges, as the triangles orient them, form one directed cycle.
bool link_is_one_fan(const std::vector<std::array<std::uint32_t, 2>>& link, LinkScratch& w) {
  if (detail::edges_form_one_directed_cycle(link.data(), link.size())) return true;
  w.ids.clear();
  for (const auto& [a, b] : link) {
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
  for (const auto& [a, b] : link) {
    const auto la = local(a), lb = local(b);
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

  // Components: union of the vertices of every proper triangle.
  UnionFind uf(nv);
  std::vector<bool> used(nv, false);
  for (const auto& f : tris) {
    if (index_degenerate(f)) {
      ++topo.index_degenerate_triangles;
      continue;
    }
    uf.unite(f[0], f[1]);
    uf.unite(f[1], f[2]);
    for (const auto v : f) used[v] = true;
  }
  // Later passes skip the index-degenerate triangles; usually there are none to test for.
  const bool any_index_degenerate = topo.index_degenerate_triangles > 0;
  const auto improper = [any_index_degenerate](const std::array<std::uint32_t, 3>& f) {
    return any_index_degenerate && index_degenerate(f);
  };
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
  for (std::size_t v = 0; v < nv; ++v)
    if (used[v]) {
      ++topo.used_vertices;
      ++topo.components[comp_of_root[uf.find(static_cast<std::uint32_t>(v))]].vertices;
    }
  std::vector<bool> comp_bad(topo.components.size(), false);

  // Edges: sort the 3 undirected edges of every proper triangle.
  struct EdgeUse {
    std::uint32_t lo, hi, tri;
    bool forward;  // the triangle traverses it lo -> hi
  };
  // Ordered by (lo, hi, tri): bucketed by lo (a counting sort, linear), each bucket
  // (the few edges from one vertex to higher ones) sorted on its own.
  std::vector<std::uint32_t> bucket(nv + 1, 0);
  for (const auto& f : tris)
    if (!improper(f))
      for (int k = 0; k < 3; ++k) ++bucket[std::min(f[k], f[(k + 1) % 3]) + 1];
  for (std::size_t v = 0; v < nv; ++v) bucket[v + 1] += bucket[v];
  std::vector<EdgeUse> uses(bucket[nv]);
  {
    std::vector<std::uint32_t> fill(bucket.begin(), bucket.end() - 1);
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const auto& f = tris[t];
      if (improper(f)) continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = f[k], b = f[(k + 1) % 3];
        uses[fill[std::min(a, b)]++] = {std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(t), a < b};
      }
    }
  }
  {
    const auto before = [](const EdgeUse& x, const EdgeUse& y) {
      return x.hi != y.hi ? x.hi < y.hi : x.tri < y.tri;
    };
    // The keys (hi, tri) of a bucket are distinct (a proper triangle has each edge once),
    // so any sort gives the same order: insertion for the usual few, std::sort beyond.
    for (std::size_t v = 0; v < nv; ++v) {
      EdgeUse* const first = uses.data() + bucket[v];
      EdgeUse* const last = uses.data() + bucket[v + 1];
      if (last - first > 16) {
        std::sort(first, last, before);
        continue;
      }
      for (EdgeUse* i = first + (first != last); i < last; ++i) {
        const EdgeUse x = *i;
        EdgeUse* j = i;
        for (; j != first && before(x, *(j - 1)); --j) *j = *(j - 1);
        *j = x;
      }
    }
  }
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    std::size_t forward = 0;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) {
      if (uses[j].forward) ++forward;
      ++j;
    }
    const std::size_t count = j - i;
    const std::uint32_t c = comp_of_tri[uses[i].tri];
    ++topo.edges;
    ++topo.components[c].edges;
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

  // Vertex links, from the incidence lists (CSR).
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (const auto& f : tris)
    if (!improper(f))
      for (const auto v : f) ++start[v + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> incident(start[nv]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < tris.size(); ++t)
      if (!improper(tris[t]))
        for (const auto v : tris[t]) incident[fill[v]++] = static_cast<std::uint32_t>(t);
  }
  std::vector<std::array<std::uint32_t, 2>> link;
  LinkScratch scratch;
  for (std::size_t v = 0; v < nv; ++v) {
    if (start[v] == start[v + 1]) continue;
    link.clear();
    for (std::uint32_t k = start[v]; k < start[v + 1]; ++k) {
      const auto& f = tris[incident[k]];
      const int at = f[0] == v ? 0 : (f[1] == v ? 1 : 2);
      link.push_back({f[(at + 1) % 3], f[(at + 2) % 3]});
    }
    if (!link_is_one_fan(link, scratch)) {
      ++topo.nonmanifold_vertices;
      comp_bad[comp_of_root[uf.find(static_cast<std::uint32_t>(v))]] = true;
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
