// Writer of the NUAGES .cnt format (see cnt.hpp).
#include <charconv>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>

#include "cnt_text.hpp"
#include "number_text.hpp"
#include "strata/io/cnt.hpp"
#include "strata/io/validate.hpp"

namespace strata::io {

std::string format_double(double value) {
  char buffer[detail::kShortestRoom];
  return std::string(buffer, detail::shortest_chars(buffer, value));
}

void write_cnt(std::ostream& out, const geom::ContourStack& stack) {
  geom::ContourStack copy = stack;
  const Validation validation = validate(copy);
  out << "s " << copy.sections.size() << '\n';
  for (std::size_t i = 0; i < copy.sections.size(); ++i) {
    const geom::Section& section = copy.sections[i];
    std::size_t vertices = 0;
    for (const auto& c : section.contours) vertices += c.points.size();
    out << "v " << vertices << " z " << format_double(section.z) << '\n';
    for (std::size_t c = 0; c < section.contours.size(); ++c) {
      const auto& pts = section.contours[c].points;
      const ContourNesting& nest = validation.nesting[i][c];
      // NUAGES: outer boundaries (even depth) clockwise, holes counter-clockwise.
      const int wanted = nest.hole() ? +1 : -1;
      const bool reverse = nest.orientation != wanted;
      out << "{\n";
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const auto& p = pts[reverse ? (pts.size() - k) % pts.size() : k];
        out << format_double(p.x) << ' ' << format_double(p.y) << '\n';
      }
      out << "}\n";
    }
  }
  out.flush();
  if (!out) throw std::runtime_error("write_cnt: the output stream failed");
}

void write_cnt(const std::string& path, const geom::ContourStack& stack) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot open " + path + " for writing");
  write_cnt(out, stack);
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace strata::io
