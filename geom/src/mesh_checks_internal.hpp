// Shared by the mesh_checks*.cpp files: argument validation.
#pragma once

#include "strata/geom/mesh.hpp"

namespace strata::geom::detail {

/// Throws MeshCheckError if a triangle refers to a vertex that does not exist.
void require_valid_indices(const SurfaceMesh& mesh);
/// Throws MeshCheckError if a vertex coordinate is outside the exactness range.
void require_exact_range(const SurfaceMesh& mesh);

}  // namespace strata::geom::detail
