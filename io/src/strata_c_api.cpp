// The C API (strata/strata.h) over the C++ API (strata/strata.hpp). No exception leaves
// this file: each is caught and turned into a status and a thread-local message.
#include "strata/strata.h"

#include <exception>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "strata/io/version.hpp"
#include "strata/strata.hpp"

struct strata_contours {
  strata::ContourStack stack;
};

struct strata_result {
  std::vector<double> vertices;
  std::vector<std::uint32_t> triangles;
  std::vector<double> tet_vertices;
  std::vector<std::uint32_t> tets;
  std::size_t input_points = 0;
  std::size_t added_points = 0;
  std::size_t defects = 0;
};

namespace {

thread_local std::string last_error;

strata_status fail(strata_status status, const std::string& message) {
  last_error = message;
  return status;
}

// Runs f, translating every exception into a status.
template <class F>
strata_status guarded(F&& f) {
  try {
    return f();
  } catch (const strata::Error& e) {
    switch (e.kind()) {
      case strata::Error::Kind::InvalidInput:
        return fail(STRATA_INVALID_INPUT, e.what());
      case strata::Error::Kind::Cancelled:
        return fail(STRATA_CANCELLED, e.what());
      case strata::Error::Kind::Internal:
        break;
    }
    return fail(STRATA_INTERNAL_ERROR, e.what());
  } catch (const std::bad_alloc&) {
    return fail(STRATA_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return fail(STRATA_INTERNAL_ERROR, std::string("internal error: ") + e.what());
  } catch (...) {
    return fail(STRATA_INTERNAL_ERROR, "internal error: unknown exception");
  }
}

void flatten(const std::vector<strata::Point3>& points, std::vector<double>& out) {
  out.reserve(points.size() * 3);
  for (const auto& p : points) {
    out.push_back(p.x);
    out.push_back(p.y);
    out.push_back(p.z);
  }
}

}  // namespace

extern "C" {

const char* strata_version(void) { return strata::version(); }

const char* strata_last_error(void) { return last_error.c_str(); }

strata_contours* strata_contours_create(void) {
  return new (std::nothrow) strata_contours();
}

void strata_contours_destroy(strata_contours* contours) { delete contours; }

strata_status strata_contours_add_section(strata_contours* contours, double z) {
  if (contours == nullptr) return fail(STRATA_INVALID_ARGUMENT, "strata_contours_add_section: NULL handle");
  return guarded([&] {
    strata::Section section;
    section.z = z;
    contours->stack.sections.push_back(std::move(section));
    return STRATA_OK;
  });
}

strata_status strata_contours_add_contour(strata_contours* contours, const double* xy, size_t n) {
  if (contours == nullptr) return fail(STRATA_INVALID_ARGUMENT, "strata_contours_add_contour: NULL handle");
  if (xy == nullptr && n > 0) return fail(STRATA_INVALID_ARGUMENT, "strata_contours_add_contour: NULL points");
  if (contours->stack.sections.empty())
    return fail(STRATA_INVALID_ARGUMENT,
                "strata_contours_add_contour: no section yet (call strata_contours_add_section first)");
  return guarded([&] {
    strata::Contour contour;
    contour.points.reserve(n);
    for (size_t i = 0; i < n; ++i) contour.points.push_back({xy[2 * i], xy[2 * i + 1]});
    contours->stack.sections.back().contours.push_back(std::move(contour));
    return STRATA_OK;
  });
}

strata_status strata_contours_read_cnt(const char* path, strata_contours** out) {
  if (path == nullptr || out == nullptr)
    return fail(STRATA_INVALID_ARGUMENT, "strata_contours_read_cnt: NULL argument");
  *out = nullptr;
  return guarded([&] {
    auto handle = std::make_unique<strata_contours>();
    handle->stack = strata::read_cnt_file(path);
    *out = handle.release();
    return STRATA_OK;
  });
}

void strata_options_init(strata_options* options) {
  if (options == nullptr) return;
  options->threads = 0;
  options->internal_points = 1;
  options->tetrahedra = 1;
  options->progress = nullptr;
  options->user_data = nullptr;
}

strata_status strata_reconstruct(const strata_contours* contours, const strata_options* options,
                                 strata_result** out) {
  if (contours == nullptr || out == nullptr)
    return fail(STRATA_INVALID_ARGUMENT, "strata_reconstruct: NULL argument");
  *out = nullptr;
  strata_options defaults;
  strata_options_init(&defaults);
  const strata_options& o = options != nullptr ? *options : defaults;
  return guarded([&] {
    strata::Options cpp;
    cpp.threads = o.threads;
    cpp.internal_points = o.internal_points != 0;
    cpp.tetrahedra = o.tetrahedra != 0;
    if (o.progress != nullptr) {
      strata_progress_fn fn = o.progress;
      void* user = o.user_data;
      cpp.progress = [fn, user](double fraction, const char* stage) {
        return fn(fraction, stage, user) == 0;
      };
    }
    strata::Result r = strata::reconstruct(contours->stack, cpp);
    auto result = std::make_unique<strata_result>();
    flatten(r.surface.vertices, result->vertices);
    result->triangles.reserve(r.surface.triangles.size() * 3);
    for (const auto& t : r.surface.triangles) result->triangles.insert(result->triangles.end(), t.begin(), t.end());
    flatten(r.tets.vertices, result->tet_vertices);
    result->tets.reserve(r.tets.tets.size() * 4);
    for (const auto& t : r.tets.tets) result->tets.insert(result->tets.end(), t.begin(), t.end());
    result->input_points = r.stats.points;
    result->defects = r.stats.nonmanifold_vertices + r.stats.uncovered_region_triangles;
    result->added_points = r.stats.added_containment + r.stats.added_obtuse + r.stats.added_internal +
                            r.stats.added_steiner;
    *out = result.release();
    return STRATA_OK;
  });
}

void strata_result_destroy(strata_result* result) { delete result; }

size_t strata_result_vertex_count(const strata_result* r) { return r ? r->vertices.size() / 3 : 0; }
const double* strata_result_vertices(const strata_result* r) { return r ? r->vertices.data() : nullptr; }
size_t strata_result_triangle_count(const strata_result* r) { return r ? r->triangles.size() / 3 : 0; }
const uint32_t* strata_result_triangles(const strata_result* r) { return r ? r->triangles.data() : nullptr; }
size_t strata_result_tet_vertex_count(const strata_result* r) { return r ? r->tet_vertices.size() / 3 : 0; }
const double* strata_result_tet_vertices(const strata_result* r) { return r ? r->tet_vertices.data() : nullptr; }
size_t strata_result_tet_count(const strata_result* r) { return r ? r->tets.size() / 4 : 0; }
const uint32_t* strata_result_tets(const strata_result* r) { return r ? r->tets.data() : nullptr; }
size_t strata_result_input_points(const strata_result* r) { return r ? r->input_points : 0; }
size_t strata_result_added_points(const strata_result* r) { return r ? r->added_points : 0; }
size_t strata_result_defects(const strata_result* r) { return r ? r->defects : 0; }

}  // extern "C"
