// Fuzz target: the mesh readers, then the surface checks on what they accept. The first
// byte chooses the format (0 OBJ, 1 OFF, 2 PLY, 3 STL, modulo 4); the rest is the file.
// Readers may only raise MeshReadError; a mesh they return has every index in range; the
// checks may only raise MeshCheckError (a coordinate outside the exact range).
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "strata/geom/mesh_checks.hpp"
#include "strata/io/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  using strata::io::SurfaceFormat;
  static const SurfaceFormat formats[] = {SurfaceFormat::Obj, SurfaceFormat::Off, SurfaceFormat::Ply,
                                          SurfaceFormat::Stl};
  const SurfaceFormat format = formats[data[0] % 4];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  strata::geom::SurfaceMesh mesh;
  try {
    mesh = strata::io::read_surface(bytes, format, "fuzz");
  } catch (const strata::io::MeshReadError&) {
    return 0;
  }
  for (const auto& t : mesh.triangles)
    for (const auto v : t)
      if (v >= mesh.vertices.size()) std::abort();
  if (mesh.triangles.size() > 200) return 0;  // keep each run short
  try {
    const strata::geom::SurfaceCheck c = strata::geom::check_surface(mesh);
    if (c.passes() && (!c.closed() || c.volume_sign <= 0)) std::abort();
  } catch (const strata::geom::MeshCheckError&) {
  }
  return 0;
}
