// A plane of contours: steps (a)-(c) of Boissonnat & Geiger, classification, skeletons.
//
// Contours are kept as cyclic vertex lists (next_/prev_), "pieces" (v, next_[v]) being
// the pieces of the input segments between the vertices inserted on them. Refinement is
// one worklist of pieces: a piece that is not a Delaunay edge is split (b); a piece that
// is an edge but sees an obtuse angle in its inside triangle gets the projection of the
// opposite vertex (c). Every insertion puts the pieces it destroyed (edges flipped or
// split away, logged by the triangulation) back on the list. The inside side of each
// contour is fixed once by the nesting-parity flood fill after (b): along one simple
// contour the region stays on the same side.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>

#include "hilbert.hpp"
#include "strata/delaunay2d/plane.hpp"
#include "strata/geom/predicates.hpp"
#include "predicates_cross_inline.hpp"  // geom::fast::cross_of_differences
#include "predicates_inline.hpp"  // geom::fast

#if defined(__GNUC__)
#define STRATA_ALWAYS_INLINE __attribute__((always_inline))
#else
#define STRATA_ALWAYS_INLINE
#endif

namespace strata::delaunay2d {

namespace {

constexpr int kNext[3] = {1, 2, 0};
constexpr int kPrev[3] = {2, 0, 1};

// Index of neighbour u in tr.n (precondition: u is a neighbour of tr), without branches.
inline int neighbour_index(const Triangle& tr, TriangleId u) {
  return static_cast<int>(tr.n[1] == u) | (static_cast<int>(tr.n[2] == u) << 1);
}

// Index of the infinite vertex of tr, or -1 if tr is finite.
inline int infinite_index(const Triangle& tr) {
  if (std::max(tr.v[0], std::max(tr.v[1], tr.v[2])) != kInfiniteVertex) return -1;
  return tr.v[0] == kInfiniteVertex ? 0 : tr.v[1] == kInfiniteVertex ? 1 : 2;
}

double dist2(const geom::Point2& a, const geom::Point2& b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// Constructed points stay in the exact range: a coordinate too small to be exact is 0
// (it only moves a placed point by less than 2^-150).
geom::Point2 snap(geom::Point2 p) {
  if (std::fabs(p.x) < geom::kMinMagnitude) p.x = 0.0;
  if (std::fabs(p.y) < geom::kMinMagnitude) p.y = 0.0;
  return p;
}

geom::Point2 lerp(const geom::Point2& a, const geom::Point2& b, double t) {
  return snap({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t});
}

// geom::in_exact_range(p) for a snapped point p (each coordinate 0, NaN or at least
// kMinMagnitude in magnitude): the magnitudes below kMaxMagnitude (false for NaN).
bool snapped_in_range(const geom::Point2& p) {
  return (static_cast<int>(std::fabs(p.x) < geom::kMaxMagnitude) &
          static_cast<int>(std::fabs(p.y) < geom::kMaxMagnitude)) != 0;
}

double segment_distance(const geom::Point2& x, const geom::Point2& a, const geom::Point2& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((x.x - a.x) * dx + (x.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::sqrt(dist2(x, {a.x + dx * t, a.y + dy * t}));
}

// Liang-Barsky: the parameter range [t0, t1] of p + t d (t0 >= lo) inside the box.
bool clip(const Box& box, const geom::Point2& p, const geom::Point2& d, double& t0, double& t1) {
  const double ps[4] = {-d.x, d.x, -d.y, d.y};
  const double qs[4] = {p.x - box.lo.x, box.hi.x - p.x, p.y - box.lo.y, box.hi.y - p.y};
  for (int i = 0; i < 4; ++i) {
    if (ps[i] == 0) {
      if (qs[i] < 0) return false;
      continue;
    }
    const double r = qs[i] / ps[i];
    if (ps[i] < 0) {
      t0 = std::max(t0, r);
    } else {
      t1 = std::min(t1, r);
    }
  }
  return t0 <= t1 && std::isfinite(t0) && std::isfinite(t1);
}

bool finite_point(const geom::Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

// ---- construction -----------------------------------------------------------------------

PlaneTriangulation::PlaneTriangulation(const geom::Section& section, const PlaneOptions& options)
    : PlaneTriangulation(section.contours, section.z, options) {}

PlaneTriangulation::PlaneTriangulation(const std::vector<geom::Contour>& contours, double z,
                                       const PlaneOptions& options)
    : z_(z), options_(options) {
  build(contours);
  refine();
}

void PlaneTriangulation::clear() noexcept {
  tri_.clear();
  kind_.clear();
  contour_.clear();
  next_.clear();
  prev_.clear();
  for (std::vector<VertexId>& map : contour_vertices_) map.clear();
  contour_vertices_.clear();
  first_.clear();
  inside_.clear();
  contour_edge_bits_.clear();
  contour_edges_.clear();
  piece_at_.clear();
  stats_ = PlaneStats{};
}

void PlaneTriangulation::assign(const std::vector<geom::Contour>& contours, double z,
                                const PlaneOptions& options) {
  clear();
  z_ = z;
  options_ = options;
  try {
    build(contours);
    refine();
  } catch (...) {
    clear();
    throw;
  }
}

void PlaneTriangulation::build(const std::vector<geom::Contour>& contours) {
  const std::uint32_t count = static_cast<std::uint32_t>(contours.size());
  stats_.contours = count;
  // Every array is empty here (new object, or clear()); their capacity is reused.
  contour_vertices_.resize(count);
  std::vector<geom::Point2>& all = tri_.points_;  // becomes the triangulation's points
  first_.resize(count + 1);
  std::size_t total = 0;
  for (const geom::Contour& c : contours) total += c.points.size();
  // Room for the points (b) and (c) add (about 17% on traced contours).
  all.reserve(total + total / 2 + 16);
  for (std::uint32_t c = 0; c < count; ++c) {
    const std::vector<geom::Point2>& pts = contours[c].points;
    // Range check without a branch per coordinate; the culprit is looked for on failure.
    bool in_range = true;
    for (const geom::Point2& q : pts) in_range &= geom::in_exact_range(q);
    if (!in_range) {
      for (std::size_t k = 0; k < pts.size(); ++k) {
        if (!geom::in_exact_range(pts[k])) {
          throw CoordinateRangeError("contour " + std::to_string(c) + " vertex " +
                                         std::to_string(k) +
                                         ": coordinate outside the exact range of the predicates",
                                     pts[k]);
        }
      }
    }
    const std::size_t base = all.size();
    first_[c] = static_cast<VertexId>(base);
    // Consecutive equal points are one vertex (and so are the last and the first).
    std::size_t merged = 0;
    if (!pts.empty()) all.push_back(pts[0]);
    for (std::size_t k = 1; k < pts.size(); ++k) {
      if (pts[k] == pts[k - 1]) {
        ++merged;
      } else {
        all.push_back(pts[k]);
      }
    }
    bool wrapped = false;
    while (all.size() - base > 1 && all.back() == all[base]) {
      all.pop_back();
      ++merged;
      wrapped = true;
    }
    stats_.merged_duplicates += merged;
    if (merged > 0) {  // input index -> vertex, explicit for this contour
      std::vector<VertexId>& map = contour_vertices_[c];
      map.resize(pts.size());
      VertexId id = static_cast<VertexId>(base);
      for (std::size_t k = 0; k < pts.size(); ++k) {
        if (k > 0 && pts[k] != pts[k - 1]) ++id;
        map[k] = id;
      }
      if (wrapped) {
        const VertexId gone = static_cast<VertexId>(all.size());  // the popped vertex
        for (VertexId& m : map) {
          if (m == gone) m = static_cast<VertexId>(base);
        }
      }
    }
    const std::size_t m = all.size() - base;
    if (m < 3) {
      throw DegenerateContourError("contour " + std::to_string(c) + " has " + std::to_string(m) +
                                       " distinct vertices (at least 3 needed)",
                                   c, 0);
    }
    bool flat = true;
    for (std::size_t j = base + 2; j < all.size() && flat; ++j) {
      flat = geom::orient2d(all[base], all[base + 1], all[j]) == 0;
    }
    if (flat) {
      throw DegenerateContourError("contour " + std::to_string(c) + " has all its vertices collinear",
                                   c, 0);
    }
  }
  const std::size_t n = all.size();
  first_[count] = static_cast<VertexId>(n);
  stats_.contour_vertices = n;
  // (kind_, contour_, next_, prev_ stay implicit: see plane.hpp.)
  // Two contour vertices at the same point: name both by contour and input index.
  const auto throw_touching = [this](VertexId v, VertexId w) {
    const auto where = [this](VertexId u) {
      const std::uint32_t c = input_contour(u);
      const std::vector<VertexId>& map = contour_vertices_[c];
      const std::size_t k = map.empty() ? u - first_[c]
                                        : std::find(map.begin(), map.end(), u) - map.begin();
      return std::make_pair(c, k);
    };
    const auto here = where(v);
    const auto there = where(w);
    throw DegenerateContourError("contour " + std::to_string(here.first) + " vertex " +
                                     std::to_string(here.second) + " equals contour " +
                                     std::to_string(there.first) + " vertex " +
                                     std::to_string(there.second) + " (contours touch)",
                                 here.first, here.second);
  };
  tri_.reserve(n + n / 2 + 16);
  tri_.reset_incident(n);

  if (options_.spatial_order) {
    for (const std::uint32_t v : hilbert_order(tri_.points_)) {
      const InsertResult r = tri_.insert_reserved(v, kNoTriangle);
      if (!r.inserted) {
        throw_touching(v, r.vertex);
      }
    }
    stats_.insertions = tri_.stats().insertions;
    stats_.walk_steps = tri_.stats().walk_steps;
    return;
  }
  // Contours in a spatial order of their first vertices, so that the walk from the end of
  // one contour to the start of the next stays short.
  std::vector<geom::Point2> starts(count);
  for (std::uint32_t c = 0; c < count; ++c) starts[c] = tri_.points_[first_[c]];
  const std::vector<std::uint32_t> order = hilbert_order(starts);
  for (const std::uint32_t c : order) {
    const std::size_t base = first_[c];
    const std::size_t m = first_[c + 1] - base;
    // Start the walk at a triangle of the edge between the two contour neighbours already
    // inserted (if it is an edge; else at one around the first): the new vertex lies
    // next to it, so the walk takes one or two steps.
    const auto start_near = [&](VertexId h1, VertexId h2) {
      const TriangleId first = tri_.incident_triangle(h1);
      if (first == kNoTriangle) return first;
      const Triangle* const tris = tri_.triangles_.data();
      TriangleId t = first;
      do {
        const Triangle& tr = tris[t];
        // h1 is in tr, and h2 != h1: h2 is in tr iff it is next to h1 there. Without
        // branches (which vertex matches is as good as random).
        if ((static_cast<int>(tr.v[0] == h2) | static_cast<int>(tr.v[1] == h2) |
             static_cast<int>(tr.v[2] == h2)) != 0) {
          return t;
        }
        const int i = static_cast<int>(tr.v[1] == h1) | (static_cast<int>(tr.v[2] == h1) << 1);
        t = tr.n[kNext[i]];
      } while (t != first);
      return first;
    };
    const auto insert_one = [&](VertexId v, TriangleId start) {
      const InsertResult r = tri_.insert_reserved(v, start);
      if (!r.inserted) {
        throw_touching(v, r.vertex);
      }
    };
    if (!options_.coarse_to_fine) {
      for (std::size_t j = 0; j < m; ++j) insert_one(static_cast<VertexId>(base + j), kNoTriangle);
      continue;
    }
    std::size_t stride = 1;
    while (stride < m) stride <<= 1;
    insert_one(static_cast<VertexId>(base), kNoTriangle);
    for (std::size_t s = stride / 2; s >= 1; s >>= 1) {
      for (std::size_t j = s; j < m; j += 2 * s) {
        const VertexId h1 = static_cast<VertexId>(base + j - s);
        const VertexId h2 = static_cast<VertexId>(base + (j + s < m ? j + s : 0));
        insert_one(static_cast<VertexId>(base + j), start_near(h1, h2));
      }
      if (s == 1) break;
    }
  }
  stats_.insertions = tri_.stats().insertions;
  stats_.walk_steps = tri_.stats().walk_steps;
}

std::uint32_t PlaneTriangulation::input_contour(VertexId v) const {
  // The last contour whose first vertex is <= v (first_ increases; contours are not empty).
  const auto it = std::upper_bound(first_.begin(), first_.end() - 1, v);
  return static_cast<std::uint32_t>(it - first_.begin() - 1);
}

VertexId PlaneTriangulation::input_next(VertexId v) const {
  const std::uint32_t c = input_contour(v);
  return v + 1 == first_[c + 1] ? first_[c] : v + 1;
}

// The implicit records of the input vertices (see plane.hpp), made explicit.
void PlaneTriangulation::make_records_explicit() {
  if (!kind_.empty() || first_.empty()) return;
  const std::size_t n = first_.back();
  // Room for the points (b) and (c) add, as for the points (see build): no reallocation
  // (a copy into fresh memory) at the first one.
  const std::size_t room = n + n / 2 + 16;
  kind_.reserve(room);
  contour_.reserve(room);
  next_.reserve(room);
  prev_.reserve(room);
  kind_.assign(n, VertexKind::Contour);
  contour_.resize(n);
  next_.resize(n);
  prev_.resize(n);
  const std::uint32_t count = static_cast<std::uint32_t>(first_.size() - 1);
  for (std::uint32_t c = 0; c < count; ++c) {
    const std::size_t base = first_[c];
    const std::size_t m = first_[c + 1] - base;
    for (std::size_t j = 0; j < m; ++j) {  // (no % m: a division per vertex costs)
      contour_[base + j] = c;
      next_[base + j] = static_cast<VertexId>(base + (j + 1 == m ? 0 : j + 1));
      prev_[base + j] = static_cast<VertexId>(base + (j == 0 ? m - 1 : j - 1));
    }
  }
}

VertexId PlaneTriangulation::add_vertex_record(VertexKind kind, std::uint32_t contour) {
  make_records_explicit();
  kind_.push_back(kind);
  contour_.push_back(contour);
  next_.push_back(kInfiniteVertex);
  prev_.push_back(kInfiniteVertex);
  return static_cast<VertexId>(kind_.size() - 1);
}

// Inserts p on the piece (a, next_[a]). Returns the new vertex, or kInfiniteVertex if p
// equals an existing vertex (nothing changes then).
VertexId PlaneTriangulation::insert_on_piece(VertexId a, const geom::Point2& p, VertexKind kind) {
  const VertexId b = next_[a];
  const InsertResult r = tri_.insert_near(p, a);
  if (!r.inserted) return kInfiniteVertex;
  const VertexId m = add_vertex_record(kind, contour_[a]);
  next_[a] = m;
  prev_[m] = a;
  next_[m] = b;
  prev_[b] = m;
  if (kind == VertexKind::Containment) ++stats_.added_containment;
  if (kind == VertexKind::Obtuse) ++stats_.added_obtuse;
  return m;
}

bool PlaneTriangulation::has_edge(VertexId a, VertexId b) const {
  const TriangleId start = tri_.incident_triangle(a);
  if (start == kNoTriangle) return false;
  TriangleId t = start;
  do {
    const Triangle& tr = tri_.triangle(t);
    const int i = tr.v[0] == a ? 0 : tr.v[1] == a ? 1 : 2;
    if (tr.v[kNext[i]] == b || tr.v[kPrev[i]] == b) return true;
    t = tr.n[kNext[i]];
  } while (t != start);
  return false;
}

// Angle at c in triangle (a, b, c) exceeds 90 degrees: (a - c) . (b - c) < 0, evaluated
// exactly as the cross product (a - c) x (rot(b) - rot(c)) with rot(x, y) = (-y, x).
// Inlined where the passes over every piece ask it (only this file calls it).
STRATA_ALWAYS_INLINE inline bool PlaneTriangulation::obtuse_opposite(VertexId a, VertexId b,
                                                                     VertexId c) const {
  const geom::Point2& pa = tri_.point(a);
  const geom::Point2& pb = tri_.point(b);
  const geom::Point2& pc = tri_.point(c);
  return geom::fast::cross_of_differences(pc, pa, {-pc.y, pc.x}, {-pb.y, pb.x}) < 0;
}

// ---- refinement ---------------------------------------------------------------------------

namespace {

// Split point of a missing piece (p, q): at a power-of-two distance from p when only p is
// an input vertex (concentric shells: pieces of segments meeting at p are cut at the
// same radii, so they stop encroaching on each other), symmetrically for q, else the
// midpoint.
geom::Point2 split_point(const geom::Point2& p, bool p_input, const geom::Point2& q, bool q_input) {
  if (p_input == q_input) return snap({p.x * 0.5 + q.x * 0.5, p.y * 0.5 + q.y * 0.5});
  const geom::Point2& anchor = p_input ? p : q;
  const geom::Point2& other = p_input ? q : p;
  const double len = std::sqrt(dist2(anchor, other));
  int e = 0;
  const double f = std::frexp(len * 0.5, &e);  // len / 2 = f 2^e, f in [0.5, 1)
  const double d = std::ldexp(1.0, f < 0.70710678118654752 ? e - 1 : e);
  const double t = d / len;
  if (!(t > 0 && t < 1)) return snap({p.x * 0.5 + q.x * 0.5, p.y * 0.5 + q.y * 0.5});
  return lerp(anchor, other, t);
}

}  // namespace

void PlaneTriangulation::refine() {
  if (!options_.containment) {  // (a) only: nothing is classified (see is_inside)
    inside_.clear();
    contour_edge_bits_.clear();
    contour_edges_.clear();
    return;
  }
  make_records_explicit();
  if (tri_.dimension() < 2) {
    classify();
    return;
  }
  std::vector<VertexId> touched;
  constexpr std::size_t kUncounted = ~std::size_t{0};
  std::size_t unresolved = kUncounted;  // known without a pass over the pieces
  tri_.touched_ = &touched;
  try {
    ++stats_.refinement_passes;
    mark_pieces();
    std::vector<VertexId> work = missing_pieces();
    if (work.empty()) {  // nothing to split: the marks stand
      classify_marked();
    } else {
      restore_containment(work, touched);
      classify();
    }
    if (options_.obtuse) {
      ++stats_.refinement_passes;
      std::vector<std::uint8_t> inside_left(stats_.contours, 1);
      for (const ContourEdge& e : contour_edges_) {
        inside_left[e.contour] = next_[e.a] == e.b ? 1 : 0;
      }
      work = obtuse_pieces(inside_left);
      // With nothing inserted, work held no missing piece (the first would have been
      // split) and every obtuse piece stayed so: they are the unresolved ones.
      const std::size_t obtuse_found = work.size();
      if (fix_obtuse_angles(work, touched, inside_left)) {
        classify();
      } else {
        unresolved = obtuse_found;
      }
    }
  } catch (...) {
    tri_.touched_ = nullptr;
    throw;
  }
  tri_.touched_ = nullptr;
  piece_at_.clear();  // (only needed during the passes; copies of the plane skip it)
  stats_.unresolved_obtuse = 0;
  if (unresolved != kUncounted) {
    stats_.unresolved_obtuse = unresolved;
  } else if (options_.obtuse) {
    for (const ContourEdge& e : contour_edges_) {
      const Triangle& t = tri_.triangle(e.inside);
      const VertexId c = t.v[0] != e.a && t.v[0] != e.b ? t.v[0]
                         : t.v[1] != e.a && t.v[1] != e.b ? t.v[1]
                                                          : t.v[2];
      if (obtuse_opposite(e.a, e.b, c)) ++stats_.unresolved_obtuse;
    }
  }
  stats_.insertions = tri_.stats().insertions;
  stats_.walk_steps = tri_.stats().walk_steps;
}

namespace {
// Pieces whose edge or adjacent triangles may have changed: those at touched vertices.
void requeue(std::vector<VertexId>& touched, const std::vector<VertexId>& next,
             const std::vector<VertexId>& prev, std::vector<VertexId>& work) {
  for (const VertexId v : touched) {
    if (v >= next.size() || next[v] == kInfiniteVertex) continue;
    work.push_back(v);
    work.push_back(prev[v]);
  }
  touched.clear();
}
}  // namespace

// Splits the piece (a, next_[a]), which is not an edge; returns the new vertex.
VertexId PlaneTriangulation::split_missing_piece(VertexId a) {
  const VertexId b = next_[a];
  const geom::Point2 pa = tri_.point(a);
  const geom::Point2 pb = tri_.point(b);
  const geom::Point2 m =
      split_point(pa, kind_[a] == VertexKind::Contour, pb, kind_[b] == VertexKind::Contour);
  if (m == pa || m == pb) {
    throw RefinementError("contour " + std::to_string(contour_[a]) +
                              ": a piece too short to split is still not a Delaunay edge "
                              "(contours cross or touch)",
                          contour_[a]);
  }
  VertexId id = insert_on_piece(a, m, VertexKind::Containment);
  // The rounded split point is an existing vertex: another contour passes within rounding
  // of this piece (without touching it: the input was checked exactly). Other points of
  // the piece, further from that vertex, are tried in a fixed order.
  for (const double t : {0.25, 0.75, 0.375, 0.625, 0.125, 0.875}) {
    if (id != kInfiniteVertex) break;
    const geom::Point2 x = lerp(pa, pb, t);
    if (x != pa && x != pb) id = insert_on_piece(a, x, VertexKind::Containment);
  }
  if (id == kInfiniteVertex) {
    throw RefinementError("contour " + std::to_string(contour_[a]) +
                              ": every split point falls on an existing vertex (contours touch)",
                          contour_[a]);
  }
  if (stats_.added_containment + stats_.added_obtuse > 64 * stats_.contour_vertices + 100000) {
    throw RefinementError("contour " + std::to_string(contour_[a]) +
                              ": refinement exceeded its budget (contours cross?)",
                          contour_[a]);
  }
  return id;
}

// Step (b) alone: split pieces until each is an edge.
void PlaneTriangulation::restore_containment(std::vector<VertexId>& work,
                                             std::vector<VertexId>& touched) {
  touched.clear();
  while (!work.empty()) {
    const VertexId a = work.back();
    work.pop_back();
    const VertexId b = next_[a];
    if (b == kInfiniteVertex || has_edge(a, b)) continue;
    const VertexId id = split_missing_piece(a);
    work.push_back(a);
    work.push_back(id);
    requeue(touched, next_, prev_, work);
  }
}

// Steps (b) and (c) together on one worklist; needs the inside side of each contour
// (classify() after a first containment pass). Returns whether anything was inserted.
bool PlaneTriangulation::fix_obtuse_angles(std::vector<VertexId>& work,
                                           std::vector<VertexId>& touched,
                                           const std::vector<std::uint8_t>& inside_left) {
  const std::size_t budget = 64 * stats_.contour_vertices + 100000;
  bool inserted = false;
  touched.clear();
  while (!work.empty()) {
    const VertexId a = work.back();
    work.pop_back();
    const VertexId b = next_[a];
    if (b == kInfiniteVertex) continue;
    if (!has_edge(a, b)) {
      const VertexId id = split_missing_piece(a);
      work.push_back(a);
      work.push_back(id);
      requeue(touched, next_, prev_, work);
      inserted = true;
      continue;
    }
    // The inside triangle: the one with the directed edge a->b if the region is on the
    // left of this contour's direction, else the one with b->a.
    int e = 0;
    const bool left = inside_left[contour_[a]] != 0;
    const TriangleId t = left ? tri_.find_edge(a, b, &e) : tri_.find_edge(b, a, &e);
    if (t == kNoTriangle || tri_.is_infinite(t)) continue;
    const VertexId c = tri_.triangle(t).v[e];
    if (!obtuse_opposite(a, b, c)) continue;
    const geom::Point2 pa = tri_.point(a);
    const geom::Point2 pb = tri_.point(b);
    const geom::Point2 pc = tri_.point(c);
    const double dx = pb.x - pa.x;
    const double dy = pb.y - pa.y;
    const double s = ((pc.x - pa.x) * dx + (pc.y - pa.y) * dy) / (dx * dx + dy * dy);
    const geom::Point2 h = lerp(pa, pb, std::clamp(s, 0.0, 1.0));
    if (h == pa || h == pb) continue;  // unresolvable at this precision; counted later
    const VertexId id = insert_on_piece(a, h, VertexKind::Obtuse);
    if (id == kInfiniteVertex) continue;
    inserted = true;
    if (stats_.added_containment + stats_.added_obtuse > budget) {
      throw RefinementError("contour " + std::to_string(contour_[a]) +
                                ": refinement exceeded its budget",
                            contour_[a]);
    }
    work.push_back(a);
    work.push_back(id);
    requeue(touched, next_, prev_, work);
  }
  return inserted;
}

// ---- classification -------------------------------------------------------------------------

std::vector<VertexId> PlaneTriangulation::missing_pieces() const {
  std::vector<VertexId> work;
  const std::size_t n = next_.size();
  for (std::size_t v = 0; v < n; ++v) {
    if (next_[v] != kInfiniteVertex && piece_at_[v] == 0xFFFFFFFFu) work.push_back(static_cast<VertexId>(v));
  }
  return work;
}

// Per piece x -> y (an edge: see piece_at_) of a contour whose region is on its left
// (inside_left), the triangle on its left; else the one on its right. The order is that of
// a scan of the triangles and their edges (t, then edge index): the key 3 t + edge index.
std::vector<VertexId> PlaneTriangulation::obtuse_pieces(const std::vector<std::uint8_t>& inside_left) const {
  std::vector<std::pair<std::uint32_t, VertexId>> found;  // (3 t + edge, piece)
  const Triangle* const tris = tri_.triangles().data();
  const std::size_t n = next_.size();
  for (std::size_t v = 0; v < n; ++v) {
    const VertexId x = static_cast<VertexId>(v);
    const VertexId y = next_[x];
    const std::uint32_t code = piece_at_[x];
    if (y == kInfiniteVertex || code == 0xFFFFFFFFu) continue;
    const TriangleId t = code / 3;
    const int i = static_cast<int>(code % 3);
    if (inside_left[contour_[x]] != 0) {  // t, which has x -> y as edge i
      const Triangle& tr = tris[t];
      if (infinite_index(tr) < 0 && obtuse_opposite(x, y, tr.v[i])) found.push_back({code, x});
    } else {  // the triangle across, which has y -> x as edge j
      const TriangleId u = tris[t].n[i];
      const Triangle& ut = tris[u];
      if (infinite_index(ut) >= 0) continue;
      const int j = kNext[tri_.index_in(u, x)];  // x = ut.v[kPrev[j]], y = ut.v[kNext[j]]
      if (obtuse_opposite(y, x, ut.v[j])) found.push_back({3 * u + static_cast<std::uint32_t>(j), x});
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<VertexId> work;
  work.reserve(found.size());
  for (const auto& f : found) work.push_back(f.second);
  const std::vector<VertexId> missing = missing_pieces();
  work.insert(work.end(), missing.begin(), missing.end());
  return work;
}

void PlaneTriangulation::classify() {
  mark_pieces();
  classify_marked();
}

void PlaneTriangulation::mark_pieces() {
  const std::size_t f = tri_.triangle_count();
  contour_edge_bits_.assign(f, 0);
  piece_at_.assign(next_.size(), 0xFFFFFFFFu);
  if (tri_.dimension() < 2) return;
  // Contour marks, in one pass over the triangles (an edge xy is a piece if one follows
  // the other on a contour); remember where each piece x->next(x) is.
  std::uint32_t* const piece_at = piece_at_.data();
  const VertexId* const next = next_.data();
  const Triangle* const tris = tri_.triangles().data();
  std::uint8_t* const bits = contour_edge_bits_.data();
  // Edge i of t, directed x -> y as in t, is the piece x -> next(x) if next(x) = y: then
  // it is marked in t and in the neighbour across. Each piece is found once so, in the
  // triangle that has it in its direction (the test of next(y) = x is not needed).
  const auto mark = [&](TriangleId t, const Triangle& tr, int i) {
    const VertexId x = tr.v[kNext[i]];
    if (next[x] != tr.v[kPrev[i]]) return;
    piece_at[x] = t * 3 + static_cast<std::uint32_t>(i);
    bits[t] = static_cast<std::uint8_t>(bits[t] | (1u << i));
    const TriangleId u = tr.n[i];
    bits[u] = static_cast<std::uint8_t>(bits[u] | (1u << neighbour_index(tris[u], t)));
  };
  for (TriangleId t = 0; t < f; ++t) {
    const Triangle& tr = tris[t];
    const int inf = infinite_index(tr);
    // The edges with two finite ends: all three, or the one opposite the infinite vertex.
    if (inf >= 0) {
      mark(t, tr, inf);
    } else {
      mark(t, tr, 0);
      mark(t, tr, 1);
      mark(t, tr, 2);
    }
  }
}

void PlaneTriangulation::classify_marked() {
  const std::size_t f = tri_.triangle_count();
  inside_.assign(f, 0);
  contour_edges_.clear();
  if (tri_.dimension() < 2) return;
  contour_edges_.reserve(next_.size());  // at most one piece per vertex
  const std::vector<std::uint32_t>& piece_at = piece_at_;
  // Flood fill from the unbounded region (outside), toggling across contour edges.
  std::vector<std::uint8_t> seen(f, 0);
  std::vector<TriangleId> stack;
  for (TriangleId t = 0; t < f; ++t) {
    if (tri_.is_infinite(t)) {
      seen[t] = 1;
      stack.push_back(t);
      break;
    }
  }
  while (!stack.empty()) {
    const TriangleId t = stack.back();
    stack.pop_back();
    const Triangle& tr = tri_.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = tr.n[i];
      if (seen[u]) continue;
      seen[u] = 1;
      inside_[u] = static_cast<std::uint8_t>(inside_[t] ^ ((contour_edge_bits_[t] >> i) & 1u));
      stack.push_back(u);
    }
  }
  for (TriangleId t = 0; t < f; ++t) {
    if (tri_.is_infinite(t)) inside_[t] = 0;
  }
  // Contour edges, region on the left, contour by contour along next_.
  for (std::uint32_t c = 0; c + 1 < first_.size(); ++c) {
    const VertexId start = first_[c];
    VertexId a = start;
    do {
      const VertexId b = next_[a];
      if (piece_at[a] != 0xFFFFFFFFu) {
        const TriangleId t = piece_at[a] / 3;
        const TriangleId u = tri_.triangle(t).n[piece_at[a] % 3];
        if (inside_[t]) {
          contour_edges_.push_back({a, b, c, t, u});
        } else {
          contour_edges_.push_back({b, a, c, u, t});
        }
      }
      a = b;
    } while (a != start);
  }
}

// ---- queries ------------------------------------------------------------------------------

VertexId PlaneTriangulation::contour_vertex(std::uint32_t contour, std::size_t index) const {
  if (std::size_t{contour} + 1 >= first_.size()) {
    throw std::out_of_range("PlaneTriangulation::contour_vertex: no such contour");
  }
  const std::vector<VertexId>& map = contour_vertices_[contour];
  if (!map.empty()) return map.at(index);
  if (index >= first_[contour + 1] - first_[contour]) {
    throw std::out_of_range("PlaneTriangulation::contour_vertex: no such vertex");
  }
  return static_cast<VertexId>(first_[contour] + index);
}

std::vector<VoronoiEdge> PlaneTriangulation::internal_skeleton() const {
  std::vector<VoronoiEdge> out;
  for (TriangleId t = 0; t < tri_.triangle_count(); ++t) {
    if (!is_inside(t)) continue;
    const Triangle& tr = tri_.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = tr.n[i];
      if (u < t || ((contour_bits(t) >> i) & 1u)) continue;
      out.push_back({t, u, tr.v[kNext[i]], tr.v[kPrev[i]]});
    }
  }
  return out;
}

// Calls visit(t, i) for every edge of external_skeleton(), in its order: edge i of an
// outside triangle t that is not a contour piece, once (from the lower triangle id, or
// from t when the other side is infinite).
template <class Visit>
void PlaneTriangulation::for_each_external_dual_edge(Visit&& visit) const {
  for (TriangleId t = 0; t < tri_.triangle_count(); ++t) {
    if (is_inside(t) || tri_.is_infinite(t)) continue;
    const Triangle& tr = tri_.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = tr.n[i];
      if ((contour_bits(t) >> i) & 1u) continue;
      if (!tri_.is_infinite(u) && u < t) continue;
      visit(t, i);
    }
  }
}

std::vector<VoronoiEdge> PlaneTriangulation::external_skeleton() const {
  std::vector<VoronoiEdge> out;
  for_each_external_dual_edge([&](TriangleId t, int i) {
    const Triangle& tr = tri_.triangle(t);
    out.push_back({t, tr.n[i], tr.v[kNext[i]], tr.v[kPrev[i]]});
  });
  return out;
}

geom::Point2 PlaneTriangulation::circumcenter(TriangleId t) const {
  const Triangle& tr = tri_.triangle(t);
  const geom::Point2& a = tri_.point(tr.v[0]);
  const geom::Point2& b = tri_.point(tr.v[1]);
  const geom::Point2& c = tri_.point(tr.v[2]);
  const double bx = b.x - a.x, by = b.y - a.y;
  const double cx = c.x - a.x, cy = c.y - a.y;
  const double b2 = bx * bx + by * by;
  const double c2 = cx * cx + cy * cy;
  const double d = 2 * (bx * cy - by * cx);
  return {a.x + (cy * b2 - by * c2) / d, a.y + (bx * c2 - cx * b2) / d};
}

// The Voronoi edges of external_skeleton(), in its order, without building that list: for
// each, emit(c0, d, ray, separates) with the edge c0 + d t, t in [0, 1] (ray: t >= 0).
// Each outside triangle's circumcentre is computed once (it ends up to three edges).
template <class Emit>
void PlaneTriangulation::for_each_external_voronoi_edge(Emit&& emit) const {
  const std::size_t f = tri_.triangle_count();
  std::vector<geom::Point2> centre(f);
  for (TriangleId t = 0; t < f; ++t) {
    if (!is_inside(t) && !tri_.is_infinite(t)) centre[t] = circumcenter(t);
  }
  for_each_external_dual_edge([&](TriangleId t, int i) {
    const geom::Point2 c0 = centre[t];
    if (!finite_point(c0)) return;
    const Triangle& tr = tri_.triangle(t);
    const TriangleId u = tr.n[i];
    const bool ray = tri_.is_infinite(u);
    const VertexId ea = tr.v[kNext[i]];
    const VertexId eb = tr.v[kPrev[i]];
    geom::Point2 d;
    if (ray) {
      const geom::Point2& a = tri_.point(ea);
      const geom::Point2& b = tri_.point(eb);
      d = {b.y - a.y, -(b.x - a.x)};  // right of a->b: out of the hull
    } else {
      // (u is outside too, across an edge that is not a contour piece; were it not, its
      // centre is computed here.)
      const geom::Point2 c1 = is_inside(u) ? circumcenter(u) : centre[u];
      if (!finite_point(c1)) return;
      d = {c1.x - c0.x, c1.y - c0.y};
    }
    const std::uint32_t ca = contour(ea);
    const std::uint32_t cb = contour(eb);
    emit(c0, d, ray, ca != kNoContour && cb != kNoContour && ca != cb);
  });
}

namespace {
// The part of the Voronoi edge c0 + d t (t in [0, 1], or t >= 0 for a ray) in box, if any.
inline void clip_voronoi_edge(const Box& box, const geom::Point2& c0, const geom::Point2& d,
                              bool ray, bool separates, std::vector<Segment2>& out) {
  double t0 = 0.0;
  double t1 = ray ? INFINITY : 1.0;
  // A finite edge well inside the box: clip() would leave t0 = 0 and t1 = 1. (Its terms
  // q_i, the same differences, all >= 0: each q_i / p_i with p_i < 0 is <= 0 (or NaN),
  // and max(0, r) keeps 0; each with p_i > 0 has q_i >= p_i, so a quotient >= 1 (or NaN),
  // and min(1, r) keeps 1; p_i == 0 with q_i >= 0 is skipped.)
  const double q0 = c0.x - box.lo.x, q1 = box.hi.x - c0.x;
  const double q2 = c0.y - box.lo.y, q3 = box.hi.y - c0.y;
  const bool inside = !ray && q0 >= 0 && q1 >= 0 && q2 >= 0 && q3 >= 0 &&
                      !(-d.x > 0 && !(q0 >= -d.x)) && !(d.x > 0 && !(q1 >= d.x)) &&
                      !(-d.y > 0 && !(q2 >= -d.y)) && !(d.y > 0 && !(q3 >= d.y));
  if (!inside && !clip(box, c0, d, t0, t1)) return;
  const geom::Point2 p{c0.x + d.x * t0, c0.y + d.y * t0};
  const geom::Point2 q{c0.x + d.x * t1, c0.y + d.y * t1};
  if (finite_point(p) && finite_point(q)) out.push_back({p, q, separates});
}
}  // namespace

std::vector<Segment2> PlaneTriangulation::external_skeleton_segments(const Box& box) const {
  std::vector<Segment2> out;
  for_each_external_voronoi_edge(
      [&](const geom::Point2& c0, const geom::Point2& d, bool ray, bool separates) {
        clip_voronoi_edge(box, c0, d, ray, separates, out);
      });
  return out;
}

void PlaneTriangulation::external_skeleton_segments(const Box& clip0, const Box& clip1,
                                                    std::vector<Segment2>& out0,
                                                    std::vector<Segment2>& out1) const {
  out0.clear();
  out1.clear();
  for_each_external_voronoi_edge(
      [&](const geom::Point2& c0, const geom::Point2& d, bool ray, bool separates) {
        clip_voronoi_edge(clip0, c0, d, ray, separates, out0);
        clip_voronoi_edge(clip1, c0, d, ray, separates, out1);
      });
}

Box PlaneTriangulation::bounding_box() const {
  Box box{{0, 0}, {0, 0}};
  const auto& pts = tri_.points();
  if (pts.empty()) return box;
  box.lo = box.hi = pts[0];
  for (const geom::Point2& p : pts) {
    box.lo.x = std::min(box.lo.x, p.x);
    box.lo.y = std::min(box.lo.y, p.y);
    box.hi.x = std::max(box.hi.x, p.x);
    box.hi.y = std::max(box.hi.y, p.y);
  }
  return box;
}

// ---- step (d) ----------------------------------------------------------------------------

namespace {

// Nearest vertex to x by greedy descent from `start` (in a Delaunay triangulation a
// vertex that is not the nearest has a nearer neighbour). Placement only.
VertexId nearest_vertex(const Triangulation& t, const geom::Point2& x, VertexId start) {
  VertexId v = start;
  double best = dist2(x, t.point(v));
  for (;;) {
    VertexId next = v;
    const TriangleId first = t.incident_triangle(v);
    TriangleId tri = first;
    do {
      const Triangle& tr = t.triangle(tri);
      const int i = tr.v[0] == v ? 0 : tr.v[1] == v ? 1 : 2;
      const VertexId w = tr.v[kNext[i]];
      if (w != kInfiniteVertex) {
        const double d = dist2(x, t.point(w));
        if (d < best) {
          best = d;
          next = w;
        }
      }
      tri = tr.n[kNext[i]];
    } while (tri != first);
    if (next == v) return v;
    v = next;
  }
}

double circumradius(const Triangulation& t, TriangleId id) {
  const Triangle& tr = t.triangle(id);
  const geom::Point2& a = t.point(tr.v[0]);
  const geom::Point2& b = t.point(tr.v[1]);
  const geom::Point2& c = t.point(tr.v[2]);
  const double ab = std::sqrt(dist2(a, b));
  const double bc = std::sqrt(dist2(b, c));
  const double ca = std::sqrt(dist2(c, a));
  const double cross = std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  return cross > 0 ? ab * bc * ca / (2 * cross) : INFINITY;
}

}  // namespace

namespace {

// Parameter (in the units of u, along a + d * u / len) where the line leaves triangle tr,
// from parameter u inside or on it: the least crossing ahead of u of an edge line the
// line goes out by. Placement only (the next triangle is located again exactly).
// For an infinite triangle only its finite edge is a wall: the hull is beyond it.
// One edge, i, of exit_parameter's loop: the edge pp -> pq (the triangle on its left).
STRATA_ALWAYS_INLINE inline void exit_by_edge(const geom::Point2& pp, const geom::Point2& pq, int i,
                                             const geom::Point2& a, const geom::Point2& d, double len,
                                             double u, bool& leaves, double& best, int* edge) {
  const double ex = pq.x - pp.x;
  const double ey = pq.y - pp.y;
  // side(s) = e x (a + d s - pp), s = u / len; positive on the left (inside, ccw).
  const double slope = ex * d.y - ey * d.x;
  if (!(slope < 0)) return;  // not going out by this edge
  const double at0 = ex * (a.y - pp.y) - ey * (a.x - pp.x);
  const double s = -at0 / slope;
  const double cross_u = s * len;
  leaves = true;
  const double at = std::max(cross_u, u);
  if (at < best && edge != nullptr) *edge = i;
  best = std::min(best, at);
}

STRATA_ALWAYS_INLINE inline double exit_parameter(const Triangulation& t, const Triangle& tr,
                                                 const geom::Point2& a, const geom::Point2& d,
                                                 double len, double u, bool& leaves,
                                                 int* edge = nullptr) {
  double best = INFINITY;
  leaves = false;
  // (Each vertex read once; per edge the same operations, in the same order, as the
  // textbook loop over edges (p, q) = (v[i + 1], v[i + 2]).)
  const bool finite = std::max(tr.v[0], std::max(tr.v[1], tr.v[2])) != kInfiniteVertex;
  const int skip = finite ? -1 : tr.v[0] == kInfiniteVertex ? 0 : tr.v[1] == kInfiniteVertex ? 1 : 2;
  for (int i = 0; i < 3; ++i) {
    // The finite edges: all three, or the one opposite the infinite vertex.
    if (skip >= 0 && i != skip) continue;
    exit_by_edge(t.point(tr.v[kNext[i]]), t.point(tr.v[kPrev[i]]), i, a, d, len, u, leaves, best, edge);
  }
  return best;
}

// exit_parameter for a finite triangle whose corners v[0], v[1], v[2] are p0, p1, p2 (the
// same operations in the same order: the same result).
STRATA_ALWAYS_INLINE inline double exit_parameter_finite(const geom::Point2& p0, const geom::Point2& p1,
                                                        const geom::Point2& p2, const geom::Point2& a,
                                                        const geom::Point2& d, double len, double u,
                                                        bool& leaves, int* edge) {
  double best = INFINITY;
  leaves = false;
  exit_by_edge(p1, p2, 0, a, d, len, u, leaves, best, edge);
  exit_by_edge(p2, p0, 1, a, d, len, u, leaves, best, edge);
  exit_by_edge(p0, p1, 2, a, d, len, u, leaves, best, edge);
  return best;
}

struct SkeletonCandidate {
  geom::Point2 x;
  double spacing;
  VertexId near;
  std::uint32_t segment;  // index of the segment it was sampled on
};

// Where a separating segment crosses the contour piece a -> b (a point on it).
struct PieceCrossing {
  VertexId a;
  VertexId b;
  geom::Point2 x;
  std::uint32_t walk;  // 2 * segment index + direction of the walk that found it
};

// A segment clipped to the bounding box: the part walked.
struct ClippedSegment {
  geom::Point2 a;
  geom::Point2 b;
  bool walked;  // finite and meets the box
};

// One sample of a phase-0 walk from a to b, kept for phase 1, which walks the same
// segment from the same end with the same steps while it is outside the region: the
// location of the sample at parameter u (locate_walk: the same from any hint), and where
// the segment leaves that triangle.
struct WalkSample {
  double u;
  Location loc;
  double out;
  int edge;
  bool leaves;
};

// Points already located strictly inside a triangle (the triangulation does not change
// while the walks run, so such a point is still there): the walks of step (d) start at
// the segments' ends, and the ends are Voronoi vertices shared by two or three segments.
// Open addressing on the coordinates' bits; a point matches only an equal point. The
// slots are the caller's storage (emptied here: only its capacity is reused).
template <class Slot>
class FaceCache {
 public:
  FaceCache(std::size_t points, std::vector<Slot>& slots) : slots_(slots) {
    std::size_t size = 16;
    while (size < 2 * points) size <<= 1;
    slots_.assign(size, Slot{{0, 0}, kNoTriangle});
    mask_ = size - 1;
  }
  // The triangle holding x strictly inside, if recorded; else kNoTriangle.
  TriangleId find(const geom::Point2& x) const {
    for (std::size_t i = slot(x);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.triangle == kNoTriangle || s.x == x) return s.triangle;
    }
  }
  // Records x strictly inside t (at most `points` distinct points).
  void add(const geom::Point2& x, TriangleId t) {
    for (std::size_t i = slot(x);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.triangle == kNoTriangle) {
        s = Slot{x, t};
        return;
      }
      if (s.x == x) return;
    }
  }

 private:
  std::size_t slot(const geom::Point2& x) const {
    std::uint64_t bx = 0;
    std::uint64_t by = 0;
    std::memcpy(&bx, &x.x, sizeof bx);
    std::memcpy(&by, &x.y, sizeof by);
    const std::uint64_t h = (bx ^ (by * 0x9E3779B97F4A7C15ull)) * 0xC2B2AE3D27D4EB4Full;
    return static_cast<std::size_t>(h >> 32) & mask_;
  }
  std::vector<Slot>& slots_;  // Slot: {geom::Point2 x; TriangleId triangle;}
  std::size_t mask_ = 0;
};

// The location "strictly inside finite triangle t".
Location face_location(TriangleId t) {
  Location loc;
  loc.kind = Location::Kind::Face;
  loc.triangle = t;
  return loc;
}

// x strictly inside the triangle p0 p1 p2 (ccw): geom::fast::orient2d(pi, pj, x) > 0 for
// the three edges, the filters on the differences pi - x computed once (the same
// subtractions: the same results). Exact.
STRATA_ALWAYS_INLINE inline bool strictly_inside(const geom::Point2& p0, const geom::Point2& p1,
                                                const geom::Point2& p2, const geom::Point2& x) {
  const double x0 = p0.x - x.x, y0 = p0.y - x.y;
  const double x1 = p1.x - x.x, y1 = p1.y - x.y;
  const double x2 = p2.x - x.x, y2 = p2.y - x.y;
  const auto positive = [&x](int s, const geom::Point2& a, const geom::Point2& b) {
    return (s != 0 ? s : geom::detail::orient2d_exact(a, b, x)) > 0;
  };
  return positive(geom::detail::orient2d_filter_diff(x0, y0, x1, y1), p0, p1) &&
         positive(geom::detail::orient2d_filter_diff(x1, y1, x2, y2), p1, p2) &&
         positive(geom::detail::orient2d_filter_diff(x2, y2, x0, y0), p2, p0);
}

// t.locate(x, hint), faster when x is strictly inside the finite triangle `guess` (the
// neighbour across the edge the walk left by, exactly: three orientation predicates):
// locate finds that triangle too, from any start (a point strictly inside one triangle is
// in no other); else locate itself is asked.
STRATA_ALWAYS_INLINE inline Location locate_along(const Triangulation& t, const geom::Point2& x,
                                                 TriangleId hint, TriangleId guess) {
  if (guess != kNoTriangle) {
    const Triangle& tr = t.triangle(guess);
    if (std::max(tr.v[0], std::max(tr.v[1], tr.v[2])) != kInfiniteVertex &&
        strictly_inside(t.point(tr.v[0]), t.point(tr.v[1]), t.point(tr.v[2]), x))
      return face_location(guess);
  }
  return t.locate(x, hint);
}


// x in the relative interior of edge loc.index of finite triangle loc.triangle: the
// triangle of the two on that edge that the walk x -> far goes into (ends of the edge
// strictly on either side of the line x far); when that does not tell (the walk along the
// edge), the lower triangle id. On a hull edge, the finite triangle.
Location canonical_edge(const Triangulation& t, const Location& loc, const geom::Point2& x,
                        const geom::Point2& far) {
  const Triangle& tr = t.triangle(loc.triangle);
  const TriangleId n = tr.n[loc.index];
  const Triangle& nt = t.triangle(n);
  if (infinite_index(nt) >= 0) return loc;
  // The edge p -> q has loc.triangle on its left: the walk goes into it when p is left
  // of x -> far and q right of it.
  const int sp = geom::fast::orient2d(x, far, t.point(tr.v[kNext[loc.index]]));
  const int sq = geom::fast::orient2d(x, far, t.point(tr.v[kPrev[loc.index]]));
  const bool here = sp > 0 && sq < 0 ? true : sp < 0 && sq > 0 ? false : loc.triangle < n;
  if (here) return loc;
  Location r = loc;
  r.triangle = n;
  r.index = nt.n[0] == loc.triangle ? 0 : nt.n[1] == loc.triangle ? 1 : 2;
  return r;
}

// x equal to vertex v (loc's vertex): the finite triangle around v whose corner at v holds
// the direction x -> far (its other corners right-or-on then left-or-on the line x far,
// not both on); the lower id if two do (the walk along an edge); if none does (v on the
// hull, the walk going out of it), the lowest id of the finite triangles around v.
Location canonical_vertex(const Triangulation& t, const Location& loc, const geom::Point2& x,
                          const geom::Point2& far) {
  const VertexId v = t.triangle(loc.triangle).v[loc.index];
  const TriangleId first = t.incident_triangle(v);
  TriangleId best = kNoTriangle;
  TriangleId lowest = kNoTriangle;
  TriangleId tri = first;
  do {
    const Triangle& tr = t.triangle(tri);
    const int i = tr.v[0] == v ? 0 : tr.v[1] == v ? 1 : 2;
    if (infinite_index(tr) < 0) {
      lowest = std::min(lowest, tri);
      const int s1 = geom::fast::orient2d(x, far, t.point(tr.v[kNext[i]]));
      const int s2 = geom::fast::orient2d(x, far, t.point(tr.v[kPrev[i]]));
      if (s1 <= 0 && s2 >= 0 && (s1 != 0 || s2 != 0)) best = std::min(best, tri);
    }
    tri = tr.n[kNext[i]];
  } while (tri != first);
  Location r = loc;
  r.triangle = best != kNoTriangle ? best : lowest;
  const Triangle& rt = t.triangle(r.triangle);
  r.index = rt.v[0] == v ? 0 : rt.v[1] == v ? 1 : 2;
  return r;
}

// x strictly beyond the hull edge of infinite triangle loc.triangle: the infinite triangle
// of the hull edge p -> q by which the ray x -> far enters the hull, i.e. the edge x sees
// (strictly) with p right of the line x far and q left of or on it. The hull edges x sees
// are a chain, seen from x in angular order, so along it the sides change at most once:
// the search goes on along p -> q from an edge with q right, back from one with p left or
// on, and stops at the end of the chain. Kind None when the ray does not enter the hull
// (x sees no such edge): the rest of the walk is beyond the hull.
Location canonical_outside(const Triangulation& t, const Location& loc, const geom::Point2& x,
                           const geom::Point2& far) {
  TriangleId tri = loc.triangle;
  int dir = 0;  // +1: on, along p -> q; -1: back
  for (;;) {
    const Triangle& tr = t.triangle(tri);
    const int inf = tr.v[0] == kInfiniteVertex ? 0 : tr.v[1] == kInfiniteVertex ? 1 : 2;
    const geom::Point2& p = t.point(tr.v[kNext[inf]]);
    const geom::Point2& q = t.point(tr.v[kPrev[inf]]);
    if (dir != 0 && !(geom::fast::orient2d(p, q, x) > 0)) return Location{};  // chain's end
    const int sp = geom::fast::orient2d(x, far, p);
    const int sq = geom::fast::orient2d(x, far, q);
    if (sp < 0 && sq >= 0) {
      Location r;
      r.kind = Location::Kind::Outside;
      r.triangle = tri;
      r.index = inf;
      return r;
    }
    if (dir == 0) {
      // p left or on, q right: the change along the chain is the other one (the line x far
      // meets the hull behind x). The ray does not go towards the line of p q (the hull
      // is on the far side of it): it never reaches the hull.
      if (sp >= 0 && sq < 0) return Location{};
      if (geom::cross_of_differences(p, q, x, far) >= 0) return Location{};
      dir = sq < 0 ? 1 : -1;
    }
    tri = dir > 0 ? tr.n[kNext[inf]] : tr.n[kPrev[inf]];
  }
}

// The location of sample x of a walk towards `far`, the same from any hint and guess
// (so the walks' results do not depend on where the previous walk ended): inside a
// triangle, that triangle; otherwise the rules of canonical_edge, canonical_vertex and
// canonical_outside (along the direction x -> far; x == far, the walk's last sample:
// the lower-id rules, and None beyond the hull).
STRATA_ALWAYS_INLINE inline Location locate_walk(const Triangulation& t, const geom::Point2& x,
                                                const geom::Point2& far, TriangleId hint,
                                                TriangleId guess) {
  const Location loc = locate_along(t, x, hint, guess);
  switch (loc.kind) {
    case Location::Kind::Edge:
      return canonical_edge(t, loc, x, far);
    case Location::Kind::Vertex:
      return canonical_vertex(t, loc, x, far);
    case Location::Kind::Outside:
      return canonical_outside(t, loc, x, far);
    default:
      return loc;
  }
}

}  // namespace

std::size_t PlaneTriangulation::add_skeleton_points(const std::vector<Segment2>& segments) {
  // (Without step (b) nothing is inside and no edge is a contour piece: no point to add.)
  if (tri_.dimension() < 2 || segments.empty() || inside_.empty()) return 0;
  make_records_explicit();
  // Phase 1, on the plane as it is now (after (c)), unchanged: walk along each segment
  // through the triangles it crosses. Outside triangles (and the exterior of the hull)
  // are skipped in one step to where the segment leaves them; inside ones are sampled,
  // and each sample that passes the contour-distance rule becomes a candidate.
  // Phase 2: candidates are inserted in order if no vertex of the growing triangulation
  // is nearer than their spacing.
  const Box box = bounding_box();
  const double diag = std::sqrt(dist2(box.lo, box.hi));
  std::vector<SkeletonCandidate> candidates;
  std::vector<PieceCrossing> crossings;
  TriangleId hint = kNoTriangle;
  // Phase 0: a segment that separates two contours of the neighbour (two branches) splits
  // the contour pieces it crosses, near their middle: else a piece, and the triangles on
  // it, straddle the line between the branches, and the tets over them join a branch to
  // the part of this contour on the other branch's side (paper figure 16).
  // Each segment is walked both ways: one that ends on a piece (clipped at the bounding
  // box, say) finds it on the way in.
  // Segments are walked in spatial (Hilbert) order of their midpoints, so each walk
  // starts near where the last one ended: the location cost is then linear. (The order
  // changes only that cost: the locations are canonical, see locate_walk; a coarse curve
  // is enough.) Points and crossings are inserted in the segments' given order, as they
  // come from the caller.
  std::vector<std::uint32_t> walk_order;
  std::vector<ClippedSegment> clipped(segments.size());
  {
    std::vector<geom::Point2> middles(segments.size(), geom::Point2{0, 0});
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const Segment2& s = segments[k];
      ClippedSegment& c = clipped[k];
      c.walked = false;
      if (!finite_point(s.a) || !finite_point(s.b)) continue;
      middles[k] = {s.a.x * 0.5 + s.b.x * 0.5, s.a.y * 0.5 + s.b.y * 0.5};
      const geom::Point2 d{s.b.x - s.a.x, s.b.y - s.a.y};
      double t0 = 0.0;
      double t1 = 1.0;
      if (!clip(box, s.a, d, t0, t1)) continue;
      c.a = {s.a.x + d.x * t0, s.a.y + d.y * t0};
      c.b = {s.a.x + d.x * t1, s.a.y + d.y * t1};
      c.walked = true;
    }
    walk_order = hilbert_order_coarse(middles);
  }
  // The forward walk of phase 0 of the segment in progress, sample by sample, for its
  // phase 1 (see WalkSample). Phase 1 skips a separating segment whose phase-1 walk would
  // repeat phase 0's forward walk without a candidate (see find_crossings).
  std::vector<WalkSample> samples;
  std::uint32_t walk = 0;  // tag of the walk in progress
  // Location of a sample (locate_walk: the same from any hint); a walk's first sample is
  // an end of its segment, looked up among the ends located before.
  // (At most one end per walk that locates its first sample: two walks per separating
  // segment, one per other segment. Phase 1 locates no first sample of a separating
  // segment: it is phase 0's forward walk's first sample, kept, or that walk kept none:
  // the segment has no length, its start is out of range, or it was located as None,
  // which is not recorded.)
  std::size_t walks = 0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    walks += clipped[k].walked ? (segments[k].separates ? 2 : 1) : 0;
  }
  FaceCache<LocatedEnd> ends(walks, located_ends_.slots);
  // A sample phase 1 takes as a candidate's place (inside the region, see its loop).
  const auto in_region = [&](const Location& loc) {
    return (loc.kind == Location::Kind::Face && is_inside(loc.triangle)) ||
           (loc.kind == Location::Kind::Edge && is_inside(loc.triangle) &&
            !((contour_bits(loc.triangle) >> loc.index) & 1u));
  };
  const auto locate_sample = [&](const geom::Point2& x, const geom::Point2& far, TriangleId guess,
                                 bool first) {
    if (first) {
      const TriangleId t = ends.find(x);
      if (t != kNoTriangle) return face_location(t);
    }
    const Location loc = locate_walk(tri_, x, far, hint, guess);
    if (first && loc.kind == Location::Kind::Face) ends.add(x, loc.triangle);
    return loc;
  };
  // Returns (for a kept walk) whether phase 1 would only repeat it and find no candidate:
  // no sample in the region and every step past the exit (then phase 1 takes the same
  // samples, at the same u: see its loop).
  // `start`: a guess for the triangle holding a (see locate_along: only the cost depends
  // on it), or kNoTriangle.
  const auto find_crossings = [&](const geom::Point2& a, const geom::Point2& b, bool keep,
                                  TriangleId start) {
    const geom::Point2 ab{b.x - a.x, b.y - a.y};
    const double len = std::sqrt(dist2(a, b));
    if (!(len > 0)) return true;
    const double nudge = std::max(len * 1e-9, diag * 1e-12);
    const double min_step = std::max(len / 1024, diag * 1e-6);  // along an edge, say
    TriangleId guess = start;
    bool repeated = true;
    for (double u = 0; u <= len;) {
      const geom::Point2 x = lerp(a, b, u / len);
      if (!snapped_in_range(x)) break;
      // The common step, x strictly inside the finite triangle entered (what locate_sample
      // finds first then, see locate_along), with that triangle's corners read once; else
      // locate_sample (its guess, known to fail, left out: the same location).
      Location loc;
      bool leaves = false;
      int edge = -1;
      double out;
      const Triangle* ptr = nullptr;
      if (u != 0 && guess != kNoTriangle) {
        const Triangle& g = tri_.triangle(guess);
        if (std::max(g.v[0], std::max(g.v[1], g.v[2])) != kInfiniteVertex) {
          const geom::Point2& p0 = tri_.point(g.v[0]);
          const geom::Point2& p1 = tri_.point(g.v[1]);
          const geom::Point2& p2 = tri_.point(g.v[2]);
          if (strictly_inside(p0, p1, p2, x)) {
            loc = face_location(guess);
            ptr = &g;
            out = exit_parameter_finite(p0, p1, p2, a, ab, len, u, leaves, &edge);
          }
        }
      }
      if (ptr == nullptr) {
        loc = locate_sample(x, b, u == 0 ? guess : kNoTriangle, u == 0);
        if (loc.kind == Location::Kind::None) break;
        ptr = &tri_.triangle(loc.triangle);
        out = exit_parameter(tri_, *ptr, a, ab, len, u, leaves, &edge);
      }
      hint = loc.triangle;
      const Triangle& tr = *ptr;
      if (keep) {
        samples.push_back({u, loc, out, edge, leaves});
        if (in_region(loc)) repeated = false;
      }
      if (!leaves || out > len) break;
      if (edge >= 0 && ((contour_bits(loc.triangle) >> edge) & 1u)) {
        VertexId p = tr.v[kNext[edge]];
        VertexId q = tr.v[kPrev[edge]];
        if (next_[p] != q) std::swap(p, q);
        const geom::Point2& pp = tri_.point(p);
        const geom::Point2& pq = tri_.point(q);
        const geom::Point2 e{pq.x - pp.x, pq.y - pp.y};
        const double t = ((a.x - pp.x) * ab.y - (a.y - pp.y) * ab.x) / (e.x * ab.y - e.y * ab.x);
        if (next_[p] == q && t > 0.25 && t < 0.75) crossings.push_back({p, q, lerp(pp, pq, t), walk});
      }
      // Progress: past the exit, or (x on an edge or a vertex, the exit behind it) one step.
      if (out > u) {
        u = out + nudge;
        guess = edge >= 0 ? tr.n[edge] : kNoTriangle;
      } else {
        u = u + min_step;
        guess = kNoTriangle;
        repeated = false;  // phase 1 steps on by nudge, not min_step
      }
    }
    return repeated;
  };
  // Phase 1 for segment k; [kept, kept_end): phase 0's samples of it (forward walk), used
  // while this walk repeats them.
  const auto sample_segment = [&](std::uint32_t k, const WalkSample* kept,
                                  const WalkSample* kept_end) {
    const ClippedSegment& c = clipped[k];
    const geom::Point2& a = c.a;
    const geom::Point2& b = c.b;
    const geom::Point2 ab{b.x - a.x, b.y - a.y};
    const double len = std::sqrt(dist2(a, b));
    if (!(len > 0)) return;
    const double min_step = std::max(len / 1024, diag * 1e-6);
    const double nudge = std::max(len * 1e-9, diag * 1e-12);  // progress past an edge
    TriangleId guess = kNoTriangle;
    for (double u = 0; u <= len;) {
      const geom::Point2 x = lerp(a, b, u / len);
      if (!snapped_in_range(x)) break;
      // The sample is phase 0's if at the same u (the same point: the same location).
      Location loc;
      const WalkSample* same = nullptr;
      if (kept != kept_end && kept->u == u) {
        loc = kept->loc;
        same = kept++;
      } else {
        kept = kept_end;
        loc = locate_sample(x, b, guess, u == 0);
      }
      if (loc.kind == Location::Kind::None) break;
      hint = loc.triangle;
      const Triangle& tr = tri_.triangle(loc.triangle);
      if (!in_region(loc)) {
        // Not inside the region here: jump to where the segment leaves this triangle
        // (beyond the hull: to where it crosses the line of this hull edge; if it never
        // does, the rest of the segment is beyond the hull).
        bool leaves = false;
        int edge = -1;
        double out;
        if (same != nullptr) {
          out = same->out;
          leaves = same->leaves;
          edge = same->edge;
        } else {
          out = exit_parameter(tri_, tr, a, ab, len, u, leaves, &edge);
        }
        if (!leaves) break;
        guess = out > u && edge >= 0 ? tr.n[edge] : kNoTriangle;
        u = std::max(out, u) + nudge;
        continue;
      }
      guess = kNoTriangle;
      VertexId start = tr.v[0] != kInfiniteVertex ? tr.v[0] : tr.v[1];
      const VertexId near = nearest_vertex(tri_, x, start);
      // Distance to the contour, estimated from the pieces at the nearest vertex and at
      // the corners of the triangle holding x.
      double contour_distance = std::sqrt(dist2(x, tri_.point(near)));
      for (const VertexId w : {near, tr.v[0], tr.v[1], tr.v[2]}) {
        if (w == kInfiniteVertex || next_[w] == kInfiniteVertex) continue;
        contour_distance = std::min(
            {contour_distance, segment_distance(x, tri_.point(w), tri_.point(next_[w])),
             segment_distance(x, tri_.point(prev_[w]), tri_.point(w))});
      }
      const double spacing = 0.5 * circumradius(tri_, loc.triangle);
      if (contour_distance >= spacing) candidates.push_back({x, spacing, near, k});
      u += std::max({min_step, contour_distance * 0.5, spacing * 0.5});
    }
  };
  // Phases 0 and 1 segment by segment: phase 1 right after phase 0's walks of the same
  // segment, near them (its samples are the last kept). The two walks of phase 0 start
  // with the one from the end nearer to where the last walk ended (the other then starts
  // where that one ends: the triangle of the first walk's last sample, where the first
  // walk's far end usually is, is the guess for its start). The order of the walks
  // changes only the cost: locations are canonical, and crossings and candidates are
  // sorted by walk and by segment afterwards (each walk's own in its order).
  geom::Point2 last_end{0, 0};
  for (const std::uint32_t k : walk_order) {
    const ClippedSegment& c = clipped[k];
    if (!c.walked) continue;
    if (!segments[k].separates) {
      sample_segment(k, nullptr, nullptr);
      last_end = c.b;
      continue;
    }
    const bool back_first = dist2(last_end, c.b) < dist2(last_end, c.a);
    if (back_first) {
      walk = 2 * k + 1;
      find_crossings(c.b, c.a, false, kNoTriangle);
    }
    samples.clear();
    walk = 2 * k;
    const bool repeated = find_crossings(c.a, c.b, true, back_first ? hint : kNoTriangle);
    if (!back_first) {
      walk = 2 * k + 1;
      find_crossings(c.b, c.a, false, hint);
    }
    last_end = back_first ? c.b : c.a;
    if (!repeated) {
      sample_segment(k, samples.data(), samples.data() + samples.size());
      last_end = c.b;
    }
  }
  // Back to the segments' order (each walk's own points stay in walk order).
  std::stable_sort(crossings.begin(), crossings.end(),
                   [](const PieceCrossing& l, const PieceCrossing& r) { return l.walk < r.walk; });
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const SkeletonCandidate& l, const SkeletonCandidate& r) { return l.segment < r.segment; });
  std::size_t split = 0;  // pieces split at crossings: Containment points
  for (const PieceCrossing& c : crossings) {
    if (next_[c.a] != c.b) continue;  // split by an earlier crossing
    if (insert_on_piece(c.a, c.x, VertexKind::Containment) != kInfiniteVertex) ++split;
  }
  std::size_t added = 0;
  for (const SkeletonCandidate& c : candidates) {
    const VertexId now = nearest_vertex(tri_, c.x, c.near);
    if (std::sqrt(dist2(c.x, tri_.point(now))) < c.spacing) continue;
    const InsertResult r = tri_.insert_near(c.x, now);
    if (r.inserted) {
      add_vertex_record(VertexKind::Skeleton, kNoContour);
      ++added;
      ++stats_.added_skeleton;
    }
  }
  if (added == 0 && split == 0) return 0;
  refine();
  return added;
}

std::size_t PlaneTriangulation::add_steiner_points(const std::vector<geom::Point2>& points) {
  if (tri_.dimension() < 2 || points.empty()) return 0;
  for (const geom::Point2& x : points)
    if (!finite_point(x) || !geom::in_exact_range(x))
      throw CoordinateRangeError("Steiner point outside the exact coordinate range", x);
  // One point at a time, each followed by (b) and (c). A point so near a contour piece
  // that restoring (b) would split the piece exactly at it makes refine() throw: the
  // plane is then restored and the point dropped. Rare (a few points per repair), so
  // the copy per point is affordable.
  std::size_t added = 0;
  for (const geom::Point2& x : points) {
    // A point on a contour (a vertex, or a contour piece: every piece is an edge after
    // (b)) would change the contour: skipped. Exact location.
    const Location loc = tri_.locate(x, kNoTriangle);
    if (loc.kind == Location::Kind::None || loc.kind == Location::Kind::Vertex) continue;
    if (loc.kind == Location::Kind::Edge && ((contour_bits(loc.triangle) >> loc.index) & 1u)) continue;
    const VertexId near = tri_.triangle(loc.triangle).v[0] != kInfiniteVertex ? tri_.triangle(loc.triangle).v[0]
                                                                             : tri_.triangle(loc.triangle).v[1];
    PlaneTriangulation backup = *this;
    try {
      if (!tri_.insert_near(x, near).inserted) continue;
      add_vertex_record(VertexKind::Steiner, kNoContour);
      ++stats_.added_steiner;
      refine();
      ++added;
    } catch (const RefinementError&) {
      *this = std::move(backup);
    }
  }
  return added;
}

// ---- validation ----------------------------------------------------------------------------

Validation PlaneTriangulation::validate() const {
  const auto fail = [](std::string message) { return Validation{false, std::move(message)}; };
  Validation base = tri_.validate();
  if (!base.ok) return base;
  const std::size_t n = tri_.vertex_count();
  if (kind_.empty() && n > 0) {  // implicit records: check them made explicit
    if (first_.empty() || first_.back() != n) {
      return fail("implicit vertex records, but not every vertex is an input vertex");
    }
    PlaneTriangulation explicit_records = *this;
    explicit_records.make_records_explicit();
    return explicit_records.validate();
  }
  if (kind_.size() != n || contour_.size() != n || next_.size() != n || prev_.size() != n) {
    return fail("per-vertex arrays differ in size from the vertex count");
  }
  const std::size_t f = tri_.triangle_count();
  const bool classified = !inside_.empty() || !contour_edge_bits_.empty();
  if (options_.containment ? (inside_.size() != f || contour_edge_bits_.size() != f)
                           : classified) {
    return fail("per-triangle arrays differ in size from the triangle count");
  }
  // Contour cycles: next_/prev_ inverse, each contour one cycle through all its vertices.
  const std::size_t contours = first_.empty() ? 0 : first_.size() - 1;
  std::vector<std::size_t> on_contour(contours, 0);
  for (std::size_t v = 0; v < n; ++v) {
    const bool skeleton = kind_[v] == VertexKind::Skeleton || kind_[v] == VertexKind::Steiner;
    if (skeleton != (next_[v] == kInfiniteVertex) || skeleton != (contour_[v] == kNoContour)) {
      return fail("vertex " + std::to_string(v) + ": kind, contour and links disagree");
    }
    if (skeleton) continue;
    if (next_[v] >= n || prev_[next_[v]] != v || contour_[next_[v]] != contour_[v]) {
      return fail("vertex " + std::to_string(v) + ": broken contour links");
    }
    ++on_contour[contour_[v]];
  }
  for (std::uint32_t c = 0; c < contours; ++c) {
    std::size_t length = 0;
    VertexId v = first_[c];
    do {
      v = next_[v];
      ++length;
    } while (v != first_[c] && length <= n);
    if (length != on_contour[c]) return fail("contour " + std::to_string(c) + " is not one cycle");
  }
  if (tri_.dimension() < 2) return {};
  // Contour pieces are edges (if (b) ran), marked on both sides, separating inside from
  // outside; no other edge separates; marks count twice the pieces.
  std::size_t pieces = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (next_[v] == kInfiniteVertex) continue;
    ++pieces;
    if (!options_.containment) continue;
    int e = 0;
    TriangleId t = tri_.find_edge(static_cast<VertexId>(v), next_[v], &e);
    if (t == kNoTriangle) {
      return fail("contour piece " + std::to_string(v) + "-" + std::to_string(next_[v]) +
                  " is not a Delaunay edge");
    }
    if (!((contour_bits(t) >> e) & 1u)) return fail("contour piece not marked");
  }
  std::size_t marks = 0;
  for (TriangleId t = 0; t < f; ++t) {
    const Triangle& tr = tri_.triangle(t);
    if (tri_.is_infinite(t) && is_inside(t)) return fail("infinite triangle marked inside");
    for (int i = 0; i < 3; ++i) {
      const bool mark = (contour_bits(t) >> i) & 1u;
      marks += mark ? 1 : 0;
      const TriangleId u = tr.n[i];
      const Triangle& ut = tri_.triangle(u);
      const int j = ut.n[0] == t ? 0 : ut.n[1] == t ? 1 : 2;
      if (mark != (((contour_bits(u) >> j) & 1u) != 0)) {
        return fail("contour mark not symmetric");
      }
      if (options_.containment && (mark == (is_inside(t) == is_inside(u)))) {
        return fail("triangles " + std::to_string(t) + ", " + std::to_string(u) +
                    (mark ? ": a contour edge does not separate inside from outside"
                          : ": inside and outside triangles meet across a non-contour edge"));
      }
    }
  }
  if (options_.containment && marks != 2 * pieces) return fail("contour marks on non-pieces");
  if (!options_.containment) return {};
  // contour_edges(): one per piece, region on the left.
  if (contour_edges_.size() != pieces) return fail("contour_edges() misses pieces");
  for (const ContourEdge& e : contour_edges_) {
    int k = 0;
    if (tri_.find_edge(e.a, e.b, &k) != e.inside || !is_inside(e.inside) || is_inside(e.outside) ||
        tri_.triangle(e.inside).n[k] != e.outside) {
      return fail("contour edge " + std::to_string(e.a) + "-" + std::to_string(e.b) +
                  " has the region on the wrong side");
    }
    if (options_.obtuse) {
      const VertexId c = tri_.triangle(e.inside).v[k];
      if (obtuse_opposite(e.a, e.b, c)) {
        return fail("obtuse angle opposite contour piece " + std::to_string(e.a) + "-" +
                    std::to_string(e.b) + " in its inside triangle (IVS may leave the region)");
      }
    }
  }
  return {};
}

}  // namespace strata::delaunay2d
