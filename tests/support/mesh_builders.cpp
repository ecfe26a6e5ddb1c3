#include "mesh_builders.hpp"

#include <cmath>
#include <utility>

namespace strata::test {

geom::SurfaceMesh cube(double x, double y, double z, double s) {
  geom::SurfaceMesh m;
  for (int k = 0; k < 8; ++k) {
    const int bx = (k == 1 || k == 2 || k == 5 || k == 6) ? 1 : 0;
    const int by = (k == 2 || k == 3 || k == 6 || k == 7) ? 1 : 0;
    const int bz = k >= 4 ? 1 : 0;
    m.vertices.push_back({x + s * bx, y + s * by, z + s * bz});
  }
  m.triangles = {{0, 3, 2}, {0, 2, 1}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  return m;
}

void append(geom::SurfaceMesh& a, const geom::SurfaceMesh& b) {
  const auto base = static_cast<std::uint32_t>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

geom::SurfaceMesh torus(double R, double r, int nu, int nv) {
  geom::SurfaceMesh m;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      m.vertices.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                            r * std::sin(v)});
    }
  const auto id = [&](int i, int j) {
    return static_cast<std::uint32_t>(((i + nu) % nu) * nv + (j + nv) % nv);
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

void flip_all(geom::SurfaceMesh& m) {
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

}  // namespace strata::test
