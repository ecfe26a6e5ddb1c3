// The per-plane stage with the refinements of delaunay2d (steps (a)-(d)).
#include <algorithm>
#include <array>
#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "parallel.hpp"
#include "plane_convert.hpp"
#include "planes.hpp"

namespace strata::slab3d {
namespace {

std::string located(const char* what, std::size_t section, const std::exception& e) {
  return std::string(what) + " in section " + std::to_string(section) + ": " + e.what();
}

// Runs f, steps (a)-(c) of section i, with delaunay2d's exceptions as InvalidInputError.
template <class F>
void refine_step(std::size_t i, F&& f) {
  try {
    f();
  } catch (const delaunay2d::DegenerateContourError& e) {
    throw InvalidInputError(located("degenerate contour", i, e), i, e.contour());
  } catch (const delaunay2d::RefinementError& e) {
    throw InvalidInputError(located("contours cross or touch", i, e), i, e.contour());
  } catch (const delaunay2d::CoordinateRangeError& e) {
    throw InvalidInputError(located("coordinate out of range", i, e), i);
  }
}

// Runs f, step (d) of section i, with delaunay2d's exception as InvalidInputError.
template <class F>
void skeleton_step(std::size_t i, F&& f) {
  try {
    f();
  } catch (const delaunay2d::RefinementError& e) {
    throw InvalidInputError(located("refinement failed", i, e), i, e.contour());
  }
}

// Step (d)'s inputs, the same rule for refine_planes and refine_plane_meshes (their
// outputs must agree). Plane p's external-skeleton segments for its neighbours, each
// clipped to that neighbour's box: into to_prev for the plane below (given prev_box),
// into to_next for the plane above (given next_box); one pass when both are asked for.
void neighbour_segments(const delaunay2d::PlaneTriangulation& p, const delaunay2d::Box* prev_box,
                        const delaunay2d::Box* next_box, std::vector<delaunay2d::Segment2>& to_prev,
                        std::vector<delaunay2d::Segment2>& to_next) {
  if (prev_box && next_box) {
    p.external_skeleton_segments(*prev_box, *next_box, to_prev, to_next);
  } else if (prev_box) {
    to_prev = p.external_skeleton_segments(*prev_box);
  } else if (next_box) {
    to_next = p.external_skeleton_segments(*next_box);
  }
}

// Plane i's step (d) input: the segments of the plane below (its to_next), then those of
// the plane above (its to_prev); either may be absent (first or last plane).
void skeleton_input(const std::vector<delaunay2d::Segment2>* below,
                    const std::vector<delaunay2d::Segment2>* above, std::vector<delaunay2d::Segment2>& out) {
  out.clear();
  if (below) out.insert(out.end(), below->begin(), below->end());
  if (above) out.insert(out.end(), above->begin(), above->end());
}

}  // namespace

PlaneMesh plane_mesh_from(const delaunay2d::PlaneTriangulation& plane, geom::Rank rank_base) {
  return detail::convert(plane.triangulation(), plane.z(), rank_base,
                 [&](delaunay2d::TriangleId t, std::uint32_t f, PlaneMesh& m) {
                   m.inside[f] = plane.is_inside(t) ? 1 : 0;
                   for (int j = 0; j < 3; ++j)
                     m.contour[3 * f + j] =
                         plane.edge_kind(t, (j + 2) % 3) == delaunay2d::EdgeKind::Contour;
                 });
}

RefinedPlanes refine_planes(const geom::ContourStack& stack, const ReconstructOptions& options,
                            ProgressMeter* meter) {
  using delaunay2d::PlaneTriangulation;
  const std::size_t n = stack.sections.size();
  const unsigned threads = resolve_threads(options.threads);
  RefinedPlanes planes(n);
  parallel_for(n, threads, [&](std::size_t i) {  // (a) Delaunay, (b) containment, (c) obtuse
    if (meter && meter->stopped()) return;
    refine_step(i, [&] { planes[i] = std::make_unique<PlaneTriangulation>(stack.sections[i]); });
    if (meter) meter->step("planes");
  });
  if (meter && meter->stopped()) return {};
  if (options.skeleton_points && n > 1) {  // (d) the neighbours' external skeletons
    // Plane i gets the segments of plane i - 1 then those of plane i + 1, each clipped to
    // the box of plane i; each plane computes its segments for both neighbours in one pass.
    const auto flat = [&](std::size_t i) { return planes[i]->triangulation().dimension() < 2; };
    std::vector<delaunay2d::Box> boxes(n);
    for (std::size_t i = 0; i < n; ++i) boxes[i] = planes[i]->bounding_box();
    std::vector<std::vector<delaunay2d::Segment2>> to_prev(n), to_next(n);
    parallel_for(n, threads, [&](std::size_t j) {
      if (flat(j)) return;
      const bool prev = j > 0 && !flat(j - 1);
      const bool next = j + 1 < n && !flat(j + 1);
      neighbour_segments(*planes[j], prev ? &boxes[j - 1] : nullptr, next ? &boxes[j + 1] : nullptr, to_prev[j],
                         to_next[j]);
    });
    std::vector<std::vector<delaunay2d::Segment2>> segments(n);
    parallel_for(n, threads, [&](std::size_t i) {
      if (flat(i)) return;
      skeleton_input(i > 0 ? &to_next[i - 1] : nullptr, i + 1 < n ? &to_prev[i + 1] : nullptr, segments[i]);
    });
    parallel_for(n, threads, [&](std::size_t i) {
      if (meter && meter->stopped()) return;
      if (!segments[i].empty()) skeleton_step(i, [&] { planes[i]->add_skeleton_points(segments[i]); });
      if (meter) meter->step("skeleton");
    });
    if (meter && meter->stopped()) return {};
  }
  return planes;
}

namespace {

// One worker's planes for refine_plane_meshes: plane j of a run lives in plane[j % 3]
// (with its segments for its neighbours), reassigned plane after plane.
struct PlaneWindow {
  std::array<std::unique_ptr<delaunay2d::PlaneTriangulation>, 3> plane;
  std::array<std::vector<delaunay2d::Segment2>, 3> to_prev;  // clipped to the box of j - 1
  std::array<std::vector<delaunay2d::Segment2>, 3> to_next;  // clipped to the box of j + 1
  std::vector<delaunay2d::Segment2> segments;                 // step (d)'s input
  std::vector<delaunay2d::Box> box;                           // per plane of the run
  std::vector<std::uint8_t> flat;                             // per plane of the run
};

// The first failure of a run in steps (a)-(c) and in the rest (lowest section first).
struct RunErrors {
  std::exception_ptr refine;
  std::exception_ptr skeleton;
};

}  // namespace

PlaneMeshes refine_plane_meshes(const geom::ContourStack& stack, const ReconstructOptions& options,
                                ProgressMeter* meter) {
  using delaunay2d::PlaneTriangulation;
  const std::size_t n = stack.sections.size();
  const unsigned threads = resolve_threads(options.threads);
  const bool skeleton = options.skeleton_points && n > 1;
  PlaneMeshes out;
  out.meshes.resize(n);
  out.stats.resize(n);
  // Runs of consecutive sections. Each run also triangulates the sections just outside it
  // (their skeletons reach into it), so a run per thread, a few more for the balance
  // where there are many sections.
  const std::size_t runs =
      n == 0 ? 0
      : threads <= 1
          ? 1
          : std::min<std::size_t>(n, std::max<std::size_t>(threads, std::min<std::size_t>(
                                                                         4 * std::size_t{threads}, n / 16)));
  std::vector<PlaneWindow> windows(std::min<std::size_t>(threads, std::max<std::size_t>(runs, 1)));
  std::vector<RunErrors> errors(runs);
  parallel_for_workers(runs, threads, [&](std::size_t r, std::size_t worker) {
    PlaneWindow& win = windows[worker];
    RunErrors& err = errors[r];
    const std::size_t lo = n * r / runs;
    const std::size_t hi = n * (r + 1) / runs;
    const std::size_t first = skeleton && lo > 0 ? lo - 1 : lo;  // planes built: [first, last)
    const std::size_t last = skeleton ? std::min(hi + 1, n) : hi;
    const auto own = [&](std::size_t j) { return j >= lo && j < hi; };
    const auto plane = [&](std::size_t j) -> PlaneTriangulation& {
      std::unique_ptr<PlaneTriangulation>& p = win.plane[j % 3];
      if (!p) p = std::make_unique<PlaneTriangulation>(std::vector<geom::Contour>{}, 0.0);
      return *p;
    };
    win.box.assign(last - first, delaunay2d::Box{});
    win.flat.assign(last - first, 0);
    const auto flat = [&](std::size_t j) { return win.flat[j - first] != 0; };
    const auto box = [&](std::size_t j) { return win.box[j - first]; };
    // Plane k's segments for its neighbours in the run (after its (c), before its (d)).
    const auto segments_of = [&](std::size_t k) {
      std::vector<delaunay2d::Segment2>& prev = win.to_prev[k % 3];
      std::vector<delaunay2d::Segment2>& next = win.to_next[k % 3];
      prev.clear();
      next.clear();
      if (flat(k)) return;
      // (Only for the planes of this run: the others are finished by their own run.)
      const bool want_prev = k > 0 && own(k - 1) && !flat(k - 1);
      const bool want_next = k + 1 < n && own(k + 1) && !flat(k + 1);
      const delaunay2d::Box prev_box = want_prev ? box(k - 1) : delaunay2d::Box{};
      const delaunay2d::Box next_box = want_next ? box(k + 1) : delaunay2d::Box{};
      neighbour_segments(plane(k), want_prev ? &prev_box : nullptr, want_next ? &next_box : nullptr, prev, next);
    };
    // Plane i's (d) (if asked for), then its mesh and stats.
    const auto finish = [&](std::size_t i) {
      PlaneTriangulation& p = plane(i);
      if (skeleton) {
        if (!flat(i)) {
          std::vector<delaunay2d::Segment2>& s = win.segments;
          skeleton_input(i > 0 ? &win.to_next[(i - 1) % 3] : nullptr, i + 1 < n ? &win.to_prev[(i + 1) % 3] : nullptr,
                         s);
          if (!s.empty()) {
            try {
              skeleton_step(i, [&] { p.add_skeleton_points(s); });
            } catch (...) {
              if (!err.skeleton) err.skeleton = std::current_exception();
              // A plane whose (d) failed is half refined (its classification no longer
              // matches its triangles): it is not converted (the call throws).
              if (meter) meter->step("skeleton");
              return;
            }
          }
        }
        if (meter) meter->step("skeleton");
      }
      out.stats[i] = p.stats();
      out.meshes[i] = plane_mesh_from(p, section_rank_base(static_cast<std::uint32_t>(i)));
    };
    // Step j builds plane j, then the segments of plane j - 1 (the box of plane j is
    // known), then finishes plane j - 2 (its neighbours' segments are known).
    const std::size_t steps = last + (skeleton ? 2 : 0);
    for (std::size_t j = first; j < steps; ++j) {
      if (meter && meter->stopped()) return;
      if (j < last) {
        try {
          const geom::Section& section = stack.sections[j];
          refine_step(j, [&] { plane(j).assign(section.contours, section.z); });
        } catch (...) {
          if (own(j)) err.refine = std::current_exception();  // (else its own run reports it)
          return;
        }
        win.box[j - first] = plane(j).bounding_box();
        win.flat[j - first] = plane(j).triangulation().dimension() < 2 ? 1 : 0;
        if (own(j) && meter) meter->step("planes");
        if (!skeleton) {
          finish(j);
          continue;
        }
      }
      try {
        if (j >= first + 1 && j - 1 < last) segments_of(j - 1);
        if (j >= first + 2 && own(j - 2)) finish(j - 2);
      } catch (...) {
        if (!err.skeleton) err.skeleton = std::current_exception();
      }
    }
  });
  // As refine_planes: the lowest failing section of steps (a)-(c), else of the rest.
  for (const RunErrors& e : errors)
    if (e.refine) std::rethrow_exception(e.refine);
  for (const RunErrors& e : errors)
    if (e.skeleton) std::rethrow_exception(e.skeleton);
  if (meter && meter->stopped()) return {};
  return out;
}

std::vector<PlaneMesh> plane_meshes(const RefinedPlanes& planes, unsigned threads) {
  std::vector<PlaneMesh> meshes(planes.size());
  parallel_for(planes.size(), threads, [&](std::size_t i) {
    meshes[i] = plane_mesh_from(*planes[i], section_rank_base(static_cast<std::uint32_t>(i)));
  });
  return meshes;
}

void add_plane_statistics(const delaunay2d::PlaneStats& s, Statistics& stats) {
  stats.contours += s.contours;
  stats.points += s.contour_vertices;
  stats.added_containment += s.added_containment;
  stats.added_obtuse += s.added_obtuse;
  stats.added_skeleton += s.added_skeleton;
  stats.added_steiner += s.added_steiner;
}

std::vector<PlaneMesh> triangulate_planes(const geom::ContourStack& stack,
                                          const ReconstructOptions& options, Statistics& stats,
                                          ProgressMeter* meter) {
  PlaneMeshes planes = refine_plane_meshes(stack, options, meter);
  if (planes.meshes.empty() || (meter && meter->stopped())) return {};
  for (const delaunay2d::PlaneStats& s : planes.stats) add_plane_statistics(s, stats);
  return std::move(planes.meshes);
}

}  // namespace strata::slab3d
