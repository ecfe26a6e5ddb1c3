// Preparation of RT Structure Set contours for reconstruction: the common plane normal and
// the local frame, grouping into sections, and the repairs that turn what planning systems
// write (keyholes, pinches, spikes, repeated points, zero-area slivers) into sections that
// obey the input rules of geom::ContourStack. Every combinatorial decision on the 2D
// contours is an exact predicate (geom::orient2d) or an exact comparison of coordinates;
// floating point only enters the frame (normal, rotation) and the area threshold.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "strata/geom/predicates.hpp"
#include "strata/io/rtstruct.hpp"

namespace strata::io {

using geom::Point2;
using geom::Point3;

geom::Point3 PlaneFrame::to_local(const geom::Point3& p) const {
  switch (orientation) {
    case PlaneOrientation::Axial: return {p.x, p.y, p.z};
    case PlaneOrientation::Sagittal: return {p.y, p.z, p.x};
    case PlaneOrientation::Coronal: return {p.z, p.x, p.y};
    case PlaneOrientation::Oblique: break;
  }
  return {p.x * u.x + p.y * u.y + p.z * u.z, p.x * v.x + p.y * v.y + p.z * v.z,
          p.x * n.x + p.y * n.y + p.z * n.z};
}

geom::Point3 PlaneFrame::to_patient(const geom::Point3& l) const {
  switch (orientation) {
    case PlaneOrientation::Axial: return {l.x, l.y, l.z};
    case PlaneOrientation::Sagittal: return {l.z, l.x, l.y};
    case PlaneOrientation::Coronal: return {l.y, l.z, l.x};
    case PlaneOrientation::Oblique: break;
  }
  return {l.x * u.x + l.y * v.x + l.z * n.x, l.x * u.y + l.y * v.y + l.z * n.y,
          l.x * u.z + l.y * v.z + l.z * n.z};
}

void to_patient(const PlaneFrame& frame, geom::SurfaceMesh& mesh) {
  for (Point3& v : mesh.vertices) v = frame.to_patient(v);
}

namespace {

using Ring = std::vector<Point2>;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// ---- Frame ----------------------------------------------------------------------

Point3 newell_normal(const std::vector<Point3>& pts) {
  // Centred on the first point, so a contour exactly in z = c gives exactly (0, 0, nz).
  Point3 n{0, 0, 0};
  const Point3 o = pts[0];
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Point3& a = pts[i];
    const Point3& b = pts[(i + 1) % pts.size()];
    const double ax = a.x - o.x, ay = a.y - o.y, az = a.z - o.z;
    const double bx = b.x - o.x, by = b.y - o.y, bz = b.z - o.z;
    n.x += (ay - by) * (az + bz);
    n.y += (az - bz) * (ax + bx);
    n.z += (ax - bx) * (ay + by);
  }
  return n;
}

double dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Point3 cross(const Point3& a, const Point3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Point3 normalized(const Point3& a) {
  const double l = std::sqrt(dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}

std::string roi_label(const RtRoi& roi) {
  return "ROI " + std::to_string(roi.number) + " '" + roi.name + "'";
}

std::vector<std::size_t> closed_contours(const RtRoi& roi) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < roi.contours.size(); ++i)
    if (roi.contours[i].type == ContourType::ClosedPlanar && !roi.contours[i].points.empty())
      idx.push_back(i);
  return idx;
}

PlaneFrame compute_frame(const RtRoi& roi, const std::vector<std::size_t>& closed) {
  PlaneFrame f;
  std::vector<Point3> normals;
  std::size_t ref = 0;
  double best = 0.0;
  for (std::size_t k = 0; k < closed.size(); ++k) {
    normals.push_back(newell_normal(roi.contours[closed[k]].points));
    const double l = dot(normals.back(), normals.back());
    if (l > best) {
      best = l;
      ref = k;
    }
  }
  if (best == 0.0) return f;  // no contour has area: axial by convention
  Point3 sum{0, 0, 0};
  for (const Point3& nc : normals) {
    const double s = dot(nc, normals[ref]) >= 0 ? 1.0 : -1.0;
    sum = {sum.x + s * nc.x, sum.y + s * nc.y, sum.z + s * nc.z};
  }
  const Point3 n = normalized(sum);
  const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
  constexpr double kSnap = 1e-6;  // |sin| of the angle to an axis that counts as on it
  if (ax <= kSnap && ay <= kSnap) return f;
  if (ay <= kSnap && az <= kSnap) {
    f.orientation = PlaneOrientation::Sagittal;
    f.u = {0, 1, 0};
    f.v = {0, 0, 1};
    f.n = {1, 0, 0};
    return f;
  }
  if (ax <= kSnap && az <= kSnap) {
    f.orientation = PlaneOrientation::Coronal;
    f.u = {0, 0, 1};
    f.v = {1, 0, 0};
    f.n = {0, 1, 0};
    return f;
  }
  // Oblique: n with its largest component positive, u from the axis least aligned with n.
  Point3 nn = n;
  const double big = ax >= ay && ax >= az ? n.x : (ay >= az ? n.y : n.z);
  if (big < 0) nn = {-n.x, -n.y, -n.z};
  Point3 e{0, 0, 0};
  if (ax <= ay && ax <= az) e.x = 1;
  else if (ay <= az) e.y = 1;
  else e.z = 1;
  f.orientation = PlaneOrientation::Oblique;
  f.n = nn;
  f.u = normalized(cross(e, nn));
  f.v = cross(nn, f.u);
  return f;
}

struct PlacedContour {
  std::size_t index;  // into roi.contours
  double position;    // along the normal
};

struct Planes {
  PlaneFrame frame;
  std::vector<PlacedContour> placed;     // closed contours, by increasing position
  std::vector<double> positions;         // distinct plane positions
  std::vector<std::size_t> plane_of;     // per placed contour, index into positions
};

Planes group_planes(const RtRoi& roi, const PrepareOptions& opt) {
  Planes P;
  const std::vector<std::size_t> closed = closed_contours(roi);
  P.frame = compute_frame(roi, closed);
  for (std::size_t idx : closed) {
    const RtContour& c = roi.contours[idx];
    double lo = 0, hi = 0, sum = 0;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const double h = P.frame.to_local(c.points[i]).z;
      if (i == 0 || h < lo) lo = h;
      if (i == 0 || h > hi) hi = h;
      sum += h;
    }
    if (hi - lo > opt.plane_tolerance_mm)
      throw RtGeometryError(
          roi_label(roi), "contour " + std::to_string(idx) + " (item at byte " +
          std::to_string(c.offset) + ") is not in a plane perpendicular to the common normal (" +
          fmt(P.frame.n.x) + ", " + fmt(P.frame.n.y) + ", " + fmt(P.frame.n.z) +
          "): its points spread " + fmt(hi - lo) + " mm along it (tolerance " +
          fmt(opt.plane_tolerance_mm) + " mm); the planes of a structure must be parallel");
    const double pos = lo == hi ? lo : sum / static_cast<double>(c.points.size());
    P.placed.push_back({idx, pos});
  }
  std::stable_sort(P.placed.begin(), P.placed.end(),
                   [](const PlacedContour& a, const PlacedContour& b) {
                     return a.position < b.position;
                   });
  // Clusters of positions no more than the tolerance apart are one plane, at their mean
  // (or at the exact common value).
  std::size_t i = 0;
  P.plane_of.resize(P.placed.size());
  while (i < P.placed.size()) {
    std::size_t j = i + 1;
    while (j < P.placed.size() &&
           P.placed[j].position - P.placed[j - 1].position <= opt.plane_tolerance_mm)
      ++j;
    double pos = P.placed[i].position;
    if (P.placed[j - 1].position != pos) {
      double s = 0;
      for (std::size_t k = i; k < j; ++k) s += P.placed[k].position;
      pos = s / static_cast<double>(j - i);
    }
    for (std::size_t k = i; k < j; ++k) P.plane_of[k] = P.positions.size();
    P.positions.push_back(pos);
    i = j;
  }
  return P;
}

// ---- Exact 2D helpers ---------------------------------------------------------------

struct PointHash {
  std::size_t operator()(const Point2& p) const {
    std::uint64_t a, b;
    std::memcpy(&a, &p.x, 8);
    std::memcpy(&b, &p.y, 8);
    return static_cast<std::size_t>(a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull + (a << 6)));
  }
};
// a, b, c collinear with b != a, c: does the path a -> b -> c turn back at b?
bool turns_back(const Point2& a, const Point2& b, const Point2& c) {
  if (a.x != b.x) return (b.x > a.x) != (c.x > b.x);
  return (b.y > a.y) != (c.y > b.y);
}

// b is the tip of a zero-width spike a -> b -> c (consecutive points distinct).
bool is_spike(const Point2& a, const Point2& b, const Point2& c) {
  return geom::orient2d(a, b, c) == 0 && turns_back(a, b, c);
}

// Removes repeated consecutive points and spike tips, cyclically. Returns the number of
// repeated points removed.
std::size_t clean_ring(Ring& ring) {
  std::size_t duplicates = 0;
  std::deque<Point2> out;
  for (const Point2& p : ring) {
    if (!out.empty() && out.back() == p) {
      ++duplicates;
      continue;
    }
    bool skip = false;
    while (out.size() >= 2 && is_spike(out[out.size() - 2], out.back(), p)) {
      out.pop_back();
      if (out.back() == p) {
        skip = true;
        break;
      }
    }
    if (!skip) out.push_back(p);
  }
  for (bool changed = true; changed && !out.empty();) {
    changed = false;
    const std::size_t n = out.size();
    if (n >= 2 && out.back() == out.front()) {
      out.pop_back();
      ++duplicates;
      changed = true;
    } else if (n >= 3 && is_spike(out[n - 2], out[n - 1], out[0])) {
      out.pop_back();
      changed = true;
    } else if (n >= 3 && is_spike(out[n - 1], out[0], out[1])) {
      out.pop_front();
      changed = true;
    }
  }
  ring.assign(out.begin(), out.end());
  return duplicates;
}

// Splits a ring without repeated consecutive points into loops in which no point repeats:
// walking the ring with a stack, a point met again closes the loop since its first visit,
// which is taken off the stack. A keyhole (...A, B, hole..., B, A...) gives the hole, a
// two-point loop (the zero-width channel A-B, counted and dropped) and the outer loop; a
// pinch gives the two loops that meet at the repeated point. Linear time.
void split_at_repeats(const Ring& r, std::vector<Ring>& loops, std::size_t& channels,
                      std::vector<Point2>& repeated) {
  std::vector<Point2> st;
  std::unordered_map<Point2, std::size_t, PointHash> pos;
  pos.reserve(r.size() * 2);
  for (const Point2& p : r) {
    const auto it = pos.find(p);
    if (it == pos.end()) {
      pos.emplace(p, st.size());
      st.push_back(p);
      continue;
    }
    const std::size_t k = it->second;
    Ring loop(st.begin() + static_cast<std::ptrdiff_t>(k), st.end());
    for (std::size_t m = k + 1; m < st.size(); ++m) pos.erase(st[m]);
    st.resize(k + 1);
    repeated.push_back(p);
    if (loop.size() == 2) ++channels;
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  if (st.size() >= 3) loops.push_back(std::move(st));
}

double area(const Ring& r) {
  double s = 0;
  const Point2 o = r[0];
  for (std::size_t i = 1; i + 1 < r.size(); ++i)
    s += (r[i].x - o.x) * (r[i + 1].y - o.y) - (r[i + 1].x - o.x) * (r[i].y - o.y);
  return 0.5 * s;
}

bool on_segment(const Point2& a, const Point2& b, const Point2& p) {  // p collinear with ab
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segments_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = geom::orient2d(a, b, c), o2 = geom::orient2d(a, b, d);
  const int o3 = geom::orient2d(c, d, a), o4 = geom::orient2d(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

// Exact point in ring (even-odd), for a point not on the ring.
bool inside(const Point2& p, const Ring& r) {
  bool in = false;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) {
    const Point2& a = r[i];
    const Point2& b = r[(i + 1) % n];
    if ((a.y > p.y) != (b.y > p.y)) {
      const int o = geom::orient2d(a, b, p);
      if ((b.y > a.y) ? o > 0 : o < 0) in = !in;
    }
  }
  return in;
}

// Exact orientation of a simple ring: +1 counter-clockwise, -1 clockwise.
int orientation(const Ring& r) {
  std::size_t m = 0;
  for (std::size_t i = 1; i < r.size(); ++i)
    if (r[i].y < r[m].y || (r[i].y == r[m].y && r[i].x < r[m].x)) m = i;
  const std::size_t n = r.size();
  return geom::orient2d(r[(m + n - 1) % n], r[m], r[(m + 1) % n]);
}

// A rotated coordinate for the exact predicates: -0 becomes +0, a magnitude below
// geom::kMinMagnitude (far below any physical meaning in mm) becomes 0, and one at or above
// geom::kMaxMagnitude is refused.
double local_coordinate(double c, const std::string& roi, const std::string& plane) {
  if (std::fabs(c) < geom::kMinMagnitude) return 0.0;
  if (!geom::in_exact_range(c))
    throw RtGeometryError(roi, plane + ": a coordinate in the plane frame, " + fmt(c) +
                          ", is outside the supported range");
  return c + 0.0;
}

struct Piece {
  Ring ring;
  std::size_t contour;  // index into roi.contours
  double area;          // absolute
};

struct Edge {
  std::size_t piece, index;  // edge index -> index+1 of the piece's ring
  double lo, hi;             // x extent
};

// Checks the input rules on a section: every ring simple, no two rings meeting. Returns an
// empty string or a description of the first violation.
std::string check_section(const std::vector<Piece>& pieces) {
  std::vector<Edge> edges;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const Ring& r = pieces[p].ring;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point2& a = r[i];
      const Point2& b = r[(i + 1) % r.size()];
      edges.push_back({p, i, std::min(a.x, b.x), std::max(a.x, b.x)});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
    return a.lo < b.lo || (a.lo == b.lo && (a.piece < b.piece || (a.piece == b.piece && a.index < b.index)));
  });
  for (std::size_t s = 0; s < edges.size(); ++s) {
    const Edge& e = edges[s];
    const Ring& re = pieces[e.piece].ring;
    const std::size_t ne = re.size();
    const Point2& a = re[e.index];
    const Point2& b = re[(e.index + 1) % ne];
    for (std::size_t t = s + 1; t < edges.size() && edges[t].lo <= e.hi; ++t) {
      const Edge& f = edges[t];
      const Ring& rf = pieces[f.piece].ring;
      const Point2& c = rf[f.index];
      const Point2& d = rf[(f.index + 1) % rf.size()];
      if (e.piece == f.piece) {
        const bool next = (e.index + 1) % ne == f.index;
        const bool prev = (f.index + 1) % ne == e.index;
        if (next || prev) {
          // Adjacent edges share one point; they must not fold back onto each other.
          const bool bad = next ? is_spike(a, b, d) : is_spike(c, d, b);
          if (!bad) continue;
          return "contour folds back on itself at (" + fmt(next ? b.x : a.x) + ", " +
                 fmt(next ? b.y : a.y) + ")";
        }
      }
      if (segments_meet(a, b, c, d)) {
        const std::string where = "near (" + fmt(a.x) + ", " + fmt(a.y) + ")";
        if (e.piece == f.piece)
          return "contour " + std::to_string(pieces[e.piece].contour) + " crosses or touches itself " + where;
        return "contours " + std::to_string(pieces[e.piece].contour) + " and " +
               std::to_string(pieces[f.piece].contour) + " cross, touch or overlap " + where;
      }
    }
  }
  return {};
}

// Cuts the vertex `i` off a ring by `cut` along its two edges (at most a quarter of each).
void cut_vertex(const Ring& r, std::size_t i, double cut, Ring& out) {
  const std::size_t n = r.size();
  const Point2& p = r[i];
  const Point2& a = r[(i + n - 1) % n];
  const Point2& b = r[(i + 1) % n];
  const double la = std::hypot(a.x - p.x, a.y - p.y);
  const double lb = std::hypot(b.x - p.x, b.y - p.y);
  const double t = std::min(cut, 0.25 * std::min(la, lb));
  out.push_back({p.x + t * (a.x - p.x) / la, p.y + t * (a.y - p.y) / la});
  out.push_back({p.x + t * (b.x - p.x) / lb, p.y + t * (b.y - p.y) / lb});
}

// Turns one contour's ring into pieces: repeated points and spikes removed, split at
// repeated points (keyhole channels dropped, pinches reported), pieces below the area
// threshold dropped with a warning.
void add_pieces(Ring ring, std::size_t ci, std::uint64_t offset, const std::string& where,
                const PrepareOptions& opt, PrepareStats& st, std::vector<std::string>& warnings,
                std::vector<Piece>& pieces) {
  st.duplicate_points += clean_ring(ring);
  if (ring.size() < 3) {
    ++st.dropped_tiny;
    warnings.push_back(where + ": contour " + std::to_string(ci) + " (item at byte " +
                           std::to_string(offset) + ") has no area; dropped");
    return;
  }
  std::vector<Ring> loops;
  std::size_t channels = 0;
  std::vector<Point2> repeated;
  split_at_repeats(ring, loops, channels, repeated);
  st.keyholes_split += channels;
  for (Ring& r : loops) st.duplicate_points += clean_ring(r);
  // A repeated point still on two loops is a pinch (a keyhole's channel ends are not).
  if (!repeated.empty()) {
    std::unordered_map<Point2, std::size_t, PointHash> on;
    for (const Ring& r : loops)
      if (r.size() >= 3)
        for (const Point2& q : r) on[q] += 1;
    std::sort(repeated.begin(), repeated.end(), [](const Point2& a, const Point2& b) {
      return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    repeated.erase(std::unique(repeated.begin(), repeated.end()), repeated.end());
    for (const Point2& q : repeated) {
      const auto it = on.find(q);
      if (it == on.end() || it->second < 2) continue;
      ++st.pinches_split;
      warnings.push_back(where + ": contour " + std::to_string(ci) + " visits (" +
                             fmt(q.x) + ", " + fmt(q.y) + ") twice; split there");
    }
  }
  const bool split = loops.size() > 1 || channels > 0;
  for (Ring& r : loops) {
    if (r.size() < 3) continue;
    const double ar = std::fabs(area(r));
    if (ar < opt.min_area_mm2) {
      ++st.dropped_tiny;
      warnings.push_back(where + ": contour " + std::to_string(ci) + " (item at byte " +
                             std::to_string(offset) + ")" + (split ? " piece" : "") +
                             " of area " + fmt(ar) + " mm^2 is below " +
                             fmt(opt.min_area_mm2) + " mm^2; dropped");
      continue;
    }
    pieces.push_back({std::move(r), ci, ar});
  }
}

// Where pieces share a vertex, keeps it in the largest and cuts it off the others.
// When anything is cut and `before` is given, *before receives the pieces as they were.
void cut_touching(std::vector<Piece>& pieces, const std::string& where, const PrepareOptions& opt,
                  PrepareStats& st, std::vector<std::string>& warnings,
                  std::vector<Piece>* before = nullptr) {
  struct Occurrence {
    Point2 p;
    std::size_t piece, index;
  };
  std::vector<Occurrence> occ;
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (std::size_t i = 0; i < pieces[p].ring.size(); ++i) occ.push_back({pieces[p].ring[i], p, i});
  std::sort(occ.begin(), occ.end(), [](const Occurrence& a, const Occurrence& b) {
    if (a.p.x != b.p.x) return a.p.x < b.p.x;
    if (a.p.y != b.p.y) return a.p.y < b.p.y;
    return a.piece < b.piece || (a.piece == b.piece && a.index < b.index);
  });
  std::vector<std::vector<std::size_t>> cuts(pieces.size());
  for (std::size_t g = 0; g < occ.size();) {
    std::size_t h = g + 1;
    while (h < occ.size() && occ[h].p == occ[g].p) ++h;
    if (h - g >= 2) {
      std::size_t keep = g;
      for (std::size_t m = g + 1; m < h; ++m)
        if (pieces[occ[m].piece].area > pieces[occ[keep].piece].area) keep = m;
      for (std::size_t m = g; m < h; ++m)
        if (m != keep) cuts[occ[m].piece].push_back(occ[m].index);
    }
    g = h;
  }
  if (before) {
    bool any = false;
    for (const auto& c : cuts) any = any || !c.empty();
    if (any) *before = pieces;
  }
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    if (cuts[p].empty()) continue;
    std::sort(cuts[p].begin(), cuts[p].end());
    const Ring& r = pieces[p].ring;
    Ring nr;
    std::size_t c = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (c < cuts[p].size() && cuts[p][c] == i) {
        cut_vertex(r, i, opt.pinch_cut_mm, nr);
        ++c;
        ++st.pinch_cuts;
        warnings.push_back(where + ": contour " + std::to_string(pieces[p].contour) +
                               " touches another piece at (" + fmt(r[i].x) + ", " +
                               fmt(r[i].y) + "); the vertex is cut off by up to " +
                               fmt(opt.pinch_cut_mm) + " mm");
      } else {
        nr.push_back(r[i]);
      }
    }
    pieces[p].ring = std::move(nr);
  }
}

// The boundary of the even-odd region of `pieces` (the XOR of their interiors), as loops
// tagged with a contributing contour: every edge is split where another edge crosses it
// (at the rounded crossing point, shared by both) or ends on it; pieces of edges covered an
// even number of times cancel; at each vertex the remaining edges, in angular order, are
// paired with their neighbours, so loops may touch there but never cross. The caller
// checks the result exactly. Returns false when the edges left do not form closed loops.
bool xor_boundary(const std::vector<Piece>& pieces, std::vector<std::pair<Ring, std::size_t>>& loops) {
  struct Seg {
    Point2 a, b;
    std::size_t contour;
    double lo, hi;
  };
  std::vector<Seg> segs;
  for (const Piece& p : pieces)
    for (std::size_t i = 0; i < p.ring.size(); ++i) {
      const Point2 a = p.ring[i], b = p.ring[(i + 1) % p.ring.size()];
      segs.push_back({a, b, p.contour, std::min(a.x, b.x), std::max(a.x, b.x)});
    }
  std::vector<std::size_t> order(segs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return segs[i].lo < segs[j].lo || (segs[i].lo == segs[j].lo && i < j);
  });
  std::vector<std::vector<std::pair<double, Point2>>> splits(segs.size());
  auto param = [](const Seg& s, const Point2& p) {
    const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
    return ((p.x - s.a.x) * dx + (p.y - s.a.y) * dy) / (dx * dx + dy * dy);
  };
  auto interior = [](const Point2& a, const Point2& b, const Point2& p) {
    return p != a && p != b && on_segment(a, b, p);
  };
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const std::size_t i = order[oi];
    const Seg& e = segs[i];
    for (std::size_t oj = oi + 1; oj < order.size() && segs[order[oj]].lo <= e.hi; ++oj) {
      const std::size_t j = order[oj];
      const Seg& f = segs[j];
      const int o1 = geom::orient2d(e.a, e.b, f.a), o2 = geom::orient2d(e.a, e.b, f.b);
      const int o3 = geom::orient2d(f.a, f.b, e.a), o4 = geom::orient2d(f.a, f.b, e.b);
      if (o1 * o2 < 0 && o3 * o4 < 0) {
        const double ex = e.b.x - e.a.x, ey = e.b.y - e.a.y, fx = f.b.x - f.a.x, fy = f.b.y - f.a.y;
        double t = ((f.a.x - e.a.x) * fy - (f.a.y - e.a.y) * fx) / (ex * fy - ey * fx);
        t = std::min(1.0, std::max(0.0, t));
        const Point2 x{e.a.x + t * ex + 0.0, e.a.y + t * ey + 0.0};
        splits[i].push_back({param(e, x), x});
        splits[j].push_back({param(f, x), x});
        continue;
      }
      if (o1 == 0 && interior(e.a, e.b, f.a)) splits[i].push_back({param(e, f.a), f.a});
      if (o2 == 0 && interior(e.a, e.b, f.b)) splits[i].push_back({param(e, f.b), f.b});
      if (o3 == 0 && interior(f.a, f.b, e.a)) splits[j].push_back({param(f, e.a), e.a});
      if (o4 == 0 && interior(f.a, f.b, e.b)) splits[j].push_back({param(f, e.b), e.b});
    }
  }
  // Sub-segments, counted without direction; those covered an odd number of times remain.
  auto less = [](const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  struct Count {
    std::size_t n = 0, contour = 0, first = 0;
  };
  std::map<std::pair<std::pair<double, double>, std::pair<double, double>>, Count> count;
  std::size_t serial = 0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    auto& sp = splits[i];
    std::sort(sp.begin(), sp.end(), [&](const auto& a, const auto& b) {
      return a.first < b.first || (a.first == b.first && less(a.second, b.second));
    });
    Point2 prev = segs[i].a;
    auto emit = [&](const Point2& q) {
      if (q == prev) return;
      const Point2 lo = less(prev, q) ? prev : q, hi = less(prev, q) ? q : prev;
      Count& c = count[{{lo.x, lo.y}, {hi.x, hi.y}}];
      if (c.n++ == 0) {
        c.contour = segs[i].contour;
        c.first = serial++;
      }
      prev = q;
    };
    for (const auto& s : sp) emit(s.second);
    emit(segs[i].b);
  }
  struct UEdge {
    std::size_t u, v, contour;
  };
  std::vector<UEdge> edges;
  std::vector<Point2> verts;
  std::unordered_map<Point2, std::size_t, PointHash> id;
  auto vid = [&](double x, double y) {
    const Point2 p{x, y};
    const auto it = id.find(p);
    if (it != id.end()) return it->second;
    id.emplace(p, verts.size());
    verts.push_back(p);
    return verts.size() - 1;
  };
  for (const auto& kv : count) {
    if (kv.second.n % 2 == 0) continue;
    edges.push_back({vid(kv.first.first.first, kv.first.first.second),
                     vid(kv.first.second.first, kv.first.second.second), kv.second.contour});
  }
  std::vector<std::vector<std::size_t>> inc(verts.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    inc[edges[k].u].push_back(k);
    inc[edges[k].v].push_back(k);
  }
  // partner[k][end]: the edge that follows edge k at its end `end` (0: u, 1: v).
  std::vector<std::array<std::size_t, 2>> partner(edges.size());
  for (std::size_t v = 0; v < verts.size(); ++v) {
    auto& l = inc[v];
    if (l.size() % 2 != 0) return false;
    auto angle = [&](std::size_t k) {
      const Point2& w = verts[edges[k].u == v ? edges[k].v : edges[k].u];
      return std::atan2(w.y - verts[v].y, w.x - verts[v].x);
    };
    std::sort(l.begin(), l.end(), [&](std::size_t a, std::size_t b) {
      const double x = angle(a), y = angle(b);
      return x < y || (x == y && a < b);
    });
    for (std::size_t m = 0; m < l.size(); m += 2) {
      partner[l[m]][edges[l[m]].u == v ? 0 : 1] = l[m + 1];
      partner[l[m + 1]][edges[l[m + 1]].u == v ? 0 : 1] = l[m];
    }
  }
  std::vector<char> used(edges.size(), 0);
  for (std::size_t k0 = 0; k0 < edges.size(); ++k0) {
    if (used[k0]) continue;
    Ring ring;
    std::size_t k = k0, from = edges[k0].u;
    for (;;) {
      used[k] = 1;
      ring.push_back(verts[from]);
      const std::size_t to = edges[k].u == from ? edges[k].v : edges[k].u;
      const std::size_t next = partner[k][edges[k].u == to ? 0 : 1];
      from = to;
      k = next;
      if (k == k0) break;
      if (used[k]) return false;
    }
    loops.push_back({std::move(ring), edges[k0].contour});
  }
  return true;
}

}  // namespace

RoiPlanes roi_planes(const RtRoi& roi, const PrepareOptions& options) {
  const Planes P = group_planes(roi, options);
  return {P.frame, P.positions};
}

PreparedRoi prepare_roi(const RtRoi& roi, const PrepareOptions& opt) {
  PreparedRoi out;
  out.number = roi.number;
  out.name = roi.name;
  const std::string label = roi_label(roi);
  PrepareStats& st = out.stats;

  std::size_t per_type[5] = {0, 0, 0, 0, 0};
  for (const RtContour& c : roi.contours) {
    if (c.type == ContourType::ClosedPlanar && !c.points.empty()) ++st.closed_contours;
    else ++per_type[static_cast<int>(c.type)];
  }
  st.skipped_contours = roi.contours.size() - st.closed_contours;
  if (st.skipped_contours > 0) {
    static const char* names[5] = {"empty CLOSED_PLANAR", "OPEN_PLANAR", "OPEN_NONPLANAR",
                                   "POINT", "other"};
    std::string what;
    for (int k = 0; k < 5; ++k)
      if (per_type[k]) what += (what.empty() ? "" : ", ") + std::to_string(per_type[k]) + " " + names[k];
    out.warnings.push_back(label + ": " + std::to_string(st.skipped_contours) +
                           " contour(s) not reconstructed (only CLOSED_PLANAR are): " + what);
  }

  const Planes P = group_planes(roi, opt);
  out.frame = P.frame;
  if (P.placed.empty()) {
    out.warnings.push_back(label + ": no closed planar contours; nothing to reconstruct");
    return out;
  }

  std::size_t first = 0;
  for (std::size_t s = 0; s < P.positions.size(); ++s) {
    std::size_t last = first;
    while (last < P.placed.size() && P.plane_of[last] == s) ++last;
    const double z = P.positions[s];
    const std::string plane = "plane at " + fmt(z) + " mm";
    const std::string where = label + ": " + plane;

    // 1. Contours to rings in the local frame; repeated points, spikes, keyholes, pinches.
    std::vector<Piece> pieces;
    for (std::size_t k = first; k < last; ++k) {
      const std::size_t ci = P.placed[k].index;
      const RtContour& c = roi.contours[ci];
      Ring ring;
      ring.reserve(c.points.size());
      for (const Point3& p : c.points) {
        const Point3 l = P.frame.to_local(p);
        ring.push_back({local_coordinate(l.x, label, plane), local_coordinate(l.y, label, plane)});
      }
      add_pieces(std::move(ring), ci, c.offset, where, opt, st, out.warnings, pieces);
    }

    // 2. Pieces that share a vertex (the two sides of a pinch, or two contours written
    //    touching) would touch: keep the vertex in the largest piece, cut it off the others.
    std::vector<Piece> cut_before;  // filled only when something is cut
    cut_touching(pieces, where, opt, st, out.warnings, &cut_before);

    // 3. The input rules, checked exactly. Contours that cross or overlap are combined by
    //    XOR (the even-odd region of all of them), then checked again.
    std::string problem = check_section(pieces);
    if (!problem.empty()) {
      std::vector<std::pair<Ring, std::size_t>> loops;
      if (!xor_boundary(cut_before.empty() ? pieces : cut_before, loops))
        throw RtGeometryError(label, plane + ": " + problem + "; combining them by XOR failed");
      out.warnings.push_back(where + ": " + problem + "; the plane's contours are combined by XOR "
                             "(even-odd)");
      ++st.xor_sections;
      pieces.clear();
      for (auto& [ring, ci] : loops)
        add_pieces(std::move(ring), ci, roi.contours[ci].offset, where, opt, st, out.warnings, pieces);
      cut_touching(pieces, where, opt, st, out.warnings);
      problem = check_section(pieces);
      if (!problem.empty())
        throw RtGeometryError(label, plane + ": after combining the contours by XOR: " + problem);
    }

    // 4. Nesting (even-odd) and orientation: outer boundaries clockwise, holes
    //    counter-clockwise seen from +z.
    geom::Section sec;
    sec.z = local_coordinate(z, label, plane);
    std::vector<std::array<double, 4>> box(pieces.size());
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      auto& bx = box[p];
      bx = {pieces[p].ring[0].x, pieces[p].ring[0].x, pieces[p].ring[0].y, pieces[p].ring[0].y};
      for (const Point2& q : pieces[p].ring) {
        bx[0] = std::min(bx[0], q.x);
        bx[1] = std::max(bx[1], q.x);
        bx[2] = std::min(bx[2], q.y);
        bx[3] = std::max(bx[3], q.y);
      }
    }
    std::vector<std::size_t> depth(pieces.size(), 0);
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const Point2 v = pieces[p].ring[0];
      for (std::size_t q = 0; q < pieces.size(); ++q) {
        if (q == p || v.x < box[q][0] || v.x > box[q][1] || v.y < box[q][2] || v.y > box[q][3])
          continue;
        if (inside(v, pieces[q].ring)) ++depth[p];
      }
    }
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const bool hole = depth[p] % 2 == 1;
      (hole ? st.holes : st.outer_contours) += 1;
      Ring r = std::move(pieces[p].ring);
      if ((orientation(r) > 0) != hole) std::reverse(r.begin(), r.end());
      sec.contours.push_back(geom::Contour{std::move(r)});
    }
    st.max_contours_per_section = std::max(st.max_contours_per_section, sec.contours.size());
    out.stack.sections.push_back(std::move(sec));
    first = last;
  }

  const auto& secs = out.stack.sections;
  for (std::size_t s = 1; s < secs.size(); ++s) {
    const double d = secs[s].z - secs[s - 1].z;
    if (s == 1 || d < st.min_spacing) st.min_spacing = d;
    if (s == 1 || d > st.max_spacing) st.max_spacing = d;
  }
  return out;
}

}  // namespace strata::io
