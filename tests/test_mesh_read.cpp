// Readers: the library's own writers read back exactly; format features (comments,
// polygons, OBJ index forms, extra PLY properties and elements, ASCII STL, merging);
// hostile input (typed errors with line or offset, no huge allocation); mutated files
// never crash and only ever raise MeshReadError.
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>

#include "check.hpp"
#include "mesh_builders.hpp"
#include "strata/io/mesh_io.hpp"

namespace g = strata::geom;
namespace io = strata::io;
using io::SurfaceFormat;

namespace {

g::SurfaceMesh sample() {
  g::SurfaceMesh m = strata::test::torus(3.0, 1.0, 7, 5);
  m.vertices[0].x = 0.1;
  m.vertices[1].y = -0.0;
  m.vertices[2].z = 1e-300;
  return m;
}

std::string bytes_of(const g::SurfaceMesh& m, SurfaceFormat f,
                     io::PlyEncoding ply = io::PlyEncoding::BinaryLittleEndian) {
  std::ostringstream out(std::ios::binary);
  io::WriteOptions o;
  o.ply = ply;
  io::write_surface(out, m, f, o);
  return out.str();
}

bool same(const g::SurfaceMesh& a, const g::SurfaceMesh& b) {
  if (a.vertices.size() != b.vertices.size() || a.triangles != b.triangles) return false;
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    if (std::memcmp(&a.vertices[i], &b.vertices[i], sizeof(g::Point3)) != 0) return false;
  return true;
}

g::SurfaceMesh parse(const std::string& text, SurfaceFormat f) { return io::read_surface(text, f, "mem"); }

// The error raised for `text`, or a default one (line 0, offset 0, what "none").
struct Failure {
  bool threw = false;
  std::size_t line = 0;
  std::uint64_t offset = 0;
  std::string what;
};
Failure failure(const std::string& text, SurfaceFormat f) {
  Failure r;
  try {
    parse(text, f);
  } catch (const io::MeshReadError& e) {
    r.threw = true;
    r.line = e.line();
    r.offset = e.offset();
    r.what = e.what();
  }
  return r;
}
bool mentions(const Failure& f, const char* word) { return f.what.find(word) != std::string::npos; }

struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
};

}  // namespace

STRATA_TEST(own_writers_read_back_exactly) {
  const g::SurfaceMesh m = sample();
  CHECK(same(parse(bytes_of(m, SurfaceFormat::Obj), SurfaceFormat::Obj), m));
  CHECK(same(parse(bytes_of(m, SurfaceFormat::Off), SurfaceFormat::Off), m));
  CHECK(same(parse(bytes_of(m, SurfaceFormat::Ply), SurfaceFormat::Ply), m));
  CHECK(same(parse(bytes_of(m, SurfaceFormat::Ply, io::PlyEncoding::Ascii), SurfaceFormat::Ply), m));
}

STRATA_TEST(stl_merges_identical_coordinates) {
  // Coordinates exact in float: the STL round trip is then exact, and merging gives back
  // the 8 corners of the cube in order of first appearance.
  const g::SurfaceMesh cube = strata::test::cube(-1, 2, 0.5, 0.25);
  const g::SurfaceMesh r = parse(bytes_of(cube, SurfaceFormat::Stl), SurfaceFormat::Stl);
  CHECK_EQ(r.vertices.size(), 8u);
  REQUIRE(r.triangles.size() == 12u);
  for (std::size_t t = 0; t < 12; ++t)
    for (int k = 0; k < 3; ++k) CHECK(r.vertices[r.triangles[t][k]] == cube.vertices[cube.triangles[t][k]]);
  // Signed zeros are one coordinate.
  g::SurfaceMesh z;
  z.vertices = {{0.0, 1, 1}, {1, 0, 0}, {0, 1, 0}, {-0.0, 1, 1}};
  z.triangles = {{0, 1, 2}, {3, 2, 1}};
  CHECK_EQ(parse(bytes_of(z, SurfaceFormat::Stl), SurfaceFormat::Stl).vertices.size(), 3u);
}

STRATA_TEST(stl_ascii) {
  const std::string text =
      "solid two\n"
      "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
      "      vertex 0 1 0\n    endloop\n  endfacet\n"
      "  facet normal 0 0 1\n    outer loop\n      vertex 1 0 0\n      vertex 1 1 0\n"
      "      vertex 0 1 0\n    endloop\n  endfacet\n"
      "endsolid two\n";
  const g::SurfaceMesh m = parse(text, SurfaceFormat::Stl);
  CHECK_EQ(m.vertices.size(), 4u);
  CHECK_EQ(m.triangles.size(), 2u);
  CHECK(m.triangles[1] == (std::array<std::uint32_t, 3>{1, 3, 2}));
  const Failure f = failure("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n", SurfaceFormat::Stl);
  CHECK(f.threw);
  CHECK(mentions(f, "z coordinate, found the end of the file"));
  CHECK(failure("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n", SurfaceFormat::Stl).threw);
}

STRATA_TEST(stl_binary_whose_header_says_solid) {
  std::string bin = bytes_of(strata::test::cube(), SurfaceFormat::Stl);
  bin.replace(0, 5, "solid");
  CHECK_EQ(parse(bin, SurfaceFormat::Stl).triangles.size(), 12u);
  std::string shorter = bin.substr(0, bin.size() - 1);
  shorter.replace(0, 5, "strat");
  const Failure f = failure(shorter, SurfaceFormat::Stl);
  CHECK(f.threw);
  CHECK_EQ(f.offset, 80u);
  // A NaN coordinate in a binary STL.
  std::string nan = bytes_of(strata::test::cube(), SurfaceFormat::Stl);
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan[84 + 50 * 3 + 12 + 4], &q, 4);
  const Failure fn = failure(nan, SurfaceFormat::Stl);
  CHECK(fn.threw);
  CHECK_EQ(fn.offset, 84u + 50 * 3 + 16);
}

STRATA_TEST(obj_features) {
  const std::string text =
      "# a quad and a triangle\n"
      "mtllib x.mtl\no thing\n"
      "v 0 0 0\nv 1 0 0 1.0\nv 1 1 0\nv 0 1 0   # trailing comment\n"
      "vt 0 0\nvn 0 0 1\ns off\n"
      "f 1/1/1 2/1/1 3//1 4\n"
      "f -4 -2 -1\n";
  const g::SurfaceMesh m = parse(text, SurfaceFormat::Obj);
  CHECK_EQ(m.vertices.size(), 4u);
  REQUIRE(m.triangles.size() == 3u);
  CHECK(m.triangles[0] == (std::array<std::uint32_t, 3>{0, 1, 2}));
  CHECK(m.triangles[1] == (std::array<std::uint32_t, 3>{0, 2, 3}));
  CHECK(m.triangles[2] == (std::array<std::uint32_t, 3>{0, 2, 3}));
  // Faces may refer to vertices defined later.
  CHECK_EQ(parse("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", SurfaceFormat::Obj).triangles.size(), 1u);
}

STRATA_TEST(obj_errors_name_the_line) {
  const struct {
    const char* text;
    std::size_t line;
    const char* word;
  } cases[] = {
      {"v 0 0 0\nv 1 0\n", 2, "z coordinate"},
      {"v 0 0 0\nv 1 x 0\n", 2, "'x'"},
      {"v nan 0 0\n", 1, "not finite"},
      {"v 1e999 0 0\n", 1, "range"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", 4, "index 0"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", 4, "at least 3"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 -4\n", 5, "relative"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 4, "defines 3"},
      {"v 0 0 0\nbogus 1\n", 2, "unknown"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n", 4, "vertex index"},
  };
  for (const auto& c : cases) {
    const Failure f = failure(c.text, SurfaceFormat::Obj);
    CHECK(f.threw);
    CHECK_EQ(f.line, c.line);
    if (!mentions(f, c.word)) {
      CHECK(false);
      std::fprintf(stderr, "  message: %s\n", f.what.c_str());
    }
    CHECK(mentions(f, "mem: line"));
  }
}

STRATA_TEST(off_features_and_errors) {
  const g::SurfaceMesh quad = parse(
      "OFF 4 1 0\n# comment\n0 0 0\n1 0 0\n1 1 0\n\n0 1 0 0.5 0.5 0.5\n4 0 1 2 3 255 0 0\n", SurfaceFormat::Off);
  CHECK_EQ(quad.vertices.size(), 4u);
  CHECK_EQ(quad.triangles.size(), 2u);
  CHECK_EQ(parse("COFF\n3 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n", SurfaceFormat::Off)
               .triangles.size(),
           1u);
  // Counts beyond what the file can hold are refused before anything is allocated.
  const Failure huge = failure("OFF\n4000000000 4000000000 0\n0 0 0\n", SurfaceFormat::Off);
  CHECK(huge.threw);
  CHECK(mentions(huge, "do not fit"));
  CHECK_EQ(huge.line, 3u);
  CHECK(failure("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", SurfaceFormat::Off).threw);
  CHECK(failure("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n", SurfaceFormat::Off).threw);          // truncated
  CHECK(failure("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n7\n", SurfaceFormat::Off).threw);  // trailing
  CHECK(failure("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n999999999 0 1 2\n", SurfaceFormat::Off).threw);
  CHECK(failure("OFF\n-3 1 0\n", SurfaceFormat::Off).threw);
  CHECK(failure("4OFF\n3 1 0\n", SurfaceFormat::Off).threw);
  CHECK(failure("OFF BINARY\n", SurfaceFormat::Off).threw);
  CHECK(failure("", SurfaceFormat::Off).threw);
}

STRATA_TEST(ply_features) {
  // float coordinates, extra vertex properties, int32 indices named vertex_index, an extra
  // element with a list before and after.
  const std::string text =
      "ply\nformat ascii 1.0\ncomment made by hand\nobj_info none\n"
      "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty list uchar int extra\n"
      "element face 1\nproperty list uchar int vertex_index\nproperty float quality\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
      "end_header\n"
      "0 0 0 255 0\n1 0 0 255 2 7 8\n1 1 0 0 0\n0 1 0 0 1 3\n"
      "4 0 1 2 3 0.5\n"
      "0 1\n";
  const g::SurfaceMesh m = parse(text, SurfaceFormat::Ply);
  CHECK_EQ(m.vertices.size(), 4u);
  CHECK_EQ(m.triangles.size(), 2u);
  CHECK(m.vertices[2] == (g::Point3{1, 1, 0}));
  // The same in binary, with windows line ends in the header.
  std::string bin =
      "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 3\r\nproperty float x\r\n"
      "property float y\r\nproperty float z\r\nelement face 1\r\n"
      "property list uchar ushort vertex_indices\r\nend_header\n";
  const float c[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bin.append(reinterpret_cast<const char*>(c), sizeof c);
  bin += '\3';
  for (int i = 0; i < 3; ++i) bin += {static_cast<char>(i), '\0'};
  const g::SurfaceMesh b = parse(bin, SurfaceFormat::Ply);
  CHECK_EQ(b.triangles.size(), 1u);
  CHECK(b.triangles[0] == (std::array<std::uint32_t, 3>{0, 1, 2}));
  CHECK(b.vertices[1] == (g::Point3{1, 0, 0}));
}

STRATA_TEST(last_line_without_newline) {
  CHECK_EQ(parse("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0", SurfaceFormat::Off).vertices.size(), 3u);
  CHECK_EQ(parse("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2", SurfaceFormat::Off).triangles.size(), 1u);
  CHECK_EQ(parse("ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
                 "property double z\nend_header\n0 0 0",
                 SurfaceFormat::Ply)
               .vertices.size(),
           1u);
  CHECK_EQ(parse("ply\nformat ascii 1.0\nelement vertex 3\nproperty uchar x\nproperty uchar y\n"
                 "property uchar z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n"
                 "0 0 0 1 0 0 0 1 0 3 0 1 2",
                 SurfaceFormat::Ply)
               .triangles.size(),
           1u);
  CHECK_EQ(parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3", SurfaceFormat::Obj).triangles.size(), 1u);
}

STRATA_TEST(ply_errors) {
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
                           "property double y\nproperty double z\nelement face 1\n"
                           "property list uchar uint vertex_indices\nend_header\n";
  std::string body;
  for (int i = 0; i < 9; ++i) {
    const double d = (i == 3 || i == 7) ? 1.0 : 0.0;
    body.append(reinterpret_cast<const char*>(&d), 8);
  }
  std::string face = "\3";
  for (std::uint32_t i : {0u, 1u, 2u}) face.append(reinterpret_cast<const char*>(&i), 4);
  CHECK_EQ(parse(head + body + face, SurfaceFormat::Ply).triangles.size(), 1u);
  // Truncated body: the error gives the byte offset.
  const Failure t = failure(head + body + face.substr(0, 7), SurfaceFormat::Ply);
  CHECK(t.threw);
  CHECK_EQ(t.line, 0u);
  CHECK(t.offset > head.size());
  // Index out of range, list count too large, non-finite coordinate.
  std::string bad = face;
  bad[5] = 9;
  CHECK(failure(head + body + bad, SurfaceFormat::Ply).threw);
  std::string many = face;
  many[0] = static_cast<char>(200);
  CHECK(failure(head + body + many, SurfaceFormat::Ply).threw);
  std::string nan_body = body;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&nan_body[8], &nan, 8);
  CHECK(failure(head + nan_body + face, SurfaceFormat::Ply).threw);
  // Huge counts are refused before allocation.
  std::string huge = head;
  huge.replace(huge.find("vertex 3"), 8, "vertex 4000000000");
  const Failure h = failure(huge + body + face, SurfaceFormat::Ply);
  CHECK(h.threw);
  CHECK(mentions(h, "more than the remaining"));
  // Header problems.
  CHECK(failure("ply\nformat binary_big_endian 1.0\nend_header\n", SurfaceFormat::Ply).threw);
  CHECK(failure("ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nend_header\n0\n", SurfaceFormat::Ply).threw);
  CHECK(failure("ply\nformat ascii 1.0\nelement vertex 0\n", SurfaceFormat::Ply).threw);
  CHECK(failure("ply\nformat ascii 1.0\nproperty double x\nend_header\n", SurfaceFormat::Ply).threw);
  CHECK(failure("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n", SurfaceFormat::Ply).threw);
  CHECK(failure("not a ply\n", SurfaceFormat::Ply).threw);
  const Failure line = failure(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 1\nproperty list uchar uint vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 zz\n3 0 1 2\n",
      SurfaceFormat::Ply);
  CHECK(line.threw);
  CHECK_EQ(line.line, 12u);
}

STRATA_TEST(files_by_extension) {
  const g::SurfaceMesh m = sample();
  const std::string path = "strata_test_mesh_read.ply";
  io::write_surface(path, m);
  CHECK(same(io::read_surface(path), m));
  std::remove(path.c_str());
  CHECK_THROWS(io::read_surface("strata_test_mesh_read_missing.obj"));
  bool threw = false;
  try {
    io::read_surface("strata_test_mesh_read_missing.obj");
  } catch (const io::FileAccessError& e) {
    threw = std::string(e.what()).find("strata_test_mesh_read_missing.obj") != std::string::npos;
  }
  CHECK(threw);
  CHECK_THROWS(io::read_surface("x.vtk"));
  CHECK_THROWS(io::read_surface("x.unknown"));
  const g::SurfaceMesh cube = io::read_surface(std::string(STRATA_TEST_DATA_DIR) + "/meshes/cube.obj");
  CHECK_EQ(cube.vertices.size(), 8u);
  CHECK_EQ(cube.triangles.size(), 12u);
}

STRATA_TEST(mutated_files_fail_cleanly) {
  // Random byte edits of valid files: each either parses into a mesh whose indices are
  // in range, or raises MeshReadError. Nothing else escapes (and the sanitizer build
  // would flag any overrun).
  const g::SurfaceMesh m = strata::test::torus(3.0, 1.0, 5, 4);
  const struct {
    SurfaceFormat format;
    io::PlyEncoding ply;
  } formats[] = {{SurfaceFormat::Obj, io::PlyEncoding::Ascii},
                 {SurfaceFormat::Off, io::PlyEncoding::Ascii},
                 {SurfaceFormat::Ply, io::PlyEncoding::Ascii},
                 {SurfaceFormat::Ply, io::PlyEncoding::BinaryLittleEndian},
                 {SurfaceFormat::Stl, io::PlyEncoding::Ascii}};
  Rng rng{0x5eed};
  int parsed = 0, rejected = 0;
  const char alphabet[] = "0123456789 -+.e\n#/abcfvnlOFFply";
  for (const auto& f : formats) {
    const std::string good = bytes_of(m, f.format, f.ply);
    for (int round = 0; round < 600; ++round) {
      std::string s = good;
      const int edits = 1 + static_cast<int>(rng.next() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = rng.next() % s.size();
        switch (rng.next() % 4) {
          case 0: s[at] = alphabet[rng.next() % (sizeof alphabet - 1)]; break;
          case 1: s[at] = static_cast<char>(rng.next()); break;
          case 2: s.erase(at, 1 + rng.next() % 8); break;
          default: s.resize(at); break;
        }
        if (s.empty()) s = "x";
      }
      try {
        const g::SurfaceMesh r = parse(s, f.format);
        for (const auto& t : r.triangles)
          for (const auto v : t) CHECK(v < r.vertices.size());
        ++parsed;
      } catch (const io::MeshReadError&) {
        ++rejected;
      }
    }
  }
  CHECK(parsed > 50);
  CHECK(rejected > 500);
}

STRATA_TEST_MAIN()
