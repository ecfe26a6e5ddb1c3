// Numbers as text, with fast paths for the values contour files and meshes are mostly
// made of (short decimals such as 21.714 or -3.5) and the exact results of the standard
// functions otherwise: the shortest decimal text of a double, byte for byte what
// std::to_chars(first, last, v) writes (shortest round trip, fixed or scientific,
// whichever is shorter, fixed on a tie), integers likewise, and reading a short decimal
// exactly as std::from_chars does.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace strata::io::detail {

/// Room shortest_chars() and decimal_chars() may use (a double in shortest form takes at
/// most 24 characters, a uint64 20; the rest is slack for fixed-size copies).
constexpr std::size_t kShortestRoom = 40;

/// "00" "01" ... "99": the two digits of each number below 100.
inline constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// The decimal digits of v (no sign, no leading zero; "0" for 0), written so that they end
/// at `end`; returns their start. Precondition: room for 20 characters before `end`.
inline char* digits_before(char* end, std::uint64_t v) {
  char* p = end;
  while (v >= 100) {
    const auto pair = static_cast<std::size_t>(v % 100) * 2;
    v /= 100;
    p -= 2;
    p[0] = kDigitPairs[pair];
    p[1] = kDigitPairs[pair + 1];
  }
  if (v >= 10) {
    p -= 2;
    p[0] = kDigitPairs[v * 2];
    p[1] = kDigitPairs[v * 2 + 1];
  } else {
    *--p = static_cast<char>('0' + v);
  }
  return p;
}

/// Writes the decimal text of v (std::to_chars' text) at `first` and returns its end.
/// Precondition: first has room for 20 characters.
inline char* decimal_chars(char* first, std::uint64_t v) {
  int n = 1;
  if (v >= 100000) {
    n = 6;
    for (std::uint64_t bound = 1000000; n < 20 && v >= bound; bound *= 10) ++n;
  } else {
    n = v >= 10000 ? 5 : v >= 1000 ? 4 : v >= 100 ? 3 : v >= 10 ? 2 : 1;
  }
  char* const end = first + n;
  digits_before(end, v);
  return end;
}

/// shortest_chars() without its first fast path (the general short-decimal search, then
/// std::to_chars). Same text, same precondition.
inline char* shortest_chars_searched(char* first, double v);

/// Writes the text std::to_chars(first, first + kShortestRoom, v) writes and returns its end.
/// Precondition: first has room for kShortestRoom characters.
///
/// First fast path: +0 (text "0"); and 10^-6 <= |v| < 10^9 when |v| = m / 10^6 for an integer
/// m whose quotient by 10^6, correctly rounded, is exactly |v| (as m < 10^15, the decimal
/// m / 10^6 has at most 15 significant digits, so by the argument below it is the shortest
/// text of v), written in fixed notation when that is provably shorter than scientific:
/// always when |v| >= 1 and m / 10^6 is not an integer (fixed "W.F" has 5 characters fewer
/// than scientific "D.DDDe+XX" with the same digits), when |v| is an integer below 10^5
/// (fixed has at most 5 characters, scientific at least 5, and a tie is fixed), and for
/// |v| < 1 when "0.F" is strictly shorter than the scientific text of the same digits.
/// Anything else goes to shortest_chars_searched().
inline char* shortest_chars(char* first, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if (bits == 0) {
    *first = '0';
    return first + 1;
  }
  const double a = v < 0 ? -v : v;
  if (!(a >= 1e-6 && a < 1e9)) return shortest_chars_searched(first, v);
  const auto m = static_cast<std::uint64_t>(a * 1e6 + 0.5);
  if (static_cast<double>(m) / 1e6 != a) return shortest_chars_searched(first, v);
  const std::uint64_t whole = m / 1000000;
  const auto frac = static_cast<std::uint32_t>(m - whole * 1000000);
  char* p = first;
  *p = '-';
  p += v < 0;
  if (frac == 0) {  // an integer (>= 1, as |v| >= 10^-6)
    if (whole >= 100000) return shortest_chars_searched(first, v);
    return decimal_chars(p, whole);
  }
  if (whole == 0) {
    // "0." and k digits against the t significant digits in scientific: t + (t > 1) + 4.
    const int t_all = frac >= 100000 ? 6
                      : frac >= 10000 ? 5
                      : frac >= 1000  ? 4
                      : frac >= 100   ? 3
                      : frac >= 10    ? 2
                                      : 1;
    std::uint32_t f = frac;
    int k = 6;
    while (f % 10 == 0) {
      f /= 10;
      --k;
    }
    const int t = t_all - (6 - k);  // significant digits: k less the leading zeros
    if (!(2 + k < t + (t > 1 ? 1 : 0) + 4)) return shortest_chars_searched(first, v);
    *p++ = '0';
  } else {
    p = decimal_chars(p, whole);
  }
  *p++ = '.';
  const std::uint32_t hi = frac / 10000, mid = (frac / 100) % 100, lo = frac % 100;
  p[0] = kDigitPairs[2 * hi];
  p[1] = kDigitPairs[2 * hi + 1];
  p[2] = kDigitPairs[2 * mid];
  p[3] = kDigitPairs[2 * mid + 1];
  p[4] = kDigitPairs[2 * lo];
  p[5] = kDigitPairs[2 * lo + 1];
  p += 6;
  while (p[-1] == '0') --p;  // frac != 0: stops within the six digits
  return p;
}

/// The search behind shortest_chars().
///
/// Fast path: |v| = m / 10^k for an integer 0 < m < 10^15 and k <= 6 such that the quotient,
/// correctly rounded, is exactly |v|. That decimal reads back as v and has at most 15
/// significant digits, and a double has only one such decimal (any two decimals of at most
/// 15 digits that round to the same double are equal), so it is the shortest one, and with
/// the smallest k it has no trailing zero after the point. It is written in fixed notation
/// when that is strictly shorter than scientific; every other case goes to std::to_chars.
inline char* shortest_chars_searched(char* first, double v) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6};
  static constexpr std::int64_t kLimit = 1000000000000000LL;  // 10^15
  const double a = v < 0 ? -v : v;
  if (a >= 1e-6 && a < 1e15) {
    for (int k = 0; k <= 6; ++k) {
      const double s = a * kPow10[k];
      if (!(s < 1e15)) break;
      const auto m = static_cast<std::int64_t>(s + 0.5);
      if (m == 0 || m >= kLimit || static_cast<double>(m) / kPow10[k] != a) continue;
      char buf[48] = {};
      char* const end = buf + 24;
      std::memset(end - 8, '0', 8);  // leading zeros for 0.000ddd (n <= k <= 6)
      const char* b = digits_before(end, static_cast<std::uint64_t>(m));
      const int n = static_cast<int>(end - b);
      // Fixed: the integer part (or "0"), then "." and k digits. Scientific: the digits
      // without trailing zeros, "." if more than one, "e", the sign and two exponent digits
      // (the exponent is below 100 here).
      const int fixed_len = k == 0 ? n : (n > k ? n + 1 : k + 2);
      int mantissa = n;
      while (b[mantissa - 1] == '0') --mantissa;
      const int sci_len = mantissa + (mantissa > 1 ? 1 : 0) + 4;
      if (fixed_len >= sci_len) break;  // to_chars decides (and writes scientific or a tie)
      char* p = first;
      *p = '-';
      p += v < 0;
      if (k == 0) {
        std::memcpy(p, b, 16);  // fixed-size copies: the tail beyond the digits is slack
        return p + n;
      }
      if (n <= k) b = end - (k + 1);  // 0.000ddd: the digits after k + 1 - n zeros
      const int whole = static_cast<int>(end - b) - k;
      std::memcpy(p, b, 16);
      p += whole;
      *p++ = '.';
      std::memcpy(p, end - k, 8);
      return p + k;
    }
  }
  return std::to_chars(first, first + kShortestRoom, v).ptr;
}

/// Reads the longest prefix of [first, last) of the form [-]digits[.digits] (a digit on
/// both sides of the point, when there is a point) and returns its end, when it is a short
/// decimal: at most 19 digits in all, with a value below 2^53 as an integer of those digits
/// and at most 22 digits after the point. Then value = m / 10^k with m and 10^k exact
/// doubles, and the one correctly rounded division gives the correctly rounded value of
/// the text: the value std::from_chars (general format) reads. Returns nullptr, leaving
/// `value` alone, when the prefix is not a short decimal (or a point follows the digits
/// without a digit after it).
inline const char* read_short_decimal_prefix(const char* first, const char* last, double& value) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const char* p = first;
  const bool negative = p != last && *p == '-';
  if (negative) ++p;
  std::uint64_t m = 0;
  const char* const int_begin = p;
  for (; p != last && static_cast<unsigned char>(*p - '0') < 10; ++p)
    m = m * 10 + static_cast<std::uint64_t>(*p - '0');
  if (p == int_begin) return nullptr;
  int digits = static_cast<int>(p - int_begin);
  int k = 0;
  if (p != last && *p == '.') {
    const char* const frac_begin = ++p;
    for (; p != last && static_cast<unsigned char>(*p - '0') < 10; ++p)
      m = m * 10 + static_cast<std::uint64_t>(*p - '0');
    k = static_cast<int>(p - frac_begin);
    if (k == 0) return nullptr;
    digits += k;
  }
  if (digits > 19 || k > 22 || m > (std::uint64_t{1} << 53)) return nullptr;
  const double magnitude = static_cast<double>(m) / kPow10[k];
  value = negative ? -magnitude : magnitude;
  return p;
}

/// Reads [first, last) when it is a short decimal (read_short_decimal_prefix() reads all
/// of it). Returns false, leaving `value` alone, for any other text.
inline bool read_short_decimal(const char* first, const char* last, double& value) {
  double v = 0.0;
  const char* const end = read_short_decimal_prefix(first, last, v);
  if (end == nullptr || end != last) return false;  // (nullptr: not a short decimal, even for an empty null range)
  value = v;
  return true;
}

}  // namespace strata::io::detail
