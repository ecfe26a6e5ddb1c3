// Small text helpers shared by the .cnt reader, writer and validation messages.
#pragma once

#include <string>
#include <string_view>

namespace strata::io {

/// The token in single quotes, non-printable bytes as \xHH, cut after 40 bytes ("...").
std::string quote_token(std::string_view text);

/// The shortest decimal text that reads back as exactly `value` (std::to_chars).
std::string format_double(double value);

}  // namespace strata::io
