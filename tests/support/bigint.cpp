#include "bigint.hpp"

#include <stdexcept>

namespace strata::test {

BigInt::BigInt(std::int64_t v) {
  neg_ = v < 0;
  // Magnitude of INT64_MIN does not fit in int64_t: go through uint64_t.
  std::uint64_t m = neg_ ? ~static_cast<std::uint64_t>(v) + 1u : static_cast<std::uint64_t>(v);
  while (m != 0) {
    limb_[size_++] = static_cast<std::uint32_t>(m);
    m >>= 32;
  }
  if (size_ == 0) neg_ = false;
}

BigInt BigInt::from_shifted(std::uint64_t m, int shift, bool negative) {
  BigInt r;
  if (m == 0) return r;
  const int limb_shift = shift / 32;
  const int bit_shift = shift % 32;
  // m << bit_shift spans at most 96 bits: three limbs.
  const std::uint64_t lo = m << bit_shift;
  const std::uint64_t hi = bit_shift == 0 ? 0 : (m >> (64 - bit_shift));
  const std::uint32_t parts[3] = {static_cast<std::uint32_t>(lo),
                                  static_cast<std::uint32_t>(lo >> 32),
                                  static_cast<std::uint32_t>(hi)};
  if (limb_shift + 3 > kLimbs) throw std::overflow_error("BigInt::from_shifted: too large");
  for (int i = 0; i < limb_shift; ++i) r.limb_[i] = 0;
  for (int i = 0; i < 3; ++i) r.limb_[limb_shift + i] = parts[i];
  r.size_ = limb_shift + 3;
  r.neg_ = negative;
  r.trim();
  return r;
}

void BigInt::trim() {
  while (size_ > 0 && limb_[size_ - 1] == 0) --size_;
  if (size_ == 0) neg_ = false;
}

int BigInt::bit_length() const {
  if (size_ == 0) return 0;
  int bits = 32 * (size_ - 1);
  for (std::uint32_t top = limb_[size_ - 1]; top != 0; top >>= 1) ++bits;
  return bits;
}

BigInt BigInt::operator-() const {
  BigInt r = *this;
  if (r.size_ != 0) r.neg_ = !r.neg_;
  return r;
}

int BigInt::compare_magnitude(const BigInt& a, const BigInt& b) {
  if (a.size_ != b.size_) return a.size_ < b.size_ ? -1 : 1;
  for (int i = a.size_ - 1; i >= 0; --i)
    if (a.limb_[i] != b.limb_[i]) return a.limb_[i] < b.limb_[i] ? -1 : 1;
  return 0;
}

BigInt BigInt::add_magnitude(const BigInt& a, const BigInt& b, bool negative) {
  const BigInt& big = a.size_ >= b.size_ ? a : b;
  const BigInt& small = a.size_ >= b.size_ ? b : a;
  BigInt r;
  std::uint64_t carry = 0;
  for (int i = 0; i < big.size_; ++i) {
    const std::uint64_t s =
        static_cast<std::uint64_t>(big.limb_[i]) + (i < small.size_ ? small.limb_[i] : 0u) + carry;
    r.limb_[i] = static_cast<std::uint32_t>(s);
    carry = s >> 32;
  }
  r.size_ = big.size_;
  if (carry != 0) {
    if (r.size_ >= kLimbs) throw std::overflow_error("BigInt: addition overflows capacity");
    r.limb_[r.size_++] = static_cast<std::uint32_t>(carry);
  }
  r.neg_ = negative;
  r.trim();
  return r;
}

BigInt BigInt::sub_magnitude(const BigInt& a, const BigInt& b, bool negative) {
  BigInt r;
  std::int64_t borrow = 0;
  for (int i = 0; i < a.size_; ++i) {
    std::int64_t d = static_cast<std::int64_t>(a.limb_[i]) -
                     (i < b.size_ ? static_cast<std::int64_t>(b.limb_[i]) : 0) - borrow;
    borrow = 0;
    if (d < 0) {
      d += static_cast<std::int64_t>(1) << 32;
      borrow = 1;
    }
    r.limb_[i] = static_cast<std::uint32_t>(d);
  }
  r.size_ = a.size_;
  r.neg_ = negative;
  r.trim();
  return r;
}

BigInt operator+(const BigInt& a, const BigInt& b) {
  if (a.neg_ == b.neg_) return BigInt::add_magnitude(a, b, a.neg_);
  const int c = BigInt::compare_magnitude(a, b);
  if (c == 0) return BigInt();
  return c > 0 ? BigInt::sub_magnitude(a, b, a.neg_) : BigInt::sub_magnitude(b, a, b.neg_);
}

BigInt operator-(const BigInt& a, const BigInt& b) { return a + (-b); }

BigInt operator*(const BigInt& a, const BigInt& b) {
  BigInt r;
  if (a.size_ == 0 || b.size_ == 0) return r;
  const int n = a.size_ + b.size_;
  if (n > BigInt::kLimbs) {
    // The true product may still fit (n - 1 limbs); check exactly by bit length.
    if (a.bit_length() + b.bit_length() > 32 * BigInt::kLimbs)
      throw std::overflow_error("BigInt: product overflows capacity");
  }
  const int m = n > BigInt::kLimbs ? BigInt::kLimbs : n;
  for (int i = 0; i < m; ++i) r.limb_[i] = 0;
  for (int i = 0; i < a.size_; ++i) {
    std::uint64_t carry = 0;
    const std::uint64_t ai = a.limb_[i];
    for (int j = 0; j < b.size_; ++j) {
      if (i + j >= m) break;  // only zero limbs can lie beyond m (checked above)
      const std::uint64_t t = ai * b.limb_[j] + r.limb_[i + j] + carry;
      r.limb_[i + j] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
    for (int k = i + b.size_; carry != 0 && k < m; ++k) {
      const std::uint64_t t = static_cast<std::uint64_t>(r.limb_[k]) + carry;
      r.limb_[k] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
  }
  r.size_ = m;
  r.neg_ = a.neg_ != b.neg_;
  r.trim();
  return r;
}

bool operator==(const BigInt& a, const BigInt& b) {
  return a.neg_ == b.neg_ && BigInt::compare_magnitude(a, b) == 0;
}

int compare(const BigInt& a, const BigInt& b) {
  const BigInt d = a - b;
  return d.sign();
}

std::string BigInt::to_hex() const {
  if (size_ == 0) return "0x0";
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (int i = 0; i < size_; ++i)
    for (int k = 0; k < 8; ++k) s.push_back(digits[(limb_[i] >> (4 * k)) & 0xfu]);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  std::string out = neg_ ? "-0x" : "0x";
  out.append(s.rbegin(), s.rend());
  return out;
}

}  // namespace strata::test
