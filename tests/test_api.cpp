// The application API (strata/strata.hpp): results keep the promises, errors say where,
// cancellation works, output does not depend on the thread count, and independent
// reconstructions run concurrently.
#include <atomic>
#include <cmath>
#include <string>
#include <thread>

#include "check.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/strata.hpp"

namespace {

strata::ContourStack prism() {
  strata::ContourStack s;
  const strata::Contour square{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}};
  s.sections.push_back({0.0, {square}});
  s.sections.push_back({2.5, {square}});
  return s;
}

bool same_mesh(const strata::SurfaceMesh& a, const strata::SurfaceMesh& b) {
  if (a.vertices.size() != b.vertices.size() || a.triangles != b.triangles) return false;
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    if (a.vertices[i] != b.vertices[i]) return false;
  return true;
}

}  // namespace

STRATA_TEST(a_single_section_reports_its_uncovered_region) {
  strata::ContourStack s = prism();
  s.sections.pop_back();
  const strata::Result r = strata::reconstruct(s);
  CHECK(r.surface.triangles.empty());
  CHECK(r.stats.uncovered_region_triangles >= 2);  // the square: at least two triangles
  CHECK_EQ(r.stats.nonmanifold_vertices, 0u);
}

STRATA_TEST(prism_is_closed_and_has_the_exact_volume) {
  const strata::Result r = strata::reconstruct(prism());
  const auto check = strata::geom::check_surface(r.surface);
  CHECK(check.passes());
  CHECK(std::fabs(check.volume - 250.0) < 1e-9);
  CHECK_EQ(r.stats.points, 8u);
  CHECK_EQ(r.stats.nonmanifold_vertices, 0u);
  CHECK_EQ(r.stats.uncovered_region_triangles, 0u);
  CHECK(!r.tets.tets.empty());
}

STRATA_TEST(invalid_input_names_section_and_contour) {
  strata::ContourStack s = prism();
  // A bow tie: the contour crosses itself.
  s.sections[1].contours.push_back({{{20, 0}, {30, 10}, {30, 0}, {20, 10}}});
  try {
    (void)strata::reconstruct(s);
    CHECK(false);
  } catch (const strata::Error& e) {
    CHECK(e.kind() == strata::Error::Kind::InvalidInput);
    CHECK_EQ(e.section(), 1u);
    CHECK_EQ(e.contour(), 1u);
    CHECK(std::string(e.what()).find("section 1") != std::string::npos);
  }
  strata::ContourStack unordered = prism();
  unordered.sections[1].z = -1.0;
  try {
    (void)strata::reconstruct(unordered);
    CHECK(false);
  } catch (const strata::Error& e) {
    CHECK(e.kind() == strata::Error::Kind::InvalidInput);
    CHECK_EQ(e.section(), 1u);
  }
}

STRATA_TEST(progress_is_monotone_and_cancels) {
  double last = -1.0;
  int calls = 0;
  bool monotone = true;
  strata::Options options;
  options.progress = [&](double f, const char*) {
    monotone = monotone && f >= last && f >= 0.0 && f <= 1.0;
    last = f;
    ++calls;
    return true;
  };
  (void)strata::reconstruct(prism(), options);
  CHECK(monotone);
  CHECK(calls >= 2);
  CHECK_EQ(last, 1.0);
  options.progress = [](double, const char*) { return false; };
  try {
    (void)strata::reconstruct(prism(), options);
    CHECK(false);
  } catch (const strata::Error& e) {
    CHECK(e.kind() == strata::Error::Kind::Cancelled);
  }
}

STRATA_TEST(cancel_in_the_middle_stops_at_once) {
  strata::phantoms::Options po;
  const strata::ContourStack stack = strata::phantoms::torus(po).stack;
  for (unsigned threads : {1u, 3u}) {
    int calls = 0;
    double last = 0.0;
    strata::Options options;
    options.threads = threads;
    options.progress = [&](double f, const char*) {
      last = f;
      return ++calls < 5;  // stop on the fifth report
    };
    try {
      (void)strata::reconstruct(stack, options);
      CHECK(false);
    } catch (const strata::Error& e) {
      CHECK(e.kind() == strata::Error::Kind::Cancelled);
    }
    CHECK_EQ(calls, 5);  // no report after the one that said stop
    CHECK(last < 0.5);
  }
}

STRATA_TEST(same_result_for_any_thread_count) {
  strata::phantoms::Options po;
  const strata::ContourStack stack = strata::phantoms::trouser(po).stack;
  strata::Options one, many;
  one.threads = 1;
  many.threads = 4;
  const strata::Result a = strata::reconstruct(stack, one);
  const strata::Result b = strata::reconstruct(stack, many);
  CHECK(same_mesh(a.surface, b.surface));
  CHECK(a.tets.tets == b.tets.tets);
}

STRATA_TEST(concurrent_reconstructions_agree) {
  strata::phantoms::Options po;
  const strata::ContourStack stack = strata::phantoms::torus(po).stack;
  const strata::Result reference = strata::reconstruct(stack);
  std::atomic<int> agree{0};
  std::thread workers[3];
  for (auto& w : workers)
    w = std::thread([&] {
      strata::Options o;
      o.threads = 1;
      if (same_mesh(strata::reconstruct(stack, o).surface, reference.surface)) ++agree;
    });
  for (auto& w : workers) w.join();
  CHECK_EQ(agree.load(), 3);
}

STRATA_TEST_MAIN()
