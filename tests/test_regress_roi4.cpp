// Issue 4, fidelity of the repair on dummy_ROI-4 (tests/data/regress/README.md): a thin
// pixel-traced ring of 3 sections that the repair makes a closed manifold. Its section copies
// once started from planes that kept the Steiner points of the rejected rounds of solve()
// (each adding defects), and took the copy requests of those rounds too: 3 copies and a
// volume 5 % above the trapezoid rule (8599 against 8185). From the best round's planes
// and requests it needs 2 copies and its volume is within 1 % of the trapezoid rule.
#include <cmath>
#include <cstdio>
#include <string>

#include "check.hpp"
#include "manifold_cases.hpp"
#include "phantom_rules.hpp"
#include "strata/io/cnt.hpp"
#include "strata/slab3d/checks.hpp"
#include "strata/slab3d/reconstruct.hpp"

using namespace strata;

STRATA_TEST(roi4_copies_start_from_the_best_round) {
  const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/dummy_ROI-4.cnt");
  const slab3d::Reconstruction r = strata::test::run_verified(d.stack, true, true);
  const slab3d::SurfaceReport rep = slab3d::check_surface(r.surface);
  CHECK(rep.ok());
  CHECK_EQ(r.stats.nonmanifold_vertices, std::size_t{0});
  CHECK_EQ(r.stats.uncovered_region_triangles, std::size_t{0});
  double volume = 0.0;
  for (const slab3d::SurfaceComponent& c : rep.components) volume += c.volume;
  const double trapezoid = test::trapezoid_sum(d.stack);
  const double error = std::fabs(volume - trapezoid) / trapezoid;
  std::fprintf(stderr, "ROI-4: volume %.3f, trapezoid rule %.3f (%.2f %%), %zu copies\n", volume, trapezoid,
               100 * error, r.stats.inserted_sections);
  // Tolerance 2 %: the trapezoid rule's own error on this ring (pixel steps, 3 sections)
  // is not known; the reconstruction of 2 copies is at 0.9 %, the one of 3 at 5.1 %.
  CHECK(error < 0.02);
  CHECK(r.stats.inserted_sections <= 2);
}

STRATA_TEST_MAIN()
