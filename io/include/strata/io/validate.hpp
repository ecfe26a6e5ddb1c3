// Validation of input contours, before any geometry runs, and their nesting.
//
// A valid geom::ContourStack has: z strictly increasing; every coordinate (x, y and z)
// within geom::in_exact_range(); in every contour at least 3 distinct vertices, not all
// collinear, and no vertex equal to the one before it (validate() removes such repeats,
// including a last vertex equal to the first, and warns); every contour simple, and no
// two contours of one section crossing or touching. The last two are decided by an exact
// sweep (Shamos-Hoey, O(n log n) per section, every comparison an exact geom::orient2d).
//
// Orientation in a file is not trusted: a contour's role comes from its nesting depth
// (even-odd): depth 0 is an outer boundary, odd depths are holes, even depths > 0 islands.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "strata/geom/contours.hpp"
#include "strata/io/cnt.hpp"
#include "strata/io/input_error.hpp"

namespace strata::io {

/// The nesting of one contour among the contours of its section.
struct ContourNesting {
  static constexpr std::size_t kNoParent = static_cast<std::size_t>(-1);
  std::size_t depth = 0;           // number of contours of the section enclosing it
  std::size_t parent = kNoParent;  // innermost enclosing contour, kNoParent if none
  int orientation = 0;             // +1 counter-clockwise as stored (seen from +z), -1 clockwise
  bool hole() const { return depth % 2 == 1; }
};

/// The segment of a section from vertex `vertex` to vertex `vertex + 1` (mod size) of
/// contour `contour`.
struct SegmentRef {
  std::size_t contour = 0;
  std::size_t vertex = 0;
};

/// Result of sweep_section().
struct SectionSweep {
  bool simple = false;  // no contour crosses or touches itself or another one
  SegmentRef first;     // when !simple: two segments that meet where they must not,
  SegmentRef second;    // first.contour <= second.contour (then first.vertex < second.vertex)
  std::vector<ContourNesting> nesting;  // when simple: one per contour of the section
};

/// Exact sweep over all segments of a section: finds two segments that cross, touch or
/// overlap (adjacent segments of a contour may share only their common vertex), or else
/// computes every contour's nesting. O(n log n) for n vertices.
/// Preconditions: every contour has >= 3 vertices, no vertex equals the next (cyclically),
/// coordinates are within geom::in_exact_range(), fewer than 2^32 - 1 vertices in all
/// (else std::length_error). Reports by its result, throws only std::bad_alloc otherwise.
SectionSweep sweep_section(const geom::Section& section);

/// What validate() found and repaired.
struct Validation {
  std::vector<InputWarning> warnings;                // one per repair, in input order
  std::vector<std::vector<ContourNesting>> nesting;  // [section][contour]
};

/// Checks `stack` (see the top of this file), removing repeated consecutive vertices
/// in place (and the matching entries of `source`, when given). Errors and warnings
/// are located with `source` (file, line) when given, else by indices only.
/// Throws InputError at the first violation, in input order (sections in order; in a
/// section its z, then each contour's coordinates, repeats, size and area; then the sweep).
/// A sweep error names both segments by contour and vertex index (vertices counted after
/// the repeats were removed) and coordinates, and whether they cross, touch or overlap;
/// it is located at the line of the first segment's first vertex.
Validation validate(geom::ContourStack& stack, CntSource* source = nullptr);

/// parse/read + validate in one call: what a command needs from an input file.
struct LoadedContours {
  geom::ContourStack stack;
  CntSource source;
  Validation validation;
};

/// read_cnt(path) then validate(). Throws InputError.
LoadedContours load_cnt(const std::string& path);

}  // namespace strata::io
