// The DICOM layer of the RT Structure Set reader: every encoding it accepts (checked by
// writing the same content with the independent writer in support/dicom_build.hpp), and
// hand-made malformed files with their exact error messages.
#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "check.hpp"
#include "dicom_build.hpp"
#include "strata/io/rtstruct.hpp"

using namespace strata::io;
namespace tb = strata::test::dicom;

namespace {

std::string slurp(const std::string& name) {
  std::ifstream in(std::string(STRATA_TEST_DATA_DIR) + "/rtstruct/" + name, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

RtStructSet read(const std::string& bytes) {
  return read_rtstruct_bytes(bytes.data(), bytes.size(), "t.dcm");
}

// what() of the DicomError the bytes raise, or a marker.
std::string error_of(const std::string& bytes) {
  try {
    read(bytes);
  } catch (const DicomError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("other exception: ") + e.what();
  }
  return "no error";
}

std::vector<tb::Roi> sample_rois() {
  tb::Roi body{1, "Body", {}};
  body.contours.push_back({"CLOSED_PLANAR", {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}}});
  body.contours.push_back(
      {"CLOSED_PLANAR", {{0.1, -0.25, 2.5}, {10, 0, 2.5}, {10, 1e-3, 2.5}, {-3.75, 10, 2.5}}});
  tb::Roi iso{7, "Isocenter", {}};
  iso.contours.push_back({"POINT", {{1.5, -2.5, 3}}});
  tb::Roi empty{3, "Empty \xe9", {}};
  return {body, iso, empty};
}

void check_same_as_written(const RtStructSet& s, const std::vector<tb::Roi>& rois) {
  REQUIRE(s.rois.size() == rois.size());
  for (std::size_t r = 0; r < rois.size(); ++r) {
    CHECK_EQ(s.rois[r].number, rois[r].number);
    CHECK_EQ(s.rois[r].name, rois[r].name);
    REQUIRE(s.rois[r].contours.size() == rois[r].contours.size());
    for (std::size_t c = 0; c < rois[r].contours.size(); ++c) {
      const RtContour& got = s.rois[r].contours[c];
      const tb::Contour& want = rois[r].contours[c];
      CHECK_EQ(got.geometric_type, want.type);
      CHECK_EQ(got.declared_points, static_cast<long>(want.points.size()));
      REQUIRE(got.points.size() == want.points.size());
      for (std::size_t i = 0; i < want.points.size(); ++i) {
        CHECK_EQ(got.points[i].x, want.points[i][0]);
        CHECK_EQ(got.points[i].y, want.points[i][1]);
        CHECK_EQ(got.points[i].z, want.points[i][2]);
      }
    }
  }
}

// The RT set as the writer's ROI list, to write it again.
std::vector<tb::Roi> as_rois(const RtStructSet& s) {
  std::vector<tb::Roi> out;
  for (const RtRoi& r : s.rois) {
    tb::Roi x{r.number, r.name, {}};
    for (const RtContour& c : r.contours) {
      tb::Contour k{c.geometric_type, {}};
      for (const auto& p : c.points) k.points.push_back({p.x, p.y, p.z});
      x.contours.push_back(k);
    }
    out.push_back(x);
  }
  return out;
}

}  // namespace

STRATA_TEST(every_encoding_reads_the_same_contours) {
  const auto rois = sample_rois();
  const auto ds = tb::rtstruct_dataset(rois);
  int variants = 0;
  for (int ex = 0; ex < 2; ++ex)
    for (int us = 0; us < 2; ++us)
      for (int ui = 0; ui < 2; ++ui) {
        const tb::Encoding enc{ex == 1, us == 1, ui == 1};
        const std::string body = tb::encode(ds, enc);
        const std::string ts = ex ? tb::kExplicitLE : tb::kImplicitLE;
        for (int form = 0; form < 3; ++form) {
          // 0: Part 10 with preamble, 1: meta without preamble, 2: bare data set.
          const std::string bytes = form == 2 ? body : tb::part10(body, ts, form == 0);
          const RtStructSet s = read(bytes);
          check_same_as_written(s, rois);
          CHECK_EQ(s.explicit_vr, ex == 1);
          CHECK_EQ(s.has_preamble, form == 0);
          CHECK_EQ(s.transfer_syntax_uid, form == 2 ? std::string() : std::string(ts));
          CHECK(s.warnings.empty());
          ++variants;
        }
      }
  CHECK_EQ(variants, 24);
}

STRATA_TEST(real_files_read_the_same_after_rewriting_in_other_encodings) {
  for (const char* name : {"pydicom_rtstruct.dcm", "rtutils_rt.dcm", "rtutils_dummy_rt.dcm"}) {
    const RtStructSet a = read(slurp(name));
    const auto rois = as_rois(a);
    for (int ex = 0; ex < 2; ++ex) {
      const tb::Encoding enc{ex == 1, true, ex == 1};
      const std::string bytes =
          tb::part10(tb::encode(tb::rtstruct_dataset(rois), enc), ex ? tb::kExplicitLE : tb::kImplicitLE);
      check_same_as_written(read(bytes), rois);
    }
  }
}

STRATA_TEST(file_and_memory_readers_agree) {
  const std::string path = std::string(STRATA_TEST_DATA_DIR) + "/rtstruct/dicompyler_rtss.dcm";
  const RtStructSet a = read_rtstruct(path);
  const RtStructSet b = read(slurp("dicompyler_rtss.dcm"));
  const auto ra = as_rois(a), rb = as_rois(b);
  REQUIRE(ra.size() == rb.size());
  std::size_t points = 0;
  for (std::size_t r = 0; r < ra.size(); ++r) {
    REQUIRE(ra[r].contours.size() == rb[r].contours.size());
    for (std::size_t c = 0; c < ra[r].contours.size(); ++c) {
      CHECK(ra[r].contours[c].points == rb[r].contours[c].points);
      points += ra[r].contours[c].points.size();
    }
  }
  CHECK_EQ(points, std::size_t{51846 + 88 + 9062 + 4732 + 19956 + 64 + 162 + 616 + 1632});
}

namespace {
// An explicit VR sequence written with VR UN: its items are in implicit VR, as DICOM
// prescribes for UN. Defined or undefined length.
std::string un_sequence(std::uint32_t tag, const std::vector<std::vector<tb::Elem>>& items,
                        bool undefined) {
  const tb::Encoding imp{false, false, false};
  std::string body;
  for (const auto& item : items) {
    const std::string inner = tb::encode(item, imp);
    tb::put_tag(body, 0xFFFEE000u);
    tb::put32(body, static_cast<std::uint32_t>(inner.size()));
    body += inner;
  }
  std::string s;
  tb::put_tag(s, tag);
  s += "UN";
  tb::put16(s, 0);
  tb::put32(s, undefined ? 0xFFFFFFFFu : static_cast<std::uint32_t>(body.size()));
  s += body;
  if (undefined) {
    tb::put_tag(s, 0xFFFEE0DDu);
    tb::put32(s, 0);
  }
  return s;
}
}  // namespace

STRATA_TEST(sequences_written_as_un_are_read_as_implicit_vr) {
  const auto rois = sample_rois();
  const auto ds = tb::rtstruct_dataset(rois);
  const tb::Encoding ex{true, false, false};
  for (int undefined = 0; undefined < 2; ++undefined) {
    std::string body;
    for (const tb::Elem& e : ds) {
      if (e.tag == 0x30060020u || e.tag == 0x30060039u)
        body += un_sequence(e.tag, e.items, undefined == 1);
      else
        body += tb::encode_elem(e, ex);
    }
    check_same_as_written(read(tb::part10(body, tb::kExplicitLE)), rois);
  }
}

STRATA_TEST(count_mismatch_and_dangling_references_are_warnings) {
  std::vector<tb::Elem> ds = tb::rtstruct_dataset(sample_rois());
  // Claim 5 points for the first contour, which has 4; reference a missing ROI 9.
  auto& contour_items = ds.back().items;
  contour_items[0][1].items[0][1] = tb::el(0x30060046, "IS", "5");
  contour_items[1][2] = tb::el(0x30060084, "IS", "9");
  const std::string bytes = tb::part10(tb::encode(ds, {}), tb::kExplicitLE);
  const RtStructSet s = read(bytes);
  REQUIRE(s.warnings.size() == 2);
  // The first contour's item header precedes its (3006,0042) element (8 + 8 bytes).
  const std::size_t item = bytes.find("CLOSED_PLANAR") - 16;
  CHECK_EQ(s.warnings[0], "contour at byte " + std::to_string(item) +
                              ": Number of Contour Points (3006,0046) is 5 but Contour Data "
                              "holds 4 points; the data are used");
  CHECK(s.warnings[1].find("references ROI Number 9, which the Structure Set ROI Sequence does "
                           "not list; kept without a name") != std::string::npos);
  REQUIRE(s.rois.size() == 4);
  CHECK_EQ(s.rois[3].number, 9L);
  CHECK_EQ(s.rois[3].contours.size(), std::size_t{1});
  CHECK(!s.rois[1].has_contour_item);  // ROI 7 lost its item to the dangling reference
}

// ---- Malformed files: exact errors ------------------------------------------------

namespace {
const tb::Encoding kEx{true, false, false};
const tb::Encoding kExUndef{true, true, true};

// A valid file split into the part before the ROI Contour Sequence and that sequence.
struct Split {
  std::string prefix, last;
};
Split split_file(const tb::Encoding& enc) {
  auto ds = tb::rtstruct_dataset(sample_rois());
  const tb::Elem last = ds.back();
  ds.pop_back();
  return {tb::part10(tb::encode(ds, enc), enc.explicit_vr ? tb::kExplicitLE : tb::kImplicitLE),
          tb::encode_elem(last, enc)};
}
std::string at(std::size_t offset) { return "t.dcm: byte " + std::to_string(offset) + ": "; }
}  // namespace

STRATA_TEST(truncated_files) {
  const Split f = split_file(kEx);
  const std::size_t p = f.prefix.size();
  const std::size_t body = f.last.size() - 12;
  CHECK_EQ(error_of(f.prefix + f.last.substr(0, f.last.size() - 3)),
           at(p) + "(3006,0039): sequence length " + std::to_string(body) + " exceeds the " +
               std::to_string(body - 3) + " bytes left in the file");
  CHECK_EQ(error_of(f.prefix + f.last.substr(0, 5)),
           at(p) + "truncated element header (5 bytes left in the file)");
  CHECK_EQ(error_of(f.prefix + f.last.substr(0, 10)),
           at(p) + "(3006,0039): truncated element header (10 bytes left in the file)");

  const Split u = split_file(kExUndef);
  const std::string cut = u.prefix + u.last.substr(0, u.last.size() - 8);  // no delimiter
  CHECK_EQ(error_of(cut), at(cut.size()) + "(3006,0039): sequence of undefined length opened at byte " +
                              std::to_string(u.prefix.size()) +
                              " is not closed before the end of the file");
  CHECK_EQ(error_of(std::string(100, '\0').substr(0, 3)),
           at(0) + "truncated element header (3 bytes left in the file)");
}

STRATA_TEST(every_truncation_of_real_files_gives_a_dicom_error_or_a_result) {
  for (const char* name : {"rtutils_rt.dcm", "pydicom_rtstruct.dcm", "dicompyler_rtss.dcm"}) {
    const std::string bytes = slurp(name);
    const std::size_t step = bytes.size() > 100000 ? 48611 : 1;
    std::size_t errors = 0, results = 0, other = 0;
    for (std::size_t n = 0; n < bytes.size(); n += step) {
      try {
        read_rtstruct_bytes(bytes.data(), n, "cut");
        ++results;
      } catch (const DicomError&) {
        ++errors;
      } catch (...) {
        ++other;
      }
    }
    CHECK_EQ(other, std::size_t{0});
    CHECK(errors > 0);
  }
}

STRATA_TEST(wrong_lengths) {
  // A Structure Set ROI Sequence of length 12 whose item claims 100 bytes.
  std::string ds;
  tb::put_tag(ds, 0x30060020u);
  ds += "SQ";
  tb::put16(ds, 0);
  tb::put32(ds, 12);
  tb::put_tag(ds, 0xFFFEE000u);
  tb::put32(ds, 100);
  ds += "abcd";
  std::string file = tb::part10(ds, tb::kExplicitLE);
  const std::size_t p = file.size() - ds.size();
  CHECK_EQ(error_of(file), at(p + 12) + "(FFFE,E000): item length 100 exceeds the 4 bytes left in "
                                        "sequence (3006,0020) at byte " + std::to_string(p));

  // An item of 12 bytes holding an element that claims 20.
  ds.clear();
  tb::put_tag(ds, 0x30060020u);
  ds += "SQ";
  tb::put16(ds, 0);
  tb::put32(ds, 20);
  tb::put_tag(ds, 0xFFFEE000u);
  tb::put32(ds, 12);
  tb::put_tag(ds, 0x30060022u);
  ds += "IS";
  tb::put16(ds, 20);
  ds += "1   ";
  file = tb::part10(ds, tb::kExplicitLE);
  const std::size_t q = file.size() - ds.size();
  CHECK_EQ(error_of(file), at(q + 20) + "(3006,0022): value length 20 exceeds the 4 bytes left in "
                                        "the item at byte " + std::to_string(q + 12));

  // Implicit VR element longer than the file.
  ds.clear();
  tb::put_tag(ds, 0x00080060u);
  tb::put32(ds, 1000);
  ds += "RTSTRUCT";
  CHECK_EQ(error_of(ds), at(0) + "(0008,0060): value length 1000 exceeds the 8 bytes left in the file");
}

STRATA_TEST(nesting_bombs_stop_at_the_depth_limit) {
  for (int ex = 0; ex < 2; ++ex) {
    // 1000 nested sequences of undefined length, each in an item of undefined length;
    // implicit VR marks them by the undefined length alone (an unknown tag).
    std::string ds;
    std::vector<std::size_t> starts;
    for (int k = 0; k < 1000; ++k) {
      starts.push_back(ds.size());
      tb::put_tag(ds, 0x00091010u);
      if (ex) {
        ds += "SQ";
        tb::put16(ds, 0);
      }
      tb::put32(ds, 0xFFFFFFFFu);
      tb::put_tag(ds, 0xFFFEE000u);
      tb::put32(ds, 0xFFFFFFFFu);
    }
    const std::string file = tb::part10(ds, ex ? tb::kExplicitLE : tb::kImplicitLE);
    const std::size_t p = file.size() - ds.size();
    CHECK_EQ(error_of(file), at(p + starts[kMaxSequenceDepth]) +
                                 "(0009,1010): sequences nested deeper than 64 levels");
  }
  // Defined lengths: a tower of sequences each exactly holding the next.
  std::string inner;
  for (int k = 0; k < 100; ++k) {
    std::string item;
    tb::put_tag(item, 0xFFFEE000u);
    tb::put32(item, static_cast<std::uint32_t>(inner.size()));
    item += inner;
    std::string seq;
    tb::put_tag(seq, 0x00091010u);
    seq += "SQ";
    tb::put16(seq, 0);
    tb::put32(seq, static_cast<std::uint32_t>(item.size()));
    inner = seq + item;
  }
  const std::string file = tb::part10(inner, tb::kExplicitLE);
  const std::size_t p = file.size() - inner.size();
  CHECK_EQ(error_of(file), at(p + 20 * kMaxSequenceDepth) +
                               "(0009,1010): sequences nested deeper than 64 levels");
}

STRATA_TEST(many_empty_items_are_fine) {
  // Width is not limited, only depth: 100000 empty items in one sequence.
  std::string ds;
  tb::put_tag(ds, 0x30060020u);
  ds += "SQ";
  tb::put16(ds, 0);
  tb::put32(ds, 0xFFFFFFFFu);
  for (int k = 0; k < 100000; ++k) {
    tb::put_tag(ds, 0xFFFEE000u);
    tb::put32(ds, 0);
  }
  tb::put_tag(ds, 0xFFFEE0DDu);
  tb::put32(ds, 0);
  const RtStructSet s = read(tb::part10(ds, tb::kExplicitLE));
  CHECK(s.rois.empty());
  CHECK_EQ(s.warnings.size(), std::size_t{100000});  // every item lacks an ROI Number
}

STRATA_TEST(odd_vrs) {
  auto with_vr = [](const std::string& vr) {
    std::string ds;
    tb::put_tag(ds, 0x00080060u);
    ds += vr;
    tb::put16(ds, 8);
    ds += "RTSTRUCT";
    return tb::part10(ds, tb::kExplicitLE);
  };
  const std::size_t p = with_vr("CS").size() - 16;
  CHECK_EQ(error_of(with_vr("ZZ")), at(p) + "(0008,0060): invalid VR 'ZZ'");
  CHECK_EQ(error_of(with_vr("cs")), at(p) + "(0008,0060): invalid VR 'cs'");
  CHECK_EQ(error_of(with_vr(std::string("\x01\xFF", 2))), at(p) + "(0008,0060): invalid VR '\\x01\\xFF'");
  // Undefined length is for sequences only (UN with undefined length is a sequence).
  std::string ds;
  tb::put_tag(ds, 0x7FE00010u);
  ds += "OB";
  tb::put16(ds, 0);
  tb::put32(ds, 0xFFFFFFFFu);
  const std::string file = tb::part10(ds, tb::kExplicitLE);
  CHECK_EQ(error_of(file), at(file.size() - 12) +
                               "(7FE0,0010): undefined length is only supported for sequences (VR OB)");
}

STRATA_TEST(unsupported_transfer_syntaxes) {
  const std::string body = tb::encode(tb::rtstruct_dataset(sample_rois()), kEx);
  CHECK_EQ(error_of(tb::part10(body, tb::kExplicitBE)),
           at(132) + "(0002,0010): transfer syntax explicit VR big endian (1.2.840.10008.1.2.2) is "
                     "not supported");
  CHECK_EQ(error_of(tb::part10(body, "1.2.840.10008.1.2.1.99")),
           at(132) + "(0002,0010): transfer syntax deflated explicit VR little endian "
                     "(1.2.840.10008.1.2.1.99) is not supported");
  // A compressed-pixel transfer syntax keeps the data set in explicit VR little endian.
  check_same_as_written(read(tb::part10(body, "1.2.840.10008.1.2.4.50")), sample_rois());
  // No transfer syntax at all.
  std::string meta;
  meta += tb::encode_elem(tb::el(0x00020001, "OB", std::string("\0\1", 2)), kEx);
  CHECK_EQ(error_of(std::string(128, '\0') + "DICM" + meta + body),
           at(132) + "(0002,0010): file meta group has no Transfer Syntax UID");
}

STRATA_TEST(misplaced_delimiters_and_items) {
  auto file = [](const std::string& ds) { return tb::part10(ds, tb::kExplicitLE); };
  std::string ds;
  tb::put_tag(ds, 0xFFFEE000u);
  tb::put32(ds, 0);
  std::string f = file(ds);
  CHECK_EQ(error_of(f), at(f.size() - 8) + "(FFFE,E000): item outside a sequence");
  ds.clear();
  tb::put_tag(ds, 0xFFFEE00Du);
  tb::put32(ds, 0);
  f = file(ds);
  CHECK_EQ(error_of(f), at(f.size() - 8) + "(FFFE,E00D): item delimiter outside an item of undefined length");
  ds.clear();
  tb::put_tag(ds, 0xFFFEE0DDu);
  tb::put32(ds, 0);
  f = file(ds);
  CHECK_EQ(error_of(f), at(f.size() - 8) + "(FFFE,E0DD): sequence delimiter outside a sequence");
  // A sequence holding an element instead of an item.
  ds.clear();
  tb::put_tag(ds, 0x30060020u);
  ds += "SQ";
  tb::put16(ds, 0);
  tb::put32(ds, 10);
  ds += tb::encode_elem(tb::el(0x30060022, "IS", "1 "), kEx);
  f = file(ds);
  CHECK_EQ(error_of(f), at(f.size() - 10) +
                            "(3006,0022): expected an item (FFFE,E000) in sequence (3006,0020)");
  // A sequence delimiter inside a sequence of defined length.
  ds.clear();
  tb::put_tag(ds, 0x30060020u);
  ds += "SQ";
  tb::put16(ds, 0);
  tb::put32(ds, 8);
  tb::put_tag(ds, 0xFFFEE0DDu);
  tb::put32(ds, 0);
  f = file(ds);
  CHECK_EQ(error_of(f), at(f.size() - 8) +
                            "(FFFE,E0DD): sequence delimiter in sequence (3006,0020) of defined length");
  // An undefined-length item that runs past the end of its defined-length sequence.
  ds.clear();
  tb::put_tag(ds, 0x30060020u);
  ds += "SQ";
  tb::put16(ds, 0);
  tb::put32(ds, 18);
  tb::put_tag(ds, 0xFFFEE000u);
  tb::put32(ds, 0xFFFFFFFFu);
  ds += tb::encode_elem(tb::el(0x30060022, "IS", "1 "), kEx);
  ds += tb::encode_elem(tb::el(0x30060026, "LO", "x "), kEx);
  f = file(ds);
  const std::size_t p = f.size() - ds.size();
  CHECK_EQ(error_of(f), at(p + 30) + "(FFFE,E000): item of undefined length opened at byte " +
                            std::to_string(p + 12) + " is not closed before the end of sequence "
                            "(3006,0020) at byte " + std::to_string(p));
}

namespace {
// A file whose first contour's Contour Data is `data`; returns the bytes and where the
// value starts.
std::string with_contour_data(const std::string& data, std::size_t& value_offset) {
  std::vector<tb::Elem> ds = tb::rtstruct_dataset(sample_rois());
  ds.back().items[0][1].items[0][2] = tb::el(0x30060050, "DS", data);
  const std::string bytes = tb::part10(tb::encode(ds, kEx), tb::kExplicitLE);
  value_offset = bytes.find(data);
  return bytes;
}
}  // namespace

STRATA_TEST(bad_values) {
  std::size_t v = 0;
  std::string f = with_contour_data("1\\2 ", v);
  CHECK_EQ(error_of(f), at(v - 8) + "(3006,0050): Contour Data holds 2 values, not a multiple of 3 "
                                    "(x\\y\\z triplets)");
  f = with_contour_data("1\\abc\\3 ", v);
  CHECK_EQ(error_of(f), at(v + 2) + "(3006,0050): value 2 of Contour Data is not a finite decimal "
                                    "number: 'abc'");
  f = with_contour_data("1\\2\\ 1e999", v);
  CHECK_EQ(error_of(f), at(v + 5) + "(3006,0050): value 3 of Contour Data is not a finite decimal "
                                    "number: '1e999'");
  f = with_contour_data("nan\\2\\3 ", v);
  CHECK_EQ(error_of(f), at(v) + "(3006,0050): value 1 of Contour Data is not a finite decimal "
                                "number: 'nan'");
  f = with_contour_data("1\\\\3 ", v);
  CHECK_EQ(error_of(f), at(v + 2) + "(3006,0050): empty value 2 in Contour Data");
  f = with_contour_data("1\\2\\1e-200 ", v);
  CHECK_EQ(error_of(f), at(v + 4) + "(3006,0050): value 3 of Contour Data, 1e-200, is outside the "
                                    "supported range (zero or 2^-150 <= |v| < 2^150)");
  // Spaces around values and a leading + are allowed.
  f = with_contour_data(" +1.5 \\-2e1\\  3  ", v);
  const RtStructSet s = read(f);
  REQUIRE(s.rois[0].contours[0].points.size() == 1);
  CHECK_EQ(s.rois[0].contours[0].points[0].x, 1.5);
  CHECK_EQ(s.rois[0].contours[0].points[0].y, -20.0);
  CHECK_EQ(s.rois[0].contours[0].points[0].z, 3.0);

  std::vector<tb::Elem> ds = tb::rtstruct_dataset(sample_rois());
  ds[ds.size() - 2].items[0][0] = tb::el(0x30060022, "IS", "x1");
  f = tb::part10(tb::encode(ds, kEx), tb::kExplicitLE);
  CHECK_EQ(error_of(f), at(f.find("x1") - 8) + "(3006,0022): ROI Number is not an integer: 'x1'");
}

STRATA_TEST(not_an_rt_structure_set) {
  std::vector<tb::Elem> ds{tb::el(0x00080060, "CS", "CT")};
  CHECK_EQ(error_of(tb::encode(ds, kEx)),
           at(0) + "(3006,0020): no Structure Set ROI Sequence: not an RT Structure Set");
  CHECK_EQ(error_of(""), at(0) + "(3006,0020): no Structure Set ROI Sequence: not an RT Structure Set");
  try {
    read_rtstruct("/nonexistent/plan.dcm");
    CHECK(false);
  } catch (const DicomError& e) {
    CHECK_EQ(std::string(e.what()), "/nonexistent/plan.dcm: byte 0: cannot open file");
    CHECK_EQ(e.tag(), DicomError::kNoTag);
    CHECK_EQ(e.reason(), "cannot open file");
    CHECK_EQ(e.message(), "byte 0: cannot open file");
  }
}

STRATA_TEST(a_directory_is_not_a_file) {
  const std::string dir = std::string(STRATA_TEST_DATA_DIR) + "/rtstruct";
  try {
    read_rtstruct(dir);
    CHECK(false);
  } catch (const DicomError& e) {
    CHECK_EQ(std::string(e.what()), dir + ": byte 0: is a directory, not a file");
  }
}

STRATA_TEST(error_fields) {
  std::string ds;
  tb::put_tag(ds, 0x00080060u);
  tb::put32(ds, 1000);
  try {
    read_rtstruct_bytes(ds.data(), ds.size(), "x.dcm");
    CHECK(false);
  } catch (const DicomError& e) {
    CHECK_EQ(e.file(), "x.dcm");
    CHECK_EQ(e.offset(), std::uint64_t{0});
    CHECK_EQ(e.tag(), 0x00080060u);
    CHECK_EQ(e.reason(), "value length 1000 exceeds the 0 bytes left in the file");
    const strata::io::InputError& base = e;
    CHECK_EQ(base.message(), "byte 0: (0008,0060): value length 1000 exceeds the 0 bytes left in the file");
  }
}

STRATA_TEST(random_corruptions_give_only_dicom_errors) {
  const std::string base = slurp("rtutils_dummy_rt.dcm");
  std::mt19937 rng(12345);
  std::size_t errors = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    std::string b = base;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < flips; ++k) {
      const std::size_t at_byte = rng() % b.size();
      b[at_byte] = static_cast<char>(rng() & 0xFF);
    }
    try {
      const RtStructSet s = read_rtstruct_bytes(b.data(), b.size(), "c");
      for (const RtRoi& r : s.rois) {
        try {
          prepare_roi(r);
        } catch (const RtGeometryError&) {
        }
      }
    } catch (const DicomError&) {
      ++errors;
    }
  }
  CHECK(errors > 30);
}

STRATA_TEST_MAIN()
