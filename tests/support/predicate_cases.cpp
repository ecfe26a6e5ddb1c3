#include "predicate_cases.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace strata::test::cases {

using geom::Point2;
using geom::Point3;

double scale() {
  if (const char* env = std::getenv("STRATA_PREDICATE_CASES")) {
    const double v = std::atof(env);
    if (v > 0.0) return v;
  }
#ifdef NDEBUG
  return 1.0;
#else
  return 1.0 / 16.0;
#endif
}

std::size_t count(std::size_t full) {
  const double n = static_cast<double>(full) * scale();
  return n < 1.0 ? 1 : static_cast<std::size_t>(n);
}

const char* name(Family2 f) {
  switch (f) {
    case Family2::uniform: return "uniform";
    case Family2::wide: return "wide";
    case Family2::wide_points: return "wide_points";
    case Family2::near_line: return "near_line";
    case Family2::near_line_mixed: return "near_line_mixed";
    case Family2::near_circle: return "near_circle";
    case Family2::near_circle_far: return "near_circle_far";
    case Family2::grid: return "grid";
    case Family2::lattice_circle: return "lattice_circle";
    case Family2::duplicates: return "duplicates";
    case Family2::kCount: break;
  }
  return "?";
}

const char* name(Family3 f) {
  switch (f) {
    case Family3::uniform: return "uniform";
    case Family3::wide: return "wide";
    case Family3::wide_points: return "wide_points";
    case Family3::near_plane: return "near_plane";
    case Family3::near_sphere: return "near_sphere";
    case Family3::near_sphere_far: return "near_sphere_far";
    case Family3::grid: return "grid";
    case Family3::lattice_sphere: return "lattice_sphere";
    case Family3::two_planes: return "two_planes";
    case Family3::duplicates: return "duplicates";
    case Family3::kCount: break;
  }
  return "?";
}

namespace {

struct IPoint2 {
  int x, y;
};
struct IPoint3 {
  int x, y, z;
};

// Integer points on circles x^2 + y^2 = R for R with many representations.
const std::vector<std::vector<IPoint2>>& lattice_circles() {
  static const std::vector<std::vector<IPoint2>> circles = [] {
    std::vector<std::vector<IPoint2>> out;
    for (int r2 : {1, 2, 5, 25, 65, 325, 1105, 5525}) {
      std::vector<IPoint2> pts;
      const int r = static_cast<int>(std::sqrt(static_cast<double>(r2))) + 1;
      for (int x = -r; x <= r; ++x)
        for (int y = -r; y <= r; ++y)
          if (x * x + y * y == r2) pts.push_back({x, y});
      out.push_back(pts);
    }
    return out;
  }();
  return circles;
}

const std::vector<std::vector<IPoint3>>& lattice_spheres() {
  static const std::vector<std::vector<IPoint3>> spheres = [] {
    std::vector<std::vector<IPoint3>> out;
    for (int r2 : {2, 3, 9, 25, 50, 81, 125}) {
      std::vector<IPoint3> pts;
      const int r = static_cast<int>(std::sqrt(static_cast<double>(r2))) + 1;
      for (int x = -r; x <= r; ++x)
        for (int y = -r; y <= r; ++y)
          for (int z = -r; z <= r; ++z)
            if (x * x + y * y + z * z == r2) pts.push_back({x, y, z});
      out.push_back(pts);
    }
    return out;
  }();
  return spheres;
}

// Families already spread over the whole exponent range are not rescaled.
bool rescalable(Family2 f) {
  return f != Family2::wide && f != Family2::wide_points && f != Family2::near_line_mixed;
}
bool rescalable(Family3 f) { return f != Family3::wide && f != Family3::wide_points; }

bool in_range(const Point2* p, int n) {
  for (int i = 0; i < n; ++i)
    if (!geom::in_exact_range(p[i])) return false;
  return true;
}
bool in_range(const Point3* p, int n) {
  for (int i = 0; i < n; ++i)
    if (!geom::in_exact_range(p[i])) return false;
  return true;
}

bool integral(Family2 f) {
  return f == Family2::grid || f == Family2::lattice_circle || f == Family2::duplicates;
}
bool integral(Family3 f) {
  return f == Family3::grid || f == Family3::lattice_sphere || f == Family3::two_planes ||
         f == Family3::duplicates;
}

}  // namespace

int Gen::range(int lo, int hi) {
  return lo + static_cast<int>(rng_() % static_cast<std::uint64_t>(hi - lo + 1));
}

double Gen::uniform() {
  // A random 53-bit integer over 2^52, minus 1: full mantissa, uniform in [-1, 1).
  const std::uint64_t m = rng_() >> 11;
  return std::ldexp(static_cast<double>(m), -52) - 1.0;
}

double Gen::wide(int kmin, int kmax) {
  if (coin(64)) return 0.0;
  const std::uint64_t m = (rng_() >> 12) | (std::uint64_t{1} << 52);  // [2^52, 2^53)
  const double v = std::ldexp(static_cast<double>(m), range(kmin, kmax) - 52);
  return coin(2) ? -v : v;
}

double Gen::nudge(double x, int max_ulps) {
  const int k = range(-max_ulps, max_ulps);
  const double to = k < 0 ? -INFINITY : INFINITY;
  for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, to);
  return x;
}

void Gen::make_raw(Family2 f, Point2* p, int n) {
  switch (f) {
    case Family2::uniform:
      for (int i = 0; i < n; ++i) p[i] = {uniform(), uniform()};
      return;
    case Family2::wide:
      for (int i = 0; i < n; ++i) p[i] = {wide(), wide()};
      return;
    case Family2::wide_points:
      for (int i = 0; i < n; ++i) {
        const int k = range(-148, 140);
        p[i] = {wide(k, k + 8), wide(k, k + 8)};
      }
      return;
    case Family2::near_line:
    case Family2::near_line_mixed: {
      if (f == Family2::near_line) {
        p[0] = {uniform(), uniform()};
        p[1] = {uniform(), uniform()};
      } else {
        p[0] = {wide(-140, -100), wide(-140, -100)};
        p[1] = {wide(100, 140), wide(100, 140)};
      }
      for (int i = 2; i < n; ++i) {
        const double t = coin(2) ? uniform() * 4.0 : wide(-60, 3);
        p[i] = {p[0].x + t * (p[1].x - p[0].x), p[0].y + t * (p[1].y - p[0].y)};
        p[i] = {nudge(p[i].x, 3), nudge(p[i].y, 3)};
      }
      // Shuffle so the near point is not always last.
      std::shuffle(p, p + n, rng_);
      return;
    }
    case Family2::near_circle:
    case Family2::near_circle_far: {
      const bool far = f == Family2::near_circle_far;
      const int k = far ? range(10, 60) : 0;
      const double cx = std::ldexp(uniform(), k), cy = std::ldexp(uniform(), k);
      const double r = std::ldexp(1.0 + 0.5 * (uniform() + 1.0), far ? k - range(8, 40) : range(-20, 20));
      for (int i = 0; i < n; ++i) {
        const double t = 3.14159265358979 * uniform();
        p[i] = {nudge(cx + r * std::cos(t), 2), nudge(cy + r * std::sin(t), 2)};
      }
      return;
    }
    case Family2::grid:
      for (int i = 0; i < n; ++i) p[i] = {double(range(-2, 2)), double(range(-2, 2))};
      return;
    case Family2::lattice_circle: {
      const auto& all = lattice_circles();
      const auto& c = all[static_cast<std::size_t>(range(3, static_cast<int>(all.size()) - 1))];
      const int ox = range(-3, 3), oy = range(-3, 3);
      for (int i = 0; i < n; ++i) {
        const IPoint2 q = c[static_cast<std::size_t>(range(0, static_cast<int>(c.size()) - 1))];
        p[i] = {double(q.x + ox), double(q.y + oy)};
      }
      return;
    }
    case Family2::duplicates: {
      make_raw(coin(2) ? Family2::grid : Family2::uniform, p, n);
      const int i = range(0, n - 1);
      int j = range(0, n - 1);
      if (j == i) j = (i + 1) % n;
      p[j] = p[i];
      return;
    }
    case Family2::kCount: break;
  }
}

void Gen::make_raw(Family3 f, Point3* p, int n) {
  switch (f) {
    case Family3::uniform:
      for (int i = 0; i < n; ++i) p[i] = {uniform(), uniform(), uniform()};
      return;
    case Family3::wide:
      for (int i = 0; i < n; ++i) p[i] = {wide(), wide(), wide()};
      return;
    case Family3::wide_points:
      for (int i = 0; i < n; ++i) {
        const int k = range(-148, 140);
        p[i] = {wide(k, k + 8), wide(k, k + 8), wide(k, k + 8)};
      }
      return;
    case Family3::near_plane: {
      for (int i = 0; i < 3; ++i) p[i] = {uniform(), uniform(), uniform()};
      for (int i = 3; i < n; ++i) {
        const double s = uniform() * 2.0, t = uniform() * 2.0;
        p[i] = {p[0].x + s * (p[1].x - p[0].x) + t * (p[2].x - p[0].x),
                p[0].y + s * (p[1].y - p[0].y) + t * (p[2].y - p[0].y),
                p[0].z + s * (p[1].z - p[0].z) + t * (p[2].z - p[0].z)};
        p[i] = {nudge(p[i].x, 2), nudge(p[i].y, 2), nudge(p[i].z, 2)};
      }
      std::shuffle(p, p + n, rng_);
      return;
    }
    case Family3::near_sphere:
    case Family3::near_sphere_far: {
      const bool far = f == Family3::near_sphere_far;
      const int k = far ? range(10, 60) : 0;
      const double cx = std::ldexp(uniform(), k), cy = std::ldexp(uniform(), k),
                   cz = std::ldexp(uniform(), k);
      const double r = std::ldexp(1.0 + 0.5 * (uniform() + 1.0), far ? k - range(8, 40) : range(-20, 20));
      for (int i = 0; i < n; ++i) {
        double u[3];
        double len = 0.0;
        do {
          for (double& c : u) c = uniform();
          len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        } while (len < 0.1 || len > 1.0);
        p[i] = {nudge(cx + r * u[0] / len, 2), nudge(cy + r * u[1] / len, 2),
                nudge(cz + r * u[2] / len, 2)};
      }
      return;
    }
    case Family3::grid:
      for (int i = 0; i < n; ++i)
        p[i] = {double(range(-2, 2)), double(range(-2, 2)), double(range(-2, 2))};
      return;
    case Family3::lattice_sphere: {
      const auto& all = lattice_spheres();
      const auto& s = all[static_cast<std::size_t>(range(0, static_cast<int>(all.size()) - 1))];
      const int ox = range(-3, 3), oy = range(-3, 3), oz = range(-3, 3);
      for (int i = 0; i < n; ++i) {
        const IPoint3 q = s[static_cast<std::size_t>(range(0, static_cast<int>(s.size()) - 1))];
        p[i] = {double(q.x + ox), double(q.y + oy), double(q.z + oz)};
      }
      return;
    }
    case Family3::two_planes: {
      Point2 q[8];
      make_raw(coin(2) ? Family2::grid : Family2::lattice_circle, q, n);
      const double z1 = double(range(-4, 4));
      const double z2 = z1 + double(range(1, 4)) * (coin(2) ? 1 : -1);
      for (int i = 0; i < n; ++i) p[i] = {q[i].x, q[i].y, coin(2) ? z1 : z2};
      return;
    }
    case Family3::duplicates: {
      make_raw(coin(2) ? Family3::grid : Family3::uniform, p, n);
      const int i = range(0, n - 1);
      int j = range(0, n - 1);
      if (j == i) j = (i + 1) % n;
      p[j] = p[i];
      return;
    }
    case Family3::kCount: break;
  }
}

void Gen::make(Family2 f, Point2* p, int n) {
  for (;;) {
    make_raw(f, p, n);
    if (rescalable(f) && !coin(3)) {
      const int k = integral(f) ? range(-130, 130) : range(-100, 100);
      double off_x = 0.0, off_y = 0.0;
      if (integral(f) && coin(2)) {
        off_x = std::ldexp(double(range(-(1 << 20), 1 << 20)), k);
        off_y = std::ldexp(double(range(-(1 << 20), 1 << 20)), k);
      }
      for (int i = 0; i < n; ++i) p[i] = {std::ldexp(p[i].x, k) + off_x, std::ldexp(p[i].y, k) + off_y};
    }
    if (in_range(p, n)) return;
  }
}

void Gen::make(Family3 f, Point3* p, int n) {
  for (;;) {
    make_raw(f, p, n);
    if (rescalable(f) && !coin(3)) {
      const int k = integral(f) ? range(-130, 130) : range(-100, 100);
      double off[3] = {0.0, 0.0, 0.0};
      if (integral(f) && coin(2))
        for (double& o : off) o = std::ldexp(double(range(-(1 << 20), 1 << 20)), k);
      for (int i = 0; i < n; ++i)
        p[i] = {std::ldexp(p[i].x, k) + off[0], std::ldexp(p[i].y, k) + off[1],
                std::ldexp(p[i].z, k) + off[2]};
    }
    if (in_range(p, n)) return;
  }
}

void Gen::ranks(geom::Rank* r, int n) {
  std::vector<geom::Rank> values(static_cast<std::size_t>(n));
  geom::Rank v = rng_() % 4;
  for (auto& x : values) {
    x = v;
    v += 1 + (coin(2) ? rng_() % 3 : rng_() % (geom::Rank{1} << 40));
  }
  std::shuffle(values.begin(), values.end(), rng_);
  for (int i = 0; i < n; ++i) r[i] = values[static_cast<std::size_t>(i)];
}

void Tally::check(int got, int want, const std::function<std::string()>& describe) {
  ++cases_;
  if (got == want) return;
  ++mismatches_;
  if (mismatches_ <= 5)
    std::fprintf(stderr, "MISMATCH %s: got %d, exact %d: %s\n", predicate_.c_str(), got, want,
                 describe().c_str());
}

void Tally::fail(const std::function<std::string()>& describe) {
  ++cases_;
  ++mismatches_;
  if (mismatches_ <= 5)
    std::fprintf(stderr, "FAILED %s: %s\n", predicate_.c_str(), describe().c_str());
}

void Tally::summary() const {
  std::fprintf(stderr, "%s: %zu cases, %zu mismatches\n", predicate_.c_str(), cases_,
               mismatches_);
}

CrossCase make_cross_case(Gen& gen, Family2 fam, const bool (&on_first)[6]) {
  CrossCase c;
  gen.make(fam, c.p, 6);
  const int plane_p = gen.range(0, 1);
  geom::Rank index[2] = {static_cast<geom::Rank>(gen.range(0, 3)),
                         static_cast<geom::Rank>(gen.range(0, 3))};
  for (int i = 0; i < 6; ++i) {
    if (on_first[i] || !gen.coin(3)) continue;
    int j = gen.range(0, 5);
    while (!on_first[j]) j = gen.range(0, 5);
    c.p[i] = c.p[j];
  }
  int order[6] = {0, 1, 2, 3, 4, 5};
  std::shuffle(order, order + 6, gen.engine());  // index order within a plane is random
  const double z1 = double(gen.range(-3, 3)), z2 = z1 + (gen.coin(2) ? 1.0 : -2.0);
  for (int k = 0; k < 6; ++k) {
    const int i = order[k];
    const int plane = on_first[i] ? plane_p : 1 - plane_p;
    c.r[i] = (static_cast<geom::Rank>(plane) << 32) | index[plane];
    index[plane] += 1 + static_cast<geom::Rank>(gen.range(0, 2));
    c.z[i] = on_first[i] ? z1 : z2;
  }
  return c;
}

std::string CrossCase::describe(Family2 f) const {
  return std::string(name(f)) + ": " + hex(p, 6) + " " + ranks_text(r, 6);
}

std::string hex(const Point2* p, int n) {
  std::string s;
  char buf[96];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%s{%a, %a}", i ? ", " : "", p[i].x, p[i].y);
    s += buf;
  }
  return s;
}

std::string hex(const Point3* p, int n) {
  std::string s;
  char buf[128];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%s{%a, %a, %a}", i ? ", " : "", p[i].x, p[i].y, p[i].z);
    s += buf;
  }
  return s;
}

std::string ranks_text(const geom::Rank* r, int n) {
  std::string s = "ranks";
  for (int i = 0; i < n; ++i) s += " " + std::to_string(r[i]);
  return s;
}

}  // namespace strata::test::cases
