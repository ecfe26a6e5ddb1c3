// A small JSON writer (internal to io): objects, arrays, strings, numbers, booleans and
// null, pretty-printed with two-space indentation. Output is deterministic: keys appear in
// the order they are written, and a double is printed with the fewest significant digits
// (15, 16 or 17) that read back to the same value. Non-finite doubles become null (JSON
// has no NaN or infinity).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace strata::io::detail {

/// The shortest of %.15g, %.16g, %.17g that parses back to exactly `value` (finite input).
std::string format_double_shortest(double value);

/// `value` as a JSON string literal, with quotes, escaping '"', '\\' and control characters.
std::string json_quote(std::string_view value);

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  /// The key of the next value; only inside an object.
  JsonWriter& key(std::string_view name);

  JsonWriter& value(bool b);
  JsonWriter& value(double d);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
  template <class Int, std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>, int> = 0>
  JsonWriter& value(Int i) {
    if constexpr (std::is_signed_v<Int>) {
      return raw(std::to_string(static_cast<long long>(i)));
    } else {
      return raw(std::to_string(static_cast<unsigned long long>(i)));
    }
  }
  JsonWriter& null();

  /// The text written so far, ending with a newline once the top value is complete.
  /// Throws std::logic_error if an object or array is still open.
  std::string str() const;

 private:
  JsonWriter& raw(const std::string& token);
  void before_value();
  void newline();
  struct Level {
    bool object;
    bool empty;
  };
  std::vector<Level> stack_;
  std::string out_;
  bool key_pending_ = false;
  bool done_ = false;
};

}  // namespace strata::io::detail
