// A deterministic random number generator for tests (splitmix64): the same sequence on
// every platform and compiler, so a failing case is reproducible from its seed.
#pragma once

#include <cstddef>
#include <cstdint>

namespace strata::test {

/// splitmix64. (Not named Rng: d2d_brute.hpp has a different strata::test::Rng, and two
/// inline classes of one name would break the one-definition rule.)
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// In [0, n), n > 0.
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  /// The same for an index: in [0, n), n > 0 and below 2^32.
  std::uint32_t index(std::size_t n) { return static_cast<std::uint32_t>(next() % n); }
  /// In [0, 1), 53 random bits.
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }
};

}  // namespace strata::test
