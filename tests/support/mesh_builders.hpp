// Small surface meshes built in code for the mesh tests: cubes, tori, triangle soups.
#pragma once

#include <cstdint>

#include "strata/geom/mesh.hpp"

namespace strata::test {

/// Axis-aligned cube [x, x+s] x [y, y+s] x [z, z+s], 8 vertices, 12 triangles,
/// counter-clockwise seen from outside.
geom::SurfaceMesh cube(double x = 0, double y = 0, double z = 0, double s = 1);

/// Appends `b` to `a` (b's indices shifted).
void append(geom::SurfaceMesh& a, const geom::SurfaceMesh& b);

/// Torus of radii R > r around the z axis, nu x nv quads split into triangles, outward.
geom::SurfaceMesh torus(double R, double r, int nu, int nv);

/// Reverses every triangle (inside out).
void flip_all(geom::SurfaceMesh& m);

}  // namespace strata::test
