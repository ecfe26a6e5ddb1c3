#include "delaunay3_bruteforce.hpp"

#include <algorithm>

#include "strata/geom/predicates.hpp"

namespace strata::test {

std::vector<RankQuad> brute_delaunay3(const std::vector<RankedPoint3>& pts) {
  std::vector<RankQuad> out;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k)
        for (std::size_t l = k + 1; l < n; ++l) {
          const auto &a = pts[i], &b = pts[j], &c = pts[k], &d = pts[l];
          const int o = geom::orient3d(a.p, b.p, c.p, d.p);
          if (o == 0) continue;
          bool empty = true;
          for (std::size_t m = 0; m < n && empty; ++m) {
            if (m == i || m == j || m == k || m == l) continue;
            const int s = geom::insphere_sos(a.p, a.rank, b.p, b.rank, c.p, c.rank, d.p, d.rank,
                                             pts[m].p, pts[m].rank);
            if (s * o > 0) empty = false;
          }
          if (!empty) continue;
          RankQuad q{a.rank, b.rank, c.rank, d.rank};
          std::sort(q.begin(), q.end());
          out.push_back(q);
        }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::array<std::uint32_t, 3>> brute_delaunay2(const std::vector<geom::Point2>& p) {
  std::vector<std::array<std::uint32_t, 3>> out;
  const std::uint32_t n = static_cast<std::uint32_t>(p.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k) {
        const int o = geom::orient2d(p[i], p[j], p[k]);
        if (o == 0) continue;
        const std::uint32_t b = o > 0 ? j : k, c = o > 0 ? k : j;
        bool empty = true;
        for (std::uint32_t m = 0; m < n && empty; ++m) {
          if (m == i || m == j || m == k) continue;
          if (geom::incircle_sos(p[i], i, p[b], b, p[c], c, p[m], m) > 0) empty = false;
        }
        if (empty) out.push_back({i, b, c});
      }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace strata::test
