// A small signed arbitrary-precision integer for the independent exact evaluator of the
// tests (exact_eval.hpp). Deliberately plain: sign + magnitude in 32-bit limbs, schoolbook
// arithmetic, a fixed capacity so that no operation allocates. It only has to be obviously
// right, not fast; the predicates in geom/ are checked against it.
#pragma once

#include <cstdint>
#include <string>

namespace strata::test {

class BigInt {
 public:
  /// Capacity in 32-bit limbs (2304 bits). Degree-5 polynomials of coordinates in
  /// geom's exactness range need at most about 1770 bits; an operation whose exact
  /// result would not fit throws std::overflow_error instead of wrapping.
  static constexpr int kLimbs = 72;

  BigInt() = default;
  explicit BigInt(std::int64_t v);
  // Copies only the limbs in use (the capacity is large, values are usually small).
  BigInt(const BigInt& o) : size_(o.size_), neg_(o.neg_) {
    for (int i = 0; i < size_; ++i) limb_[i] = o.limb_[i];
  }
  BigInt& operator=(const BigInt& o) {
    size_ = o.size_;
    neg_ = o.neg_;
    for (int i = 0; i < size_; ++i) limb_[i] = o.limb_[i];
    return *this;
  }

  /// (negative ? -1 : 1) * m * 2^shift, shift >= 0. Throws std::overflow_error if it
  /// does not fit.
  static BigInt from_shifted(std::uint64_t m, int shift, bool negative);

  /// -1, 0 or +1.
  int sign() const { return size_ == 0 ? 0 : (neg_ ? -1 : 1); }
  bool is_zero() const { return size_ == 0; }
  /// Number of significant bits of the magnitude (0 for zero).
  int bit_length() const;

  BigInt operator-() const;
  friend BigInt operator+(const BigInt& a, const BigInt& b);
  friend BigInt operator-(const BigInt& a, const BigInt& b);
  friend BigInt operator*(const BigInt& a, const BigInt& b);
  BigInt& operator+=(const BigInt& b) { return *this = *this + b; }
  BigInt& operator-=(const BigInt& b) { return *this = *this - b; }
  friend bool operator==(const BigInt& a, const BigInt& b);
  friend bool operator!=(const BigInt& a, const BigInt& b) { return !(a == b); }
  /// -1, 0, +1 as a < b, a == b, a > b.
  friend int compare(const BigInt& a, const BigInt& b);

  /// Hexadecimal, e.g. "-0x1f" (for failure messages).
  std::string to_hex() const;

 private:
  static int compare_magnitude(const BigInt& a, const BigInt& b);
  static BigInt add_magnitude(const BigInt& a, const BigInt& b, bool negative);
  // |a| - |b|, requires |a| >= |b|.
  static BigInt sub_magnitude(const BigInt& a, const BigInt& b, bool negative);
  void trim();

  std::uint32_t limb_[kLimbs];  // little endian; only [0, size_) is meaningful
  int size_ = 0;
  bool neg_ = false;
};

}  // namespace strata::test
