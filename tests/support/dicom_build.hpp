// A small DICOM writer for tests and fuzz seeds, written independently of the reader in
// io/src/dicom*.cpp: data sets as trees of elements, encoded in implicit or explicit VR
// little endian with defined or undefined lengths, optionally wrapped in a Part 10 file.
// Also a builder for RT Structure Sets, and raw byte helpers for hand-made malformed files.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace strata::test::dicom {

struct Elem {
  std::uint32_t tag = 0;
  std::string vr;                               // "SQ" for a sequence
  std::string value;                            // raw bytes (non-sequences)
  std::vector<std::vector<Elem>> items;         // sequences
};

inline Elem el(std::uint32_t tag, const std::string& vr, std::string value) {
  if (value.size() % 2 == 1) value += (vr == "UI" ? '\0' : ' ');
  return Elem{tag, vr, std::move(value), {}};
}
inline Elem sq(std::uint32_t tag, std::vector<std::vector<Elem>> items) {
  return Elem{tag, "SQ", "", std::move(items)};
}

inline void put16(std::string& s, std::uint32_t v) {
  s += static_cast<char>(v & 0xFF);
  s += static_cast<char>((v >> 8) & 0xFF);
}
inline void put32(std::string& s, std::uint32_t v) {
  put16(s, v & 0xFFFF);
  put16(s, v >> 16);
}
inline void put_tag(std::string& s, std::uint32_t tag) {
  put16(s, tag >> 16);
  put16(s, tag & 0xFFFF);
}

struct Encoding {
  bool explicit_vr = true;
  bool undefined_sequences = false;  // sequences end with a sequence delimiter
  bool undefined_items = false;      // items end with an item delimiter
};

inline bool long_vr(const std::string& vr) {
  for (const char* v : {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"})
    if (vr == v) return true;
  return false;
}

inline std::string encode(const std::vector<Elem>& ds, const Encoding& enc);

inline std::string encode_elem(const Elem& e, const Encoding& enc) {
  std::string s;
  put_tag(s, e.tag);
  std::string body;
  const bool seq = e.vr == "SQ";
  if (seq) {
    for (const auto& item : e.items) {
      const std::string inner = encode(item, enc);
      put_tag(body, 0xFFFEE000u);
      put32(body, enc.undefined_items ? 0xFFFFFFFFu : static_cast<std::uint32_t>(inner.size()));
      body += inner;
      if (enc.undefined_items) {
        put_tag(body, 0xFFFEE00Du);
        put32(body, 0);
      }
    }
  } else {
    body = e.value;
  }
  const bool undefined = seq && enc.undefined_sequences;
  const std::uint32_t len = undefined ? 0xFFFFFFFFu : static_cast<std::uint32_t>(body.size());
  if (enc.explicit_vr) {
    s += e.vr;
    if (long_vr(e.vr)) {
      put16(s, 0);
      put32(s, len);
    } else {
      put16(s, len);
    }
  } else {
    put32(s, len);
  }
  s += body;
  if (undefined) {
    put_tag(s, 0xFFFEE0DDu);
    put32(s, 0);
  }
  return s;
}

inline std::string encode(const std::vector<Elem>& ds, const Encoding& enc) {
  std::string s;
  for (const Elem& e : ds) s += encode_elem(e, enc);
  return s;
}

inline const char* kImplicitLE = "1.2.840.10008.1.2";
inline const char* kExplicitLE = "1.2.840.10008.1.2.1";
inline const char* kExplicitBE = "1.2.840.10008.1.2.2";

/// A Part 10 file: preamble, "DICM", file meta (explicit VR LE) naming `ts`, then `dataset`.
inline std::string part10(const std::string& dataset, const std::string& ts, bool preamble = true) {
  std::string meta_body;
  const Encoding ex{true, false, false};
  meta_body += encode_elem(el(0x00020001, "OB", std::string("\0\1", 2)), ex);
  meta_body += encode_elem(el(0x00020002, "UI", "1.2.840.10008.5.1.4.1.1.481.3"), ex);
  meta_body += encode_elem(el(0x00020003, "UI", "1.2.3.4"), ex);
  meta_body += encode_elem(el(0x00020010, "UI", ts), ex);
  std::string glen;
  put32(glen, static_cast<std::uint32_t>(meta_body.size()));
  std::string s;
  if (preamble) s = std::string(128, '\0') + "DICM";
  s += encode_elem(el(0x00020000, "UL", glen), ex);
  s += meta_body;
  return s + dataset;
}

// ---- RT Structure Sets -------------------------------------------------------------

struct Contour {
  std::string type = "CLOSED_PLANAR";
  std::vector<std::array<double, 3>> points;
};
struct Roi {
  long number = 1;
  std::string name;
  std::vector<Contour> contours;
};

inline std::string decimal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The data set of an RT Structure Set holding `rois` (plus a few unrelated elements and
/// a nested sequence the reader must skip).
inline std::vector<Elem> rtstruct_dataset(const std::vector<Roi>& rois) {
  std::vector<Elem> ds;
  ds.push_back(el(0x00080016, "UI", "1.2.840.10008.5.1.4.1.1.481.3"));
  ds.push_back(el(0x00080060, "CS", "RTSTRUCT"));
  ds.push_back(el(0x30060002, "SH", "test set"));
  ds.push_back(sq(0x30060010, {{el(0x00200052, "UI", "1.2.3"),
                                sq(0x30060012, {{el(0x00081150, "UI", "1.2.840.10008.3.1.2.3.1")}})}}));
  std::vector<std::vector<Elem>> roi_items, contour_items;
  for (const Roi& r : rois) {
    roi_items.push_back({el(0x30060022, "IS", std::to_string(r.number)),
                         el(0x30060024, "UI", "1.2.3"), el(0x30060026, "LO", r.name),
                         el(0x30060036, "CS", "MANUAL")});
    std::vector<std::vector<Elem>> cs;
    for (const Contour& c : r.contours) {
      std::string data;
      for (const auto& p : c.points)
        for (double v : p) data += (data.empty() ? "" : "\\") + decimal(v);
      cs.push_back({el(0x30060042, "CS", c.type),
                    el(0x30060046, "IS", std::to_string(c.points.size())),
                    el(0x30060050, "DS", data)});
    }
    contour_items.push_back({el(0x3006002A, "IS", "255\\0\\0"), sq(0x30060040, cs),
                             el(0x30060084, "IS", std::to_string(r.number))});
  }
  ds.push_back(sq(0x30060020, roi_items));
  ds.push_back(sq(0x30060039, contour_items));
  return ds;
}

}  // namespace strata::test::dicom
