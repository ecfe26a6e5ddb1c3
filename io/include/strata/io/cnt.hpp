// The NUAGES contour format (.cnt), the input format of Boissonnat & Geiger's program:
//
//   s 2              number of sections
//   v 4 z 0.5        section header: number of vertices of the section, and its z
//   { 0 0  1 0       a contour: "x y" pairs, closed implicitly (last vertex not repeated)
//     1 1  0 1 }
//   v 0 z 1.5        a section may hold no contour
//
// Tokens are separated by any white space (line breaks carry no meaning; a contour may
// sit on one line); '{' and '}' also end a token, so "{0 0" reads as "{" "0" "0". Numbers
// are decimal (optional sign, fraction, exponent; no hex, no "inf" or "nan").
//
// Counts: `s N` must equal the number of sections that follow. `v N` is the number of
// vertices of the whole section: the sum of the numbers of "x y" pairs of its contours,
// as written (before validate() removes repeated vertices). A section ends where the
// next token is not '{'.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "strata/geom/contours.hpp"
#include "strata/io/input_error.hpp"

namespace strata::io {

/// The 1-based lines where each part of a stack was read, for located messages.
/// Indices follow geom::ContourStack; validate() keeps it in step when it removes vertices.
struct CntSource {
  std::string file;                                                  // name used in messages
  std::vector<std::uint32_t> section_line;                           // line of each "v N z Z"
  std::vector<std::vector<std::uint32_t>> contour_line;              // line of each "{"
  std::vector<std::vector<std::vector<std::uint32_t>>> vertex_line;  // line of each "x"
};

/// A parsed .cnt file: the contours as written (not yet validated) and where they were.
struct CntDocument {
  geom::ContourStack stack;
  CntSource source;
};

/// Parses .cnt text held in memory. `name` is the file name used in messages.
/// Checks the syntax only (tokens, counts, finite numbers); the geometry is checked by
/// validate(). Memory stays proportional to bytes.size(): a count is rejected when the
/// remaining bytes cannot hold that many items, before anything is reserved.
/// Throws InputError (located at the offending token) on any syntax error.
CntDocument parse_cnt(std::string_view bytes, const std::string& name = "<buffer>");

/// Reads and parses the file at `path` (see parse_cnt); messages name `path`.
/// Throws InputError if the file cannot be read or is invalid.
CntDocument read_cnt(const std::string& path);

/// Writes `stack` in the .cnt format, the way NUAGES does: outer contours clockwise and
/// holes counter-clockwise seen from +z (orientation derived from nesting, see
/// validate.hpp), every double in the shortest decimal form that reads back to the same
/// value, so parse_cnt(write_cnt(s)) gives back s exactly up to the orientation.
/// The stack is validated first (on a copy): repeated vertices are left out as validate()
/// removes them, and an invalid stack throws InputError (located by indices only).
/// Throws std::runtime_error if the stream fails.
void write_cnt(std::ostream& out, const geom::ContourStack& stack);

/// write_cnt() to a file (created or truncated). Throws InputError as write_cnt does,
/// std::runtime_error if the file cannot be written.
void write_cnt(const std::string& path, const geom::ContourStack& stack);

}  // namespace strata::io
