// Errors and warnings about input contours, located in the input file.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace strata::io {

/// Where something is in an input: the file name used in messages, a 1-based line
/// (0 = unknown) and 0-based section and contour indices (kNone = not applicable).
/// Section and contour indices are those of geom::ContourStack (the first section of the
/// file is section 0).
struct InputLocation {
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::string file;
  std::size_t line = 0;
  std::size_t section = kNone;
  std::size_t contour = kNone;
};

/// "FILE:LINE: section S, contour C: MESSAGE", leaving out the parts that are unknown
/// (no ":LINE" when line is 0, no "section S" or "contour C" when kNone).
std::string format_located(const InputLocation& where, const std::string& message);

/// Invalid input: a syntax error in a file, or contours that break the promises of
/// geom::ContourStack (see validate.hpp). what() is format_located(location(), message()).
class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& message);

  const InputLocation& location() const noexcept { return where_; }
  const std::string& file() const noexcept { return where_.file; }
  std::size_t line() const noexcept { return where_.line; }
  std::size_t section() const noexcept { return where_.section; }
  std::size_t contour() const noexcept { return where_.contour; }
  /// The description alone, without the location.
  const std::string& message() const noexcept { return message_; }

 private:
  InputLocation where_;
  std::string message_;
};

/// Something in the input that was repaired rather than rejected (e.g. a repeated vertex
/// removed). Library code returns warnings; it never prints them.
struct InputWarning {
  InputLocation where;
  std::string message;
  /// format_located(where, message).
  std::string text() const { return format_located(where, message); }
};

}  // namespace strata::io
