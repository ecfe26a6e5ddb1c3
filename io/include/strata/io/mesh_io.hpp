// Writing and reading meshes. The format follows the file extension (case-insensitive):
//
//   surfaces  .obj  Wavefront OBJ (text)
//             .off  Object File Format (text)
//             .ply  PLY: binary little-endian by default, ASCII on request (WriteOptions)
//             .stl  STL: binary when written (coordinates rounded to float, as the format
//                   requires); binary or ASCII when read
//             .vtk  VTK legacy POLYDATA (text)
//   tetrahedra .vtk VTK legacy UNSTRUCTURED_GRID (text) with two integer cell arrays:
//                   tet_kind (1 = t1, 2 = t2, 3 = t12) and section (index of the lower plane)
//             .mesh Medit (MeshVersionFormatted 2, double precision); the reference number of
//                   each tetrahedron is its kind (1, 2, 3)
//
// Text formats print every coordinate as the shortest decimal that reads back as the same
// double (std::to_chars), so reading a file back gives the very same doubles; PLY stores
// doubles. Output bytes depend only on the mesh
// (no dates, no version strings, little-endian whatever the host).
//
// Readers (OBJ, OFF, PLY ascii and binary little-endian, STL binary and ASCII) accept
// polygons and split each into a fan of triangles (v0, vi, vi+1). STL has no shared
// vertices: identical coordinates are merged exactly (0.0 and -0.0 are identical), in
// order of first appearance. Readers never allocate beyond what the file can hold: every
// count is checked against the file size first. Hostile input ends in MeshReadError,
// naming the file and the line (text) or byte offset (binary).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <string_view>

#include "strata/geom/mesh.hpp"

namespace strata::io {

/// Base of every error of this header; path() is the file concerned ("" for streams).
class MeshIoError : public std::runtime_error {
 public:
  MeshIoError(std::string path, const std::string& message);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// The extension of the path names no format this header handles (for that kind of mesh).
class UnknownFormatError : public MeshIoError {
 public:
  using MeshIoError::MeshIoError;
};

/// The file could not be opened, written or read (what() includes the system's reason).
class FileAccessError : public MeshIoError {
 public:
  using MeshIoError::MeshIoError;
};

/// The content of a mesh file is malformed. line() is the 1-based line for text formats
/// (0 when not applicable), offset() the byte offset of the problem.
class MeshReadError : public MeshIoError {
 public:
  MeshReadError(std::string path, std::size_t line, std::uint64_t offset, const std::string& what);
  std::size_t line() const { return line_; }
  std::uint64_t offset() const { return offset_; }

 private:
  std::size_t line_;
  std::uint64_t offset_;
};

enum class SurfaceFormat { Obj, Off, Ply, Stl, Vtk };
enum class TetFormat { Vtk, Medit };
enum class PlyEncoding { BinaryLittleEndian, Ascii };

struct WriteOptions {
  PlyEncoding ply = PlyEncoding::BinaryLittleEndian;
};

/// The surface format named by the extension of `path`. Throws UnknownFormatError.
SurfaceFormat surface_format_for(const std::string& path);
/// The tetrahedral format named by the extension of `path`. Throws UnknownFormatError.
TetFormat tet_format_for(const std::string& path);

/// Writes `mesh` to `path` in the format of its extension. Throws UnknownFormatError,
/// FileAccessError (cannot create or write the file), std::invalid_argument (a triangle
/// index out of range).
void write_surface(const std::string& path, const geom::SurfaceMesh& mesh,
                   const WriteOptions& options = {});
/// The same, to a stream opened in binary mode. Throws as above (FileAccessError when the
/// stream fails).
void write_surface(std::ostream& out, const geom::SurfaceMesh& mesh, SurfaceFormat format,
                   const WriteOptions& options = {});

/// Writes `mesh` to `path` in the format of its extension. Throws UnknownFormatError,
/// FileAccessError, std::invalid_argument (an index out of range, or kinds / slabs not of
/// the same length as tets).
void write_tets(const std::string& path, const geom::TetMesh& mesh);
void write_tets(std::ostream& out, const geom::TetMesh& mesh, TetFormat format);

/// Reads the surface mesh in `path` (format from the extension). Throws UnknownFormatError
/// (a .vtk surface is written but not read), FileAccessError, MeshReadError (malformed
/// content, a non-finite coordinate, an index out of range, a polygon of fewer than three
/// vertices).
geom::SurfaceMesh read_surface(const std::string& path);
/// The same from bytes in memory; `name` is used in error messages.
geom::SurfaceMesh read_surface(std::string_view bytes, SurfaceFormat format,
                               const std::string& name);

}  // namespace strata::io
