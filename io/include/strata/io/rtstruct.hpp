// DICOM RT Structure Sets (RTSTRUCT): reading the contours of every structure (ROI) from a
// DICOM file, without any DICOM library, and preparing them for reconstruction.
//
//   RtStructSet set = read_rtstruct("plan.dcm");                  // throws DicomError
//   for (const RtRoi& roi : set.rois) {
//     PreparedRoi p = prepare_roi(roi);                           // throws RtGeometryError
//     ... reconstruct p.stack (local frame, sections z = const) ...
//     ... map output vertices back with p.frame.to_patient() ...
//   }
//
// Reading (read_rtstruct*): DICOM Part 10 files (128-byte preamble, "DICM", file meta
// group in explicit VR little endian) and bare data sets without preamble; data sets in
// implicit or explicit VR little endian (explicit VR big endian and deflated data sets are
// refused). Sequences and items of defined and undefined length, nested up to
// kMaxSequenceDepth. Elements that are not needed are skipped without being read. Every
// length is checked against the bytes that remain, so memory stays below the file size.
//
// Preparation (prepare_roi): only CLOSED_PLANAR contours are used (others are counted and
// reported). The common normal of the contour planes is computed and snapped to an axis
// when the data are axial, sagittal or coronal (then the change of frame is an exact
// permutation of coordinates); contours are grouped into sections z = const; keyholes,
// pinches, spikes and repeated points are resolved; contours below an area threshold are
// dropped; every section is checked with exact predicates to obey the input rules of
// geom::ContourStack (simple polygons that neither cross nor touch). Warnings are returned,
// never printed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/geom/contours.hpp"
#include "strata/geom/mesh.hpp"
#include "strata/geom/point.hpp"
#include "strata/io/input_error.hpp"

namespace strata::io {

/// A malformed, unsupported or non-RTSTRUCT file: an InputError located in the file by byte
/// offset. what() reads "FILE: byte OFFSET: (GGGG,EEEE): REASON" (the tag part only when a
/// tag is known); InputError::message() is what() without "FILE: ".
class DicomError : public InputError {
 public:
  static constexpr std::uint32_t kNoTag = 0xFFFFFFFFu;
  DicomError(std::string file, std::uint64_t offset, std::uint32_t tag, std::string reason);
  std::uint64_t offset() const { return offset_; }     ///< byte offset in the file
  std::uint32_t tag() const { return tag_; }           ///< (group << 16) | element, or kNoTag
  const std::string& reason() const { return reason_; }  ///< without file, offset and tag

 private:
  std::uint64_t offset_;
  std::uint32_t tag_;
  std::string reason_;
};

/// Sequences nested deeper than this are refused (DicomError).
inline constexpr std::size_t kMaxSequenceDepth = 64;

enum class ContourType { ClosedPlanar, OpenPlanar, OpenNonplanar, Point, Other };

/// One item of the Contour Sequence (3006,0040), in patient coordinates (mm).
struct RtContour {
  ContourType type = ContourType::Other;
  std::string geometric_type;   ///< (3006,0042) as written, e.g. "CLOSED_PLANAR"
  long declared_points = -1;    ///< (3006,0046), -1 when absent
  std::vector<geom::Point3> points;  ///< (3006,0050); every coordinate in geom's exact range
  std::uint64_t offset = 0;     ///< byte offset of the contour's item, for messages
};

/// A structure: its entry of the Structure Set ROI Sequence (3006,0020) and the contours of
/// its ROI Contour Sequence (3006,0039) item (none when it has no such item).
struct RtRoi {
  long number = 0;      ///< ROI Number (3006,0022)
  std::string name;     ///< ROI Name (3006,0026), surrounding spaces removed, bytes as written
  bool has_contour_item = false;  ///< a (3006,0039) item references this ROI
  std::vector<RtContour> contours;
};

struct RtStructSet {
  std::vector<RtRoi> rois;  ///< in the order of the Structure Set ROI Sequence
  std::string transfer_syntax_uid;  ///< empty for a bare data set without file meta
  bool explicit_vr = false;         ///< encoding of the data set
  bool has_preamble = false;        ///< 128-byte preamble and "DICM" present
  std::vector<std::string> warnings;  ///< oddities that did not prevent reading
};

/// Reads the RT Structure Set in the file at `path`.
/// Throws DicomError when the file cannot be opened, is malformed or truncated, uses an
/// unsupported transfer syntax, has no Structure Set ROI Sequence (3006,0020), or holds a
/// value that cannot be parsed (ROI number, contour data that is not x\y\z triplets of
/// finite decimals within geom::in_exact_range).
RtStructSet read_rtstruct(const std::string& path);

/// The same from bytes in memory; `name` stands for the file in error messages.
RtStructSet read_rtstruct_bytes(const void* data, std::size_t size, const std::string& name);

// ---- Preparation for reconstruction -----------------------------------------------

/// Contours that cannot be made to obey the input rules (planes that are not parallel, a
/// contour that is not planar, a plane still invalid after the repairs): an InputError whose
/// file() is the ROI ("ROI 5 'BODY'"), so what() reads "ROI 5 'BODY': plane at 12 mm: ...".
class RtGeometryError : public InputError {
 public:
  RtGeometryError(const std::string& roi, const std::string& message)
      : InputError(InputLocation{roi, 0, InputLocation::kNone, InputLocation::kNone}, message) {}
};

enum class PlaneOrientation { Axial, Sagittal, Coronal, Oblique };

/// The change of frame between patient coordinates and the local frame in which the
/// sections are the planes z = const: local = (p.u, p.v, p.n), with u, v, n orthonormal
/// and u x v = n. Axial: identity; sagittal: (y, z, x); coronal: (z, x, y); these three
/// are exact permutations of coordinates (both directions). Every case is a rotation
/// (determinant +1): orientations, and so outward normals, are kept.
struct PlaneFrame {
  PlaneOrientation orientation = PlaneOrientation::Axial;
  geom::Point3 u{1, 0, 0};
  geom::Point3 v{0, 1, 0};
  geom::Point3 n{0, 0, 1};

  geom::Point3 to_local(const geom::Point3& patient) const;
  geom::Point3 to_patient(const geom::Point3& local) const;
};

/// Maps the vertices of a mesh reconstructed in frame's local coordinates to patient
/// coordinates (triangles unchanged; they keep their orientation).
void to_patient(const PlaneFrame& frame, geom::SurfaceMesh& mesh);

struct PrepareOptions {
  /// Contours enclosing less than this area (mm^2) are dropped with a warning.
  double min_area_mm2 = 0.1;
  /// Contours whose plane positions differ by at most this (mm) form one section; a
  /// contour whose points spread more than this along the normal is not planar (error).
  double plane_tolerance_mm = 0.01;
  /// Where two prepared contours would touch at a vertex (a pinch), the vertex is cut
  /// off one of them by this distance (mm) along its two edges (or a quarter of the
  /// shorter edge when that is smaller).
  double pinch_cut_mm = 0.01;
};

/// What prepare_roi() did, for reports (`strata info`) and tests.
struct PrepareStats {
  std::size_t closed_contours = 0;   ///< CLOSED_PLANAR contours in the input
  std::size_t skipped_contours = 0;  ///< POINT / OPEN_* / unknown types, not used
  std::size_t dropped_tiny = 0;      ///< pieces below min_area_mm2 (or degenerate) dropped
  std::size_t keyholes_split = 0;    ///< zero-width channels removed
  std::size_t pinches_split = 0;     ///< contours split where they visit a point twice
  std::size_t pinch_cuts = 0;        ///< vertices cut off where pieces touched
  std::size_t duplicate_points = 0;  ///< repeated consecutive points removed
  std::size_t xor_sections = 0;      ///< planes whose crossing contours were combined by XOR
  std::size_t outer_contours = 0;    ///< prepared contours at even nesting depth
  std::size_t holes = 0;             ///< prepared contours at odd nesting depth
  std::size_t max_contours_per_section = 0;
  double min_spacing = 0.0;          ///< smallest / largest distance between consecutive
  double max_spacing = 0.0;          ///< sections (0 with fewer than two sections)
};

struct PreparedRoi {
  long number = 0;
  std::string name;
  PlaneFrame frame;
  /// Sections in the local frame, strictly increasing z. A plane on which every contour
  /// was dropped stays as an empty section (the structure is interrupted there). Outer
  /// contours are clockwise seen from +z, holes counter-clockwise.
  geom::ContourStack stack;
  PrepareStats stats;
  std::vector<std::string> warnings;
};

/// Prepares the closed planar contours of `roi` for reconstruction (see the top of this
/// file). Preconditions: options are positive. Throws RtGeometryError when the planes are
/// not parallel or a contour is not planar, or when a section still breaks the input
/// rules after the repairs (contours that cross or overlap: combining them by XOR is not
/// implemented). An ROI without closed planar contours gives an empty stack and a warning.
PreparedRoi prepare_roi(const RtRoi& roi, const PrepareOptions& options = {});

/// The orientation and plane count of an ROI's closed planar contours without preparing
/// them: sections as prepare_roi() would group them. Throws RtGeometryError as prepare_roi()
/// does for non-parallel or non-planar contours.
struct RoiPlanes {
  PlaneFrame frame;
  std::vector<double> positions;  ///< distinct plane positions along frame.n, increasing
};
RoiPlanes roi_planes(const RtRoi& roi, const PrepareOptions& options = {});

}  // namespace strata::io
