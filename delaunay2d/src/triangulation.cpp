// Incremental Delaunay triangulation: visibility walk, 1->3 and 2->4 splits, Lawson flips.
//
// Conventions (see triangulation.hpp): triangle (v0, v1, v2) is counter-clockwise,
// n[i] is across edge (v[i+1], v[i+2]). An infinite triangle (a, b, inf) has the outer
// side of its finite edge a->b on the left. A point p "conflicts" with a triangle when it
// lies in its (perturbed) circumdisc; for an infinite triangle (a, b, inf) the disc is
// the open half-plane left of a->b plus the open segment ab.
//
// Speed (step (a) on contour-ordered input, ~9 incircle and ~5 orient2d tests, 3 flips per
// vertex): the filters are inlined (geom::fast), the two incircle tests after a flip run
// in one SSE2 filter (geom::detail::incircle_filter2), each edge is tested when it is made
// (see legalize), and branches on as-good-as-random data (which neighbour, which vertex,
// the filter's sign) are replaced by arithmetic; a flip continues with the edge it found
// illegal from the values in hand (see legalize). Measured with
//   valgrind --tool=callgrind build/bin/strata-bench delaunay --min 1e5 --max 1e5
//       --orders contour --a-only
// (PlaneTriangulation::build, inclusive, per vertex; the bench builds the plane 3 times):
// 3058 -> 2205 -> 1840 -> 1729 instructions; the order of flips, the triangle ids and
// every result are unchanged.
#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>

#include "hilbert.hpp"
#include "strata/delaunay2d/triangulation.hpp"
#include "strata/geom/predicates.hpp"
#include "predicates_inline.hpp"  // geom::fast: the same predicates with the filter inlined

#if defined(__GNUC__)
#define STRATA_ALWAYS_INLINE __attribute__((always_inline))
#else
#define STRATA_ALWAYS_INLINE
#endif
// GCC's straight-line vectorizer packs the ids of a new triangle into a vector register
// one by one (a move and a shuffle each) to store it in two pieces: more instructions than
// the six scalar stores it replaces. Off in the functions that write triangles.
#if defined(__GNUC__) && !defined(__clang__)
#define STRATA_NO_SLP __attribute__((optimize("no-tree-slp-vectorize")))
#else
#define STRATA_NO_SLP
#endif

namespace strata::delaunay2d {

namespace {

constexpr int kNext[3] = {1, 2, 0};
constexpr int kPrev[3] = {2, 0, 1};

// kInfiniteVertex is the largest id: one comparison tells infinite triangles apart.
inline bool has_infinite_vertex(const Triangle& tr) {
  return std::max(tr.v[0], std::max(tr.v[1], tr.v[2])) == kInfiniteVertex;
}

// Index of neighbour u in tr.n (precondition: u is a neighbour of tr). Without branches:
// which neighbour matches is as good as random, so a branch would often be mispredicted.
inline int neighbour_index(const Triangle& tr, TriangleId u) {
  return static_cast<int>(tr.n[1] == u) | (static_cast<int>(tr.n[2] == u) << 1);
}

bool lex_less(const geom::Point2& a, const geom::Point2& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// p strictly between a and b, given that a, b, p are collinear and a != b (exact: only
// comparisons of input coordinates).
bool strictly_between(const geom::Point2& a, const geom::Point2& b, const geom::Point2& p) {
  if (a.x != b.x) return (a.x < p.x && p.x < b.x) || (b.x < p.x && p.x < a.x);
  return (a.y < p.y && p.y < b.y) || (b.y < p.y && p.y < a.y);
}

void check_range(const geom::Point2& p) {
  if (!geom::in_exact_range(p)) {
    throw CoordinateRangeError("delaunay2d: coordinate outside the exact range of the predicates",
                               p);
  }
}

// p conflicts with triangle o (see Triangulation::conflict), whose vertices are a, b, c
// counter-clockwise (a rotation of the stored order).
inline bool conflicts(const Triangle* tris, const geom::Point2* pts, TriangleId o, VertexId a,
                      VertexId b, VertexId c, VertexId p) {
  if (std::max(a, std::max(b, c)) == kInfiniteVertex) {
    const Triangle& tr = tris[o];
    const int i = tr.v[0] == kInfiniteVertex ? 0 : tr.v[1] == kInfiniteVertex ? 1 : 2;
    const VertexId e = tr.v[kNext[i]];
    const VertexId f = tr.v[kPrev[i]];
    const int o2 = geom::fast::orient2d(pts[e], pts[f], pts[p]);
    if (o2 != 0) return o2 > 0;
    return strictly_between(pts[e], pts[f], pts[p]);
  }
  return geom::fast::incircle_sos(pts[a], a, pts[b], b, pts[c], c, pts[p], p) > 0;
}

// conflicts() for two triangles at once: bit 0 for o0 (vertices a0, b0, c0), bit 1 for o1.
// Always inlined (GCC would not, for its size: the call cost a third of it).
STRATA_ALWAYS_INLINE inline unsigned conflicts2(const Triangle* tris, const geom::Point2* pts,
                                                TriangleId o0, VertexId a0, VertexId b0,
                                                VertexId c0, TriangleId o1, VertexId a1,
                                                VertexId b1, VertexId c1, VertexId p) {
  const VertexId top0 = std::max(a0, std::max(b0, c0));
  const VertexId top1 = std::max(a1, std::max(b1, c1));
  if (std::max(top0, top1) == kInfiniteVertex) {  // on the hull: rare
    return static_cast<unsigned>(conflicts(tris, pts, o0, a0, b0, c0, p)) |
           (static_cast<unsigned>(conflicts(tris, pts, o1, a1, b1, c1, p)) << 1);
  }
  unsigned decided = 0;
  unsigned in = geom::detail::incircle_filter2(pts[a0], pts[b0], pts[c0], pts[a1], pts[b1],
                                               pts[c1], pts[p], &decided);
  if (decided != 3u) {  // the exact stage for a lane the filter left open: rare
    if (!(decided & 1u) &&
        geom::detail::incircle_sos_exact(pts[a0], a0, pts[b0], b0, pts[c0], c0, pts[p], p) > 0) {
      in |= 1u;
    }
    if (!(decided & 2u) &&
        geom::detail::incircle_sos_exact(pts[a1], a1, pts[b1], b1, pts[c1], c1, pts[p], p) > 0) {
      in |= 2u;
    }
  }
  return in;
}

}  // namespace

// ---- predicates by vertex id ----------------------------------------------------------

int Triangulation::orient(VertexId a, VertexId b, VertexId c) const {
  return geom::fast::orient2d(points_[a], points_[b], points_[c]);
}

bool Triangulation::conflict(TriangleId t, VertexId p) const {
  const Triangle& tr = triangles_[t];
  return conflicts(triangles_.data(), points_.data(), t, tr.v[0], tr.v[1], tr.v[2], p);
}

// ---- point location ---------------------------------------------------------------------

inline TriangleId Triangulation::start_triangle(TriangleId start) const {
  if (start != kNoTriangle && start < triangles_.size()) return start;
  if (last_ != kInfiniteVertex && vertex_triangle_[last_] != kNoTriangle) {
    return vertex_triangle_[last_];
  }
  return 0;
}

Location Triangulation::locate(const geom::Point2& p, TriangleId start) const {
  Location loc;
  if (dimension_ < 2) return loc;
  TriangleId t = start_triangle(start);
  TriangleId previous = kNoTriangle;
  std::uint32_t steps = 0;
  std::uint32_t random_state = 0x9E3779B9u;
  const double px = p.x, py = p.y;
  for (;;) {
    ++steps;
    const Triangle& tr = triangles_[t];
    if (has_infinite_vertex(tr)) {
      const int inf = tr.v[0] == kInfiniteVertex ? 0 : tr.v[1] == kInfiniteVertex ? 1 : 2;
      const VertexId a = tr.v[kNext[inf]];
      const VertexId b = tr.v[kPrev[inf]];
      const int o = geom::fast::orient2d(points_[a], points_[b], p);
      if (o > 0) {
        loc.kind = Location::Kind::Outside;
        loc.triangle = t;
        loc.index = inf;
        break;
      }
      const TriangleId u = tr.n[inf];
      if (o == 0) {
        if (p == points_[a] || p == points_[b]) {
          loc.kind = Location::Kind::Vertex;
          loc.triangle = t;
          loc.index = p == points_[a] ? kNext[inf] : kPrev[inf];
          break;
        }
        if (strictly_between(points_[a], points_[b], p)) {
          const Triangle& ut = triangles_[u];
          loc.kind = Location::Kind::Edge;
          loc.triangle = u;
          loc.index = neighbour_index(ut, t);
          break;
        }
      }
      previous = t;
      t = u;
      continue;
    }
    // Finite triangle: step across the first edge that has p strictly on its far side.
    // After many steps (never seen on Delaunay triangulations, where the visibility walk
    // cannot cycle) the first edge tried is chosen pseudo-randomly.
    if (steps <= 64) {
      // The loop below with first = 0, unrolled (edges 0, 1, 2 in order): the common case.
      // The orientation filters are those of geom::fast::orient2d(pi, pj, p), on the
      // differences pi - p computed once per triangle.
      const geom::Point2* const pts = points_.data();
      const geom::Point2& p0 = pts[tr.v[0]];
      const geom::Point2& p1 = pts[tr.v[1]];
      const geom::Point2& p2 = pts[tr.v[2]];
      const double x0 = p0.x - px, y0 = p0.y - py;
      const double x1 = p1.x - px, y1 = p1.y - py;
      const double x2 = p2.x - px, y2 = p2.y - py;
      const auto orient = [&p](int s, const geom::Point2& a, const geom::Point2& b) {
        return s != 0 ? s : geom::detail::orient2d_exact(a, b, p);
      };
      int zeros = 0;
      int zero_edges[3];
      int o = tr.n[0] == previous ? 1
                                  : orient(geom::detail::orient2d_filter_diff(x1, y1, x2, y2), p1, p2);
      if (o < 0) {
        previous = t;
        t = tr.n[0];
        continue;
      }
      if (o == 0) zero_edges[zeros++] = 0;
      o = tr.n[1] == previous ? 1
                              : orient(geom::detail::orient2d_filter_diff(x2, y2, x0, y0), p2, p0);
      if (o < 0) {
        previous = t;
        t = tr.n[1];
        continue;
      }
      if (o == 0) zero_edges[zeros++] = 1;
      o = tr.n[2] == previous ? 1
                              : orient(geom::detail::orient2d_filter_diff(x0, y0, x1, y1), p0, p1);
      if (o < 0) {
        previous = t;
        t = tr.n[2];
        continue;
      }
      if (o == 0) zero_edges[zeros++] = 2;
      loc.triangle = t;
      if (zeros == 0) {
        loc.kind = Location::Kind::Face;
      } else if (zeros == 1) {
        loc.kind = Location::Kind::Edge;
        loc.index = zero_edges[0];
      } else {
        loc.kind = Location::Kind::Vertex;
        loc.index = 3 - zero_edges[0] - zero_edges[1];
      }
      break;
    }
    int first = 0;
    if (steps > 64) {
      random_state ^= random_state << 13;
      random_state ^= random_state >> 17;
      random_state ^= random_state << 5;
      first = static_cast<int>(random_state % 3);
    }
    int zeros = 0;
    int zero_edges[3];
    bool moved = false;
    for (int k = 0, e = first; k < 3; ++k, e = kNext[e]) {
      if (tr.n[e] == previous) continue;  // p is strictly on this side of that edge
      const int o = geom::fast::orient2d(points_[tr.v[kNext[e]]], points_[tr.v[kPrev[e]]], p);
      if (o < 0) {
        previous = t;
        t = tr.n[e];
        moved = true;
        break;
      }
      if (o == 0) zero_edges[zeros++] = e;
    }
    if (moved) continue;
    loc.triangle = t;
    if (zeros == 0) {
      loc.kind = Location::Kind::Face;
    } else if (zeros == 1) {
      loc.kind = Location::Kind::Edge;
      loc.index = zero_edges[0];
    } else {
      loc.kind = Location::Kind::Vertex;
      loc.index = 3 - zero_edges[0] - zero_edges[1];
    }
    break;
  }
  loc.steps = steps;
  return loc;
}

// ---- topology updates -------------------------------------------------------------------
//
// Lawson's legalisation, testing eagerly: when a split or a flip creates a triangle
// (p, x, y) whose outer edge xy may be illegal, the test "does p lie in the circle of the
// triangle across xy" is made at once (the new triangles come in pairs after a flip, and
// so do their tests: geom::detail::incircle_filter2 runs both filters in the two lanes of
// one vector), and only an edge found illegal goes on the stack, to be flipped when popped
// (LIFO). This flips the same edges in the same order as testing each edge when it is
// popped (the previous scheme): a test reads only the outer triangle O across the edge,
// and O is rewritten only by a flip of one of its edges shared with the star of p, which
// needs p in conflict with O. O conflicting with p is adjacent to the star by that one
// edge: were it adjacent by two, (p, x, y), (p, y, z) and O = (x, z, y) would enclose y,
// O would be in the final triangulation, and no (exact) test would find it in conflict.
// So an edge's result does not change between its test and its pop. (Checked too: the
// triangle arrays, ids included, are byte-identical to the previous scheme's on the
// benchmark planes up to 10^6 vertices.) The triangles' vertices are passed
// counter-clockwise but rotated from their stored order; the perturbed incircle test is
// invariant under rotation, so the decisions are the same.

namespace {
// Replaces the neighbour `from` of triangle t by `to` (precondition: t has neighbour `from`).
// Returns the vertex of t opposite that edge; *k = its index.
inline VertexId relink(Triangle* tris, TriangleId t, TriangleId from, TriangleId to, int* k) {
  Triangle& tr = tris[t];
  *k = neighbour_index(tr, from);
  tr.n[*k] = to;
  return tr.v[*k];
}

// The vertex of o opposite its edge shared with neighbour t; *k = its index.
inline VertexId opposite(const Triangle* tris, TriangleId o, TriangleId t, int* k) {
  const Triangle& tr = tris[o];
  *k = neighbour_index(tr, t);
  return tr.v[*k];
}

// Stack entry: triangle t whose edge opposite its vertex i (the new vertex) is to be
// flipped; the triangle across has t as its neighbour j.
inline std::uint64_t entry(TriangleId t, int i, int j) {
  return (static_cast<std::uint64_t>(t) << 4) | static_cast<std::uint64_t>(i << 2 | j);
}
}  // namespace

inline std::uint64_t* Triangulation::flip_room(std::size_t k) {
  if (flip_top_ + k > flip_stack_.size()) grow_flip_stack(k);  // (rare: kept out of line)
  return flip_stack_.data();
}

void Triangulation::grow_flip_stack(std::size_t k) { flip_stack_.resize(2 * flip_top_ + k + 16); }

// (v0, v1, v2) -> (v0, v1, p), (v1, v2, p), (v2, v0, p), each with p at index 2.
template <bool kLog>
STRATA_NO_SLP void Triangulation::split_face(TriangleId t, VertexId p) {
  const Triangle& old = triangles_[t];
  const VertexId v0 = old.v[0], v1 = old.v[1], v2 = old.v[2];
  const TriangleId n0 = old.n[0], n1 = old.n[1], n2 = old.n[2];
  if (kLog) log_touched(v0, v1, v2, p);
  const TriangleId t1 = static_cast<TriangleId>(triangles_.size());
  const TriangleId t2 = t1 + 1;
  triangles_.push_back({{v1, v2, p}, {t2, t, n0}});
  triangles_.push_back({{v2, v0, p}, {t, t1, n1}});
  Triangle* const tris = triangles_.data();
  tris[t] = {{v0, v1, p}, {t1, t2, n2}};
  int k0, k1, k2;
  const VertexId x0 = relink(tris, n0, t, t1, &k0);  // n0 = (v2, v1, x0)
  const VertexId x1 = relink(tris, n1, t, t2, &k1);  // n1 = (v0, v2, x1)
  const VertexId x2 = opposite(tris, n2, t, &k2);    // n2 = (v1, v0, x2)
  set_vertex_triangle(v0, t);
  set_vertex_triangle(v1, t);
  set_vertex_triangle(v2, t1);
  vertex_triangle_[p] = t;
  const geom::Point2* const pts = points_.data();
  const unsigned c = conflicts2(tris, pts, n2, v1, v0, x2, n0, v2, v1, x0, p);
  const bool c2 = conflicts(tris, pts, n1, v0, v2, x1, p);
  std::uint64_t* const stack = flip_room(3);
  std::size_t top = flip_top_;
  stack[top] = entry(t, 2, k2);
  top += c & 1u;
  stack[top] = entry(t1, 2, k0);
  top += c >> 1;
  stack[top] = entry(t2, 2, k1);
  top += c2 ? 1 : 0;
  flip_top_ = top;
}

// p on edge e = (a, b) of finite t = (c, a, b); u = (w, b, a) across. Four triangles:
//
//            c                  t  = (c, a, p)    t1 = (c, p, b)
//          /   \                u  = (w, b, p)    u1 = (w, p, a)
//        a --p-- b
//          \   /
//            w
template <bool kLog>
STRATA_NO_SLP void Triangulation::split_edge(TriangleId t, int e, VertexId p) {
  const Triangle told = triangles_[t];
  const VertexId c = told.v[e];
  const VertexId a = told.v[kNext[e]];
  const VertexId b = told.v[kPrev[e]];
  const TriangleId tn_a = told.n[kNext[e]];  // across (b, c)
  const TriangleId tn_b = told.n[kPrev[e]];  // across (c, a)
  const TriangleId u = told.n[e];
  const Triangle uold = triangles_[u];
  const int f = neighbour_index(uold, t);
  const VertexId w = uold.v[f];
  // In u = (w, b, a): index of b is f+1, of a is f+2.
  const TriangleId un_b = uold.n[kNext[f]];  // across (a, w)
  const TriangleId un_a = uold.n[kPrev[f]];  // across (w, b)
  if (kLog) {
    log_touched(a, b, c, w);
    log_touched(p, kInfiniteVertex, kInfiniteVertex, kInfiniteVertex);
  }
  const TriangleId t1 = static_cast<TriangleId>(triangles_.size());
  const TriangleId u1 = t1 + 1;
  triangles_[t] = {{c, a, p}, {u1, t1, tn_b}};
  triangles_.push_back({{c, p, b}, {u, tn_a, t}});
  triangles_[u] = {{w, b, p}, {t1, u1, un_a}};
  triangles_.push_back({{w, p, a}, {t, un_b, u}});
  Triangle* const tris = triangles_.data();
  int ka, kw, kc, kb;
  const VertexId xa = relink(tris, tn_a, t, t1, &ka);  // tn_a = (c, b, xa)
  const VertexId xw = relink(tris, un_b, u, u1, &kw);  // un_b = (w, a, xw)
  const VertexId xc = opposite(tris, tn_b, t, &kc);    // tn_b = (a, c, xc)
  const VertexId xb = opposite(tris, un_a, u, &kb);    // un_a = (b, w, xb)
  set_vertex_triangle(c, t);
  set_vertex_triangle(a, t);
  set_vertex_triangle(b, t1);
  set_vertex_triangle(w, u);
  vertex_triangle_[p] = t;
  const geom::Point2* const pts = points_.data();
  const unsigned ct = conflicts2(tris, pts, tn_b, a, c, xc, tn_a, c, b, xa, p);
  const unsigned cu = conflicts2(tris, pts, un_a, b, w, xb, un_b, w, a, xw, p);
  std::uint64_t* const stack = flip_room(4);
  std::size_t top = flip_top_;
  stack[top] = entry(t, 2, kc);
  top += ct & 1u;
  stack[top] = entry(t1, 1, ka);
  top += ct >> 1;
  stack[top] = entry(u, 2, kb);
  top += cu & 1u;
  stack[top] = entry(u1, 1, kw);
  top += cu >> 1;
  flip_top_ = top;
}

// Lawson: every entry on the stack names a triangle t = (p, a, b) (up to rotation, p at the
// entry's index i) and p lies in the circle of the triangle u = (d, b, a) across ab (t is
// neighbour j of u): flip ab to pd, giving t = (p, a, d) and u = (p, d, b), and test their
// outer edges ad and db. On entry the stack holds the edges the split found illegal (below
// flip_top_).
//
// An edge found illegal after a flip is flipped next if it is the last one pushed (the one
// of u; else the one of t): LIFO, as if pushed and popped at once, but from the values in
// hand instead of a round trip through the stack and a reread of the triangle. The index j
// given by an entry stays right until it is popped: the triangle across (in conflict with
// p) is rewritten only by the flip of that edge (see the comment above).
template <bool kLog>
STRATA_NO_SLP void Triangulation::legalize(VertexId p) {
  std::size_t top = flip_top_;
  if (top == 0) return;
  const geom::Point2* const pts = points_.data();
  std::uint64_t* stack = flip_stack_.data();
  Triangle* const tris = triangles_.data();
  TriangleId* const vt = vertex_triangle_.data();
  std::uint64_t flips = 0;
  TriangleId last = kNoTriangle;  // the triangle of p made by the last flip
  while (top > 0) {
    const std::uint64_t e = stack[--top];
    TriangleId t = static_cast<TriangleId>(e >> 4);
    const int i = static_cast<int>((e >> 2) & 3);
    int j = static_cast<int>(e & 3);
    const Triangle& tt = tris[t];
    VertexId a = tt.v[kNext[i]];
    VertexId b = tt.v[kPrev[i]];
    TriangleId tn_a = tt.n[kNext[i]];  // across (b, p)
    TriangleId tn_b = tt.n[kPrev[i]];  // across (p, a)
    TriangleId u = tt.n[i];
    for (;;) {
      const Triangle& ut = tris[u];
      const VertexId d = ut.v[j];
      const TriangleId un_b = ut.n[kNext[j]];  // across (a, d)
      const TriangleId un_a = ut.n[kPrev[j]];  // across (d, b)
      if (kLog) log_touched(p, a, b, d);
      tris[t] = {{p, a, d}, {un_b, u, tn_b}};
      tris[u] = {{p, d, b}, {un_a, tn_a, t}};
      int kb, ka, k;
      const VertexId xb = relink(tris, un_b, u, t, &kb);  // un_b = (d, a, xb)
      relink(tris, tn_a, t, u, &k);
      const VertexId xa = opposite(tris, un_a, u, &ka);   // un_a = (b, d, xa)
      if (a != kInfiniteVertex) vt[a] = t;
      if (d != kInfiniteVertex) vt[d] = t;
      if (b != kInfiniteVertex) vt[b] = u;
      last = t;
      ++flips;
      const unsigned c = conflicts2(tris, pts, un_b, d, a, xb, un_a, b, d, xa, p);
      if (c & 2u) {  // next: u = (p, d, b) across db, neighbour ka of un_a
        if (c & 1u) {  // and later t = (p, a, d) across ad
          if (top == flip_stack_.size()) {
            flip_stack_.resize(2 * top + 2);
            stack = flip_stack_.data();
          }
          stack[top++] = entry(t, 0, kb);
        }
        tn_b = t;
        t = u;
        a = d;
        u = un_a;
        j = ka;
      } else if (c & 1u) {  // next: t = (p, a, d) across ad, neighbour kb of un_b
        b = d;
        tn_a = u;
        u = un_b;
        j = kb;
      } else {
        break;
      }
    }
  }
  vt[p] = last;
  stats_.flips += flips;
  flip_top_ = 0;
}

// ---- the collinear start ----------------------------------------------------------------

// q is off the line of the pending (sorted) vertices: triangulate the fan from q over the
// chain. The fan is already Delaunay: a circle through two consecutive chain vertices
// meets their line only there, so every other chain vertex is strictly outside it.
void Triangulation::build_fan(VertexId q) {
  std::vector<VertexId> chain = pending_;
  pending_.clear();
  pending_.shrink_to_fit();
  if (orient(chain.front(), chain.back(), q) < 0) std::reverse(chain.begin(), chain.end());
  const std::size_t k = chain.size() - 1;  // chain edges
  // Triangles: F_i = (c_i, c_{i+1}, q) for i < k, I_i = (c_{i+1}, c_i, inf) for i < k,
  // A = (q, c_k, inf), B = (c_0, q, inf).
  triangles_.clear();
  triangles_.reserve(2 * k + 2);
  const auto F = [](std::size_t i) { return static_cast<TriangleId>(i); };
  const auto I = [k](std::size_t i) { return static_cast<TriangleId>(k + i); };
  const TriangleId A = static_cast<TriangleId>(2 * k);
  const TriangleId B = A + 1;
  triangles_.resize(2 * k + 2);
  for (std::size_t i = 0; i < k; ++i) {
    // F_i: opposite c_i is edge (c_{i+1}, q): F_{i+1} or A; opposite c_{i+1} is (q, c_i):
    // F_{i-1} or B; opposite q is the chain edge: I_i.
    triangles_[F(i)] = {{chain[i], chain[i + 1], q},
                        {i + 1 < k ? F(i + 1) : A, i > 0 ? F(i - 1) : B, I(i)}};
    // I_i = (c_{i+1}, c_i, inf): opposite c_{i+1} is (c_i, inf): I_{i-1} or B; opposite
    // c_i is (inf, c_{i+1}): I_{i+1} or A; opposite inf is F_i.
    triangles_[I(i)] = {{chain[i + 1], chain[i], kInfiniteVertex},
                        {i > 0 ? I(i - 1) : B, i + 1 < k ? I(i + 1) : A, F(i)}};
  }
  // A = (q, c_k, inf): opposite q is (c_k, inf): I_{k-1}; opposite c_k is (inf, q): B;
  // opposite inf is (q, c_k): F_{k-1}.
  triangles_[A] = {{q, chain[k], kInfiniteVertex}, {I(k - 1), B, F(k - 1)}};
  // B = (c_0, q, inf): opposite c_0 is (q, inf): A; opposite q is (inf, c_0): I_0;
  // opposite inf is (c_0, q): F_0.
  triangles_[B] = {{chain[0], q, kInfiniteVertex}, {A, I(0), F(0)}};
  for (std::size_t i = 0; i < k; ++i) vertex_triangle_[chain[i]] = F(i);
  vertex_triangle_[chain[k]] = F(k - 1);
  vertex_triangle_[q] = F(0);
  dimension_ = 2;
}

void Triangulation::insert_pending(VertexId v) {
  if (pending_.size() >= 2 &&
      orient(pending_.front(), pending_.back(), v) != 0) {
    build_fan(v);
    return;
  }
  const auto it = std::lower_bound(
      pending_.begin(), pending_.end(), v,
      [this](VertexId a, VertexId b) { return lex_less(points_[a], points_[b]); });
  pending_.insert(it, v);
  dimension_ = pending_.size() == 1 ? 0 : 1;
}

// ---- insertion --------------------------------------------------------------------------

template <bool kLog>
void Triangulation::place_logged(VertexId v, const Location& loc) {
  if (loc.kind == Location::Kind::Edge) {
    split_edge<kLog>(loc.triangle, loc.index, v);
  } else {
    split_face<kLog>(loc.triangle, v);
  }
  legalize<kLog>(v);
}

void Triangulation::place(VertexId v, const Location& loc) {
  if (touched_ != nullptr) {
    place_logged<true>(v, loc);
  } else {
    place_logged<false>(v, loc);
  }
  last_ = v;
}

InsertResult Triangulation::insert_point(const geom::Point2& p, TriangleId start) {
  check_range(p);
  ++stats_.insertions;
  if (dimension_ < 2) {
    const auto it = std::lower_bound(
        pending_.begin(), pending_.end(), p,
        [this](VertexId a, const geom::Point2& q) { return lex_less(points_[a], q); });
    if (it != pending_.end() && points_[*it] == p) {
      ++stats_.duplicates;
      last_ = *it;
      return {*it, false};
    }
    const VertexId v = static_cast<VertexId>(points_.size());
    points_.push_back(p);
    vertex_triangle_.push_back(kNoTriangle);
    insert_pending(v);
    last_ = v;
    return {v, true};
  }
  const Location loc = locate(p, start);
  stats_.walk_steps += loc.steps;
  if (loc.kind == Location::Kind::Vertex) {
    ++stats_.duplicates;
    last_ = triangles_[loc.triangle].v[loc.index];
    return {last_, false};
  }
  const VertexId v = static_cast<VertexId>(points_.size());
  points_.push_back(p);
  vertex_triangle_.push_back(kNoTriangle);
  place(v, loc);
  return {v, true};
}

InsertResult Triangulation::insert_reserved(VertexId v, TriangleId start) {
  const geom::Point2& p = points_[v];
  ++stats_.insertions;
  if (dimension_ < 2) {
    const auto it = std::lower_bound(
        pending_.begin(), pending_.end(), p,
        [this](VertexId a, const geom::Point2& q) { return lex_less(points_[a], q); });
    if (it != pending_.end() && points_[*it] == p) {
      ++stats_.duplicates;
      return {*it, false};
    }
    insert_pending(v);
    last_ = v;
    return {v, true};
  }
  const Location loc = locate(p, start);
  stats_.walk_steps += loc.steps;
  if (loc.kind == Location::Kind::Vertex) {
    ++stats_.duplicates;
    return {triangles_[loc.triangle].v[loc.index], false};
  }
  place(v, loc);
  return {v, true};
}

InsertResult Triangulation::insert(const geom::Point2& p) { return insert_point(p, kNoTriangle); }

InsertResult Triangulation::insert_near(const geom::Point2& p, VertexId near) {
  return insert_point(p, dimension_ < 2 ? kNoTriangle : vertex_triangle_[near]);
}

void Triangulation::reserve(std::size_t n) {
  points_.reserve(n);
  vertex_triangle_.reserve(n);
  triangles_.reserve(2 * n + 2);
}

void Triangulation::clear() noexcept {
  points_.clear();
  triangles_.clear();
  vertex_triangle_.clear();
  pending_.clear();
  last_ = kInfiniteVertex;
  dimension_ = -1;
  stats_ = TriangulationStats{};
  flip_top_ = 0;
  touched_ = nullptr;
}

Triangulation Triangulation::from_points(const std::vector<geom::Point2>& points,
                                         std::vector<VertexId>* ids) {
  for (const geom::Point2& p : points) check_range(p);
  const std::size_t n = points.size();
  // Merge exact duplicates: the first occurrence in input order names the vertex.
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    if (points[a] == points[b]) return a < b;
    return lex_less(points[a], points[b]);
  });
  std::vector<std::uint32_t> representative(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    representative[i] = (k > 0 && points[order[k - 1]] == points[i]) ? representative[order[k - 1]]
                                                                     : i;
  }
  Triangulation tri;
  tri.reserve(n);
  std::vector<VertexId> local(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (representative[i] == i) {
      local[i] = static_cast<VertexId>(tri.points_.size());
      tri.points_.push_back(points[i]);
    } else {
      local[i] = local[representative[i]];
    }
  }
  tri.stats_.duplicates = n - tri.points_.size();
  tri.vertex_triangle_.assign(tri.points_.size(), kNoTriangle);
  const std::vector<std::uint32_t> sorted = hilbert_order(tri.points_);
  for (const std::uint32_t v : sorted) tri.insert_reserved(v, kNoTriangle);
  tri.stats_.insertions = n;
  if (ids != nullptr) *ids = std::move(local);
  return tri;
}

// ---- queries ----------------------------------------------------------------------------

std::size_t Triangulation::finite_triangle_count() const {
  std::size_t count = 0;
  for (TriangleId t = 0; t < triangles_.size(); ++t) count += is_infinite(t) ? 0 : 1;
  return count;
}

std::vector<TriangleId> Triangulation::triangles_around(VertexId v) const {
  std::vector<TriangleId> out;
  if (dimension_ < 2) return out;
  const TriangleId start = vertex_triangle_[v];
  TriangleId t = start;
  do {
    out.push_back(t);
    const int i = index_in(t, v);
    t = triangles_[t].n[kNext[i]];
  } while (t != start);
  return out;
}

TriangleId Triangulation::find_edge(VertexId a, VertexId b, int* edge) const {
  if (dimension_ < 2) return kNoTriangle;
  const TriangleId start = vertex_triangle_[a];
  TriangleId t = start;
  do {
    const Triangle& tr = triangles_[t];
    const int i = tr.v[0] == a ? 0 : tr.v[1] == a ? 1 : 2;
    if (tr.v[kNext[i]] == b) {
      if (edge != nullptr) *edge = kPrev[i];
      return t;
    }
    t = tr.n[kNext[i]];
  } while (t != start);
  return kNoTriangle;
}

// ---- validation -------------------------------------------------------------------------

Validation Triangulation::validate() const {
  const auto fail = [](std::string message) { return Validation{false, std::move(message)}; };
  const std::size_t n = points_.size();
  if (vertex_triangle_.size() != n) return fail("vertex_triangle size differs from vertex count");
  for (std::size_t v = 0; v < n; ++v) {
    if (!geom::in_exact_range(points_[v])) return fail("vertex out of range");
  }
  if (dimension_ < 2) {
    if (!triangles_.empty()) return fail("triangles present in dimension < 2");
    if (pending_.size() != n) return fail("pending vertices differ from vertex count");
    for (std::size_t i = 0; i + 1 < pending_.size(); ++i) {
      if (!lex_less(points_[pending_[i]], points_[pending_[i + 1]])) {
        return fail("pending vertices not sorted / duplicated");
      }
    }
    for (std::size_t i = 1; i + 1 < pending_.size(); ++i) {
      if (orient(pending_.front(), pending_.back(), pending_[i]) != 0) {
        return fail("dimension < 2 but vertices are not collinear");
      }
    }
    const int expected = n == 0 ? -1 : n == 1 ? 0 : 1;
    if (dimension_ != expected) return fail("wrong dimension");
    return {};
  }
  const std::size_t f = triangles_.size();
  // Euler on the sphere (infinite vertex included): (n + 1) - 3f/2 + f = 2.
  if (2 * (n + 1) != f + 4) {
    return fail("Euler characteristic: " + std::to_string(n) + " vertices, " + std::to_string(f) +
                " triangles");
  }
  std::vector<std::uint8_t> used(n, 0);
  for (TriangleId t = 0; t < f; ++t) {
    const Triangle& tr = triangles_[t];
    int infinite = 0;
    for (int i = 0; i < 3; ++i) {
      if (tr.v[i] == kInfiniteVertex) {
        ++infinite;
      } else if (tr.v[i] >= n) {
        return fail("triangle " + std::to_string(t) + " has a bad vertex id");
      } else {
        used[tr.v[i]] = 1;
      }
    }
    if (infinite > 1) return fail("triangle " + std::to_string(t) + " has two infinite vertices");
    if (tr.v[0] == tr.v[1] || tr.v[1] == tr.v[2] || tr.v[0] == tr.v[2]) {
      return fail("triangle " + std::to_string(t) + " repeats a vertex");
    }
    if (infinite == 0 && orient(tr.v[0], tr.v[1], tr.v[2]) <= 0) {
      return fail("triangle " + std::to_string(t) + " is not positively oriented");
    }
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = tr.n[i];
      if (u >= f) return fail("triangle " + std::to_string(t) + " has a bad neighbour id");
      const Triangle& ut = triangles_[u];
      const int j = ut.n[0] == t ? 0 : ut.n[1] == t ? 1 : ut.n[2] == t ? 2 : -1;
      if (j < 0) return fail("neighbours not symmetric at triangle " + std::to_string(t));
      if (ut.v[kNext[j]] != tr.v[kPrev[i]] || ut.v[kPrev[j]] != tr.v[kNext[i]]) {
        return fail("neighbours " + std::to_string(t) + ", " + std::to_string(u) +
                    " do not share their edge");
      }
      // Perturbed empty circle across the edge (for infinite triangles: convex hull).
      if (ut.v[j] != kInfiniteVertex && conflict(t, ut.v[j])) {
        return fail("edge " + std::to_string(tr.v[kNext[i]]) + "-" + std::to_string(tr.v[kPrev[i]]) +
                    " is not locally Delaunay");
      }
    }
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (!used[v]) return fail("vertex " + std::to_string(v) + " is in no triangle");
    const TriangleId t = vertex_triangle_[v];
    if (t >= f || index_in(t, static_cast<VertexId>(v)) < 0) {
      return fail("vertex " + std::to_string(v) + " has a wrong incident triangle");
    }
  }
  return {};
}

}  // namespace strata::delaunay2d
