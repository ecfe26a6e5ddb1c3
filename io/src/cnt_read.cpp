// Reader of the NUAGES .cnt format (see cnt.hpp).
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include "cnt_text.hpp"
#include "number_text.hpp"
#include "strata/io/cnt.hpp"

namespace strata::io {
namespace {

// Bytes the shortest possible text of one item takes, a separator included: "0 0 " for
// a vertex, "v 0 z 0 " for a section. A count of items needs at least count * size - 1
// bytes.
constexpr std::size_t kMinVertexBytes = 4;
constexpr std::size_t kMinSectionBytes = 8;

struct Token {
  std::string_view text;  // empty at the end of the input
  std::size_t line = 0;
  bool end() const { return text.empty(); }
};

// Which bytes are white space, and which end a token (white space and braces).
struct CharClass {
  bool space[256];
  bool ends_token[256];
  constexpr CharClass() : space(), ends_token() {
    for (const char c : {' ', '\t', '\n', '\r', '\v', '\f'})
      space[static_cast<unsigned char>(c)] = ends_token[static_cast<unsigned char>(c)] = true;
    ends_token[static_cast<unsigned char>('{')] = ends_token[static_cast<unsigned char>('}')] = true;
  }
};
static constexpr CharClass kClass{};

class Lexer {
 public:
  explicit Lexer(std::string_view bytes) : s_(bytes) {}

  Token next() {
    skip_space();
    Token t;
    if (pos_ == s_.size()) {  // the end is reported on the line of the last token
      t.line = last_line_;
      return t;
    }
    t.line = line_;
    const std::size_t begin = pos_;
    if (s_[pos_] == '{' || s_[pos_] == '}') {
      ++pos_;
    } else {
      while (pos_ < s_.size() && !kClass.ends_token[static_cast<unsigned char>(s_[pos_])]) ++pos_;
    }
    t.text = s_.substr(begin, pos_ - begin);
    last_line_ = line_;
    return t;
  }

  Token peek() {
    const std::size_t pos = pos_;
    const std::size_t line = line_;
    const std::size_t last_line = last_line_;
    Token t = next();
    pos_ = pos;
    line_ = line;
    last_line_ = last_line;
    return t;
  }

  std::size_t remaining() const { return s_.size() - pos_; }

  // The next token when it is a short decimal (detail::read_short_decimal): its value and
  // line, the token consumed, as next() would. Otherwise false, with nothing consumed (the
  // caller then reads the token with next(), which sees the same text).
  bool next_short_decimal(double& value, std::size_t& line) {
    const std::size_t pos = pos_;
    const std::size_t line_before = line_;
    skip_space();
    // The token is a short decimal when the longest short-decimal prefix is followed by
    // the end of the token.
    const char* const last = s_.data() + s_.size();
    const char* const end = detail::read_short_decimal_prefix(s_.data() + pos_, last, value);
    if (end != nullptr && (end == last || kClass.ends_token[static_cast<unsigned char>(*end)])) {
      pos_ = static_cast<std::size_t>(end - s_.data());
      line = line_;
      last_line_ = line_;
      return true;
    }
    pos_ = pos;
    line_ = line_before;
    return false;
  }

 private:

  static bool is_space(char c) { return kClass.space[static_cast<unsigned char>(c)]; }
  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view s_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t last_line_ = 1;
};

std::string describe(const Token& t) { return t.end() ? "end of file" : quote_token(t.text); }

std::uint32_t clamp_line(std::size_t line) {
  return line > std::numeric_limits<std::uint32_t>::max()
             ? std::numeric_limits<std::uint32_t>::max()
             : static_cast<std::uint32_t>(line);
}

class Parser {
 public:
  Parser(std::string_view bytes, const std::string& name) : lex_(bytes) { doc_.source.file = name; }

  CntDocument parse() {
    const Token s = lex_.next();
    if (s.text != "s") fail(s, "expected 's' and the number of sections, found " + describe(s));
    const Token count_token = lex_.next();
    std::uint64_t sections = 0;
    if (!parse_count(count_token.text, sections))
      fail(count_token,
           "expected the number of sections after 's', found " + describe(count_token));
    check_fits(count_token, sections, kMinSectionBytes, "sections");
    doc_.stack.sections.reserve(static_cast<std::size_t>(sections));
    for (std::uint64_t i = 0; i < sections; ++i) parse_section(i, sections);
    section_ = InputLocation::kNone;
    const Token extra = lex_.next();
    if (!extra.end())
      fail(extra, "extra text after the last of the " + std::to_string(sections) +
                      " announced sections: " + describe(extra));
    return std::move(doc_);
  }

 private:
  [[noreturn]] void fail(const Token& at, const std::string& message) const {
    fail_at(at.line, message);
  }
  [[noreturn]] void fail_at(std::size_t line, const std::string& message) const {
    InputLocation where;
    where.file = doc_.source.file;
    where.line = line;
    where.section = section_;
    where.contour = contour_;
    throw InputError(where, message);
  }

  // A non-negative decimal integer; absurdly long ones saturate (check_fits rejects them).
  static bool parse_count(std::string_view text, std::uint64_t& value) {
    if (text.empty()) return false;
    for (char c : text)
      if (c < '0' || c > '9') return false;
    if (text.size() > 18) {
      value = std::numeric_limits<std::uint64_t>::max();
      return true;
    }
    value = 0;
    for (char c : text) value = value * 10 + static_cast<std::uint64_t>(c - '0');
    return true;
  }

  // A count of items, each taking at least `item_bytes` bytes, must fit in what is left.
  void check_fits(const Token& at, std::uint64_t count, std::size_t item_bytes,
                  const char* what) const {
    const std::uint64_t room = (static_cast<std::uint64_t>(lex_.remaining()) + 1) / item_bytes;
    if (count > room)
      fail(at, (at.text.size() > 24 ? std::string(at.text.substr(0, 24)) + "..."
                                    : std::string(at.text)) +
                   " " + what + " announced, but the remaining " +
                   std::to_string(lex_.remaining()) + " bytes can hold at most " +
                   std::to_string(room));
  }

  double number(const Token& t, const char* what) const {
    if (t.end()) fail(t, std::string("expected ") + what + ", found end of file");
    std::string_view text = t.text;
    if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
    double value = 0.0;
    if (detail::read_short_decimal(text.data(), text.data() + text.size(), value)) return value;
    const auto [ptr, ec] =
        std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
    if (ptr != text.data() + text.size() ||
        (ec != std::errc() && ec != std::errc::result_out_of_range))
      fail(t, std::string("expected ") + what + ", found " + describe(t));
    if (ec == std::errc::result_out_of_range)
      fail(t, describe(t) + " is out of the range of double");
    if (!std::isfinite(value)) fail(t, describe(t) + " is not a finite number");
    return value;
  }

  void parse_section(std::uint64_t index, std::uint64_t announced) {
    section_ = InputLocation::kNone;
    contour_ = InputLocation::kNone;
    const Token v = lex_.next();
    if (v.end())
      fail(v, "unexpected end of file: " + std::to_string(index) + " of the " +
                  std::to_string(announced) + " announced sections read");
    section_ = static_cast<std::size_t>(index);
    if (v.text != "v")
      fail(v, "expected 'v' and the section's number of vertices, found " + describe(v));
    const Token count_token = lex_.next();
    std::uint64_t vertices = 0;
    if (!parse_count(count_token.text, vertices))
      fail(count_token,
           "expected the number of vertices after 'v', found " + describe(count_token));
    check_fits(count_token, vertices, kMinVertexBytes, "vertices");
    const Token z = lex_.next();
    if (z.text != "z") fail(z, "expected 'z' after the number of vertices, found " + describe(z));
    geom::Section section;
    section.z = number(lex_.next(), "the section's z");
    doc_.source.section_line.push_back(clamp_line(v.line));
    doc_.source.contour_line.emplace_back();
    doc_.source.vertex_line.emplace_back();

    std::uint64_t held = 0;
    while (lex_.peek().text == "{") {
      const Token open = lex_.next();
      contour_ = section.contours.size();
      geom::Contour contour;
      std::vector<std::uint32_t> lines;
      for (;;) {
        // Fast path: x a short decimal (what number() would read it as); y too when it
        // is one, else number() reads it.
        double px = 0.0, py = 0.0;
        std::size_t x_line = 0, y_line = 0;
        if (lex_.next_short_decimal(px, x_line)) {
          if (!lex_.next_short_decimal(py, y_line)) {
            const Token y = lex_.next();
            if (y.text == "}") fail(y, "the contour ends after an x without its y");
            py = number(y, "a number (y)");
          }
          contour.points.push_back({px, py});
          lines.push_back(clamp_line(x_line));
          continue;
        }
        const Token x = lex_.next();
        if (x.text == "}") break;
        if (x.end())
          fail(x, "unexpected end of file in the contour opened at line " +
                      std::to_string(open.line) + " (missing '}')");
        px = number(x, "a number or '}'");
        const Token y = lex_.next();
        if (y.text == "}") fail(y, "the contour ends after an x without its y");
        py = number(y, "a number (y)");
        contour.points.push_back({px, py});
        lines.push_back(clamp_line(x.line));
      }
      held += contour.points.size();
      section.contours.push_back(std::move(contour));
      doc_.source.contour_line.back().push_back(clamp_line(open.line));
      doc_.source.vertex_line.back().push_back(std::move(lines));
    }
    contour_ = InputLocation::kNone;
    const Token after = lex_.peek();
    if (index + 1 < announced && !after.end() && after.text != "v")
      fail(after, "expected '{' (a contour) or 'v' (the next section), found " + describe(after));
    if (held != vertices)
      fail_at(v.line, "the section header announces " + std::to_string(vertices) +
                          " vertices, its contours hold " + std::to_string(held));
    doc_.stack.sections.push_back(std::move(section));
  }

  Lexer lex_;
  CntDocument doc_;
  std::size_t section_ = InputLocation::kNone;
  std::size_t contour_ = InputLocation::kNone;
};

}  // namespace

std::string quote_token(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  static const char* hex = "0123456789abcdef";
  for (std::size_t i = 0; i < text.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\' && c != '\'') {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (text.size() > kMax) out += "...";
  return out + "'";
}

CntDocument parse_cnt(std::string_view bytes, const std::string& name) {
  return Parser(bytes, name).parse();
}

CntDocument read_cnt(const std::string& path) {
  InputLocation where;
  where.file = path;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(where, "is a directory, not a .cnt file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, "cannot open the file");
  // One read into a buffer of the file's size when it is known (no regrowth), then
  // blocks for whatever follows (a file that grew, or a size the system does not tell).
  std::string bytes;
  if (const std::uintmax_t size = std::filesystem::file_size(path, ec);
      !ec && size < std::numeric_limits<std::size_t>::max() / 2) {
    bytes.resize(static_cast<std::size_t>(size));
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
  }
  char block[1 << 16];
  while (in.read(block, sizeof block) || in.gcount() > 0)
    bytes.append(block, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(where, "cannot read the file");
  return parse_cnt(bytes, path);
}

}  // namespace strata::io
