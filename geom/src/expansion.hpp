// Expansion arithmetic: exact sums and products of doubles, represented as a sum of
// non-overlapping doubles in increasing order of magnitude (Priest; Shewchuk, "Adaptive
// Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997).
//
// Correctness needs IEEE double arithmetic with round-to-nearest-even and no fused
// multiply-add contraction (the build passes -ffp-contract=off), and operands whose
// products neither overflow nor underflow: guaranteed by geom::in_exact_range (point.hpp).
//
// Internal to geom: the combinatorial code never sees expansions, only predicate signs.
#pragma once

#include <cmath>

namespace strata::geom::exact {

/// x + y == a + b exactly, with x = fl(a + b) (Knuth's branch-free two-sum).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  const double b_roundoff = b - b_virtual;
  const double a_roundoff = a - a_virtual;
  y = a_roundoff + b_roundoff;
}

/// Splits a into hi + lo, each with at most 26 significant bits (Veltkamp), so that
/// products of halves are exact.
inline void split(double a, double& hi, double& lo) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  const double a_big = c - a;
  hi = c - a_big;
  lo = a - hi;
}

/// x + y == a * b exactly, with x = fl(a * b) (Dekker's two-product).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  double a_hi, a_lo, b_hi, b_lo;
  split(a, a_hi, a_lo);
  split(b, b_hi, b_lo);
  const double err1 = x - (a_hi * b_hi);
  const double err2 = err1 - (a_lo * b_hi);
  const double err3 = err2 - (a_hi * b_lo);
  y = (a_lo * b_lo) - err3;
}

/// An expansion with room for N components. size == 0 means the value zero.
template <int N>
struct Expansion {
  static constexpr int kCapacity = N;
  int size = 0;
  double c[N];

  /// The sign of the value: that of the largest (last) component, since components
  /// do not overlap and zeros are eliminated.
  int sign() const { return size == 0 ? 0 : (c[size - 1] > 0.0 ? 1 : -1); }
  /// An approximation of the value (for tests and diagnostics only).
  double estimate() const {
    double s = 0.0;
    for (int i = 0; i < size; ++i) s += c[i];
    return s;
  }
};

namespace raw {

/// h = e + f; returns the number of components of h (zeros eliminated). h must have
/// room for elen + flen components and must not alias e or f.
inline int sum(int elen, const double* e, int flen, const double* f, double* h) {
  int ei = 0, fi = 0, hi = 0;
  if (elen == 0 && flen == 0) return 0;
  // Merge by increasing magnitude, carrying the running sum Q with exact two-sums.
  auto next = [&]() -> double {
    if (fi >= flen || (ei < elen && std::fabs(e[ei]) < std::fabs(f[fi]))) return e[ei++];
    return f[fi++];
  };
  double q = next();
  while (ei < elen || fi < flen) {
    const double g = next();
    double q_new, err;
    two_sum(q, g, q_new, err);
    if (err != 0.0) h[hi++] = err;
    q = q_new;
  }
  if (q != 0.0 || hi == 0) h[hi++] = q;
  if (hi == 1 && h[0] == 0.0) return 0;
  return hi;
}

/// h = e * b; returns the number of components. h needs room for 2 * elen.
inline int scale(int elen, const double* e, double b, double* h) {
  if (elen == 0 || b == 0.0) return 0;
  int hi = 0;
  double q, err;
  two_product(e[0], b, q, err);
  if (err != 0.0) h[hi++] = err;
  for (int i = 1; i < elen; ++i) {
    double p1, p0, s;
    two_product(e[i], b, p1, p0);
    two_sum(q, p0, s, err);
    if (err != 0.0) h[hi++] = err;
    two_sum(p1, s, q, err);
    if (err != 0.0) h[hi++] = err;
  }
  if (q != 0.0 || hi == 0) h[hi++] = q;
  if (hi == 1 && h[0] == 0.0) return 0;
  return hi;
}

}  // namespace raw

template <int A, int B>
Expansion<A + B> operator+(const Expansion<A>& e, const Expansion<B>& f) {
  Expansion<A + B> h;
  h.size = raw::sum(e.size, e.c, f.size, f.c, h.c);
  return h;
}

template <int A>
Expansion<A> operator-(const Expansion<A>& e) {
  Expansion<A> h;
  h.size = e.size;
  for (int i = 0; i < e.size; ++i) h.c[i] = -e.c[i];
  return h;
}

template <int A, int B>
Expansion<A + B> operator-(const Expansion<A>& e, const Expansion<B>& f) {
  return e + (-f);
}

/// e * b for a double b.
template <int A>
Expansion<2 * A> scale(const Expansion<A>& e, double b) {
  Expansion<2 * A> h;
  h.size = raw::scale(e.size, e.c, b, h.c);
  return h;
}

/// e * f: the sum of one operand scaled by each component of the other (the shorter
/// one is the multiplier, so the number of scale-and-add steps is the smaller size).
template <int A, int B>
Expansion<2 * A * B> operator*(const Expansion<A>& e, const Expansion<B>& f) {
  constexpr int kPart = 2 * (A > B ? A : B);
  Expansion<2 * A * B> acc, tmp;
  double part[kPart];
  const bool e_longer = e.size >= f.size;
  const int long_size = e_longer ? e.size : f.size;
  const double* long_c = e_longer ? e.c : f.c;
  const int short_size = e_longer ? f.size : e.size;
  const double* short_c = e_longer ? f.c : e.c;
  acc.size = 0;
  for (int i = 0; i < short_size; ++i) {
    const int plen = raw::scale(long_size, long_c, short_c[i], part);
    tmp.size = raw::sum(acc.size, acc.c, plen, part, tmp.c);
    acc.size = tmp.size;
    for (int k = 0; k < tmp.size; ++k) acc.c[k] = tmp.c[k];
  }
  return acc;
}

inline Expansion<1> exact(double a) {
  Expansion<1> h;
  h.size = a != 0.0 ? 1 : 0;
  h.c[0] = a;
  return h;
}

inline Expansion<2> product(double a, double b) {
  Expansion<2> h;
  double x, y;
  two_product(a, b, x, y);
  h.size = 0;
  if (y != 0.0) h.c[h.size++] = y;
  if (x != 0.0) h.c[h.size++] = x;
  return h;
}

inline Expansion<2> difference(double a, double b) {
  Expansion<2> h;
  double x, y;
  two_sum(a, -b, x, y);
  h.size = 0;
  if (y != 0.0) h.c[h.size++] = y;
  if (x != 0.0) h.c[h.size++] = x;
  return h;
}

}  // namespace strata::geom::exact
