// The DICOM pull parser: file meta, element headers in both little-endian encodings,
// sequences and items on an explicit stack (no recursion).
#include "dicom.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

namespace strata::io {

namespace {
std::string located_reason(std::uint64_t offset, std::uint32_t tag, const std::string& reason) {
  std::string s = "byte " + std::to_string(offset) + ": ";
  if (tag != DicomError::kNoTag) s += dicom::tag_string(tag) + ": ";
  return s + reason;
}
}  // namespace

DicomError::DicomError(std::string file, std::uint64_t offset, std::uint32_t tag,
                       std::string reason)
    : InputError(InputLocation{std::move(file), 0, InputLocation::kNone, InputLocation::kNone},
                 located_reason(offset, tag, reason)),
      offset_(offset),
      tag_(tag),
      reason_(std::move(reason)) {}

namespace dicom {

std::string tag_string(std::uint32_t tag) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "(%04X,%04X)", static_cast<unsigned>(tag >> 16),
                static_cast<unsigned>(tag & 0xFFFFu));
  return buf;
}

void MemorySource::read(std::uint64_t offset, void* out, std::size_t n) {
  if (n != 0) std::memcpy(out, data_ + offset, n);
}

namespace {
constexpr std::size_t kWindow = 1 << 16;
}

FileSource::FileSource(const std::string& path) : path_(path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw DicomError(path, 0, DicomError::kNoTag, "is a directory, not a file");
  in_.open(path, std::ios::binary);
  if (!in_) throw DicomError(path, 0, DicomError::kNoTag, "cannot open file");
  in_.seekg(0, std::ios::end);
  const auto end = in_.tellg();
  if (end < 0) throw DicomError(path, 0, DicomError::kNoTag, "cannot determine the file size");
  size_ = static_cast<std::uint64_t>(end);
  window_.resize(kWindow);
}

void FileSource::read(std::uint64_t offset, void* out, std::size_t n) {
  if (n == 0) return;
  if (offset >= window_start_ && offset + n <= window_start_ + window_size_) {
    std::memcpy(out, window_.data() + (offset - window_start_), n);
    return;
  }
  auto fetch = [&](std::uint64_t at, char* dst, std::size_t count) {
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
    in_.read(dst, static_cast<std::streamsize>(count));
    if (static_cast<std::size_t>(in_.gcount()) != count)
      throw DicomError(path_, at, DicomError::kNoTag, "read error");
  };
  if (n > kWindow) {
    fetch(offset, static_cast<char*>(out), n);
    return;
  }
  window_start_ = offset;
  window_size_ = static_cast<std::size_t>(std::min<std::uint64_t>(kWindow, size_ - offset));
  fetch(offset, window_.data(), window_size_);
  std::memcpy(out, window_.data(), n);
}

namespace {

bool is_long_vr(const char* vr) {
  static const char* const kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ",
                                      "SV", "UC", "UN", "UR", "UT", "UV"};
  for (const char* v : kLong)
    if (vr[0] == v[0] && vr[1] == v[1]) return true;
  return false;
}

bool is_short_vr(const char* vr) {
  static const char* const kShort[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD",
                                       "IS", "LO", "LT", "PN", "SH", "SL", "SS", "ST", "TM",
                                       "UI", "UL", "US"};
  for (const char* v : kShort)
    if (vr[0] == v[0] && vr[1] == v[1]) return true;
  return false;
}

// Sequences an RT Structure Set may hold, for data sets in implicit VR (where a sequence of
// defined length is only recognisable by its tag). Unknown sequences of defined length are
// skipped whole, which is all the reader needs.
bool is_known_sequence(std::uint32_t tag) {
  switch (tag) {
    case make_tag(0x3006, 0x0010): case make_tag(0x3006, 0x0012): case make_tag(0x3006, 0x0014):
    case make_tag(0x3006, 0x0016): case make_tag(0x3006, 0x0018): case make_tag(0x3006, 0x0020):
    case make_tag(0x3006, 0x0030): case make_tag(0x3006, 0x0039): case make_tag(0x3006, 0x0040):
    case make_tag(0x3006, 0x0080): case make_tag(0x3006, 0x0086): case make_tag(0x3006, 0x00A0):
    case make_tag(0x3006, 0x00B0): case make_tag(0x0008, 0x1110): case make_tag(0x0008, 0x1111):
    case make_tag(0x0008, 0x1115): case make_tag(0x0008, 0x1140): case make_tag(0x0008, 0x1032):
    case make_tag(0x0008, 0x1250): case make_tag(0x300C, 0x0002): case make_tag(0x300C, 0x0060):
      return true;
    default:
      return false;
  }
}

const char* implicit_vr(std::uint32_t tag) {
  if (is_known_sequence(tag)) return "SQ";
  switch (tag) {
    case make_tag(0x3006, 0x0022): case make_tag(0x3006, 0x0046): case make_tag(0x3006, 0x0084):
      return "IS";
    case make_tag(0x3006, 0x0026): return "LO";
    case make_tag(0x3006, 0x0042): return "CS";
    case make_tag(0x3006, 0x0050): return "DS";
    case make_tag(0x0008, 0x0016): case make_tag(0x0008, 0x0018): return "UI";
    case make_tag(0x0008, 0x0060): return "CS";
    default: return "UN";
  }
}

std::string vr_printable(const unsigned char* b) {
  std::string s;
  for (int i = 0; i < 2; ++i) {
    if (b[i] >= 0x20 && b[i] < 0x7F) {
      s += static_cast<char>(b[i]);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", b[i]);
      s += buf;
    }
  }
  return s;
}

std::string trim_uid(std::string s) {
  while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && s[b] == ' ') ++b;
  return s.substr(b);
}

}  // namespace

Parser::Parser(ByteSource& source, std::string name) : src_(source), name_(std::move(name)) {
  const std::uint64_t size = src_.size();
  char magic[4] = {0, 0, 0, 0};
  if (size >= 132) src_.read(128, magic, 4);
  if (size >= 132 && std::memcmp(magic, "DICM", 4) == 0) {
    has_preamble_ = true;
    pos_ = 132;
    read_meta();
    return;
  }
  if (size >= 8 && u16(0) == 0x0002) {  // file meta without the preamble
    pos_ = 0;
    read_meta();
    return;
  }
  // A bare data set: guess the encoding from the first element header.
  explicit_vr_ = false;
  if (size >= 6) {
    unsigned char vr[2];
    src_.read(4, vr, 2);
    const char v[2] = {static_cast<char>(vr[0]), static_cast<char>(vr[1])};
    explicit_vr_ = is_long_vr(v) || is_short_vr(v);
  }
}

std::uint16_t Parser::u16(std::uint64_t offset) {
  unsigned char b[2];
  src_.read(offset, b, 2);
  return static_cast<std::uint16_t>(b[0] | (b[1] << 8));
}

std::uint32_t Parser::u32(std::uint64_t offset) {
  unsigned char b[4];
  src_.read(offset, b, 4);
  return std::uint32_t{b[0]} | (std::uint32_t{b[1]} << 8) | (std::uint32_t{b[2]} << 16) |
         (std::uint32_t{b[3]} << 24);
}

void Parser::fail(std::uint64_t offset, std::uint32_t tag, const std::string& msg) const {
  throw DicomError(name_, offset, tag, msg);
}

std::uint64_t Parser::limit() const {
  for (auto it = stack_.rbegin(); it != stack_.rend(); ++it)
    if (it->defined) return it->end;
  return src_.size();
}

void Parser::read_meta() {
  const std::uint64_t size = src_.size();
  const std::uint64_t meta_start = pos_;
  std::string ts;
  bool have_ts = false;
  while (pos_ + 8 <= size && u16(pos_) == 0x0002) {
    const std::uint32_t tag = make_tag(0x0002, u16(pos_ + 2));
    unsigned char vrb[2];
    src_.read(pos_ + 4, vrb, 2);
    const char vr[2] = {static_cast<char>(vrb[0]), static_cast<char>(vrb[1])};
    std::uint64_t header = 8;
    std::uint64_t len = 0;
    if (is_long_vr(vr)) {
      if (pos_ + 12 > size) fail(pos_, tag, "truncated element header in the file meta group");
      header = 12;
      len = u32(pos_ + 8);
    } else if (is_short_vr(vr)) {
      len = u16(pos_ + 6);
    } else {
      fail(pos_, tag, "invalid VR '" + vr_printable(vrb) + "' in the file meta group");
    }
    if (vr[0] == 'S' && vr[1] == 'Q') fail(pos_, tag, "sequence in the file meta group");
    if (len == kUndefinedLength) fail(pos_, tag, "undefined length in the file meta group");
    if (len > size - (pos_ + header))
      fail(pos_, tag,
           "value length " + std::to_string(len) + " exceeds the " +
               std::to_string(size - (pos_ + header)) + " bytes left in the file");
    if (tag == make_tag(0x0002, 0x0010)) {
      ts.resize(static_cast<std::size_t>(len));
      src_.read(pos_ + header, ts.data(), ts.size());
      have_ts = true;
    }
    pos_ += header + len;
  }
  if (!have_ts)
    fail(meta_start, make_tag(0x0002, 0x0010), "file meta group has no Transfer Syntax UID");
  transfer_syntax_ = trim_uid(ts);
  if (transfer_syntax_ == "1.2.840.10008.1.2") {
    explicit_vr_ = false;
  } else if (transfer_syntax_ == "1.2.840.10008.1.2.2") {
    fail(meta_start, make_tag(0x0002, 0x0010),
         "transfer syntax explicit VR big endian (1.2.840.10008.1.2.2) is not supported");
  } else if (transfer_syntax_ == "1.2.840.10008.1.2.1.99") {
    fail(meta_start, make_tag(0x0002, 0x0010),
         "transfer syntax deflated explicit VR little endian (1.2.840.10008.1.2.1.99) is not "
         "supported");
  } else {
    // Explicit VR little endian, and every compressed transfer syntax (they only change
    // how pixel data is encapsulated; the data set itself is explicit VR little endian).
    explicit_vr_ = true;
  }
}

Event Parser::next() {
  Event ev;
  ev.depth = sequence_depth_;
  if (ended_) return ev;

  if (!stack_.empty() && stack_.back().defined && pos_ == stack_.back().end) {
    const Container c = stack_.back();
    stack_.pop_back();
    if (c.is_sequence) {
      --sequence_depth_;
      ev.kind = Event::Kind::SequenceEnd;
    } else {
      ev.kind = Event::Kind::ItemEnd;
    }
    ev.tag = c.tag;
    ev.offset = pos_;
    ev.depth = sequence_depth_;
    return ev;
  }

  const std::uint64_t lim = limit();
  // Which container the limit belongs to, for messages.
  std::string inside = "the file";
  for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {
    if (it->defined) {
      inside = it->is_sequence
                   ? "sequence " + tag_string(it->tag) + " at byte " + std::to_string(it->start)
                   : "the item at byte " + std::to_string(it->start);
      break;
    }
  }

  if (pos_ == lim) {
    if (stack_.empty()) {
      ended_ = true;
      ev.offset = pos_;
      return ev;
    }
    const Container& c = stack_.back();
    fail(pos_, c.tag,
         std::string(c.is_sequence ? "sequence" : "item") + " of undefined length opened at byte " +
             std::to_string(c.start) + " is not closed before the end of " + inside);
  }
  if (lim - pos_ < 8)
    fail(pos_, DicomError::kNoTag,
         "truncated element header (" + std::to_string(lim - pos_) + " bytes left in " + inside +
             ")");

  const std::uint64_t start = pos_;
  const std::uint32_t tag = (std::uint32_t{u16(pos_)} << 16) | u16(pos_ + 2);
  ev.tag = tag;
  ev.offset = start;

  if (!stack_.empty() && stack_.back().is_sequence) {
    const Container& seq = stack_.back();
    if (tag == kItem) {
      const std::uint32_t len = u32(pos_ + 4);
      pos_ += 8;
      Container item{false, kItem, start, len != kUndefinedLength, lim, seq.explicit_vr};
      if (item.defined) {
        if (len > lim - pos_)
          fail(start, kItem,
               "item length " + std::to_string(len) + " exceeds the " +
                   std::to_string(lim - pos_) + " bytes left in " + inside);
        item.end = pos_ + len;
      }
      stack_.push_back(item);
      ev.kind = Event::Kind::ItemStart;
      ev.tag = kItem;
      return ev;
    }
    if (tag == kSequenceDelimiter) {
      if (seq.defined)
        fail(start, tag,
             "sequence delimiter in sequence " + tag_string(seq.tag) + " of defined length");
      pos_ += 8;
      ev.tag = seq.tag;
      stack_.pop_back();
      --sequence_depth_;
      ev.kind = Event::Kind::SequenceEnd;
      ev.depth = sequence_depth_;
      return ev;
    }
    fail(start, tag, "expected an item (FFFE,E000) in sequence " + tag_string(seq.tag));
  }

  if (tag == kItemDelimiter) {
    if (stack_.empty() || stack_.back().defined)
      fail(start, tag, "item delimiter outside an item of undefined length");
    pos_ += 8;
    stack_.pop_back();
    ev.kind = Event::Kind::ItemEnd;
    ev.tag = kItem;
    return ev;
  }
  if (tag == kItem) fail(start, tag, "item outside a sequence");
  if (tag == kSequenceDelimiter) fail(start, tag, "sequence delimiter outside a sequence");

  const bool ex = stack_.empty() ? explicit_vr_ : stack_.back().explicit_vr;
  std::uint64_t header = 8;
  std::uint32_t len = 0;
  if (ex) {
    unsigned char vrb[2];
    src_.read(pos_ + 4, vrb, 2);
    ev.vr[0] = static_cast<char>(vrb[0]);
    ev.vr[1] = static_cast<char>(vrb[1]);
    if (is_long_vr(ev.vr)) {
      if (lim - pos_ < 12)
        fail(start, tag,
             "truncated element header (" + std::to_string(lim - pos_) + " bytes left in " +
                 inside + ")");
      header = 12;
      len = u32(pos_ + 8);
    } else if (is_short_vr(ev.vr)) {
      len = u16(pos_ + 6);
    } else {
      fail(start, tag, "invalid VR '" + vr_printable(vrb) + "'");
    }
  } else {
    const char* vr = implicit_vr(tag);
    ev.vr[0] = vr[0];
    ev.vr[1] = vr[1];
    len = u32(pos_ + 4);
  }

  const bool is_sq = ev.vr[0] == 'S' && ev.vr[1] == 'Q';
  const bool is_un = ev.vr[0] == 'U' && ev.vr[1] == 'N';
  const bool sequence =
      is_sq || (!ex && len == kUndefinedLength) ||
      (ex && is_un && (len == kUndefinedLength || is_known_sequence(tag)));
  if (sequence) {
    if (sequence_depth_ >= kMaxSequenceDepth)
      fail(start, tag,
           "sequences nested deeper than " + std::to_string(kMaxSequenceDepth) + " levels");
    pos_ += header;
    // A sequence written with VR UN holds its items in implicit VR little endian.
    Container seq{true, tag, start, len != kUndefinedLength, lim, ex && !is_un};
    if (seq.defined) {
      if (len > lim - pos_)
        fail(start, tag,
             "sequence length " + std::to_string(len) + " exceeds the " +
                 std::to_string(lim - pos_) + " bytes left in " + inside);
      seq.end = pos_ + len;
    }
    stack_.push_back(seq);
    ev.kind = Event::Kind::SequenceStart;
    ev.vr[0] = 'S';
    ev.vr[1] = 'Q';
    ++sequence_depth_;
    return ev;
  }
  if (len == kUndefinedLength)
    fail(start, tag,
         std::string("undefined length is only supported for sequences (VR ") + ev.vr + ")");
  if (len > lim - (pos_ + header))
    fail(start, tag,
         "value length " + std::to_string(len) + " exceeds the " +
             std::to_string(lim - (pos_ + header)) + " bytes left in " + inside);
  ev.kind = Event::Kind::Element;
  ev.value_offset = pos_ + header;
  ev.length = len;
  pos_ += header + len;
  return ev;
}

std::string Parser::value(const Event& element) {
  std::string s(element.length, '\0');
  src_.read(element.value_offset, s.data(), s.size());
  return s;
}

}  // namespace dicom
}  // namespace strata::io
