// Shared pieces of the phantom library: point allocation, prism volume, the .cnt text
// writer and the table of named generators.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <ostream>
#include <stdexcept>
#include <string>

#include "phantoms/phantoms.hpp"
#include "phantoms/support.hpp"

namespace strata::phantoms {

namespace detail {

std::vector<int> allocate(long long total, const std::vector<double>& weights, int minimum) {
  const std::size_t n = weights.size();
  std::vector<int> out(n, minimum);
  if (n == 0) return out;
  const long long spare = total - static_cast<long long>(minimum) * static_cast<long long>(n);
  if (spare < 0) throw std::invalid_argument("strata::phantoms: too few points for the contours");
  const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
  std::vector<double> frac(n, 0.0);
  long long given = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double share = static_cast<double>(spare) * weights[i] / sum;
    const long long whole = static_cast<long long>(share);
    out[i] += static_cast<int>(whole);
    given += whole;
    frac[i] = share - static_cast<double>(whole);
  }
  // Hand out what rounding down left over, largest fraction first, ties to the lower
  // index (a stable order, so the result is deterministic).
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return frac[a] > frac[b]; });
  long long left = spare - given;
  for (std::size_t k = 0; left > 0; k = (k + 1) % n, --left) ++out[order[k]];
  while (left < 0) {  // cannot happen with exact arithmetic; guards against rounding up
    auto it = std::max_element(out.begin(), out.end());
    --*it;
    ++left;
  }
  return out;
}

}  // namespace detail

double prism_volume(const geom::ContourStack& stack) {
  const auto& s = stack.sections;
  const std::size_t n = s.size();
  if (n < 2) return 0.0;
  double volume = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double w = 0.0;
    if (i == 0) {
      w = s[1].z - s[0].z;
    } else if (i + 1 == n) {
      w = s[n - 1].z - s[n - 2].z;
    } else {
      w = 0.5 * (s[i + 1].z - s[i - 1].z);
    }
    double twice_area = 0.0;
    for (const auto& c : s[i].contours) twice_area -= detail::twice_signed_area(c);
    volume += 0.5 * twice_area * w;
  }
  return volume;
}

namespace {

Phantom scale_entry(const Options& options) {
  detail::require(options.points >= 100, "scale needs --points (total vertices) >= 100");
  return scale(static_cast<std::uint64_t>(options.points), options.seed);
}

}  // namespace

const std::vector<Generator>& generators() {
  static const std::vector<Generator> list = {
      {"sphere", "ball of radius 50", &sphere},
      {"ellipsoid", "sheared, turned ellipsoid 60 x 40 x 30", &ellipsoid},
      {"cylinder", "upright cylinder, radius 40, height 100", &cylinder},
      {"sheared_cylinder", "the cylinder sheared by x += 0.6 z, y += 0.2 z", &sheared_cylinder},
      {"torus", "torus lying flat (annuli), radii 50 and 20", &torus},
      {"spindle_torus", "apple-shaped spindle torus: rings at top and bottom, discs between",
       &spindle_torus},
      {"merging_spheres", "two overlapping balls: 2 -> 1 -> 2 contours", &merging_spheres},
      {"trouser", "three legs parting: 1 -> 2 -> 3 contours", &trouser},
      {"hollow_sphere", "ball with a cavity (annuli in the middle)", &hollow_sphere},
      {"nested_spheres", "hollow ball with a ball in its cavity (3 deep)", &nested_spheres},
      {"islands", "ellipsoid with five small balls appearing and vanishing", &islands},
      {"pelvis", "paper-sized stand-in: 23 sections, 84 contours, 2059 points", &pelvis},
      {"knee", "paper-sized stand-in: 42 sections, 106 contours, 2028 points", &knee},
      {"heart", "paper-sized stand-in: 29 sections, 58 contours, 1222 points", &heart},
      {"head", "paper-sized stand-in: 17 sections, 25 contours, 856 points", &head},
      {"pixel_torus", "torus rasterized and traced by marching squares", &pixel_torus},
      {"pixel_spheres", "merging balls rasterized and traced", &pixel_spheres},
      {"pixel_organ", "organ-like blob with cavity and island, rasterized", &pixel_organ},
      {"scale", "organ-like tubes with exactly --points vertices in all", &scale_entry},
  };
  return list;
}

const Generator* find_generator(const std::string& name) {
  for (const auto& g : generators()) {
    if (name == g.name) return &g;
  }
  return nullptr;
}

}  // namespace strata::phantoms
