// The refined planes of every section, exactly as the reconstruction builds them before
// its repair (slab3d's refine_planes: steps (a)-(d)).
#include <vector>

#include "planes.hpp"  // slab3d/src: refine_planes
#include "strata/delaunay2d/plane.hpp"
#include "strata/io/svg.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::io {

std::vector<delaunay2d::PlaneTriangulation> refined_section_planes(const geom::ContourStack& stack,
                                                                   bool skeleton_points) {
  slab3d::ReconstructOptions options;
  options.skeleton_points = skeleton_points;
  options.threads = 1;
  slab3d::RefinedPlanes refined = slab3d::refine_planes(stack, options);
  std::vector<delaunay2d::PlaneTriangulation> planes;
  planes.reserve(refined.size());
  for (auto& p : refined) planes.push_back(std::move(*p));
  return planes;
}

}  // namespace strata::io
