#include "d2d_brute.hpp"

#include <algorithm>

#include "strata/geom/predicates.hpp"

namespace strata::test {

IdTriangle canonical(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

std::set<IdTriangle> triangle_set(const delaunay2d::Triangulation& t) {
  std::set<IdTriangle> out;
  for (delaunay2d::TriangleId i = 0; i < t.triangle_count(); ++i) {
    if (t.is_infinite(i)) continue;
    const auto& v = t.triangle(i).v;
    out.insert(canonical(v[0], v[1], v[2]));
  }
  return out;
}

std::set<IdTriangle> brute_force_delaunay(const std::vector<geom::Point2>& p) {
  std::set<IdTriangle> out;
  const std::uint32_t n = static_cast<std::uint32_t>(p.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = i + 1; j < n; ++j) {
      for (std::uint32_t k = j + 1; k < n; ++k) {
        const int o = geom::orient2d(p[i], p[j], p[k]);
        if (o == 0) continue;
        const std::uint32_t a = i;
        const std::uint32_t b = o > 0 ? j : k;
        const std::uint32_t c = o > 0 ? k : j;
        bool empty = true;
        for (std::uint32_t l = 0; l < n && empty; ++l) {
          if (l == a || l == b || l == c) continue;
          if (geom::incircle_sos(p[a], a, p[b], b, p[c], c, p[l], l) > 0) empty = false;
        }
        if (empty) out.insert(canonical(a, b, c));
      }
    }
  }
  return out;
}

std::set<std::array<std::array<double, 2>, 3>> point_triangle_set(
    const delaunay2d::Triangulation& t) {
  std::set<std::array<std::array<double, 2>, 3>> out;
  for (delaunay2d::TriangleId i = 0; i < t.triangle_count(); ++i) {
    if (t.is_infinite(i)) continue;
    std::array<std::array<double, 2>, 3> tri;
    for (int k = 0; k < 3; ++k) {
      const geom::Point2& q = t.point(t.triangle(i).v[k]);
      tri[k] = {q.x, q.y};
    }
    // Rotate so the lexicographically smallest point is first (keeps orientation).
    const auto m = std::min_element(tri.begin(), tri.end()) - tri.begin();
    std::rotate(tri.begin(), tri.begin() + m, tri.end());
    out.insert(tri);
  }
  return out;
}

namespace {

// Integer points on circles centred at the origin (x^2 + y^2 = r^2).
std::vector<geom::Point2> ring(int r) {
  std::vector<geom::Point2> out;
  for (int x = -r; x <= r; ++x) {
    for (int y = -r; y <= r; ++y) {
      if (x * x + y * y == r * r) out.push_back({double(x), double(y)});
    }
  }
  return out;
}

}  // namespace

std::vector<geom::Point2> degenerate_points(int kind, int size, Rng& rng) {
  std::vector<geom::Point2> out;
  const int n = std::max(size, 1);
  switch (kind) {
    case 0: {  // random small integers: many collinear and cocircular quadruples
      const int range = 2 + static_cast<int>(rng.below(6));
      for (int i = 0; i < n; ++i) {
        out.push_back({double(rng.below(range)), double(rng.below(range))});
      }
      break;
    }
    case 1: {  // a full grid, shuffled
      const int w = 1 + static_cast<int>(rng.below(5));
      const int h = 1 + static_cast<int>(rng.below(5));
      for (int x = 0; x < w; ++x) {
        for (int y = 0; y < h; ++y) out.push_back({double(x), double(y)});
      }
      break;
    }
    case 2: {  // cocircular rings, with and without centre, shuffled
      const int radii[3] = {5, 25, 65};
      out = ring(radii[rng.below(3)]);
      if (rng.below(2)) out.push_back({0, 0});
      if (out.size() > 28) out.resize(28);
      break;
    }
    case 3: {  // collinear run plus a few points off the line
      const int dx = 1 + static_cast<int>(rng.below(3));
      const int dy = static_cast<int>(rng.below(3));
      for (int i = 0; i < n; ++i) out.push_back({double(i * dx), double(i * dy)});
      const int extra = static_cast<int>(rng.below(4));
      for (int i = 0; i < extra; ++i) {
        out.push_back({double(rng.below(n * dx + 1)), double(rng.below(n * dy + 3)) - 1});
      }
      break;
    }
    case 4: {  // all collinear
      for (int i = 0; i < n; ++i) out.push_back({double(rng.below(50)), double(rng.below(50))});
      for (auto& p : out) p.y = p.x * 2 - 3;
      break;
    }
    case 5: {  // random doubles with exact duplicates
      for (int i = 0; i < n; ++i) out.push_back({rng.unit(), rng.unit()});
      const int dups = n / 3;
      for (int i = 0; i < dups; ++i) out.push_back(out[rng.below(out.size())]);
      break;
    }
    default: {  // grid plus ring points plus duplicates
      for (int x = -2; x <= 2; ++x) {
        for (int y = -2; y <= 2; ++y) {
          if (rng.below(3) == 0) out.push_back({double(x * 5), double(y * 5)});
        }
      }
      for (const auto& p : ring(5)) {
        if (rng.below(2)) out.push_back(p);
      }
      if (!out.empty()) out.push_back(out[rng.below(out.size())]);
      break;
    }
  }
  // Shuffle (Fisher-Yates with the portable generator).
  for (std::size_t i = out.size(); i > 1; --i) std::swap(out[i - 1], out[rng.below(i)]);
  return out;
}

}  // namespace strata::test
