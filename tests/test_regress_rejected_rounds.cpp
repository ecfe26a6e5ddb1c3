// Issue 4, the copy requests of rejected Steiner rounds (tests/data/regress/README.md,
// "rejected rounds"). solve() keeps the planes and copy requests of its best round; where
// that round asked for no copy at all (each of its defects got Steiner points, which did not
// lower the defects), it passes on the copies the later, rejected rounds asked for, and the
// planes they copy keep those rounds' points. Both inputs keep every promise in the one
// pass of step 2 only with that rule (without it, the first keeps 2 non-manifold vertices and
// the second 1; with the copies passed on but without the points kept, the second keeps 1).
#include <cstdio>
#include <string>
#include <vector>

#include "check.hpp"
#include "manifold_cases.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/io/cnt.hpp"
#include "strata/slab3d/checks.hpp"
#include "strata/slab3d/reconstruct.hpp"

using namespace strata;

namespace {

slab3d::Reconstruction run(const char* file) {
  const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/" + file);
  // Both come from odd-sized fuzz inputs: skeleton points off (fuzz_reconstruct's rule).
  const slab3d::Reconstruction r = test::run_verified(d.stack, false, true);
  const std::vector<std::string> problems = slab3d::check_reconstruction(r);
  for (std::size_t i = 0; i < problems.size() && i < 4; ++i) std::fprintf(stderr, "  %s\n", problems[i].c_str());
  std::fprintf(stderr, "%s: %zu non-manifold vertices, %zu uncovered triangles, %zu copies\n", file,
               r.stats.nonmanifold_vertices, r.stats.uncovered_region_triangles, r.stats.inserted_sections);
  CHECK(problems.empty());
  CHECK_EQ(r.stats.nonmanifold_vertices, std::size_t{0});
  CHECK_EQ(r.stats.uncovered_region_triangles, std::size_t{0});
  CHECK(geom::check_surface(r.surface).passes());
  return r;
}

}  // namespace

// rnd r439: the best round (0) asks for a copy above section 1 (the rejected rounds 1-3 also
// ask above and below section 2: not passed on, the best round asked for a copy). The best
// round of that copy pass asks for none, and its rejected round 1 asks for a copy above
// input section 2: passed on, that second copy leaves no defect. The former second pass
// (every round's points and requests, from step 1 again) made 3 copies.
STRATA_TEST(rejected_round_copies_pass_on_where_the_best_round_asks_none) {
  const slab3d::Reconstruction r = run("rejected_round_copies_r439.cnt");
  CHECK(r.stats.inserted_sections <= 2);
}

// rnd3 e0136: after the first copies the best round asks for none; the rejected rounds ask
// for copies above and below the copy of section 1. Copies of that plane as the best round
// had it keep a defect; copies of it with the rejected rounds' Steiner points (the defects
// those requests were made at are at those points) leave none.
STRATA_TEST(passed_on_copies_keep_the_rounds_points) {
  const slab3d::Reconstruction r = run("rejected_round_points_e0136.cnt");
  CHECK(r.stats.inserted_sections <= 4);
}

STRATA_TEST_MAIN()
