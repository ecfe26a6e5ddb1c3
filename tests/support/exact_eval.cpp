#include "exact_eval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "bigint.hpp"

namespace strata::test::exact {
namespace {

using geom::Point2;
using geom::Point3;
using geom::Rank;

// ---- doubles -> integers with one common power of two ------------------------------

struct Dyadic {
  std::uint64_t m = 0;  // odd, or 0 for zero
  int e = 0;            // value = (neg ? -1 : 1) * m * 2^e
  bool neg = false;
};

Dyadic decompose(double x) {
  if (!std::isfinite(x)) throw std::domain_error("exact_eval: non-finite coordinate");
  Dyadic d;
  if (x == 0.0) return d;
  int k = 0;
  const double f = std::frexp(std::fabs(x), &k);  // x = f * 2^k, 0.5 <= f < 1
  d.m = static_cast<std::uint64_t>(std::ldexp(f, 53));  // exact: f has <= 53 bits
  d.e = k - 53;
  d.neg = x < 0.0;
  while ((d.m & 1u) == 0) {
    d.m >>= 1;
    ++d.e;
  }
  return d;
}

// out[i] = in[i] * 2^-E for the largest E making every out[i] an integer. Multiplying all
// coordinates by one positive constant multiplies every column of every determinant
// below by a positive constant, so no sign changes.
template <int N>
void to_integers(const double (&in)[N], BigInt (&out)[N]) {
  Dyadic d[N];
  bool any = false;
  int emin = 0;
  for (int i = 0; i < N; ++i) {
    d[i] = decompose(in[i]);
    if (d[i].m == 0) continue;
    if (!any || d[i].e < emin) emin = d[i].e;
    any = true;
  }
  for (int i = 0; i < N; ++i)
    out[i] = d[i].m == 0 ? BigInt() : BigInt::from_shifted(d[i].m, d[i].e - emin, d[i].neg);
}

// ---- determinants by Laplace expansion, memoised over row subsets -------------------

constexpr int kMaxN = 5;

// table[S] = det of the rows in S (ascending) and the columns 0 .. |S|-1, expanded along
// its last column. table[0] = 1. table[(1<<n)-1] is the determinant of m.
void minor_table(const BigInt (&m)[kMaxN][kMaxN], int n, BigInt* table) {
  table[0] = BigInt(1);
  for (unsigned s = 1; s < (1u << n); ++s) {
    int k = 0;
    for (unsigned t = s; t != 0; t &= t - 1) ++k;
    const int col = k - 1;
    BigInt sum;
    int pos = 0;
    for (int i = 0; i < n; ++i) {
      if (!(s & (1u << i))) continue;
      const BigInt term = m[i][col] * table[s & ~(1u << i)];
      if ((pos + col) % 2 == 0) {
        sum += term;
      } else {
        sum -= term;
      }
      ++pos;
    }
    table[s] = sum;
  }
}

// Sign of det over rows (coords, 1) -- the unperturbed orientation determinants.
int orientation_sign(const BigInt (&m)[kMaxN][kMaxN], int n) {
  BigInt table[1 << kMaxN];
  minor_table(m, n, table);
  return table[(1u << n) - 1].sign();
}

// Determinant over rows (coords, h, 1) as the header defines it, with h = |p|^2 (+
// eps^(rank+1) when ranks != nullptr). `m` holds the rows with the columns in the order
// (coords, 1, h): one column swap away from the definition, hence the minus signs. The
// cofactor of h in row t is C_t = -(-1)^(t+n-1) * minor(t); the perturbed determinant is
// det + sum_t eps^(r_t+1) C_t.
int lifted_sign(const BigInt (&m)[kMaxN][kMaxN], int n, const Rank* ranks) {
  BigInt table[1 << kMaxN];
  minor_table(m, n, table);
  const unsigned full = (1u << n) - 1;
  const int det = -table[full].sign();
  if (det != 0 || ranks == nullptr) return det;
  BigInt cof[kMaxN];
  for (int t = 0; t < n; ++t) {
    const BigInt& minor = table[full & ~(1u << t)];
    cof[t] = ((t + n - 1) % 2 == 0) ? -minor : minor;
  }
  int order[kMaxN];
  for (int t = 0; t < n; ++t) order[t] = t;
  std::stable_sort(order, order + n, [&](int x, int y) { return ranks[x] < ranks[y]; });
  for (int i = 0; i < n;) {
    BigInt sum;
    int j = i;
    for (; j < n && ranks[order[j]] == ranks[order[i]]; ++j) sum += cof[order[j]];
    if (!sum.is_zero()) return sum.sign();
    i = j;
  }
  return 0;
}

BigInt sq(const BigInt& x) { return x * x; }

int incircle_impl(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                  const Rank* ranks) {
  const double in[8] = {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
  BigInt v[8];
  to_integers(in, v);
  BigInt m[kMaxN][kMaxN];
  for (int i = 0; i < 4; ++i) {
    m[i][0] = v[2 * i];
    m[i][1] = v[2 * i + 1];
    m[i][2] = BigInt(1);
    m[i][3] = sq(v[2 * i]) + sq(v[2 * i + 1]);
  }
  return lifted_sign(m, 4, ranks);
}

int insphere_impl(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                  const Point3& e, const Rank* ranks) {
  const double in[15] = {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z,
                         e.x, e.y, e.z};
  BigInt v[15];
  to_integers(in, v);
  BigInt m[kMaxN][kMaxN];
  for (int i = 0; i < 5; ++i) {
    m[i][0] = v[3 * i];
    m[i][1] = v[3 * i + 1];
    m[i][2] = v[3 * i + 2];
    m[i][3] = BigInt(1);
    m[i][4] = sq(v[3 * i]) + sq(v[3 * i + 1]) + sq(v[3 * i + 2]);
  }
  return lifted_sign(m, 5, ranks);
}

// ---- affine forms in the eps symbols, for the cross-plane predicates ----------------

// k + sum_i e[i] * eps_i, the eps_i being the perturbations of the five arguments.
struct Form {
  BigInt k;
  BigInt e[5];
};

Form operator*(const BigInt& s, const Form& f) {
  Form r;
  r.k = s * f.k;
  for (int i = 0; i < 5; ++i) r.e[i] = s * f.e[i];
  return r;
}
Form operator+(const Form& f, const Form& g) {
  Form r;
  r.k = f.k + g.k;
  for (int i = 0; i < 5; ++i) r.e[i] = f.e[i] + g.e[i];
  return r;
}
Form operator-(const Form& f, const Form& g) { return f + BigInt(-1) * g; }

// Sign of a form with eps_i = eps^(rank_i + 1): the constant, then the coefficients by
// increasing rank (equal ranks are one symbol).
int form_sign(const Form& f, const Rank (&ranks)[5]) {
  if (!f.k.is_zero()) return f.k.sign();
  int order[5] = {0, 1, 2, 3, 4};
  std::stable_sort(order, order + 5, [&](int x, int y) { return ranks[x] < ranks[y]; });
  for (int i = 0; i < 5;) {
    BigInt sum;
    int j = i;
    for (; j < 5 && ranks[order[j]] == ranks[order[i]]; ++j) sum += f.e[order[j]];
    if (!sum.is_zero()) return sum.sign();
    i = j;
  }
  return 0;
}

// The point X with pow_p(X) = pow_q(X) and pow_r(X) = pow_s(X), pow_t(X) = |X - t|^2 +
// eps_t, i.e. 2 (q - p).X = |q|^2 - |p|^2 + eps_q - eps_p and the same for (r, s). By
// Cramer's rule: delta * X = (nx, ny) with delta = 4 (q - p) x (s - r) unperturbed, so X
// is affine in the eps symbols. Indices name the argument slots 0..4 of the predicate.
struct Crossing {
  BigInt delta;
  Form nx, ny;
};

Crossing solve(const BigInt (&v)[10], int p, int q, int r, int s) {
  const BigInt ux = v[2 * q] - v[2 * p], uy = v[2 * q + 1] - v[2 * p + 1];
  const BigInt wx = v[2 * s] - v[2 * r], wy = v[2 * s + 1] - v[2 * r + 1];
  Form r1, r2;
  r1.k = sq(v[2 * q]) + sq(v[2 * q + 1]) - sq(v[2 * p]) - sq(v[2 * p + 1]);
  r1.e[q] += BigInt(1);
  r1.e[p] -= BigInt(1);
  r2.k = sq(v[2 * s]) + sq(v[2 * s + 1]) - sq(v[2 * r]) - sq(v[2 * r + 1]);
  r2.e[s] += BigInt(1);
  r2.e[r] -= BigInt(1);
  const BigInt two(2);
  Crossing x;
  x.delta = BigInt(4) * (ux * wy - uy * wx);
  x.nx = two * (wy * r1 - uy * r2);
  x.ny = two * (ux * r2 - wx * r1);
  return x;
}

// delta * (pow_i(X) - pow_j(X)) = delta (|i|^2 - |j|^2) - 2 (i - j).(delta X)
//                                  + delta (eps_i - eps_j).
Form scaled_power_difference(const BigInt (&v)[10], const Crossing& x, int i, int j) {
  Form f;
  f.k = x.delta * (sq(v[2 * i]) + sq(v[2 * i + 1]) - sq(v[2 * j]) - sq(v[2 * j + 1]));
  f.e[i] += x.delta;
  f.e[j] -= x.delta;
  const BigInt dx = v[2 * i] - v[2 * j], dy = v[2 * i + 1] - v[2 * j + 1];
  return f - BigInt(2) * (dx * x.nx + dy * x.ny);
}

}  // namespace

// ---- public ----------------------------------------------------------------------

int orient2d(const Point2& a, const Point2& b, const Point2& c) {
  const double in[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
  BigInt v[6];
  to_integers(in, v);
  BigInt m[kMaxN][kMaxN];
  for (int i = 0; i < 3; ++i) {
    m[i][0] = v[2 * i];
    m[i][1] = v[2 * i + 1];
    m[i][2] = BigInt(1);
  }
  return orientation_sign(m, 3);
}

int incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return incircle_impl(a, b, c, d, nullptr);
}

int orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  // det[(x, y, z, 1)] over a, b, c, d equals det[a-d; b-d; c-d] (subtract row d,
  // expand along the last column).
  const double in[12] = {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z};
  BigInt v[12];
  to_integers(in, v);
  BigInt m[kMaxN][kMaxN];
  for (int i = 0; i < 4; ++i) {
    m[i][0] = v[3 * i];
    m[i][1] = v[3 * i + 1];
    m[i][2] = v[3 * i + 2];
    m[i][3] = BigInt(1);
  }
  return orientation_sign(m, 4);
}

int insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
             const Point3& e) {
  return insphere_impl(a, b, c, d, e, nullptr);
}

int cross_of_differences(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double in[8] = {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
  BigInt v[8];
  to_integers(in, v);
  const BigInt ux = v[2] - v[0], uy = v[3] - v[1], wx = v[6] - v[4], wy = v[7] - v[5];
  return compare(ux * wy, uy * wx);
}

int incircle_sos(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c, Rank rc,
                 const Point2& d, Rank rd) {
  const Rank ranks[4] = {ra, rb, rc, rd};
  return incircle_impl(a, b, c, d, ranks);
}

int insphere_sos(const Point3& a, Rank ra, const Point3& b, Rank rb, const Point3& c, Rank rc,
                 const Point3& d, Rank rd, const Point3& e, Rank re) {
  const Rank ranks[5] = {ra, rb, rc, rd, re};
  return insphere_impl(a, b, c, d, e, ranks);
}

int nearer_to_circumcenter_sos(const Point2& a, Rank ra, const Point2& b, Rank rb,
                               const Point2& c, Rank rc, const Point2& v, Rank rv,
                               const Point2& w, Rank rw) {
  const double in[10] = {a.x, a.y, b.x, b.y, c.x, c.y, v.x, v.y, w.x, w.y};
  BigInt z[10];
  to_integers(in, z);
  const Rank ranks[5] = {ra, rb, rc, rv, rw};
  // Circumcentre X: equal power distance to a and b, and to a and c.
  const Crossing x = solve(z, 0, 1, 0, 2);
  if (x.delta.is_zero()) return 0;  // a, b, c collinear: no circumcentre
  // v nearer <=> pow_v(X) - pow_w(X) < 0.
  const int s = form_sign(scaled_power_difference(z, x, 3, 4), ranks);
  return -s * x.delta.sign();
}

int crossing_excludes_sos(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c,
                          Rank rc, const Point2& d, Rank rd, const Point2& e, Rank re) {
  const double in[10] = {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y, e.x, e.y};
  BigInt z[10];
  to_integers(in, z);
  const Rank ranks[5] = {ra, rb, rc, rd, re};
  const Crossing x = solve(z, 0, 1, 2, 3);
  if (x.delta.is_zero()) return 0;  // parallel bisectors
  // +1 <=> pow_e(X) - pow_a(X) > 0.
  const int s = form_sign(scaled_power_difference(z, x, 4, 0), ranks);
  return s * x.delta.sign();
}

std::string hex(const Point2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "{%a, %a}", p.x, p.y);
  return buf;
}

std::string hex(const Point3& p) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "{%a, %a, %a}", p.x, p.y, p.z);
  return buf;
}

}  // namespace strata::test::exact
