// RT Structure Set extraction: a small state machine over the events of dicom::Parser that
// picks the Structure Set ROI Sequence and the ROI Contour Sequence and ignores the rest.
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <system_error>
#include <vector>

#include "dicom.hpp"
#include "strata/io/rtstruct.hpp"

namespace strata::io {

namespace {

using dicom::Event;
using dicom::make_tag;

constexpr std::uint32_t kStructureSetRoiSeq = make_tag(0x3006, 0x0020);
constexpr std::uint32_t kRoiNumber = make_tag(0x3006, 0x0022);
constexpr std::uint32_t kRoiName = make_tag(0x3006, 0x0026);
constexpr std::uint32_t kRoiContourSeq = make_tag(0x3006, 0x0039);
constexpr std::uint32_t kContourSeq = make_tag(0x3006, 0x0040);
constexpr std::uint32_t kGeometricType = make_tag(0x3006, 0x0042);
constexpr std::uint32_t kNumberOfPoints = make_tag(0x3006, 0x0046);
constexpr std::uint32_t kContourData = make_tag(0x3006, 0x0050);
constexpr std::uint32_t kReferencedRoiNumber = make_tag(0x3006, 0x0084);

bool is_space(char c) { return c == ' ' || c == '\0' || c == '\t' || c == '\r' || c == '\n'; }

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

// A value quoted for a message: at most 40 characters, non-printable bytes escaped.
std::string quote(const std::string& s) {
  std::string out = "'";
  const std::size_t n = s.size() < 40 ? s.size() : 40;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789ABCDEF";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (s.size() > n) out += "...";
  return out + "'";
}

long parse_integer_string(dicom::Parser& p, const Event& e, const char* what) {
  const std::string raw = p.value(e);
  std::string s = trim(raw);
  const char* b = s.data();
  const char* end = s.data() + s.size();
  if (b != end && *b == '+') ++b;
  long v = 0;
  const auto r = std::from_chars(b, end, v);
  if (s.empty() || r.ec != std::errc{} || r.ptr != end)
    p.fail(e.offset, e.tag, std::string(what) + " is not an integer: " + quote(raw));
  return v;
}

ContourType contour_type(const std::string& t) {
  if (t == "CLOSED_PLANAR" || t == "CLOSEDPLANAR_XOR") return ContourType::ClosedPlanar;
  if (t == "OPEN_PLANAR") return ContourType::OpenPlanar;
  if (t == "OPEN_NONPLANAR") return ContourType::OpenNonplanar;
  if (t == "POINT") return ContourType::Point;
  return ContourType::Other;
}

// Contour Data: decimal strings x\y\z\x\y\z... Each value is parsed exactly (correctly
// rounded) and must be finite and within geom's exact range.
std::vector<geom::Point3> parse_contour_data(dicom::Parser& p, const Event& e) {
  const std::string s = p.value(e);
  std::vector<double> values;
  values.reserve(s.size() / 8 + 1);
  std::size_t i = 0;
  const std::size_t n = s.size();
  bool all_blank = true;
  for (char c : s)
    if (!is_space(c)) all_blank = false;
  if (!all_blank) {
    for (;;) {
      std::size_t j = i;
      while (j < n && s[j] != '\\') ++j;
      std::size_t b = i, t = j;
      while (b < t && is_space(s[b])) ++b;
      while (t > b && is_space(s[t - 1])) --t;
      const std::uint64_t at = e.value_offset + b;
      if (b == t)
        p.fail(at, e.tag, "empty value " + std::to_string(values.size() + 1) + " in Contour Data");
      const char* first = s.data() + b;
      const char* last = s.data() + t;
      if (*first == '+') ++first;
      double v = 0.0;
      const auto r = std::from_chars(first, last, v);
      auto token = [&] { return s.substr(b, t - b); };
      if (first == last || r.ec != std::errc{} || r.ptr != last || !std::isfinite(v))
        p.fail(at, e.tag,
               "value " + std::to_string(values.size() + 1) + " of Contour Data is not a finite "
               "decimal number: " + quote(token()));
      if (!geom::in_exact_range(v))
        p.fail(at, e.tag,
               "value " + std::to_string(values.size() + 1) + " of Contour Data, " + token() +
                   ", is outside the supported range (zero or 2^-150 <= |v| < 2^150)");
      values.push_back(v);
      if (j >= n) break;
      i = j + 1;
    }
  }
  if (values.size() % 3 != 0)
    p.fail(e.offset, e.tag,
           "Contour Data holds " + std::to_string(values.size()) +
               " values, not a multiple of 3 (x\\y\\z triplets)");
  std::vector<geom::Point3> pts(values.size() / 3);
  for (std::size_t k = 0; k < pts.size(); ++k)
    pts[k] = {values[3 * k], values[3 * k + 1], values[3 * k + 2]};
  return pts;
}

struct RoiEntry {
  long number = 0;
  bool has_number = false;
  std::string name;
  std::uint64_t offset = 0;
};

struct ContourEntry {
  long ref = 0;
  bool has_ref = false;
  std::vector<RtContour> contours;
  std::uint64_t offset = 0;
};

bool path_is(const std::vector<std::uint32_t>& path, std::uint32_t a) {
  return path.size() == 1 && path[0] == a;
}
bool path_is(const std::vector<std::uint32_t>& path, std::uint32_t a, std::uint32_t b) {
  return path.size() == 2 && path[0] == a && path[1] == b;
}

RtStructSet read_with(dicom::ByteSource& src, const std::string& name) {
  dicom::Parser p(src, name);
  RtStructSet out;
  out.transfer_syntax_uid = p.transfer_syntax();
  out.explicit_vr = p.explicit_vr();
  out.has_preamble = p.has_preamble();

  std::vector<std::uint32_t> path;  // tags of the open sequences
  bool seen_roi_seq = false;
  std::vector<RoiEntry> rois;
  std::vector<ContourEntry> entries;
  RoiEntry roi;
  ContourEntry entry;
  RtContour contour;

  for (;;) {
    const Event e = p.next();
    if (e.kind == Event::Kind::End) break;
    switch (e.kind) {
      case Event::Kind::SequenceStart:
        if (path.empty() && e.tag == kStructureSetRoiSeq) seen_roi_seq = true;
        path.push_back(e.tag);
        break;
      case Event::Kind::SequenceEnd:
        path.pop_back();
        break;
      case Event::Kind::ItemStart:
        if (path_is(path, kStructureSetRoiSeq)) {
          roi = RoiEntry{};
          roi.offset = e.offset;
        } else if (path_is(path, kRoiContourSeq)) {
          entry = ContourEntry{};
          entry.offset = e.offset;
        } else if (path_is(path, kRoiContourSeq, kContourSeq)) {
          contour = RtContour{};
          contour.offset = e.offset;
        }
        break;
      case Event::Kind::ItemEnd:
        if (path_is(path, kStructureSetRoiSeq)) {
          rois.push_back(std::move(roi));
        } else if (path_is(path, kRoiContourSeq)) {
          entries.push_back(std::move(entry));
        } else if (path_is(path, kRoiContourSeq, kContourSeq)) {
          if (contour.geometric_type.empty())
            out.warnings.push_back("contour at byte " + std::to_string(contour.offset) +
                                   " has no Contour Geometric Type (3006,0042)");
          if (contour.declared_points >= 0 &&
              static_cast<std::size_t>(contour.declared_points) != contour.points.size())
            out.warnings.push_back(
                "contour at byte " + std::to_string(contour.offset) +
                ": Number of Contour Points (3006,0046) is " +
                std::to_string(contour.declared_points) + " but Contour Data holds " +
                std::to_string(contour.points.size()) + " points; the data are used");
          entry.contours.push_back(std::move(contour));
        }
        break;
      case Event::Kind::Element:
        if (path_is(path, kStructureSetRoiSeq)) {
          if (e.tag == kRoiNumber) {
            roi.number = parse_integer_string(p, e, "ROI Number");
            roi.has_number = true;
          } else if (e.tag == kRoiName) {
            roi.name = trim(p.value(e));
          }
        } else if (path_is(path, kRoiContourSeq)) {
          if (e.tag == kReferencedRoiNumber) {
            entry.ref = parse_integer_string(p, e, "Referenced ROI Number");
            entry.has_ref = true;
          }
        } else if (path_is(path, kRoiContourSeq, kContourSeq)) {
          if (e.tag == kGeometricType) {
            contour.geometric_type = trim(p.value(e));
            contour.type = contour_type(contour.geometric_type);
          } else if (e.tag == kNumberOfPoints) {
            contour.declared_points = parse_integer_string(p, e, "Number of Contour Points");
          } else if (e.tag == kContourData) {
            contour.points = parse_contour_data(p, e);
          }
        }
        break;
      case Event::Kind::End:
        break;
    }
  }
  if (!seen_roi_seq)
    throw DicomError(name, 0, kStructureSetRoiSeq,
                     "no Structure Set ROI Sequence: not an RT Structure Set");

  std::map<long, std::size_t> by_number;
  for (RoiEntry& r : rois) {
    if (!r.has_number) {
      out.warnings.push_back("Structure Set ROI item at byte " + std::to_string(r.offset) +
                             " has no ROI Number (3006,0022); ignored");
      continue;
    }
    if (by_number.count(r.number)) {
      out.warnings.push_back("ROI Number " + std::to_string(r.number) + " appears twice (item at byte " +
                             std::to_string(r.offset) + " ignored)");
      continue;
    }
    by_number[r.number] = out.rois.size();
    RtRoi x;
    x.number = r.number;
    x.name = std::move(r.name);
    out.rois.push_back(std::move(x));
  }
  for (ContourEntry& c : entries) {
    if (!c.has_ref) {
      out.warnings.push_back("ROI Contour item at byte " + std::to_string(c.offset) +
                             " has no Referenced ROI Number (3006,0084); ignored");
      continue;
    }
    auto it = by_number.find(c.ref);
    if (it == by_number.end()) {
      out.warnings.push_back("ROI Contour item at byte " + std::to_string(c.offset) +
                             " references ROI Number " + std::to_string(c.ref) +
                             ", which the Structure Set ROI Sequence does not list; kept "
                             "without a name");
      by_number[c.ref] = out.rois.size();
      RtRoi x;
      x.number = c.ref;
      out.rois.push_back(std::move(x));
      it = by_number.find(c.ref);
    }
    RtRoi& target = out.rois[it->second];
    if (target.has_contour_item)
      out.warnings.push_back("ROI Number " + std::to_string(c.ref) +
                             " has several ROI Contour items; their contours are merged");
    target.has_contour_item = true;
    for (RtContour& k : c.contours) target.contours.push_back(std::move(k));
  }
  return out;
}

}  // namespace

RtStructSet read_rtstruct(const std::string& path) {
  dicom::FileSource src(path);
  return read_with(src, path);
}

RtStructSet read_rtstruct_bytes(const void* data, std::size_t size, const std::string& name) {
  dicom::MemorySource src(data, size);
  return read_with(src, name);
}

}  // namespace strata::io
