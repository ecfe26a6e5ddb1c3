// Building blocks shared by the point decoders of the fuzz targets: point sets that are
// degenerate by construction (cocircular rings, collinear runs) and 1-ulp nudges.
#pragma once

#include <cmath>

namespace strata::fuzz {

/// v moved by one ulp up (bit 0x40 of b) or down (else bit 0x80), or v itself; 0 stays 0
/// (1 ulp off 0 is subnormal, outside geom's exact range).
inline double nudge(double v, int b) {
  if (v == 0.0) return v;
  if (b & 0x40) return std::nextafter(v, INFINITY);
  if (b & 0x80) return std::nextafter(v, -INFINITY);
  return v;
}

/// The lattice points of one circle x^2 + y^2 = r^2 centred at the origin.
struct Ring {
  int x[32] = {}, y[32] = {};
  int n = 0;
};

/// Ring `which % 4`: r^2 = 25, 65, 325, 1105, with 12, 16, 24 and 32 lattice points (all
/// coordinates in [-33, 33]). The four are concentric: each is a cocircular set, and the
/// origin is a Voronoi vertex of any union of whole rings.
inline const Ring& ring(int which) {
  struct Rings {
    Ring r[4];
    Rings() {
      const int r2[4] = {25, 65, 325, 1105};
      for (int k = 0; k < 4; ++k)
        for (int x = -34; x <= 34; ++x)
          for (int y = -34; y <= 34; ++y)
            if (x * x + y * y == r2[k] && r[k].n < 32) {
              r[k].x[r[k].n] = x;
              r[k].y[r[k].n] = y;
              ++r[k].n;
            }
    }
  };
  static const Rings rings;
  return rings.r[which % 4];
}

/// Point t of lattice line `which % 8` (8 lines with small integer base points and
/// directions, crossing each other at lattice points): collinear runs.
inline void line_point(int which, int t, int& x, int& y) {
  static const int base[8][2] = {{0, 0}, {0, 3}, {3, 0}, {-2, 5}, {1, 1}, {4, -4}, {0, -6}, {-5, 2}};
  static const int dir[8][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}, {2, 1}, {1, 3}, {3, -2}, {2, 5}};
  x = base[which % 8][0] + t * dir[which % 8][0];
  y = base[which % 8][1] + t * dir[which % 8][1];
}

}  // namespace strata::fuzz
