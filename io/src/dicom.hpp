// Low-level DICOM data set parser (internal to io): a pull parser that turns a Part 10 file
// or a bare data set into a flat stream of events (element, sequence start/end, item
// start/end), without recursion. Values are not read unless asked for (Parser::value), so
// skipping an element costs nothing. Every length is checked against the bytes that remain
// in the enclosing defined-length item or sequence and in the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "strata/io/rtstruct.hpp"

namespace strata::io::dicom {

constexpr std::uint32_t make_tag(std::uint16_t group, std::uint16_t element) {
  return (std::uint32_t{group} << 16) | element;
}
inline constexpr std::uint32_t kItem = make_tag(0xFFFE, 0xE000);
inline constexpr std::uint32_t kItemDelimiter = make_tag(0xFFFE, 0xE00D);
inline constexpr std::uint32_t kSequenceDelimiter = make_tag(0xFFFE, 0xE0DD);
inline constexpr std::uint32_t kUndefinedLength = 0xFFFFFFFFu;

/// "(GGGG,EEEE)" in upper-case hexadecimal.
std::string tag_string(std::uint32_t tag);

/// Random-access bytes. read() is only called with offset + n <= size().
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual std::uint64_t size() const = 0;
  virtual void read(std::uint64_t offset, void* out, std::size_t n) = 0;
};

class MemorySource final : public ByteSource {
 public:
  MemorySource(const void* data, std::size_t size)
      : data_(static_cast<const unsigned char*>(data)), size_(size) {}
  std::uint64_t size() const override { return size_; }
  void read(std::uint64_t offset, void* out, std::size_t n) override;

 private:
  const unsigned char* data_;
  std::size_t size_;
};

/// A file read through a small window; throws DicomError when it cannot be opened or read.
class FileSource final : public ByteSource {
 public:
  explicit FileSource(const std::string& path);
  std::uint64_t size() const override { return size_; }
  void read(std::uint64_t offset, void* out, std::size_t n) override;

 private:
  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::vector<char> window_;
  std::uint64_t window_start_ = 0;
  std::size_t window_size_ = 0;
};

struct Event {
  enum class Kind { Element, SequenceStart, SequenceEnd, ItemStart, ItemEnd, End };
  Kind kind = Kind::End;
  std::uint32_t tag = 0;          ///< element or sequence tag (item events: kItem)
  char vr[3] = {0, 0, 0};         ///< explicit VR as written; implicit: from the dictionary
                                  ///< ("SQ" for sequences, "UN" for unknown elements)
  std::uint64_t offset = 0;       ///< byte offset of the element/item header
  std::uint64_t value_offset = 0; ///< Element: where its value starts
  std::uint32_t length = 0;       ///< Element: value length
  std::size_t depth = 0;          ///< number of open sequences around this event
};

/// Pull parser over a whole file. The constructor reads the preamble and file meta group.
class Parser {
 public:
  /// Throws DicomError for an unsupported transfer syntax or a malformed file meta group.
  Parser(ByteSource& source, std::string name);

  /// The next event; Kind::End once, at the end of the data set (then again End).
  /// Throws DicomError on malformed input.
  Event next();

  /// Reads the value of an Element event (at most its length bytes).
  std::string value(const Event& element);

  const std::string& name() const { return name_; }
  const std::string& transfer_syntax() const { return transfer_syntax_; }
  bool explicit_vr() const { return explicit_vr_; }
  bool has_preamble() const { return has_preamble_; }

  [[noreturn]] void fail(std::uint64_t offset, std::uint32_t tag, const std::string& msg) const;

 private:
  struct Container {
    bool is_sequence;        // else an item
    std::uint32_t tag;       // sequence tag (items: kItem)
    std::uint64_t start;     // header offset
    bool defined;            // defined length
    std::uint64_t end;       // defined: end offset; else the enclosing limit
    bool explicit_vr;        // encoding of the elements inside
  };

  std::uint16_t u16(std::uint64_t offset);
  std::uint32_t u32(std::uint64_t offset);
  std::uint64_t limit() const;
  void read_meta();

  ByteSource& src_;
  std::string name_;
  std::uint64_t pos_ = 0;
  std::vector<Container> stack_;
  std::size_t sequence_depth_ = 0;
  bool explicit_vr_ = true;
  bool has_preamble_ = false;
  bool ended_ = false;
  std::string transfer_syntax_;
};

}  // namespace strata::io::dicom
