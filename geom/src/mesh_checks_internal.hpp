// Shared by the mesh_checks*.cpp files: argument validation, and the checks of
// check_surface() without the argument validation it has done once already.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "strata/geom/mesh.hpp"

namespace strata::geom::detail {

/// Throws MeshCheckError if a triangle refers to a vertex that does not exist.
void require_valid_indices(const SurfaceMesh& mesh);
/// Throws MeshCheckError if a vertex coordinate is outside the exactness range.
void require_exact_range(const SurfaceMesh& mesh);

/// The measures of check_surface(): the exact sign of the signed volume, the volume and
/// the area (the values signed_volume_sign(), signed_volume() and surface_area() return),
/// in one pass. Precondition: valid indices and coordinates in the exactness range.
struct VolumeArea {
  int sign = 0;
  double volume = 0.0;
  double area = 0.0;
};
VolumeArea volume_and_area_checked(const SurfaceMesh& mesh);

/// self_intersections() for a mesh known to have valid indices and coordinates in the
/// exactness range.
std::vector<std::pair<std::uint32_t, std::uint32_t>> self_intersections_checked(
    const SurfaceMesh& mesh, std::size_t max_pairs);

}  // namespace strata::geom::detail
