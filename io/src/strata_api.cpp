// The application API (strata/strata.hpp): validation (io) and reconstruction (slab3d)
// behind one call, with errors mapped to strata::Error.
#include "strata/strata.hpp"

#include <chrono>
#include <exception>
#include <new>

#include "strata/io/cnt.hpp"
#include "strata/io/input_error.hpp"
#include "strata/io/validate.hpp"
#include "strata/io/version.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata {

namespace {

// Calls the user's progress callback; throws Error(Cancelled) when it says stop.
class Progress {
 public:
  explicit Progress(const ProgressCallback& callback) : callback_(callback) {}
  void operator()(double fraction, const char* stage) const {
    if (!callback_) return;
    bool go_on = true;
    try {
      go_on = callback_(fraction, stage);
    } catch (...) {
      throw Error(Error::Kind::Cancelled, "the progress callback threw an exception");
    }
    if (!go_on) throw Error(Error::Kind::Cancelled, "reconstruction cancelled by the progress callback");
  }

 private:
  const ProgressCallback& callback_;
};

}  // namespace

Result reconstruct(const ContourStack& contours, const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  const Progress progress(options.progress);
  progress(0.0, "validate");

  ContourStack stack = contours;  // validate() repairs repeated vertices in place
  io::Validation validation;
  try {
    validation = io::validate(stack);
  } catch (const io::InputError& e) {
    throw Error(Error::Kind::InvalidInput, e.what(), e.section(), e.contour());
  }
  progress(0.05, "planes");

  slab3d::ReconstructOptions o;
  o.threads = options.threads;
  o.skeleton_points = options.internal_points;
  o.keep_tets = options.tetrahedra;
  if (options.progress) {
    // The reconstruction's own fractions, mapped after validation's share.
    o.progress = [&options](double fraction, const char* stage) {
      return options.progress(0.05 + 0.95 * fraction, stage);
    };
  }
  slab3d::Reconstruction r;
  try {
    r = slab3d::reconstruct(stack, o);
  } catch (const slab3d::Cancelled& e) {
    throw Error(Error::Kind::Cancelled, e.what());
  } catch (const slab3d::InvalidInputError& e) {
    throw Error(Error::Kind::InvalidInput, e.what(), e.section(), e.contour());
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(Error::Kind::Internal, std::string("internal error: ") + e.what());
  }
  if (!options.progress) progress(1.0, "done");

  Result result;
  result.surface = std::move(r.surface);
  result.tets = std::move(r.tets);
  Statistics& s = result.stats;
  const slab3d::Statistics& t = r.stats;
  s.sections = t.sections;
  s.contours = t.contours;
  s.points = t.points;
  s.added_containment = t.added_containment;
  s.added_obtuse = t.added_obtuse;
  s.added_internal = t.added_skeleton;
  s.added_steiner = t.added_steiner;
  s.tets_t1 = t.tets_graph.t1;
  s.tets_t2 = t.tets_graph.t2;
  s.tets_t12 = t.tets_graph.t12;
  s.tets_kept = t.tets_kept.total();
  s.surface_triangles = t.surface_triangles;
  s.nonmanifold_vertices = t.nonmanifold_vertices;
  s.uncovered_region_triangles = t.uncovered_region_triangles;
  for (const io::InputWarning& w : validation.warnings) s.warnings.push_back(w.text());
  s.seconds_total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

ContourStack read_cnt_file(const std::string& path) {
  try {
    return io::read_cnt(path).stack;
  } catch (const io::InputError& e) {
    throw Error(Error::Kind::InvalidInput, e.what(), e.section(), e.contour());
  }
}

}  // namespace strata
