#include "d2d_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <utility>

namespace strata::test {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<geom::Contour> trace(int extent, const std::function<bool(double, double)>& inside) {
  // Boundary unit edges with the pixel on their left, chained into cycles.
  std::map<std::pair<int, int>, std::pair<int, int>> next;
  const auto in = [&](int i, int j) { return inside(i + 0.5, j + 0.5); };
  for (int i = -extent; i <= extent; ++i) {
    for (int j = -extent; j <= extent; ++j) {
      if (!in(i, j)) continue;
      if (!in(i, j - 1)) next[{i, j}] = {i + 1, j};              // bottom, going +x
      if (!in(i + 1, j)) next[{i + 1, j}] = {i + 1, j + 1};      // right, going +y
      if (!in(i, j + 1)) next[{i + 1, j + 1}] = {i, j + 1};      // top, going -x
      if (!in(i - 1, j)) next[{i, j + 1}] = {i, j};              // left, going -y
    }
  }
  std::vector<geom::Contour> out;
  while (!next.empty()) {
    geom::Contour c;
    const auto start = next.begin()->first;
    auto at = start;
    bool closed = true;
    do {
      c.points.push_back({double(at.first), double(at.second)});
      const auto it = next.find(at);
      if (it == next.end()) {  // a corner pinch overwrote an edge: drop this cycle
        closed = false;
        break;
      }
      const auto to = it->second;
      next.erase(it);
      at = to;
    } while (at != start);
    if (closed) out.push_back(std::move(c));
  }
  return out;
}
}  // namespace

geom::Contour circle(double cx, double cy, double r, int n) {
  geom::Contour c;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    c.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return c;
}

geom::Contour star(double cx, double cy, double r_in, double r_out, int spikes, double tip_degrees,
                   int subdivide) {
  geom::Contour c;
  const double half = tip_degrees * kPi / 360;
  const double len = r_out - r_in;
  for (int k = 0; k < spikes; ++k) {
    const double a = 2 * kPi * k / spikes;
    const double ux = std::cos(a), uy = std::sin(a);  // radial
    const double vx = -uy, vy = ux;                    // tangential
    const double tx = cx + r_out * ux, ty = cy + r_out * uy;
    const double along = len * std::cos(half), across = len * std::sin(half);
    const double bx = tx - along * ux - across * vx, by = ty - along * uy - across * vy;
    c.points.push_back({bx, by});
    for (int s = 1; s <= subdivide; ++s) {
      const double f = std::ldexp(1.0, -s);  // fraction of the way from the tip
      c.points.push_back({tx + (bx - tx) * f, ty + (by - ty) * f});
    }
    c.points.push_back({tx, ty});
    c.points.push_back({tx - along * ux + across * vx, ty - along * uy + across * vy});
  }
  return c;
}

geom::Contour comb(int teeth, double w, double g, double h, double s) {
  geom::Contour c;
  const double total = teeth * w + (teeth - 1) * g;
  c.points.push_back({0, 0});
  c.points.push_back({total, 0});
  for (int k = teeth - 1; k >= 0; --k) {
    const double x0 = k * (w + g);
    c.points.push_back({x0 + w, s + h});
    c.points.push_back({x0, s + h});
    if (k > 0) {
      c.points.push_back({x0, s});
      c.points.push_back({x0 - g, s});
    }
  }
  return c;
}

std::vector<geom::Contour> traced_disk(int radius) {
  const double r2 = double(radius) * radius;
  return trace(radius + 2, [r2](double x, double y) { return x * x + y * y < r2; });
}

std::vector<geom::Contour> traced_annulus(int outer, int inner) {
  const double o2 = double(outer) * outer, i2 = double(inner) * inner;
  return trace(outer + 2, [o2, i2](double x, double y) {
    const double d = x * x + y * y;
    return d < o2 && d >= i2;
  });
}

geom::Contour reversed(geom::Contour c) {
  std::reverse(c.points.begin(), c.points.end());
  return c;
}

}  // namespace strata::test
