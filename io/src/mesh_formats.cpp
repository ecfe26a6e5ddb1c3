// Errors of mesh_io.hpp and the choice of format from a file extension.
#include <algorithm>
#include <cctype>
#include <string>

#include "strata/io/mesh_io.hpp"

namespace strata::io {

MeshIoError::MeshIoError(std::string path, const std::string& message)
    : std::runtime_error(path.empty() ? message : path + ": " + message), path_(std::move(path)) {}

namespace {
std::string location(std::size_t line, std::uint64_t offset) {
  if (line > 0) return "line " + std::to_string(line);
  return "byte " + std::to_string(offset);
}
}  // namespace

MeshReadError::MeshReadError(std::string path, std::size_t line, std::uint64_t offset,
                             const std::string& what)
    : MeshIoError(std::move(path), location(line, offset) + ": " + what),
      line_(line),
      offset_(offset) {}

namespace {
std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of("/\\");
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}
}  // namespace

SurfaceFormat surface_format_for(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "obj") return SurfaceFormat::Obj;
  if (ext == "off") return SurfaceFormat::Off;
  if (ext == "ply") return SurfaceFormat::Ply;
  if (ext == "stl") return SurfaceFormat::Stl;
  if (ext == "vtk") return SurfaceFormat::Vtk;
  throw UnknownFormatError(path, "unknown surface format '." + ext +
                                     "' (expected .obj, .off, .ply, .stl or .vtk)");
}

TetFormat tet_format_for(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "vtk") return TetFormat::Vtk;
  if (ext == "mesh") return TetFormat::Medit;
  throw UnknownFormatError(path,
                           "unknown tetrahedral mesh format '." + ext + "' (expected .vtk or .mesh)");
}

}  // namespace strata::io
