// Writers: every format read back by a minimal reader written here (not the
// library's), compared exactly; golden files checked by hand once; errors;
// deterministic bytes.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "strata/geom/predicates.hpp"
#include "strata/io/mesh_io.hpp"

namespace g = strata::geom;
namespace io = strata::io;

namespace {

// Coordinates that need all 17 digits, signed zero, extremes.
g::SurfaceMesh tricky_surface() {
  g::SurfaceMesh m;
  m.vertices = {{0.1, 1.0 / 3.0, -0.0},
                {123456789.123456789, -2.5e-17, 1e300},
                {0x1p-1000, -7.0, 2.0 / 3.0},
                {-1e-10, 3.141592653589793, 1e22},
                {0.0, 0.0, 2.2250738585072014e-308}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 3, 2}, {4, 0, 1}};
  return m;
}

g::TetMesh tricky_tets() {
  g::TetMesh t;
  t.vertices = tricky_surface().vertices;
  t.tets = {{0, 1, 2, 3}, {4, 3, 2, 1}, {0, 4, 1, 2}};
  t.kinds = {g::TetKind::T1, g::TetKind::T2, g::TetKind::T12};
  t.slabs = {0, 7, 40000};
  return t;
}

std::string surface_bytes(const g::SurfaceMesh& m, io::SurfaceFormat f,
                          io::PlyEncoding ply = io::PlyEncoding::BinaryLittleEndian) {
  std::ostringstream out(std::ios::binary);
  io::WriteOptions o;
  o.ply = ply;
  io::write_surface(out, m, f, o);
  return out.str();
}

std::string tet_bytes(const g::TetMesh& m, io::TetFormat f) {
  std::ostringstream out(std::ios::binary);
  io::write_tets(out, m, f);
  return out.str();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_point(const g::Point3& a, const g::Point3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

// Whitespace tokens of a text.
std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}
double num(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (*end != '\0') return std::numeric_limits<double>::quiet_NaN();
  return v;
}
std::uint64_t to_u(const std::string& s) { return std::strtoull(s.c_str(), nullptr, 10); }

void check_same_surface(const g::SurfaceMesh& got, const g::SurfaceMesh& want) {
  REQUIRE(got.vertices.size() == want.vertices.size());
  REQUIRE(got.triangles.size() == want.triangles.size());
  for (std::size_t i = 0; i < want.vertices.size(); ++i) CHECK(same_point(got.vertices[i], want.vertices[i]));
  for (std::size_t i = 0; i < want.triangles.size(); ++i) CHECK(got.triangles[i] == want.triangles[i]);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::uint64_t le(const std::string& s, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}

}  // namespace

STRATA_TEST(obj_round_trip) {
  const g::SurfaceMesh m = tricky_surface();
  g::SurfaceMesh r;
  std::istringstream in(surface_bytes(m, io::SurfaceFormat::Obj));
  for (std::string line; std::getline(in, line);) {
    const auto w = tokens(line);
    if (w.empty() || w[0] == "#") continue;
    if (w[0] == "v") {
      REQUIRE(w.size() == 4);
      r.vertices.push_back({num(w[1]), num(w[2]), num(w[3])});
    } else if (w[0] == "f") {
      REQUIRE(w.size() == 4);
      r.triangles.push_back({std::uint32_t(to_u(w[1]) - 1), std::uint32_t(to_u(w[2]) - 1),
                             std::uint32_t(to_u(w[3]) - 1)});
    } else {
      CHECK(false);
    }
  }
  check_same_surface(r, m);
}

STRATA_TEST(off_round_trip) {
  const g::SurfaceMesh m = tricky_surface();
  const auto w = tokens(surface_bytes(m, io::SurfaceFormat::Off));
  REQUIRE(w.size() >= 4);
  CHECK_EQ(w[0], std::string("OFF"));
  const std::size_t nv = to_u(w[1]), nf = to_u(w[2]);
  REQUIRE(w.size() == 4 + 3 * nv + 4 * nf);
  g::SurfaceMesh r;
  std::size_t k = 4;
  for (std::size_t i = 0; i < nv; ++i, k += 3) r.vertices.push_back({num(w[k]), num(w[k + 1]), num(w[k + 2])});
  for (std::size_t i = 0; i < nf; ++i, k += 4) {
    CHECK_EQ(w[k], std::string("3"));
    r.triangles.push_back({std::uint32_t(to_u(w[k + 1])), std::uint32_t(to_u(w[k + 2])), std::uint32_t(to_u(w[k + 3]))});
  }
  check_same_surface(r, m);
}

STRATA_TEST(ply_ascii_round_trip) {
  const g::SurfaceMesh m = tricky_surface();
  const std::string s = surface_bytes(m, io::SurfaceFormat::Ply, io::PlyEncoding::Ascii);
  const auto end = s.find("end_header\n");
  REQUIRE(end != std::string::npos);
  CHECK(s.find("format ascii 1.0\n") != std::string::npos);
  CHECK(s.find("element vertex 5\n") != std::string::npos);
  CHECK(s.find("element face 4\n") != std::string::npos);
  const auto w = tokens(s.substr(end + 11));
  REQUIRE(w.size() == 3 * 5 + 4 * 4);
  g::SurfaceMesh r;
  std::size_t k = 0;
  for (int i = 0; i < 5; ++i, k += 3) r.vertices.push_back({num(w[k]), num(w[k + 1]), num(w[k + 2])});
  for (int i = 0; i < 4; ++i, k += 4)
    r.triangles.push_back({std::uint32_t(to_u(w[k + 1])), std::uint32_t(to_u(w[k + 2])), std::uint32_t(to_u(w[k + 3]))});
  check_same_surface(r, m);
}

STRATA_TEST(ply_binary_round_trip) {
  const g::SurfaceMesh m = tricky_surface();
  const std::string s = surface_bytes(m, io::SurfaceFormat::Ply);
  CHECK(s.find("format binary_little_endian 1.0\n") != std::string::npos);
  CHECK(s.find("property double x\nproperty double y\nproperty double z\n") != std::string::npos);
  CHECK(s.find("property list uchar uint vertex_indices\n") != std::string::npos);
  const auto end = s.find("end_header\n");
  REQUIRE(end != std::string::npos);
  std::size_t at = end + 11;
  REQUIRE(s.size() == at + 5 * 24 + 4 * 13);
  g::SurfaceMesh r;
  for (int i = 0; i < 5; ++i) {
    double c[3];
    for (double& x : c) {
      const std::uint64_t bits = le(s, at, 8);
      std::memcpy(&x, &bits, 8);
      at += 8;
    }
    r.vertices.push_back({c[0], c[1], c[2]});
  }
  for (int i = 0; i < 4; ++i) {
    CHECK_EQ(le(s, at, 1), 3u);
    r.triangles.push_back({std::uint32_t(le(s, at + 1, 4)), std::uint32_t(le(s, at + 5, 4)),
                           std::uint32_t(le(s, at + 9, 4))});
    at += 13;
  }
  check_same_surface(r, m);
}

STRATA_TEST(stl_binary_round_trip_in_float) {
  g::SurfaceMesh m = tricky_surface();
  m.vertices[1].z = 1e30;  // STL is float: keep within its range
  m.vertices[3].z = 1e22;
  const std::string s = surface_bytes(m, io::SurfaceFormat::Stl);
  REQUIRE(s.size() == 84 + 50 * m.triangles.size());
  CHECK(s.compare(0, 5, "solid") != 0);
  CHECK_EQ(le(s, 80, 4), m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const std::size_t base = 84 + 50 * t;
    float f[12];
    for (int k = 0; k < 12; ++k) {
      const auto bits = static_cast<std::uint32_t>(le(s, base + 4 * k, 4));
      std::memcpy(&f[k], &bits, 4);
    }
    const double len = std::sqrt(double(f[0]) * f[0] + double(f[1]) * f[1] + double(f[2]) * f[2]);
    CHECK(std::fabs(len - 1.0) < 1e-6);  // unit normal (these triangles are proper)
    for (int v = 0; v < 3; ++v) {
      const g::Point3& p = m.vertices[m.triangles[t][v]];
      CHECK(f[3 + 3 * v] == static_cast<float>(p.x));
      CHECK(f[4 + 3 * v] == static_cast<float>(p.y));
      CHECK(f[5 + 3 * v] == static_cast<float>(p.z));
    }
    CHECK_EQ(le(s, base + 48, 2), 0u);
  }
}

STRATA_TEST(stl_normal_points_out) {
  g::SurfaceMesh m;
  m.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}};
  m.triangles = {{0, 1, 2}};
  const std::string s = surface_bytes(m, io::SurfaceFormat::Stl);
  float n[3];
  for (int k = 0; k < 3; ++k) {
    const auto bits = static_cast<std::uint32_t>(le(s, 84 + 4 * k, 4));
    std::memcpy(&n[k], &bits, 4);
  }
  CHECK(n[0] == 0.0f && n[1] == 0.0f && n[2] == 1.0f);
}

STRATA_TEST(vtk_polydata_round_trip) {
  const g::SurfaceMesh m = tricky_surface();
  const std::string s = surface_bytes(m, io::SurfaceFormat::Vtk);
  CHECK(s.rfind("# vtk DataFile Version 3.0\n", 0) == 0);
  const auto w = tokens(s);
  std::size_t k = 0;
  while (k < w.size() && w[k] != "POINTS") ++k;
  REQUIRE(k + 2 < w.size());
  CHECK_EQ(w[k + 2], std::string("double"));
  const std::size_t nv = to_u(w[k + 1]);
  k += 3;
  g::SurfaceMesh r;
  for (std::size_t i = 0; i < nv; ++i, k += 3) r.vertices.push_back({num(w[k]), num(w[k + 1]), num(w[k + 2])});
  REQUIRE(k + 2 < w.size());
  CHECK_EQ(w[k], std::string("POLYGONS"));
  const std::size_t nf = to_u(w[k + 1]);
  CHECK_EQ(to_u(w[k + 2]), 4 * nf);
  k += 3;
  REQUIRE(w.size() == k + 4 * nf);
  for (std::size_t i = 0; i < nf; ++i, k += 4)
    r.triangles.push_back({std::uint32_t(to_u(w[k + 1])), std::uint32_t(to_u(w[k + 2])), std::uint32_t(to_u(w[k + 3]))});
  check_same_surface(r, m);
}

STRATA_TEST(vtk_unstructured_grid_round_trip) {
  const g::TetMesh m = tricky_tets();
  const auto w = tokens(tet_bytes(m, io::TetFormat::Vtk));
  std::size_t k = 0;
  while (k < w.size() && w[k] != "POINTS") ++k;
  REQUIRE(k + 2 < w.size());
  const std::size_t nv = to_u(w[k + 1]);
  REQUIRE(nv == m.vertices.size());
  k += 3;
  for (std::size_t i = 0; i < nv; ++i, k += 3)
    CHECK(same_point({num(w[k]), num(w[k + 1]), num(w[k + 2])}, m.vertices[i]));
  REQUIRE(w[k] == "CELLS");
  const std::size_t nt = to_u(w[k + 1]);
  REQUIRE(nt == m.tets.size());
  CHECK_EQ(to_u(w[k + 2]), 5 * nt);
  k += 3;
  for (std::size_t i = 0; i < nt; ++i, k += 5) {
    CHECK_EQ(w[k], std::string("4"));
    for (int j = 0; j < 4; ++j) CHECK_EQ(to_u(w[k + 1 + j]), m.tets[i][j]);
  }
  REQUIRE(w[k] == "CELL_TYPES");
  k += 2;
  for (std::size_t i = 0; i < nt; ++i, ++k) CHECK_EQ(w[k], std::string("10"));
  REQUIRE(w[k] == "CELL_DATA");
  CHECK_EQ(to_u(w[k + 1]), nt);
  k += 2;
  for (const char* array : {"tet_kind", "section"}) {
    REQUIRE(k + 6 <= w.size());
    CHECK_EQ(w[k], std::string("SCALARS"));
    CHECK_EQ(w[k + 1], std::string(array));
    CHECK_EQ(w[k + 2], std::string("int"));
    k += 6;  // SCALARS name int 1 LOOKUP_TABLE default
    for (std::size_t i = 0; i < nt; ++i, ++k) {
      const std::uint64_t want = std::string(array) == "tet_kind" ? std::uint64_t(static_cast<int>(m.kinds[i]))
                                                                  : std::uint64_t(m.slabs[i]);
      CHECK_EQ(to_u(w[k]), want);
    }
  }
  CHECK_EQ(k, w.size());
}

STRATA_TEST(medit_round_trip) {
  const g::TetMesh m = tricky_tets();
  const auto w = tokens(tet_bytes(m, io::TetFormat::Medit));
  REQUIRE(w.size() > 6);
  CHECK_EQ(w[0], std::string("MeshVersionFormatted"));
  CHECK_EQ(w[1], std::string("2"));  // double precision
  CHECK_EQ(w[2], std::string("Dimension"));
  CHECK_EQ(w[3], std::string("3"));
  REQUIRE(w[4] == "Vertices");
  const std::size_t nv = to_u(w[5]);
  REQUIRE(nv == m.vertices.size());
  std::size_t k = 6;
  for (std::size_t i = 0; i < nv; ++i, k += 4) {
    CHECK(same_point({num(w[k]), num(w[k + 1]), num(w[k + 2])}, m.vertices[i]));
    CHECK_EQ(w[k + 3], std::string("0"));
  }
  REQUIRE(w[k] == "Tetrahedra");
  const std::size_t nt = to_u(w[k + 1]);
  REQUIRE(nt == m.tets.size());
  k += 2;
  for (std::size_t i = 0; i < nt; ++i, k += 5) {
    for (int j = 0; j < 4; ++j) CHECK_EQ(to_u(w[k + j]), m.tets[i][j] + 1u);
    CHECK_EQ(to_u(w[k + 4]), std::uint64_t(static_cast<int>(m.kinds[i])));
  }
  REQUIRE(k < w.size());
  CHECK_EQ(w[k], std::string("End"));
  CHECK_EQ(k + 1, w.size());
}

// Golden files: a tetrahedron and two tetrahedra, written once and checked by hand
// (coordinates, 1-based OBJ / Medit indices, little-endian doubles and floats, unit
// normals of the STL, VTK counts and cell types).
// The texts of vertex numbers past several powers of ten (the writers make them once by
// counting up) and of coordinates whose z repeats (its text is reused), against a writer
// written here with std::to_chars.
std::string chars(double v) {
  char b[64];
  return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
}
std::string chars(std::uint64_t v) {
  char b[32];
  return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
}

STRATA_TEST(text_of_many_vertex_numbers_and_repeated_z) {
  const std::uint32_t n = 100001;  // OBJ numbers 1..100001, OFF and VTK 0..100000
  g::SurfaceMesh m;
  g::TetMesh t;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double z = i < 16 ? (i % 3 == 0 ? -0.0 : 0.0) : static_cast<double>(i / 997) * 0.25 + (i % 5000 == 0 ? 1e-9 : 0.0);
    m.vertices.push_back({static_cast<double>(i) / 1000.0, i * 0.1 + 1.0 / 3.0, z});
  }
  for (std::uint32_t i = 0; i < n; ++i)
    m.triangles.push_back({i, static_cast<std::uint32_t>((std::uint64_t{i} * 7919 + 1) % n), n - 1 - i});
  t.vertices = m.vertices;
  for (std::uint32_t i = 0; i < n; i += 3) {
    t.tets.push_back({i, (i + 1) % n, static_cast<std::uint32_t>((std::uint64_t{i} * 104729) % n), n - 1 - i});
    t.kinds.push_back(g::TetKind::T12);
    t.slabs.push_back(i % 7);
  }
  auto point = [](const g::Point3& p) { return chars(p.x) + " " + chars(p.y) + " " + chars(p.z); };
  std::string obj = "# strata surface: " + chars(std::uint64_t{n}) + " vertices, " +
                    chars(std::uint64_t{m.triangles.size()}) + " triangles\n";
  std::string off = "OFF\n" + chars(std::uint64_t{n}) + " " + chars(std::uint64_t{m.triangles.size()}) + " 0\n";
  for (const auto& p : m.vertices) {
    obj += "v " + point(p) + "\n";
    off += point(p) + "\n";
  }
  for (const auto& f : m.triangles) {
    obj += "f " + chars(f[0] + std::uint64_t{1}) + " " + chars(f[1] + std::uint64_t{1}) + " " +
           chars(f[2] + std::uint64_t{1}) + "\n";
    off += "3 " + chars(std::uint64_t{f[0]}) + " " + chars(std::uint64_t{f[1]}) + " " +
           chars(std::uint64_t{f[2]}) + "\n";
  }
  CHECK(surface_bytes(m, io::SurfaceFormat::Obj) == obj);
  CHECK(surface_bytes(m, io::SurfaceFormat::Off) == off);
  std::string medit = "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n" + chars(std::uint64_t{n}) + "\n";
  for (const auto& p : t.vertices) medit += point(p) + " 0\n";
  medit += "\nTetrahedra\n" + chars(std::uint64_t{t.tets.size()}) + "\n";
  for (const auto& c : t.tets) {
    for (const auto v : c) medit += chars(v + std::uint64_t{1}) + " ";
    medit += "3\n";
  }
  medit += "\nEnd\n";
  CHECK(tet_bytes(t, io::TetFormat::Medit) == medit);
  const std::string vtk = tet_bytes(t, io::TetFormat::Vtk);
  std::string cells = "\nCELLS " + chars(std::uint64_t{t.tets.size()}) + " " + chars(5 * std::uint64_t{t.tets.size()}) + "\n";
  for (const auto& c : t.tets)
    cells += "4 " + chars(std::uint64_t{c[0]}) + " " + chars(std::uint64_t{c[1]}) + " " +
             chars(std::uint64_t{c[2]}) + " " + chars(std::uint64_t{c[3]}) + "\n";
  CHECK(vtk.find(cells) != std::string::npos);
}

STRATA_TEST(golden_files) {
  g::SurfaceMesh s;
  s.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0.5}};
  s.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  g::TetMesh t;
  t.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  t.tets = {{0, 2, 1, 3}, {2, 1, 3, 4}};
  t.kinds = {g::TetKind::T1, g::TetKind::T12};
  t.slabs = {0, 3};
  for (const auto& c : t.tets)  // positively oriented, as TetMesh promises
    CHECK(g::orient3d(t.vertices[c[0]], t.vertices[c[1]], t.vertices[c[2]], t.vertices[c[3]]) > 0);
  const std::string dir = std::string(STRATA_TEST_DATA_DIR) + "/golden/";
  CHECK(surface_bytes(s, io::SurfaceFormat::Obj) == read_file(dir + "tetra.obj"));
  CHECK(surface_bytes(s, io::SurfaceFormat::Off) == read_file(dir + "tetra.off"));
  CHECK(surface_bytes(s, io::SurfaceFormat::Ply) == read_file(dir + "tetra.ply"));
  CHECK(surface_bytes(s, io::SurfaceFormat::Ply, io::PlyEncoding::Ascii) == read_file(dir + "tetra_ascii.ply"));
  CHECK(surface_bytes(s, io::SurfaceFormat::Stl) == read_file(dir + "tetra.stl"));
  CHECK(surface_bytes(s, io::SurfaceFormat::Vtk) == read_file(dir + "tetra.vtk"));
  CHECK(tet_bytes(t, io::TetFormat::Vtk) == read_file(dir + "tets.vtk"));
  CHECK(tet_bytes(t, io::TetFormat::Medit) == read_file(dir + "tets.mesh"));
}

STRATA_TEST(files_by_extension_and_deterministic) {
  const g::SurfaceMesh m = tricky_surface();
  const std::string base = "strata_test_writers_out";
  for (const char* ext : {".obj", ".OFF", ".ply", ".stl", ".Vtk"}) {
    const std::string path = base + ext;
    io::write_surface(path, m);
    const std::string first = read_file(path);
    io::write_surface(path, m);
    CHECK(read_file(path) == first);
    CHECK(first == surface_bytes(m, io::surface_format_for(path)));
    std::remove(path.c_str());
  }
  for (const char* ext : {".vtk", ".mesh"}) {
    const std::string path = base + ext;
    io::write_tets(path, tricky_tets());
    CHECK(read_file(path) == tet_bytes(tricky_tets(), io::tet_format_for(path)));
    std::remove(path.c_str());
  }
}

STRATA_TEST(errors_are_typed_and_name_the_path) {
  const g::SurfaceMesh m = tricky_surface();
  bool threw = false;
  try {
    io::write_surface("out.xyz", m);
  } catch (const io::UnknownFormatError& e) {
    threw = std::string(e.what()).find("out.xyz") != std::string::npos && e.path() == "out.xyz";
  }
  CHECK(threw);
  CHECK_THROWS(io::surface_format_for("noextension"));
  CHECK_THROWS(io::surface_format_for("dir.obj/file"));
  CHECK_THROWS(io::write_tets("out.obj", tricky_tets()));
  threw = false;
  try {
    io::write_surface("/nonexistent-dir/strata/out.obj", m);
  } catch (const io::FileAccessError& e) {
    threw = std::string(e.what()).find("/nonexistent-dir/strata/out.obj") != std::string::npos;
  }
  CHECK(threw);
  g::SurfaceMesh bad = m;
  bad.triangles.push_back({0, 1, 5});
  threw = false;
  try {
    surface_bytes(bad, io::SurfaceFormat::Obj);
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  CHECK(threw);
  g::TetMesh bad_tets = tricky_tets();
  bad_tets.kinds.pop_back();
  CHECK_THROWS(tet_bytes(bad_tets, io::TetFormat::Vtk));
}

STRATA_TEST_MAIN()
