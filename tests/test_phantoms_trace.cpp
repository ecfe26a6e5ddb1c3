// Marching squares (phantoms::trace_mask) on random and hand-made masks: the contours
// obey the input rules, their even-odd interior is exactly the set of inside pixel
// centres, and their number is what digital topology predicts (8-connected inside
// components plus 4-connected holes), counted here by an independent flood fill.
#include <cstdint>
#include <string>
#include <vector>

#include "check.hpp"
#include "phantom_rules.hpp"
#include "phantoms/phantoms.hpp"
#include "phantoms/support.hpp"

using namespace strata;

namespace {

struct Mask {
  int w, h;
  std::vector<std::uint8_t> px;
  bool at(int i, int j) const {
    return i >= 0 && j >= 0 && i < w && j < h && px[static_cast<std::size_t>(j * w + i)];
  }
};

// Components of inside pixels (8-connected) plus components of outside pixels
// (4-connected) that do not reach the border: each is bounded by exactly one contour.
std::size_t expected_contours(const Mask& m) {
  // Work on the mask padded by one outside pixel all round.
  const int W = m.w + 2, H = m.h + 2;
  std::vector<int> label(static_cast<std::size_t>(W * H), -1);
  auto inside = [&](int i, int j) { return m.at(i - 1, j - 1); };
  std::size_t count = 0;
  std::vector<std::pair<int, int>> stack;
  for (int j = 0; j < H; ++j) {
    for (int i = 0; i < W; ++i) {
      if (label[static_cast<std::size_t>(j * W + i)] >= 0) continue;
      const bool in = inside(i, j);
      const bool eight = in;
      bool touches_border = false;
      label[static_cast<std::size_t>(j * W + i)] = 1;
      stack.push_back({i, j});
      while (!stack.empty()) {
        auto [x, y] = stack.back();
        stack.pop_back();
        if (x == 0 || y == 0 || x == W - 1 || y == H - 1) touches_border = true;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
            const int u = x + dx, v = y + dy;
            if (u < 0 || v < 0 || u >= W || v >= H) continue;
            if (label[static_cast<std::size_t>(v * W + u)] >= 0 || inside(u, v) != in) continue;
            label[static_cast<std::size_t>(v * W + u)] = 1;
            stack.push_back({u, v});
          }
        }
      }
      if (in || !touches_border) ++count;
    }
  }
  return count;
}

void check_trace(const Mask& m, const char* what) {
  geom::ContourStack st;
  st.sections.push_back({0.0, phantoms::trace_mask(m.px, m.w, m.h)});
  const geom::Section& s = st.sections[0];
  const std::string why = test::check_stack_rules(st);
  if (!why.empty()) std::fprintf(stderr, "%s: %s\n", what, why.c_str());
  CHECK(why.empty());
  CHECK_EQ(s.contours.size(), expected_contours(m));
  // Even-odd interior = inside pixel centres (no centre lies on a contour).
  for (int j = -1; j <= m.h; ++j) {
    for (int i = -1; i <= m.w; ++i) {
      bool in = false;
      for (const auto& c : s.contours) {
        if (test::inside_polygon(c, {static_cast<double>(i), static_cast<double>(j)})) in = !in;
      }
      CHECK_EQ(in, m.at(i, j));
    }
  }
  // Every vertex is the midpoint between an inside and an outside pixel centre.
  for (const auto& c : s.contours) {
    for (const auto& v : c.points) {
      const bool half_x = v.x != std::floor(v.x);
      const int i = static_cast<int>(std::floor(v.x)), j = static_cast<int>(std::floor(v.y));
      CHECK(half_x ? m.at(i, j) != m.at(i + 1, j) : m.at(i, j) != m.at(i, j + 1));
    }
  }
}

}  // namespace

STRATA_TEST(random_masks_trace_to_valid_contours_with_the_right_topology) {
  phantoms::detail::Rng rng(2024);
  for (int trial = 0; trial < 60; ++trial) {
    Mask m;
    m.w = 1 + static_cast<int>(rng.next() % 23);
    m.h = 1 + static_cast<int>(rng.next() % 19);
    const double density = rng.uniform(0.1, 0.9);
    m.px.resize(static_cast<std::size_t>(m.w * m.h));
    for (auto& p : m.px) p = rng.unit() < density ? 1 : 0;
    check_trace(m, "random mask");
  }
}

STRATA_TEST(saddles_checkerboards_and_rings) {
  // Two diagonal pixels: one contour (diagonals connect).
  Mask diag{2, 2, {1, 0, 0, 1}};
  check_trace(diag, "diagonal");
  CHECK_EQ(phantoms::trace_mask(diag.px, 2, 2).size(), std::size_t{1});
  // A checkerboard: every cell a saddle, all one component.
  Mask board{9, 7, {}};
  for (int j = 0; j < 7; ++j) {
    for (int i = 0; i < 9; ++i) board.px.push_back((i + j) % 2 == 0);
  }
  check_trace(board, "checkerboard");
  // A ring with a pixel in its hole: outer boundary, hole, island.
  Mask ring{5, 5, {1, 1, 1, 1, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 1, 1, 1, 1}};
  check_trace(ring, "ring");
  CHECK_EQ(phantoms::trace_mask(ring.px, 5, 5).size(), std::size_t{3});
  // A single pixel: the diamond through the four edge midpoints, clockwise.
  const auto one = phantoms::trace_mask({1}, 1, 1);
  REQUIRE(one.size() == 1);
  CHECK_EQ(one[0].points.size(), std::size_t{4});
  CHECK_EQ(test::polygon_orientation(one[0]), -1);
  // Nothing inside: no contour. Full image: one rectangle-like contour.
  CHECK(phantoms::trace_mask(std::vector<std::uint8_t>(12, 0), 4, 3).empty());
  check_trace(Mask{4, 3, std::vector<std::uint8_t>(12, 1)}, "full");
}

STRATA_TEST(the_rule_checker_catches_each_violation) {
  using geom::Contour;
  auto stack = [](std::vector<Contour> cs, double z2 = 1.0) {
    geom::ContourStack st;
    st.sections.push_back({0.0, std::move(cs)});
    st.sections.push_back({z2, {}});
    return st;
  };
  const Contour outer{{{0, 0}, {0, 4}, {4, 4}, {4, 0}}};  // clockwise
  const Contour hole{{{1, 1}, {3, 1}, {3, 3}, {1, 3}}};   // counter-clockwise
  CHECK_EQ(test::check_stack_rules(stack({outer, hole})), std::string());
  CHECK(!test::check_stack_rules(stack({outer, hole}, 0.0)).empty());  // z not increasing
  CHECK(!test::check_stack_rules(stack({outer, Contour{{{1, 1}, {1, 3}, {3, 3}, {3, 1}}}})).empty());
  CHECK(!test::check_stack_rules(stack({Contour{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}}})).empty());
  CHECK(!test::check_stack_rules(stack({Contour{{{0, 0}, {1, 1}, {2, 2}}}})).empty());
  CHECK(!test::check_stack_rules(stack({Contour{{{0, 0}, {0, 1}, {0, 1}, {1, 0}}}})).empty());
  CHECK(!test::check_stack_rules(stack({Contour{{{0, 0}, {1, 1}, {0, 1}}}})).empty());  // ccw outer
  // Folding back along a line, a vertex on another contour's edge, a shared vertex.
  CHECK(!test::check_stack_rules(stack({Contour{{{0, 0}, {1, 1}, {2, 0}, {3, 0}, {1, 0}}}})).empty());
  CHECK_EQ(test::check_stack_rules(stack({Contour{{{0, 0}, {1, 1}, {2, 0}, {1, 0}}}})), std::string());
  CHECK(!test::check_stack_rules(stack({outer, Contour{{{4, 2}, {6, 3}, {6, 1}}}})).empty());
  CHECK(!test::check_stack_rules(stack({outer, Contour{{{4, 4}, {5, 6}, {6, 5}}}})).empty());
  CHECK(!test::check_stack_rules(stack({Contour{{{0, 0}, {0, 4}, {2, 2}, {4, 4}, {4, 0}, {2, 2}}}}))
             .empty());
  CHECK(!test::check_stack_rules(stack({Contour{{{0, 0}, {0, 1e300}, {1, 0}}}})).empty());
}

STRATA_TEST_MAIN()
