// Mesh writers: OBJ, OFF, PLY, STL, VTK polydata (surfaces); VTK unstructured grid and
// Medit .mesh (tetrahedra). See mesh_io.hpp for the promises (exact text round trip,
// deterministic bytes).
#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "number_text.hpp"
#include "strata/io/mesh_io.hpp"

namespace strata::io {
namespace {

using geom::Point3;
using geom::SurfaceMesh;
using geom::TetMesh;

// The decimal text of the vertex numbers base, base + 1, ..., base + n - 1, made once by
// counting up, for the face and cell lines that name each vertex several times. Each text
// is kept in 8 bytes with its length; with more than 8 digits (a last number above
// 99999999) nothing is kept and put() formats the number (the same text).
class IndexText {
 public:
  IndexText(std::size_t n, std::uint64_t base) : base_(base) {
    if (n == 0 || base + n - 1 > 99999999) return;
    text_.resize(n);
    len_.resize(n);
    char cur[detail::kShortestRoom] = {};
    int len = static_cast<int>(detail::decimal_chars(cur, base) - cur);
    for (std::size_t i = 0;; ++i) {
      std::memcpy(&text_[i], cur, 8);
      len_[i] = static_cast<std::uint8_t>(len);
      if (i + 1 == n) break;
      int j = len - 1;  // add one: trailing nines become zeros, the digit before goes up
      while (j >= 0 && cur[j] == '9') cur[j--] = '0';
      if (j >= 0) {
        ++cur[j];
      } else {  // 99..9 + 1 = 100..0 (at most 8 digits: the last number has at most 8)
        cur[0] = '1';
        cur[len++] = '0';
      }
    }
  }
  // Writes the text of vertex number v + base at q and returns its end. Precondition: v < n,
  // and room for 20 characters at q.
  char* put(char* q, std::uint32_t v) const {
    if (text_.empty()) return detail::decimal_chars(q, v + base_);
    std::memcpy(q, &text_[v], 8);
    return q + len_[v];
  }

 private:
  std::uint64_t base_;
  std::vector<std::uint64_t> text_;  // the digits, left-aligned, zero bytes after them
  std::vector<std::uint8_t> len_;
};

// Text buffer with the number formats every text writer shares. It writes into a
// string it grows in large steps (the unused tail is cut off by data()), so that a
// number costs its formatting and no per-character append.
class Text {
 public:
  // The shortest text that reads back as exactly v (std::to_chars' text; "0.1", not
  // "0.10000000000000001"), independent of the locale.
  Text& num(double v) {
    char* p = room(kNumberRoom);
    used_ += static_cast<std::size_t>(detail::shortest_chars(p, v) - p);
    return *this;
  }
  Text& num(std::uint64_t v) {
    char* p = room(kNumberRoom);
    used_ += static_cast<std::size_t>(detail::decimal_chars(p, v) - p);
    return *this;
  }
  // "x y z" (the coordinates as num(double) writes them). The text of z is kept and
  // copied while z stays the same (the vertices of one section come one after another).
  Text& point(const Point3& p) {
    char* q = room(3 * kNumberRoom + 2);
    char* const begin = q;
    q = detail::shortest_chars(q, p.x);
    *q++ = ' ';
    q = detail::shortest_chars(q, p.y);
    *q++ = ' ';
    std::uint64_t z_bits;
    std::memcpy(&z_bits, &p.z, sizeof z_bits);
    if (z_len_ == 0 || z_bits != z_bits_) {
      z_bits_ = z_bits;
      z_len_ = static_cast<std::size_t>(detail::shortest_chars(z_text_, p.z) - z_text_);
    }
    std::memcpy(q, z_text_, kLongestShortest);
    q += z_len_;
    used_ += static_cast<std::size_t>(q - begin);
    return *this;
  }
  // One face line: the two characters of `lead` ("f " or "3 "), the texts of the three
  // vertex numbers (with the base of `index`), separated by spaces, and a newline.
  Text& face(const char* lead, const std::array<std::uint32_t, 3>& f, const IndexText& index) {
    char* q = room(3 * kNumberRoom + 6);
    char* const begin = q;
    *q++ = lead[0];
    *q++ = lead[1];
    q = index.put(q, f[0]);
    *q++ = ' ';
    q = index.put(q, f[1]);
    *q++ = ' ';
    q = index.put(q, f[2]);
    *q++ = '\n';
    used_ += static_cast<std::size_t>(q - begin);
    return *this;
  }
  // "v\n" for an integer v.
  Text& uint_line(std::uint64_t v) {
    char* q = room(kNumberRoom + 1);
    char* const begin = q;
    q = detail::decimal_chars(q, v);
    *q++ = '\n';
    used_ += static_cast<std::size_t>(q - begin);
    return *this;
  }
  // One tetrahedron line, its vertex numbers as `index` writes them: the VTK cell "4 a b c d"
  // (vtk), or the Medit line "a b c d tail".
  Text& tet_line(const std::array<std::uint32_t, 4>& c, const IndexText& index, bool vtk,
                 std::uint64_t tail) {
    char* q = room(5 * kNumberRoom + 8);
    char* const begin = q;
    if (vtk) {
      *q++ = '4';
      for (const auto v : c) {
        *q++ = ' ';
        q = index.put(q, v);
      }
    } else {
      for (const auto v : c) {
        q = index.put(q, v);
        *q++ = ' ';
      }
      q = detail::decimal_chars(q, tail);
    }
    *q++ = '\n';
    used_ += static_cast<std::size_t>(q - begin);
    return *this;
  }
  Text& sp() { return put(' '); }
  Text& nl() { return put('\n'); }
  Text& str(const char* t) {
    const std::size_t k = std::strlen(t);
    std::memcpy(room(k), t, k);
    used_ += k;
    return *this;
  }
  /// The text written so far (the buffer is cut to it).
  std::string& data() {
    s_.resize(used_);
    return s_;
  }

 private:
  // Enough for any double in shortest form (at most 24 characters) or any uint64 (20).
  static constexpr std::size_t kNumberRoom = detail::kShortestRoom;
  static constexpr std::size_t kLongestShortest = 24;  // "-2.2250738585072014e-308"
  Text& put(char c) {
    *room(1) = c;
    ++used_;
    return *this;
  }
  // Room for k more characters at the end of the text.
  char* room(std::size_t k) {
    if (s_.size() - used_ < k) s_.resize(std::max(2 * s_.size(), used_ + k + 4096));
    return &s_[used_];
  }
  std::string s_;
  std::size_t used_ = 0;
  char z_text_[kNumberRoom] = {};  // the text of the last z point() wrote (z_len_ > 0)
  std::uint64_t z_bits_ = 0;
  std::size_t z_len_ = 0;
};

// Little-endian byte encoding, independent of the host, into storage sized beforehand.
class Bytes {
 public:
  explicit Bytes(char* p) : p_(p) {}
  void u8(std::uint8_t v) { *p_++ = static_cast<char>(v); }
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void f64(double d) {
    std::uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    put(bits, 8);
  }
  void f32(float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    put(bits, 4);
  }

 private:
  void put(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) p_[i] = static_cast<char>((v >> (8 * i)) & 0xFF);
    p_ += n;
  }
  char* p_;
};

void check_surface(const SurfaceMesh& m) {
  const std::size_t n = m.vertices.size();
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (const auto v : m.triangles[t])
      if (v >= n)
        throw std::invalid_argument("write_surface: triangle " + std::to_string(t) +
                                    " refers to vertex " + std::to_string(v) + " of " +
                                    std::to_string(n));
}

void check_tets(const TetMesh& m) {
  if (m.kinds.size() != m.tets.size() || m.slabs.size() != m.tets.size())
    throw std::invalid_argument("write_tets: kinds and slabs must have one entry per tetrahedron");
  const std::size_t n = m.vertices.size();
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (const auto v : m.tets[t])
      if (v >= n)
        throw std::invalid_argument("write_tets: tetrahedron " + std::to_string(t) +
                                    " refers to vertex " + std::to_string(v) + " of " +
                                    std::to_string(n));
}

std::string obj(const SurfaceMesh& m) {
  Text t;
  t.str("# strata surface: ").num(std::uint64_t{m.vertices.size()}).str(" vertices, ");
  t.num(std::uint64_t{m.triangles.size()}).str(" triangles").nl();
  for (const auto& p : m.vertices) t.str("v ").point(p).nl();
  const IndexText index(m.vertices.size(), 1);
  for (const auto& f : m.triangles) t.face("f ", f, index);
  return std::move(t.data());
}

std::string off(const SurfaceMesh& m) {
  Text t;
  t.str("OFF").nl().num(std::uint64_t{m.vertices.size()}).sp();
  t.num(std::uint64_t{m.triangles.size()}).str(" 0").nl();
  for (const auto& p : m.vertices) t.point(p).nl();
  const IndexText index(m.vertices.size(), 0);
  for (const auto& f : m.triangles) t.face("3 ", f, index);
  return std::move(t.data());
}

std::string ply(const SurfaceMesh& m, PlyEncoding enc) {
  Text t;
  t.str("ply").nl();
  t.str(enc == PlyEncoding::Ascii ? "format ascii 1.0" : "format binary_little_endian 1.0").nl();
  t.str("comment strata surface").nl();
  t.str("element vertex ").num(std::uint64_t{m.vertices.size()}).nl();
  t.str("property double x").nl().str("property double y").nl().str("property double z").nl();
  t.str("element face ").num(std::uint64_t{m.triangles.size()}).nl();
  t.str("property list uchar uint vertex_indices").nl();
  t.str("end_header").nl();
  if (enc == PlyEncoding::Ascii) {
    for (const auto& p : m.vertices) t.point(p).nl();
    const IndexText index(m.vertices.size(), 0);
    for (const auto& f : m.triangles) t.face("3 ", f, index);
    return std::move(t.data());
  }
  std::string out = std::move(t.data());
  const std::size_t head = out.size();
  out.resize(head + 24 * m.vertices.size() + 13 * m.triangles.size());
  Bytes w(&out[0] + head);
  for (const auto& p : m.vertices) {
    w.f64(p.x);
    w.f64(p.y);
    w.f64(p.z);
  }
  for (const auto& f : m.triangles) {
    w.u8(3);
    for (const auto v : f) w.u32(v);
  }
  return out;
}

std::string stl(const SurfaceMesh& m) {
  // The 80-byte header must not begin with "solid" (readers take that for ASCII STL).
  std::string out = "strata binary STL";
  out.resize(80, ' ');
  out.resize(84 + 50 * m.triangles.size());
  Bytes w(&out[0] + 80);
  w.u32(static_cast<std::uint32_t>(m.triangles.size()));
  for (const auto& f : m.triangles) {
    const Point3& a = m.vertices[f[0]];
    const Point3& b = m.vertices[f[1]];
    const Point3& c = m.vertices[f[2]];
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
    const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
    double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (len > 0 && std::isfinite(len)) {
      nx /= len;
      ny /= len;
      nz /= len;
    } else {
      nx = ny = nz = 0;
    }
    w.f32(static_cast<float>(nx));
    w.f32(static_cast<float>(ny));
    w.f32(static_cast<float>(nz));
    for (const Point3* p : {&a, &b, &c}) {
      w.f32(static_cast<float>(p->x));
      w.f32(static_cast<float>(p->y));
      w.f32(static_cast<float>(p->z));
    }
    w.u16(0);
  }
  return out;
}

void vtk_points(Text& t, const std::vector<Point3>& pts) {
  t.str("POINTS ").num(std::uint64_t{pts.size()}).str(" double").nl();
  for (const auto& p : pts) t.point(p).nl();
}

std::string vtk_polydata(const SurfaceMesh& m) {
  Text t;
  t.str("# vtk DataFile Version 3.0").nl().str("strata surface").nl().str("ASCII").nl();
  t.str("DATASET POLYDATA").nl();
  vtk_points(t, m.vertices);
  const std::uint64_t nt = m.triangles.size();
  t.str("POLYGONS ").num(nt).sp().num(4 * nt).nl();
  const IndexText index(m.vertices.size(), 0);
  for (const auto& f : m.triangles) t.face("3 ", f, index);
  return std::move(t.data());
}

std::string vtk_grid(const TetMesh& m) {
  Text t;
  t.str("# vtk DataFile Version 3.0").nl().str("strata tetrahedra").nl().str("ASCII").nl();
  t.str("DATASET UNSTRUCTURED_GRID").nl();
  vtk_points(t, m.vertices);
  const std::uint64_t nt = m.tets.size();
  t.str("CELLS ").num(nt).sp().num(5 * nt).nl();
  const IndexText index(m.vertices.size(), 0);
  for (const auto& c : m.tets) t.tet_line(c, index, true, 0);
  t.str("CELL_TYPES ").num(nt).nl();
  for (std::uint64_t i = 0; i < nt; ++i) t.uint_line(10);  // VTK_TETRA
  t.str("CELL_DATA ").num(nt).nl();
  t.str("SCALARS tet_kind int 1").nl().str("LOOKUP_TABLE default").nl();
  for (const auto k : m.kinds) t.uint_line(std::uint64_t{static_cast<std::uint8_t>(k)});
  t.str("SCALARS section int 1").nl().str("LOOKUP_TABLE default").nl();
  for (const auto s : m.slabs) t.uint_line(std::uint64_t{s});
  return std::move(t.data());
}

std::string medit(const TetMesh& m) {
  Text t;
  t.str("MeshVersionFormatted 2").nl().nl().str("Dimension 3").nl().nl();
  t.str("Vertices").nl().num(std::uint64_t{m.vertices.size()}).nl();
  for (const auto& p : m.vertices) t.point(p).str(" 0").nl();
  t.nl().str("Tetrahedra").nl().num(std::uint64_t{m.tets.size()}).nl();
  const IndexText index(m.vertices.size(), 1);
  for (std::size_t i = 0; i < m.tets.size(); ++i)
    t.tet_line(m.tets[i], index, false, std::uint64_t{static_cast<std::uint8_t>(m.kinds[i])});
  t.nl().str("End").nl();
  return std::move(t.data());
}

void emit(std::ostream& out, const std::string& bytes, const std::string& path) {
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw FileAccessError(path, "write failed");
}

void emit_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw FileAccessError(path, std::string("cannot create file: ") + std::strerror(errno));
  emit(out, bytes, path);
  out.close();
  if (!out) throw FileAccessError(path, "write failed when closing the file");
}

std::string surface_bytes(const SurfaceMesh& m, SurfaceFormat f, const WriteOptions& o) {
  check_surface(m);
  switch (f) {
    case SurfaceFormat::Obj: return obj(m);
    case SurfaceFormat::Off: return off(m);
    case SurfaceFormat::Ply: return ply(m, o.ply);
    case SurfaceFormat::Stl: return stl(m);
    case SurfaceFormat::Vtk: return vtk_polydata(m);
  }
  throw std::invalid_argument("write_surface: unknown format");
}

std::string tet_bytes(const TetMesh& m, TetFormat f) {
  check_tets(m);
  switch (f) {
    case TetFormat::Vtk: return vtk_grid(m);
    case TetFormat::Medit: return medit(m);
  }
  throw std::invalid_argument("write_tets: unknown format");
}

}  // namespace

void write_surface(const std::string& path, const SurfaceMesh& mesh, const WriteOptions& options) {
  const SurfaceFormat f = surface_format_for(path);
  emit_file(path, surface_bytes(mesh, f, options));
}

void write_surface(std::ostream& out, const SurfaceMesh& mesh, SurfaceFormat format,
                   const WriteOptions& options) {
  emit(out, surface_bytes(mesh, format, options), "");
}

void write_tets(const std::string& path, const TetMesh& mesh) {
  const TetFormat f = tet_format_for(path);
  emit_file(path, tet_bytes(mesh, f));
}

void write_tets(std::ostream& out, const TetMesh& mesh, TetFormat format) {
  emit(out, tet_bytes(mesh, format), "");
}

}  // namespace strata::io
