#include "strata/slab3d/checks.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <string>
#include <tuple>

#include "slab_solid.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/geom/predicates.hpp"

namespace strata::slab3d {
namespace {

using Tri = std::array<std::uint32_t, 3>;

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
  geom::MeshTopology topo;
  try {
    topo = geom::analyze_topology(s);
  } catch (const geom::MeshCheckError& e) {
    rep.problems.push_back(e.what());
    return rep;
  }
  auto count = [&](std::size_t n, const char* what) {
    if (n > 0) rep.problems.push_back(std::to_string(n) + " " + what);
  };
  count(topo.index_degenerate_triangles, "triangle(s) repeat a vertex");
  count(s.vertices.size() - topo.used_vertices, "vertex(es) in no triangle");
  count(topo.boundary_edges, "edge(s) with no opposite half (a hole)");
  count(topo.nonmanifold_edges, "edge(s) in three triangles or more");
  count(topo.misoriented_edges, "edge(s) traversed twice in one direction (inconsistent orientation)");
  count(topo.nonmanifold_vertices, "vertex(es) whose link is not one cycle (not manifold)");

  // Components with their Euler characteristic, and the volume each one encloses
  // (relative to its smallest vertex, for accuracy).
  constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;
  std::vector<std::uint32_t> origin(topo.components.size(), kNoVertex);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const std::uint32_t c = topo.component_of_triangle[t];
    if (c == geom::MeshTopology::kNoComponent) continue;
    for (std::uint32_t x : s.triangles[t]) origin[c] = std::min(origin[c], x);
  }
  std::vector<double> volume(topo.components.size(), 0.0);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const std::uint32_t c = topo.component_of_triangle[t];
    if (c == geom::MeshTopology::kNoComponent) continue;
    const Tri& f = s.triangles[t];
    volume[c] += det3(s.vertices[f[0]], s.vertices[f[1]], s.vertices[f[2]], s.vertices[origin[c]]) / 6.0;
  }
  std::vector<std::size_t> order(topo.components.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return origin[i] < origin[j]; });
  double total = 0.0;
  for (std::size_t i : order) {
    const geom::ComponentTopology& t = topo.components[i];
    SurfaceComponent c;
    c.vertices = t.vertices;
    c.edges = t.edges;
    c.triangles = t.triangles;
    c.euler = static_cast<long>(t.euler);
    c.genus = (2 - c.euler) / 2;
    c.volume = volume[i];
    total += c.volume;
    rep.components.push_back(c);
  }
  if (!s.triangles.empty() && !(total > 0.0)) rep.problems.push_back("the enclosed volume is not positive (inward or flat)");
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
  for (auto& p : slab3d::check_surface(r.surface).problems) problems.push_back("surface: " + p);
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
