// Mesh readers: OBJ, OFF, PLY (ascii, binary little-endian), STL (binary, ascii). Every
// count read from a file is checked against the bytes that remain before anything is
// allocated for it; every error names the file and the line or byte offset.
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "number_text.hpp"
#include "strata/io/mesh_io.hpp"

namespace strata::io {
namespace {

using geom::Point3;
using geom::SurfaceMesh;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Reads whitespace-separated tokens and tracks the line. With `hash_comments`, '#' starts
// a comment to the end of the line.
class Tokens {
 public:
  Tokens(std::string_view text, const std::string& name, bool hash_comments, std::size_t pos = 0,
         std::size_t line = 1)
      : s_(text), name_(name), comments_(hash_comments), pos_(pos), line_(line) {}

  // Next token on any line; empty at end of input.
  std::string_view next() {
    skip_space(true);
    return take();
  }
  // Next token on the current line; empty at the end of the line or input.
  std::string_view next_on_line() {
    skip_space(false);
    return take();
  }
  // Moves to the start of the next line.
  void next_line() {
    while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
    if (pos_ < s_.size()) {
      ++pos_;
      ++line_;
    }
  }
  bool at_end() {
    skip_space(true);
    return pos_ >= s_.size();
  }
  std::size_t line() const { return line_; }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return s_.size() - pos_; }

  [[noreturn]] void fail(const std::string& what) const {
    throw MeshReadError(name_, line_, pos_, what);
  }

  double number(std::string_view tok, const char* what) const {
    if (tok.empty()) fail(std::string("expected ") + what + ", found the end of the " +
                          (pos_ >= s_.size() ? "file" : "line"));
    const char* first = tok.data();
    const char* last = tok.data() + tok.size();
    if (*first == '+') ++first;
    double v = 0;
    if (detail::read_short_decimal(first, last, v)) return v;  // std::from_chars' value
    const auto r = std::from_chars(first, last, v);
    if (r.ec == std::errc::result_out_of_range)
      fail(std::string(what) + " '" + std::string(tok) + "' is out of the range of a double");
    if (r.ec != std::errc() || r.ptr != last)
      fail(std::string("expected ") + what + ", found '" + std::string(tok) + "'");
    if (!std::isfinite(v)) fail(std::string(what) + " '" + std::string(tok) + "' is not finite");
    return v;
  }

  // A signed integer token (OBJ indices may be negative).
  long long integer(std::string_view tok, const char* what) const {
    if (tok.empty()) fail(std::string("expected ") + what);
    const char* first = tok.data();
    const char* last = tok.data() + tok.size();
    if (*first == '+') ++first;
    long long v = 0;
    const auto r = std::from_chars(first, last, v);
    if (r.ec != std::errc() || r.ptr != last)
      fail(std::string("expected ") + what + ", found '" + std::string(tok) + "'");
    return v;
  }

  std::uint64_t count(std::string_view tok, const char* what) const {
    const long long v = integer(tok, what);
    if (v < 0) fail(std::string(what) + " is negative");
    return static_cast<std::uint64_t>(v);
  }

 private:
  void skip_space(bool newlines) {
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == '\n') {
        if (!newlines) return;
        ++line_;
        ++pos_;
      } else if (is_space(c)) {
        ++pos_;
      } else if (comments_ && c == '#') {
        while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
      } else {
        return;
      }
    }
  }
  std::string_view take() {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !is_space(s_[pos_]) && !(comments_ && s_[pos_] == '#')) ++pos_;
    return s_.substr(start, pos_ - start);
  }

  std::string_view s_;
  const std::string& name_;
  bool comments_;
  std::size_t pos_;
  std::size_t line_;
};

// Appends the fan (v0, vi, vi+1) of a polygon; the caller has checked the indices.
void add_fan(SurfaceMesh& m, const std::vector<std::uint32_t>& poly) {
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) m.triangles.push_back({poly[0], poly[i], poly[i + 1]});
}

std::uint32_t checked_vertex_count(std::size_t n, const Tokens& t) {
  if (n >= std::numeric_limits<std::uint32_t>::max()) t.fail("more than 2^32 - 1 vertices");
  return static_cast<std::uint32_t>(n);
}

// ---- OBJ --------------------------------------------------------------------------

SurfaceMesh read_obj(std::string_view text, const std::string& name) {
  SurfaceMesh m;
  Tokens t(text, name, true);
  struct Pending {
    std::size_t line, pos;
    std::uint64_t index;
  };
  std::vector<Pending> forward;  // positive indices not yet defined when read
  std::vector<std::uint32_t> poly;
  while (!t.at_end()) {
    const std::string_view kw = t.next_on_line();
    if (kw == "v") {
      Point3 p;
      p.x = t.number(t.next_on_line(), "x coordinate");
      p.y = t.number(t.next_on_line(), "y coordinate");
      p.z = t.number(t.next_on_line(), "z coordinate");
      checked_vertex_count(m.vertices.size() + 1, t);
      m.vertices.push_back(p);
    } else if (kw == "f") {
      poly.clear();
      for (std::string_view tok = t.next_on_line(); !tok.empty(); tok = t.next_on_line()) {
        const std::string_view idx = tok.substr(0, tok.find('/'));
        const long long i = t.integer(idx, "vertex index");
        const auto n = static_cast<long long>(m.vertices.size());
        long long v;
        if (i > 0) {
          v = i - 1;
          if (i > n) forward.push_back({t.line(), t.pos(), static_cast<std::uint64_t>(i)});
          if (v >= static_cast<long long>(std::numeric_limits<std::uint32_t>::max()))
            t.fail("vertex index " + std::to_string(i) + " is too large");
        } else if (i < 0) {
          if (-i > n)
            t.fail("relative vertex index " + std::to_string(i) + " with only " +
                   std::to_string(n) + " vertices defined");
          v = n + i;
        } else {
          t.fail("vertex index 0 (OBJ indices start at 1)");
        }
        poly.push_back(static_cast<std::uint32_t>(v));
      }
      if (poly.size() < 3)
        t.fail("a face needs at least 3 vertices, found " + std::to_string(poly.size()));
      add_fan(m, poly);
    } else if (kw == "vt" || kw == "vn" || kw == "vp" || kw == "g" || kw == "o" || kw == "s" ||
               kw == "usemtl" || kw == "mtllib" || kw == "l" || kw == "p") {
      // texture, normals, groups, materials, lines and points carry nothing we keep
    } else {
      t.fail("unknown OBJ statement '" + std::string(kw) + "'");
    }
    t.next_line();  // after v: an optional w or a vertex colour; after others: their arguments
  }
  for (const Pending& p : forward)
    if (p.index > m.vertices.size())
      throw MeshReadError(name, p.line, p.pos,
                          "vertex index " + std::to_string(p.index) + " but the file defines " +
                              std::to_string(m.vertices.size()) + " vertices");
  return m;
}

// ---- OFF --------------------------------------------------------------------------

SurfaceMesh read_off(std::string_view text, const std::string& name) {
  SurfaceMesh m;
  Tokens t(text, name, true);
  const std::string_view magic = t.next();
  const bool off_magic = magic.size() >= 3 && magic.substr(magic.size() - 3) == "OFF" &&
                         magic.find_first_of("4n") == std::string_view::npos;
  if (!off_magic) t.fail("not an OFF file (expected the keyword OFF)");
  std::string_view tok = t.next_on_line();
  if (tok == "BINARY") t.fail("binary OFF is not supported");
  if (tok.empty()) tok = t.next();
  const std::uint64_t nv = t.count(tok, "vertex count");
  const std::uint64_t nf = t.count(t.next_on_line(), "face count");
  t.next_line();
  // Each vertex takes at least 6 bytes ("0 0 0\n"), each face at least 8 ("3 0 0 0\n"),
  // but for the newline the last line may lack.
  const std::uint64_t room = t.remaining() + 1;
  if (nv > room / 6 || nf > room / 8 || nv * 6 + nf * 8 > room)
    t.fail("counts of " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
           " faces do not fit in the remaining " + std::to_string(room) + " bytes");
  checked_vertex_count(nv, t);
  m.vertices.resize(nv);
  for (auto& p : m.vertices) {
    p.x = t.number(t.next(), "x coordinate");
    p.y = t.number(t.next_on_line(), "y coordinate");
    p.z = t.number(t.next_on_line(), "z coordinate");
    t.next_line();  // normals, colours, texture coordinates may follow
  }
  std::vector<std::uint32_t> poly;
  for (std::uint64_t f = 0; f < nf; ++f) {
    const std::uint64_t k = t.count(t.next(), "polygon size");
    if (k < 3) t.fail("a face needs at least 3 vertices, found " + std::to_string(k));
    if (k > (t.remaining() + 1) / 2) t.fail("polygon size " + std::to_string(k) + " exceeds the file");
    poly.clear();
    for (std::uint64_t j = 0; j < k; ++j) {
      const std::uint64_t v = t.count(t.next_on_line(), "vertex index");
      if (v >= nv)
        t.fail("vertex index " + std::to_string(v) + " out of range (" + std::to_string(nv) +
               " vertices)");
      poly.push_back(static_cast<std::uint32_t>(v));
    }
    add_fan(m, poly);
    t.next_line();  // a face colour may follow
  }
  if (!t.at_end()) t.fail("unexpected content after the last face");
  return m;
}

// ---- PLY --------------------------------------------------------------------------

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool ply_type(std::string_view s, PlyType& out) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [n, t] : names)
    if (s == n) {
      out = t;
      return true;
    }
  return false;
}

std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 8;
}

bool ply_is_integer(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count_type = PlyType::UInt8;
  PlyType type = PlyType::Float64;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
};

// Reads values of the PLY body, ascii or binary little-endian, with positions for errors.
class PlyBody {
 public:
  PlyBody(std::string_view bytes, std::size_t start, std::size_t line, bool binary,
          const std::string& name)
      : bytes_(bytes), binary_(binary), name_(name), pos_(start), text_(bytes, name, false, start, line) {}

  double read(PlyType t, const char* what) {
    if (!binary_) {
      const std::string_view tok = text_.next();
      if (ply_is_integer(t)) return static_cast<double>(text_.integer(tok, what));
      return text_.number(tok, what);
    }
    const std::size_t n = ply_size(t);
    if (bytes_.size() - pos_ < n) fail(std::string("file ends inside ") + what);
    std::uint64_t u = 0;
    for (std::size_t i = 0; i < n; ++i)
      u |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[pos_ + i])) << (8 * i);
    pos_ += n;
    switch (t) {
      case PlyType::Int8: return static_cast<std::int8_t>(u);
      case PlyType::UInt8: return static_cast<double>(u);
      case PlyType::Int16: return static_cast<std::int16_t>(u);
      case PlyType::UInt16: return static_cast<double>(u);
      case PlyType::Int32: return static_cast<std::int32_t>(static_cast<std::uint32_t>(u));
      case PlyType::UInt32: return static_cast<double>(u);
      case PlyType::Float32: {
        const auto b = static_cast<std::uint32_t>(u);
        float f;
        std::memcpy(&f, &b, sizeof f);
        if (!std::isfinite(f)) fail(std::string(what) + " is not finite", n);
        return f;
      }
      case PlyType::Float64: {
        double d;
        std::memcpy(&d, &u, sizeof d);
        if (!std::isfinite(d)) fail(std::string(what) + " is not finite", n);
        return d;
      }
    }
    return 0;
  }

  // Bytes left; in text, one more, for the white space the last value may lack.
  std::uint64_t remaining() const { return binary_ ? bytes_.size() - pos_ : text_.remaining() + 1; }
  bool at_end() { return binary_ ? pos_ == bytes_.size() : text_.at_end(); }

  [[noreturn]] void fail(const std::string& what, std::size_t back = 0) const {
    if (binary_) throw MeshReadError(name_, 0, pos_ - back, what);
    text_.fail(what);
  }

 private:
  std::string_view bytes_;
  bool binary_;
  const std::string& name_;
  std::size_t pos_;
  Tokens text_;
};

SurfaceMesh read_ply(std::string_view bytes, const std::string& name) {
  // Header: lines up to "end_header".
  Tokens h(bytes, name, false);
  if (h.next_on_line() != "ply") h.fail("not a PLY file (expected 'ply' on the first line)");
  h.next_line();
  bool binary = false;
  bool have_format = false;
  std::vector<PlyElement> elements;
  for (;;) {
    if (h.remaining() == 0) h.fail("the header has no end_header line");
    const std::string_view kw = h.next_on_line();
    if (kw == "end_header") {
      // The body starts after this line's newline.
      h.next_line();
      break;
    }
    if (kw == "format") {
      const std::string_view f = h.next_on_line();
      if (f == "ascii") binary = false;
      else if (f == "binary_little_endian") binary = true;
      else if (f == "binary_big_endian") h.fail("binary big-endian PLY is not supported");
      else h.fail("unknown PLY format '" + std::string(f) + "'");
      if (h.next_on_line() != "1.0") h.fail("unsupported PLY version (expected 1.0)");
      have_format = true;
    } else if (kw == "element") {
      PlyElement e;
      e.name = std::string(h.next_on_line());
      if (e.name.empty()) h.fail("element without a name");
      e.count = h.count(h.next_on_line(), "element count");
      elements.push_back(std::move(e));
    } else if (kw == "property") {
      if (elements.empty()) h.fail("property before any element");
      PlyProperty p;
      std::string_view tt = h.next_on_line();
      if (tt == "list") {
        p.list = true;
        if (!ply_type(h.next_on_line(), p.count_type) || !ply_is_integer(p.count_type))
          h.fail("a list count must have an integer type");
        tt = h.next_on_line();
      }
      if (!ply_type(tt, p.type)) h.fail("unknown property type '" + std::string(tt) + "'");
      p.name = std::string(h.next_on_line());
      if (p.name.empty()) h.fail("property without a name");
      elements.back().props.push_back(std::move(p));
    } else if (kw == "comment" || kw == "obj_info" || kw.empty()) {
      // nothing to keep
    } else {
      h.fail("unknown header keyword '" + std::string(kw) + "'");
    }
    h.next_line();
  }
  if (!have_format) h.fail("the header has no format line");

  PlyBody body(bytes, h.pos(), h.line(), binary, name);
  SurfaceMesh m;
  bool have_vertices = false;
  std::vector<std::uint32_t> poly;
  for (const PlyElement& e : elements) {
    // The least number of bytes one instance takes, to bound the count by the file size.
    std::uint64_t least = 0;
    for (const PlyProperty& p : e.props)
      least += binary ? ply_size(p.list ? p.count_type : p.type) : 2;
    if (least == 0) least = 1;
    if (e.count > body.remaining() / least)
      body.fail("element '" + e.name + "' declares " + std::to_string(e.count) +
                " instances, more than the remaining " + std::to_string(body.remaining()) +
                " bytes can hold");
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, iidx = -1;
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      const PlyProperty& p = e.props[k];
      if (is_vertex && !p.list) {
        if (p.name == "x") ix = static_cast<int>(k);
        if (p.name == "y") iy = static_cast<int>(k);
        if (p.name == "z") iz = static_cast<int>(k);
      }
      if (is_face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if (!ply_is_integer(p.type)) body.fail("face vertex indices must have an integer type");
        iidx = static_cast<int>(k);
      }
    }
    if (is_vertex) {
      if (ix < 0 || iy < 0 || iz < 0) body.fail("element vertex lacks property x, y or z");
      if (have_vertices) body.fail("a second vertex element");
      have_vertices = true;
      if (e.count >= std::numeric_limits<std::uint32_t>::max()) body.fail("more than 2^32 - 1 vertices");
      m.vertices.reserve(e.count);
    }
    if (is_face) {
      if (iidx < 0) body.fail("element face lacks the list property vertex_indices");
      if (!have_vertices) body.fail("element face before element vertex");
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      Point3 pt;
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const PlyProperty& p = e.props[k];
        if (p.list) {
          const double c = body.read(p.count_type, "list count");
          if (c < 0) body.fail("negative list count");
          const auto n = static_cast<std::uint64_t>(c);
          const std::uint64_t item = binary ? ply_size(p.type) : 2;
          if (n > body.remaining() / item) body.fail("list of " + std::to_string(n) + " items exceeds the file");
          const bool indices = static_cast<int>(k) == iidx;
          if (indices) {
            if (n < 3) body.fail("a face needs at least 3 vertices, found " + std::to_string(n));
            poly.clear();
          }
          for (std::uint64_t j = 0; j < n; ++j) {
            const double v = body.read(p.type, "list item");
            if (!indices) continue;
            if (v < 0 || v >= static_cast<double>(m.vertices.size()))
              body.fail("vertex index " + std::to_string(static_cast<long long>(v)) +
                        " out of range (" + std::to_string(m.vertices.size()) + " vertices)");
            poly.push_back(static_cast<std::uint32_t>(v));
          }
          if (indices) add_fan(m, poly);
        } else {
          const double v = body.read(p.type, "property value");
          if (static_cast<int>(k) == ix) pt.x = v;
          if (static_cast<int>(k) == iy) pt.y = v;
          if (static_cast<int>(k) == iz) pt.z = v;
        }
      }
      if (is_vertex) m.vertices.push_back(pt);
    }
  }
  if (!have_vertices) body.fail("no vertex element");
  if (!body.at_end()) body.fail("unexpected data after the last element");
  return m;
}

// ---- STL --------------------------------------------------------------------------

// Merges identical coordinates exactly, numbering vertices by first appearance.
class VertexMerger {
 public:
  explicit VertexMerger(SurfaceMesh& m) : m_(m) {}
  std::uint32_t add(Point3 p) {
    // 0.0 and -0.0 are the same coordinate.
    if (p.x == 0) p.x = 0;
    if (p.y == 0) p.y = 0;
    if (p.z == 0) p.z = 0;
    const auto [it, inserted] = index_.try_emplace(Key{p.x, p.y, p.z},
                                                   static_cast<std::uint32_t>(m_.vertices.size()));
    if (inserted) m_.vertices.push_back(p);
    return it->second;
  }

 private:
  struct Key {
    double x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 1469598103934665603ull;
      for (const double d : {k.x, k.y, k.z}) {
        std::uint64_t b;
        std::memcpy(&b, &d, sizeof b);
        h = (h ^ b) * 1099511628211ull;
        h ^= h >> 29;
      }
      return static_cast<std::size_t>(h);
    }
  };
  SurfaceMesh& m_;
  std::unordered_map<Key, std::uint32_t, Hash> index_;
};

SurfaceMesh read_stl_binary(std::string_view bytes, const std::string& name) {
  SurfaceMesh m;
  std::uint32_t n = 0;
  for (int i = 0; i < 4; ++i)
    n |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[80 + i])) << (8 * i);
  const std::uint64_t expected = 84 + 50 * std::uint64_t{n};
  if (expected != bytes.size())
    throw MeshReadError(name, 0, 80,
                        "binary STL header declares " + std::to_string(n) + " triangles (" +
                            std::to_string(expected) + " bytes) but the file has " +
                            std::to_string(bytes.size()) + " bytes");
  VertexMerger merge(m);
  m.triangles.reserve(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const std::size_t base = 84 + 50 * static_cast<std::size_t>(t) + 12;  // skip the normal
    std::array<std::uint32_t, 3> tri{};
    for (int v = 0; v < 3; ++v) {
      float c[3];
      for (int k = 0; k < 3; ++k) {
        const std::size_t at = base + 12 * v + 4 * k;
        std::uint32_t b = 0;
        for (int i = 0; i < 4; ++i)
          b |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
        std::memcpy(&c[k], &b, sizeof(float));
        if (!std::isfinite(c[k]))
          throw MeshReadError(name, 0, at, "coordinate of triangle " + std::to_string(t) + " is not finite");
      }
      tri[v] = merge.add({c[0], c[1], c[2]});
    }
    m.triangles.push_back(tri);
  }
  return m;
}

SurfaceMesh read_stl_ascii(std::string_view text, const std::string& name) {
  SurfaceMesh m;
  VertexMerger merge(m);
  Tokens t(text, name, false);
  auto expect = [&](std::string_view word) {
    const std::string_view tok = t.next();
    if (tok != word)
      t.fail("expected '" + std::string(word) + "', found " +
             (tok.empty() ? std::string("the end of the file") : "'" + std::string(tok) + "'"));
  };
  std::vector<std::uint32_t> poly;
  bool any_solid = false;
  while (!t.at_end()) {
    expect("solid");
    any_solid = true;
    t.next_line();  // the solid's name
    for (;;) {
      const std::string_view kw = t.next();
      if (kw == "endsolid") {
        t.next_line();
        break;
      }
      if (kw != "facet")
        t.fail(kw.empty() ? "file ends inside a solid" : "expected 'facet' or 'endsolid', found '" + std::string(kw) + "'");
      expect("normal");
      for (int k = 0; k < 3; ++k) t.number(t.next(), "normal component");
      expect("outer");
      expect("loop");
      poly.clear();
      for (;;) {
        const std::string_view w = t.next();
        if (w == "endloop") break;
        if (w != "vertex") t.fail("expected 'vertex' or 'endloop', found '" + std::string(w) + "'");
        Point3 p;
        p.x = t.number(t.next(), "x coordinate");
        p.y = t.number(t.next(), "y coordinate");
        p.z = t.number(t.next(), "z coordinate");
        if (m.vertices.size() + 1 >= std::numeric_limits<std::uint32_t>::max()) t.fail("too many vertices");
        poly.push_back(merge.add(p));
      }
      if (poly.size() < 3) t.fail("a facet needs at least 3 vertices, found " + std::to_string(poly.size()));
      add_fan(m, poly);
      expect("endfacet");
    }
  }
  if (!any_solid) t.fail("empty STL file");
  return m;
}

SurfaceMesh read_stl(std::string_view bytes, const std::string& name) {
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    for (int i = 0; i < 4; ++i)
      n |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[80 + i])) << (8 * i);
    if (84 + 50 * std::uint64_t{n} == bytes.size()) return read_stl_binary(bytes, name);
  }
  std::size_t i = 0;
  while (i < bytes.size() && is_space(bytes[i])) ++i;
  if (bytes.substr(i, 5) == "solid") return read_stl_ascii(bytes, name);
  if (bytes.size() < 84) throw MeshReadError(name, 0, 0, "too short for a binary STL and not ASCII STL");
  return read_stl_binary(bytes, name);
}

}  // namespace

SurfaceMesh read_surface(std::string_view bytes, SurfaceFormat format, const std::string& name) {
  switch (format) {
    case SurfaceFormat::Obj: return read_obj(bytes, name);
    case SurfaceFormat::Off: return read_off(bytes, name);
    case SurfaceFormat::Ply: return read_ply(bytes, name);
    case SurfaceFormat::Stl: return read_stl(bytes, name);
    case SurfaceFormat::Vtk: break;
  }
  throw UnknownFormatError(name, "reading .vtk surfaces is not supported (use .obj, .off, .ply or .stl)");
}

SurfaceMesh read_surface(const std::string& path) {
  const SurfaceFormat format = surface_format_for(path);
  if (format == SurfaceFormat::Vtk)
    throw UnknownFormatError(path, "reading .vtk surfaces is not supported (use .obj, .off, .ply or .stl)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileAccessError(path, std::string("cannot open file: ") + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw FileAccessError(path, "read failed");
  return read_surface(bytes, format, path);
}

}  // namespace strata::io
