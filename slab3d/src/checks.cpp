#include "strata/slab3d/checks.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <tuple>

#include "slab_solid.hpp"
#include "strata/geom/predicates.hpp"

namespace strata::slab3d {
namespace {

using Tri = std::array<std::uint32_t, 3>;

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

double det3(const geom::Point3& a, const geom::Point3& b, const geom::Point3& c, const geom::Point3& o) {
  const double ax = a.x - o.x, ay = a.y - o.y, az = a.z - o.z;
  const double bx = b.x - o.x, by = b.y - o.y, bz = b.z - o.z;
  const double cx = c.x - o.x, cy = c.y - o.y, cz = c.z - o.z;
  return ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
}

bool less_point(const geom::Point3& a, const geom::Point3& b) {
  return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
}

}  // namespace

SurfaceReport check_surface(const geom::SurfaceMesh& s) {
  SurfaceReport rep;
  const std::size_t nv = s.vertices.size();
  auto problem = [&](const std::string& m) {
    if (rep.problems.size() < 20) rep.problems.push_back(m);
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> directed;  // (a << 32 | b, triangle)
  directed.reserve(3 * s.triangles.size());
  std::vector<char> used(nv, 0);
  for (std::uint32_t t = 0; t < s.triangles.size(); ++t) {
    const Tri& f = s.triangles[t];
    if (f[0] >= nv || f[1] >= nv || f[2] >= nv) {
      problem("triangle " + std::to_string(t) + " has a vertex out of range");
      return rep;
    }
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
      problem("triangle " + std::to_string(t) + " repeats a vertex");
    for (int k = 0; k < 3; ++k) {
      used[f[k]] = 1;
      directed.push_back({(std::uint64_t{f[k]} << 32) | f[(k + 1) % 3], t});
    }
  }
  for (std::size_t x = 0; x < nv; ++x)
    if (!used[x]) {
      problem("vertex " + std::to_string(x) + " is in no triangle");
      break;
    }
  std::sort(directed.begin(), directed.end());
  for (std::size_t i = 0; i < directed.size(); ++i) {
    const std::uint64_t key = directed[i].first;
    if (i + 1 < directed.size() && directed[i + 1].first == key) {
      problem("directed edge " + std::to_string(key >> 32) + "->" + std::to_string(key & 0xFFFFFFFFu) +
              " used twice (non-manifold or inconsistent orientation)");
      continue;
    }
    const std::uint64_t reverse = (key << 32) | (key >> 32);
    if (!std::binary_search(directed.begin(), directed.end(), std::pair<std::uint64_t, std::uint32_t>{reverse, 0},
                            [](const auto& a, const auto& b) { return a.first < b.first; }))
      problem("edge " + std::to_string(key >> 32) + "-" + std::to_string(key & 0xFFFFFFFFu) +
              " has no opposite half (hole or inconsistent orientation)");
  }

  // Vertex links: the triangles around v, as arcs b -> c for each (v, b, c), form one cycle.
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (const Tri& f : s.triangles)
    for (std::uint32_t x : f) ++start[x + 1];
  for (std::size_t i = 1; i <= nv; ++i) start[i] += start[i - 1];
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs(start[nv]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const Tri& f : s.triangles)
      for (int k = 0; k < 3; ++k) arcs[fill[f[k]]++] = {f[(k + 1) % 3], f[(k + 2) % 3]};
  }
  for (std::uint32_t v = 0; v < nv; ++v) {
    auto first = arcs.begin() + start[v], last = arcs.begin() + start[v + 1];
    if (first == last) continue;
    std::sort(first, last);
    std::size_t steps = 0;
    std::uint32_t at = first->first;
    const std::uint32_t origin = at;
    do {
      auto it = std::lower_bound(first, last, std::pair<std::uint32_t, std::uint32_t>{at, 0});
      if (it == last || it->first != at) break;
      at = it->second;
      ++steps;
    } while (at != origin && steps <= static_cast<std::size_t>(last - first));
    if (at != origin || steps != static_cast<std::size_t>(last - first)) {
      problem("vertex " + std::to_string(v) + " is not manifold (its link is not one cycle)");
    }
  }

  // Components, Euler characteristic, volume.
  UnionFind uf(nv);
  for (const Tri& f : s.triangles) {
    uf.unite(f[0], f[1]);
    uf.unite(f[1], f[2]);
  }
  std::vector<std::int64_t> comp_of(nv, -1);
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    const std::uint32_t root = uf.find(v);
    if (comp_of[root] < 0) {
      comp_of[root] = static_cast<std::int64_t>(rep.components.size());
      rep.components.push_back({});
    }
    comp_of[v] = comp_of[root];
    ++rep.components[comp_of[v]].vertices;
  }
  std::vector<geom::Point3> origin(rep.components.size());
  for (std::uint32_t v = nv; v-- > 0;)
    if (used[v]) origin[comp_of[v]] = s.vertices[v];
  for (const Tri& f : s.triangles) {
    SurfaceComponent& c = rep.components[comp_of[f[0]]];
    ++c.triangles;
    c.volume += det3(s.vertices[f[0]], s.vertices[f[1]], s.vertices[f[2]], origin[comp_of[f[0]]]) / 6.0;
  }
  for (const auto& d : directed) {
    const std::uint32_t a = static_cast<std::uint32_t>(d.first >> 32), b = static_cast<std::uint32_t>(d.first);
    if (a < b) ++rep.components[comp_of[a]].edges;  // each undirected edge once (if manifold)
  }
  double total = 0.0;
  for (std::size_t i = 0; i < rep.components.size(); ++i) {
    SurfaceComponent& c = rep.components[i];
    c.euler = static_cast<long>(c.vertices) - static_cast<long>(c.edges) + static_cast<long>(c.triangles);
    c.genus = (2 - c.euler) / 2;
    total += c.volume;
  }
  if (!s.triangles.empty() && !(total > 0.0)) problem("the enclosed volume is not positive (inward or flat)");
  return rep;
}

std::vector<std::string> check_tets(const geom::TetMesh& m) {
  std::vector<std::string> problems;
  if (m.kinds.size() != m.tets.size() || m.slabs.size() != m.tets.size())
    problems.push_back("kinds / slabs not sized like tets");
  std::vector<std::pair<Tri, std::uint32_t>> faces;  // sorted face, tet * 4 + slot
  faces.reserve(4 * m.tets.size());
  for (std::uint32_t t = 0; t < m.tets.size(); ++t) {
    const auto& v = m.tets[t];
    for (std::uint32_t x : v)
      if (x >= m.vertices.size()) {
        problems.push_back("tet " + std::to_string(t) + ": vertex out of range");
        return problems;
      }
    if (geom::orient3d(m.vertices[v[0]], m.vertices[v[1]], m.vertices[v[2]], m.vertices[v[3]]) <= 0) {
      problems.push_back("tet " + std::to_string(t) + " is not positively oriented");
      if (problems.size() > 20) return problems;
    }
    for (int k = 0; k < 4; ++k) {
      Tri f = outward_face(v, k);
      std::sort(f.begin(), f.end());
      faces.push_back({f, 4 * t + static_cast<std::uint32_t>(k)});
    }
  }
  std::sort(faces.begin(), faces.end());
  for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
    if (faces[i].first != faces[i + 1].first) continue;
    if (i + 2 < faces.size() && faces[i + 2].first == faces[i].first) {
      problems.push_back("a face is held by three tets");
      continue;
    }
    const Tri& f = faces[i].first;
    const auto& a = m.tets[faces[i].second / 4];
    const auto& b = m.tets[faces[i + 1].second / 4];
    const geom::Point3 &p0 = m.vertices[f[0]], &p1 = m.vertices[f[1]], &p2 = m.vertices[f[2]];
    const int sa = geom::orient3d(p0, p1, p2, m.vertices[a[faces[i].second % 4]]);
    const int sb = geom::orient3d(p0, p1, p2, m.vertices[b[faces[i + 1].second % 4]]);
    if (sa * sb >= 0) problems.push_back("two tets sharing a face overlap");
  }
  return problems;
}

double tets_volume(const geom::TetMesh& m) {
  double v = 0.0;
  for (const auto& t : m.tets)
    v += det3(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], m.vertices[t[3]]) / 6.0;
  return v;
}

std::vector<std::string> check_reconstruction(const Reconstruction& r) {
  std::vector<std::string> problems = r.stats.verification;
  for (auto& p : check_surface(r.surface).problems) problems.push_back("surface: " + p);
  for (auto& p : check_tets(r.tets)) problems.push_back("tets: " + p);
  // The surface is the boundary of the tets: faces held by one tet, outward, compared as
  // point triples (a point is a unique key: one plane never repeats a point).
  using PTri = std::array<geom::Point3, 3>;
  auto canonical = [](PTri t) {
    while (less_point(t[1], t[0]) || less_point(t[2], t[0])) t = {t[1], t[2], t[0]};
    return t;
  };
  auto less_tri = [](const PTri& a, const PTri& b) {
    for (int k = 0; k < 3; ++k) {
      if (less_point(a[k], b[k])) return true;
      if (less_point(b[k], a[k])) return false;
    }
    return false;
  };
  std::vector<std::pair<Tri, Tri>> faces;  // sorted, outward
  for (const auto& v : r.tets.tets)
    for (int k = 0; k < 4; ++k) {
      const Tri out = outward_face(v, k);
      Tri key = out;
      std::sort(key.begin(), key.end());
      faces.push_back({key, out});
    }
  std::sort(faces.begin(), faces.end());
  std::vector<PTri> boundary, surface;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const bool shared = (i + 1 < faces.size() && faces[i + 1].first == faces[i].first) ||
                        (i > 0 && faces[i - 1].first == faces[i].first);
    if (shared) continue;
    const Tri& o = faces[i].second;
    boundary.push_back(canonical({r.tets.vertices[o[0]], r.tets.vertices[o[1]], r.tets.vertices[o[2]]}));
  }
  for (const Tri& t : r.surface.triangles)
    surface.push_back(canonical({r.surface.vertices[t[0]], r.surface.vertices[t[1]], r.surface.vertices[t[2]]}));
  std::sort(boundary.begin(), boundary.end(), less_tri);
  std::sort(surface.begin(), surface.end(), less_tri);
  auto same = [&](const PTri& a, const PTri& b) { return !less_tri(a, b) && !less_tri(b, a); };
  if (boundary.size() != surface.size() || !std::equal(boundary.begin(), boundary.end(), surface.begin(), same))
    problems.push_back("the surface is not the boundary of the kept tets (" + std::to_string(surface.size()) +
                       " surface triangles, " + std::to_string(boundary.size()) + " boundary faces)");
  return problems;
}

}  // namespace strata::slab3d
