// Validation of a contour stack (see validate.hpp).
#include "strata/io/validate.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "cnt_text.hpp"
#include "strata/geom/point.hpp"
#include "strata/geom/predicates.hpp"

namespace strata::io {
namespace {

using geom::Point2;

std::string point_text(const Point2& p) {
  return "(" + format_double(p.x) + ", " + format_double(p.y) + ")";
}

const char* kRangeText = "outside the range of exact predicates (0 or 2^-150 <= |c| < 2^150)";

bool lex_less(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// How two closed segments ab and cd that are known to meet do so.
const char* meeting_verb(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = geom::orient2d(a, b, c);
  const int o2 = geom::orient2d(a, b, d);
  const int o3 = geom::orient2d(c, d, a);
  const int o4 = geom::orient2d(c, d, b);
  if (o1 == 0 && o2 == 0) {
    const Point2& a0 = lex_less(a, b) ? a : b;
    const Point2& a1 = lex_less(a, b) ? b : a;
    const Point2& c0 = lex_less(c, d) ? c : d;
    const Point2& c1 = lex_less(c, d) ? d : c;
    const Point2& start = lex_less(a0, c0) ? c0 : a0;
    const Point2& end = lex_less(a1, c1) ? a1 : c1;
    return lex_less(start, end) ? "overlaps" : "touches";
  }
  if (o1 * o2 < 0 && o3 * o4 < 0) return "crosses";
  return "touches";
}

class Validator {
 public:
  Validator(geom::ContourStack& stack, CntSource* source, Validation& out)
      : stack_(stack), source_(source), out_(out) {}

  void run() {
    out_.nesting.reserve(stack_.sections.size());
    for (std::size_t i = 0; i < stack_.sections.size(); ++i) {
      section_ = i;
      check_section();
    }
  }

 private:
  InputLocation where(std::size_t contour, std::size_t line) const {
    InputLocation w;
    w.file = source_ != nullptr ? source_->file : std::string();
    w.line = line;
    w.section = section_;
    w.contour = contour;
    return w;
  }
  std::size_t section_line() const {
    return source_ != nullptr && section_ < source_->section_line.size()
               ? source_->section_line[section_]
               : 0;
  }
  std::size_t contour_line(std::size_t c) const {
    if (source_ == nullptr || section_ >= source_->contour_line.size()) return 0;
    const auto& lines = source_->contour_line[section_];
    return c < lines.size() ? lines[c] : 0;
  }
  std::vector<std::uint32_t>* vertex_lines(std::size_t c) const {
    if (source_ == nullptr || section_ >= source_->vertex_line.size()) return nullptr;
    auto& lines = source_->vertex_line[section_];
    return c < lines.size() ? &lines[c] : nullptr;
  }
  std::size_t vertex_line(std::size_t c, std::size_t v) const {
    const auto* lines = vertex_lines(c);
    return lines != nullptr && v < lines->size() ? (*lines)[v] : contour_line(c);
  }

  void check_section() {
    geom::Section& section = stack_.sections[section_];
    if (!geom::in_exact_range(section.z))
      throw InputError(where(InputLocation::kNone, section_line()),
                       "z = " + format_double(section.z) + " is " + kRangeText);
    if (section_ > 0 && !(stack_.sections[section_ - 1].z < section.z))
      throw InputError(
          where(InputLocation::kNone, section_line()),
          "z = " + format_double(section.z) + " is not above the previous section's z = " +
              format_double(stack_.sections[section_ - 1].z) + " (z must increase strictly)");
    std::size_t total = 0;
    for (std::size_t c = 0; c < section.contours.size(); ++c) {
      check_contour(c, section.contours[c]);
      total += section.contours[c].points.size();
    }
    if (total >= std::numeric_limits<std::uint32_t>::max())
      throw InputError(where(InputLocation::kNone, section_line()),
                       "the section has too many vertices (" + std::to_string(total) + ")");
    SectionSweep sweep = sweep_section(section);
    if (!sweep.simple) throw sweep_error(section, sweep.first, sweep.second);
    out_.nesting.push_back(std::move(sweep.nesting));
  }

  void check_contour(std::size_t c, geom::Contour& contour) {
    auto& pts = contour.points;
    std::vector<std::uint32_t>* lines = vertex_lines(c);
    if (lines != nullptr && lines->size() != pts.size()) lines = nullptr;  // not in step: drop
    for (std::size_t v = 0; v < pts.size(); ++v) {
      for (double value : {pts[v].x, pts[v].y})
        if (!geom::in_exact_range(value))
          throw InputError(where(c, vertex_line(c, v)), "coordinate " + format_double(value) +
                                                            " of vertex " + std::to_string(v) +
                                                            " is " + kRangeText);
    }
    // Remove each vertex equal to the one before it, then a last vertex equal to the first.
    std::size_t kept = 0;
    for (std::size_t v = 0; v < pts.size(); ++v) {
      if (kept > 0 && pts[v] == pts[kept - 1]) {
        warn(c, lines != nullptr ? (*lines)[v] : contour_line(c),
             "vertex " + point_text(pts[v]) + " repeats the vertex before it; removed");
        continue;
      }
      pts[kept] = pts[v];
      if (lines != nullptr) (*lines)[kept] = (*lines)[v];
      ++kept;
    }
    while (kept > 1 && pts[kept - 1] == pts[0]) {
      warn(c, lines != nullptr ? (*lines)[kept - 1] : contour_line(c),
           "vertex " + point_text(pts[kept - 1]) +
               " repeats the first vertex (contours close implicitly); removed");
      --kept;
    }
    pts.resize(kept);
    if (lines != nullptr) lines->resize(kept);

    if (pts.size() < 3)
      throw InputError(
          where(c, contour_line(c)),
          "the contour has fewer than 3 distinct vertices (" + std::to_string(pts.size()) + ")");
    std::size_t other = 1;  // pts[1] != pts[0] (no repeats left)
    bool collinear = true;
    for (std::size_t v = 2; v < pts.size() && collinear; ++v)
      collinear = geom::orient2d(pts[0], pts[other], pts[v]) == 0;
    if (collinear) {
      std::vector<Point2> sorted = pts;
      std::sort(sorted.begin(), sorted.end(), lex_less);
      const std::size_t distinct =
          static_cast<std::size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
      if (distinct < 3)
        throw InputError(
            where(c, contour_line(c)),
            "the contour has fewer than 3 distinct vertices (" + std::to_string(distinct) + ")");
      throw InputError(where(c, contour_line(c)), "the contour has zero area: its " +
                                                      std::to_string(pts.size()) +
                                                      " vertices are collinear");
    }
  }

  void warn(std::size_t c, std::size_t line, std::string message) {
    out_.warnings.push_back({where(c, line), std::move(message)});
  }

  std::string segment_text(const geom::Section& section, const SegmentRef& s) const {
    const auto& pts = section.contours[s.contour].points;
    const std::size_t w = (s.vertex + 1) % pts.size();
    return "segment " + std::to_string(s.vertex) + " from vertex " + std::to_string(s.vertex) +
           " " + point_text(pts[s.vertex]) + " to vertex " + std::to_string(w) + " " +
           point_text(pts[w]);
  }

  InputError sweep_error(const geom::Section& section, const SegmentRef& a,
                         const SegmentRef& b) const {
    const auto& pa = section.contours[a.contour].points;
    const auto& pb = section.contours[b.contour].points;
    const char* verb = meeting_verb(pa[a.vertex], pa[(a.vertex + 1) % pa.size()], pb[b.vertex],
                                    pb[(b.vertex + 1) % pb.size()]);
    std::string message = a.contour == b.contour ? "the contour is not simple: " : "";
    message += segment_text(section, a) + " " + verb + " ";
    if (a.contour != b.contour) message += "contour " + std::to_string(b.contour) + ", ";
    message += segment_text(section, b);
    const std::size_t line_b = source_ != nullptr ? vertex_line(b.contour, b.vertex) : 0;
    if (line_b != 0) message += " (line " + std::to_string(line_b) + ")";
    return InputError(where(a.contour, vertex_line(a.contour, a.vertex)), message);
  }

  geom::ContourStack& stack_;
  CntSource* source_;
  Validation& out_;
  std::size_t section_ = 0;
};

}  // namespace

Validation validate(geom::ContourStack& stack, CntSource* source) {
  Validation out;
  Validator(stack, source, out).run();
  return out;
}

LoadedContours load_cnt(const std::string& path) {
  CntDocument doc = read_cnt(path);
  LoadedContours out;
  out.validation = validate(doc.stack, &doc.source);
  out.stack = std::move(doc.stack);
  out.source = std::move(doc.source);
  return out;
}

}  // namespace strata::io
