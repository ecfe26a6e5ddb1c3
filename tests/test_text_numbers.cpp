// The fast number paths of io against the references they promise to match exactly: the
// writers' formatting (number_text.hpp) against std::to_chars, the .cnt reader's
// numbers against std::from_chars.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "check.hpp"
#include "number_text.hpp"
#include "strata/io/cnt.hpp"

namespace {

using strata::io::detail::kShortestRoom;
using strata::io::detail::shortest_chars;

std::string reference(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string fast(double v) {
  char buf[kShortestRoom];
  return std::string(buf, shortest_chars(buf, v));
}

int mismatches = 0;
void compare(double v) {
  for (double x : {v, -v, std::nextafter(v, 0.0), std::nextafter(v, 1e300)}) {
    const std::string r = reference(x), f = fast(x);
    if (r != f && ++mismatches <= 10) CHECK_EQ(f, r);
  }
}

}  // namespace

STRATA_TEST(shortest_chars_matches_to_chars_on_edge_values) {
  mismatches = 0;
  const double specials[] = {0.0, -0.0, 1.0, 0.5, 0.1, 0.2, 0.3, 1e-6, 1e-7, 9.99999e-7, 1e15, 1e15 - 1,
                             999999999999999.0, 99999999999999.9, 123456789012345.0, 12345678901234.5,
                             1e14, 1e16, 1e21, 1e22, 1e23, 10000.0, 100000.0, 1000000.0, 120000.0, 12000.0,
                             0.001, 0.0001, 0.00012, 0.0012, 0.01, 1.5e-5, 2.5e-6, 4503599627370496.0,
                             9007199254740992.0, 21.714, -3.5, 0.1 + 0.2, 1.0 / 3.0, 2.0 / 3.0,
                             std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::epsilon()};
  for (double v : specials) compare(v);
  for (int e = -30; e <= 30; ++e) {
    compare(std::pow(10.0, e));
    compare(3 * std::pow(10.0, e));
    compare(std::ldexp(1.0, e));
  }
  const std::string nan = fast(std::numeric_limits<double>::quiet_NaN());
  CHECK_EQ(nan, reference(std::numeric_limits<double>::quiet_NaN()));
  CHECK_EQ(mismatches, 0);
}

STRATA_TEST(shortest_chars_matches_to_chars_on_short_decimals) {
  mismatches = 0;
  std::mt19937_64 rng(20261213);
  for (int i = 0; i < 400000; ++i) {
    const int digits = 1 + static_cast<int>(rng() % 17);
    std::uint64_t m = rng() % 100000000000000000ULL;
    for (int d = digits; d < 17; ++d) m /= 10;
    const int k = static_cast<int>(rng() % 12);
    compare(static_cast<double>(m) / std::pow(10.0, k));
  }
  CHECK_EQ(mismatches, 0);
}

STRATA_TEST(shortest_chars_matches_to_chars_on_random_bits) {
  mismatches = 0;
  std::mt19937_64 rng(42);
  for (int i = 0; i < 200000; ++i) {
    std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isnan(v)) continue;
    compare(v);
    // Values of moderate size with a random fraction (rounded constructed points).
    compare(static_cast<double>(static_cast<std::int64_t>(rng() % 2000000) - 1000000) / 1024.0 +
            std::ldexp(static_cast<double>(rng() % 1000), -40));
  }
  CHECK_EQ(mismatches, 0);
}

STRATA_TEST(shortest_chars_matches_to_chars_on_six_decimal_values) {
  // The first fast path of shortest_chars (|v| = m / 10^6 below 10^9): every multiple of
  // 10^-6 below 0.3 and around the powers of ten, integers across the 10^5 limit, and
  // random W.F with W < 10^9 and up to six decimals, with their neighbours.
  mismatches = 0;
  for (std::int64_t i = 1; i < 300000; ++i) compare(static_cast<double>(i) / 1e6);
  for (double p10 : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0, 10.0, 1e5, 1e8, 1e9})
    for (std::int64_t i = -2000; i <= 2000; ++i) compare(p10 + static_cast<double>(i) / 1e6);
  for (std::int64_t i = 99000; i <= 101000; ++i) compare(static_cast<double>(i));
  std::mt19937_64 rng(99);
  for (int i = 0; i < 300000; ++i) {
    const std::uint64_t w = (rng() % 1000000000ULL) >> (rng() % 30);
    const int k = 1 + static_cast<int>(rng() % 6);
    const double scale = std::pow(10.0, k);
    const std::uint64_t f = rng() % static_cast<std::uint64_t>(scale);
    compare((static_cast<double>(w) * scale + static_cast<double>(f)) / scale);
  }
  CHECK_EQ(mismatches, 0);
}

STRATA_TEST(decimal_chars_matches_to_chars) {
  std::mt19937_64 rng(3);
  int wrong = 0;
  std::vector<std::uint64_t> values = {0, 1, 9, 10, 99, 100, 101, 999, 1000, 4294967295ULL, 4294967296ULL,
                                       18446744073709551615ULL, 10000000000000000000ULL};
  for (int i = 0; i < 100000; ++i) values.push_back(rng() >> (rng() % 64));
  for (std::uint64_t v : values) {
    char want[32], got[kShortestRoom];
    const std::string w(want, std::to_chars(want, want + sizeof want, v).ptr);
    const std::string g(got, strata::io::detail::decimal_chars(got, v));
    if (w != g && ++wrong <= 10) CHECK_EQ(g, w);
  }
  CHECK_EQ(wrong, 0);
}

// A random number token of one of the forms a .cnt file may hold.
std::string random_token(std::mt19937_64& rng) {
  std::string t;
  switch (rng() % 8) {
    case 0: t = "-"; break;
    case 1: t = "+"; break;
    default: break;
  }
  const int int_digits = static_cast<int>(rng() % 24);
  const int frac_digits = static_cast<int>(rng() % 26);
  for (int i = 0; i < int_digits; ++i) t += static_cast<char>('0' + rng() % 10);
  if (int_digits == 0 || rng() % 3 != 0) {
    t += '.';
    for (int i = 0; i < frac_digits; ++i) t += static_cast<char>('0' + rng() % 10);
  }
  if (t.empty() || t.back() == '-' || t.back() == '+' || t == "." || t == "-." || t == "+.") t += '7';
  if (rng() % 10 == 0) t += "e" + std::to_string(static_cast<int>(rng() % 40) - 20);
  return t;
}

STRATA_TEST(read_short_decimal_reads_as_from_chars_or_declines) {
  std::mt19937_64 rng(11);
  int wrong = 0, taken = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string t = random_token(rng);
    if (t[0] == '+') t.erase(0, 1);
    double want = 0, got = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), want);
    if (!strata::io::detail::read_short_decimal(t.data(), t.data() + t.size(), got)) continue;
    ++taken;
    const bool same = r.ec == std::errc() && r.ptr == t.data() + t.size() &&
                      std::memcmp(&got, &want, sizeof got) == 0;
    if (!same && ++wrong <= 10) CHECK_EQ(t, std::string("(read differently)"));
  }
  CHECK_EQ(wrong, 0);
  CHECK(taken > 20000);
  double v = 5;
  for (const char* t : {"", "-", ".5", "5.", "1e3", "+1", "--1", "0x10", "1.2.3", "9007199254740993", "nan"})
    CHECK(!strata::io::detail::read_short_decimal(t, t + std::strlen(t), v));
  CHECK_EQ(v, 5.0);
}

STRATA_TEST(cnt_numbers_read_as_from_chars_reads_them) {
  std::mt19937_64 rng(7);
  const char* fixed[] = {"0", "-0", "0.0", "-0.000", "1", "21.714", "-3.5", "5.", ".5", "-.25", "+0.5",
                         "9007199254740992", "9007199254740993", "9007199254740993.0",
                         "0.1000000000000000055511151231257827", "1234567890123456789", "1e22",
                         "1.7976931348623157e308", "00000000000000000000000000012.5",
                         "0.0000000000000000000001", "0.00000000000000000000001", "123456789.0123456789"};
  std::vector<std::string> tokens(std::begin(fixed), std::end(fixed));
  for (int i = 0; i < 20000; ++i) tokens.push_back(random_token(rng));
  if (tokens.size() % 2 != 0) tokens.push_back("1");
  std::string text = "s 1\nv " + std::to_string(tokens.size() / 2) + " z 0\n{\n";
  for (std::size_t i = 0; i < tokens.size(); i += 2) text += tokens[i] + " " + tokens[i + 1] + "\n";
  text += "}\n";
  const strata::io::CntDocument doc = strata::io::parse_cnt(text);
  REQUIRE(doc.stack.sections.size() == 1 && doc.stack.sections[0].contours.size() == 1);
  const auto& pts = doc.stack.sections[0].contours[0].points;
  REQUIRE(pts.size() * 2 == tokens.size());
  int wrong = 0;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    std::string_view t = tokens[i];
    if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
    double want = 0;
    std::from_chars(t.data(), t.data() + t.size(), want);
    const double got = i % 2 == 0 ? pts[i / 2].x : pts[i / 2].y;
    if (std::memcmp(&got, &want, sizeof got) != 0 && ++wrong <= 10) CHECK_EQ(got, want);
  }
  CHECK_EQ(wrong, 0);
}

STRATA_TEST_MAIN()
