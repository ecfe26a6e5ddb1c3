#include <utility>

#include "strata/io/input_error.hpp"

namespace strata::io {

std::string format_located(const InputLocation& where, const std::string& message) {
  std::string out = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line != 0) out += ":" + std::to_string(where.line);
  out += ": ";
  if (where.section != InputLocation::kNone) {
    out += "section " + std::to_string(where.section);
    out += where.contour != InputLocation::kNone
               ? ", contour " + std::to_string(where.contour) + ": "
               : std::string(": ");
  } else if (where.contour != InputLocation::kNone) {
    out += "contour " + std::to_string(where.contour) + ": ";
  }
  return out + message;
}

InputError::InputError(InputLocation where, const std::string& message)
    : std::runtime_error(format_located(where, message)),
      where_(std::move(where)),
      message_(message) {}

}  // namespace strata::io
