// Graph G: see slab_graph.hpp. Every decision is one of the exact, perturbed predicates
// of geom asked about input points; no circumcentre or crossing is ever constructed.
#include "slab_graph.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "predicates_cross_inline.hpp"  // geom::fast: the same predicates, filters inlined
#include "strata/geom/predicates.hpp"

#if defined(__GNUC__)
#define STRATA_NO_INLINE __attribute__((noinline))
#else
#define STRATA_NO_INLINE
#endif

namespace strata::slab3d {
namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;
constexpr std::int32_t kUnlinked = -3;
// The t12 around an upper edge are matched pair by pair up to this many (build_graph).
constexpr std::size_t kShortChain = 6;

// t1 of lower triangle (c0, c1, c2) is (c0, c2, c1, apex); t2 of upper triangle is
// (c0, c1, c2, apex). The face holding edge k of the triangle (edge k goes from corner k
// to corner k+1) is opposite the corner k+2.
constexpr int kT1Slot[3] = {1, 0, 2};
constexpr int kT2Slot[3] = {2, 0, 1};

/// The site of `to` nearest (perturbed power distance) to the circumcentre of triangle t
/// of `from`, by a greedy walk in DT(to) from site s: a site that is not the nearest
/// always has a Delaunay neighbour that is nearer.
std::uint32_t nearest_site(const PlaneMesh& from, std::uint32_t t, const PlaneMesh& to,
                           std::uint32_t s) {
  const std::uint32_t ia = from.corner[3 * t], ib = from.corner[3 * t + 1],
                      ic = from.corner[3 * t + 2];
  const geom::Point2 &a = from.points[ia], &b = from.points[ib], &c = from.points[ic];
  const geom::Rank ra = from.rank(ia), rb = from.rank(ib), rc = from.rank(ic);
  for (;;) {
    const std::uint32_t here = s;
    const bool moved = for_each_neighbor(to, here, [&](std::uint32_t w, std::uint32_t) {
      if (geom::fast::nearer_to_circumcenter_ccw_sos(a, ra, b, rb, c, rc, to.points[w], to.rank(w),
                                                     to.points[here], to.rank(here)) > 0) {
        s = w;
        return true;
      }
      return false;
    });
    if (!moved) return s;
  }
}

void link(SlabTets& g, std::uint32_t t, int slot, std::uint32_t u, int uslot) {
  g.n[t][slot] = static_cast<std::int32_t>(u);
  g.n[u][uslot] = static_cast<std::int32_t>(t);
}

[[noreturn]] void inconsistent(const char* what) {
  throw std::logic_error(std::string("slab3d::build_graph: inconsistent overlay: ") + what);
}

// A face c d u of a t12 around upper edge cd whose other t12 is not found yet: per lower
// vertex u, valid while edge == the upper edge being linked.
struct PendingFace {
  std::uint32_t edge = kNone;
  std::uint32_t tet = 0;
  int slot = 0;
  bool linked = false;
};

/// The Voronoi cells of the upper plane as rings: for each site s, its outgoing
/// half-edges counter-clockwise from out_edge[s] (ring(s)), and whether s is on the hull.
/// Per ring position also the triangle of that half-edge and the neighbour it leads to
/// (the walks ask both several times per position), and per half-edge its position in
/// its start's ring (a walk entering a cell across an edge finds its place at once).
/// Built once per slab: every walk visits a cell several times.
class CellRings {
 public:
  struct Slot {
    std::uint32_t tri;        // triangle of the ring half-edge (its circumcentre: a cell vertex)
    std::uint32_t neighbour;  // end of the ring half-edge (the cell edge's other site)
  };
  explicit CellRings(const PlaneMesh& m)
      : begin_(m.vertex_count() + 1), edges_(m.corner.size()), slots_(m.corner.size()), pos_(m.corner.size()),
        hull_(m.vertex_count(), 0) {
    // The rings one after the other, each from out_edge[s]: every half-edge must turn up
    // exactly once, in the ring of its start (it does for a valid PlaneMesh).
    const std::uint32_t total = static_cast<std::uint32_t>(m.corner.size());
    std::uint32_t k = 0;
    for (std::uint32_t s = 0; s < m.vertex_count(); ++s) {
      const std::uint32_t first = k;
      begin_[s] = first;
      const std::uint32_t start = m.out_edge[s];
      std::uint32_t e = start;
      for (;;) {
        if (k == total || m.corner[e] != s) inconsistent("a vertex ring is longer than its degree");
        edges_[k] = e;
        slots_[k] = {e / 3, m.corner[next_he(e)]};
        pos_[e] = k - first;
        ++k;
        const std::int32_t t = m.twin[prev_he(e)];
        if (t < 0) {
          hull_[s] = 1;
          break;
        }
        e = static_cast<std::uint32_t>(t);
        if (e == start) break;
      }
    }
    if (k != total) inconsistent("a vertex ring is shorter than its degree");
    begin_[m.vertex_count()] = k;
  }
  const std::uint32_t* ring(std::uint32_t s) const { return &edges_[begin_[s]]; }
  const Slot* slots(std::uint32_t s) const { return &slots_[begin_[s]]; }
  std::size_t size(std::uint32_t s) const { return begin_[s + 1] - begin_[s]; }
  bool hull(std::uint32_t s) const { return hull_[s] != 0; }
  /// Position of half-edge e in ring(corner[e]).
  std::uint32_t position(std::uint32_t e) const { return pos_[e]; }

 private:
  std::vector<std::uint32_t> begin_;
  std::vector<std::uint32_t> edges_;
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> pos_;
  std::vector<std::uint8_t> hull_;
};

/// cross_of_differences(a, b, s, w) = sign of (b - a) x (w - s) for every crossing the
/// walks below find (the Voronoi edge of lower edge ab leaving the cell of upper site s
/// across the Voronoi edge of sw), so it is never computed. Why: all the predicates the
/// walks ask are exact signs in one perturbed configuration (power distances
/// |X - p|^2 + eps^(r(p)+1), eps small enough for every question asked), where the
/// overlay is a true overlay of two power diagrams. There the line of ab's Voronoi edge
/// runs in direction d = (b - a) turned clockwise, and the exit rule (the cell edge whose
/// earlier vertex is nearer to a and later one nearer to b, see EdgeWalker) finds where it
/// leaves the cell of s forwards: across the bisector of s and w, from the side nearer
/// to s to the side nearer to w. Along d, pd(X, s) - pd(X, w) changes at the rate
/// 2 d . (w - s) (the eps terms are constants), so that rate is > 0: the line cannot
/// cross a parallel bisector (the perturbation moves bisectors, never turns them; both
/// ends of such a cell edge, or the far end of such a hull ray, which ray_side puts on
/// the side of its origin, lie on one side of the line), and it crosses from s's side
/// to w's. d . (w - s) = -(b - a) x (w - s), unperturbed and exact. Hence the sign is
/// -1: every t12 is (b, a, s, w) to be positive (orient3d has the sign of
/// (b - a) x (w - s) when a, b lie below s, w), and crossing_excludes_sos gets -1 as its
/// direction. (check_slab_tiling, run by the tests against the brute force, checks the
/// orientation of every tet.)
constexpr int kExitDirection = -1;

/// Walks the Voronoi edge of one lower edge ab across the upper Voronoi cells.
///
/// The cell of upper site s is bounded by the Voronoi vertices of the triangles around s
/// (circumcentres, counter-clockwise; two rays at a hull vertex). The bisector of ab
/// crosses the cell boundary where consecutive Voronoi vertices lie on different sides of
/// it, and the side of the circumcentre of a triangle T is one exact predicate:
/// nearer_to_circumcenter_sos(T, a, b), cached per upper triangle for the current edge.
///
/// The Voronoi edge of ab runs from the circumcentre of ab's triangle (a, b, o1) away
/// from o1, in direction d = (b - a) turned clockwise; it has the sites nearer to a on its
/// right and those nearer to b on its left. Going counter-clockwise around a convex cell,
/// the boundary passes from the right of that line to its left where the line leaves the
/// cell forwards: the exit is the cell edge whose earlier vertex is nearer to a and whose
/// later one is nearer to b. In the first cell (which holds the start) that rule picks
/// the exit without testing the other crossing; in later cells the entry is the other
/// change of side. Every crossing found lies ahead of the start, hence nearer to a and b
/// than to o1, so only the far end o2 (the circumcentre of the triangle across ab) can
/// end the edge inside a cell: crossing_excludes_sos(o2).
class EdgeWalker {
 public:
  EdgeWalker(const PlaneMesh& lower, const PlaneMesh& upper)
      : lower_(lower), upper_(upper), rings_(upper), side_(upper.triangle_count(), 0),
        stamp_(upper.triangle_count(), 0) {
    // The part of the circumcentre filter that depends on the triangle alone, once per
    // triangle: tri_side asks it about several lower edges.
    circle_.reserve(upper.triangle_count());
    for (std::uint32_t t = 0; t < upper.triangle_count(); ++t) {
      const std::uint32_t* c = &upper.corner[3 * t];
      circle_.emplace_back(upper.points[c[0]], upper.points[c[1]], upper.points[c[2]]);
    }
  }

  /// Starts the walk of lower half-edge e (its twin, if any, gives the other end).
  /// `target`: the upper cell holding the far end (the apex of the t1 across e), when
  /// already known, else kNone.
  void begin(std::uint32_t e, std::uint32_t target) {
    ++walk_;
    target_ = target;
    ia_ = lower_.corner[e];
    ib_ = lower_.corner[next_he(e)];
    a_ = lower_.points[ia_];
    b_ = lower_.points[ib_];
    ra_ = lower_.rank(ia_);
    rb_ = lower_.rank(ib_);
    abx_ = a_.x - b_.x;  // for every circumcentre filter of this walk
    aby_ = a_.y - b_.y;
    const std::int32_t te = lower_.twin[e];
    io2_ = te >= 0 ? lower_.corner[prev_he(static_cast<std::uint32_t>(te))] : kNone;
    crossing_ready_ = false;
  }

  /// The Voronoi edge of ab, inside the cell of s (starting inside the cell when `first`,
  /// else entered across the cell edge the previous exit() crossed: s is its w), leaves
  /// the cell across the upper Voronoi edge of sw: returns true with w and a half-edge h
  /// of sw. With a known target, the edge ends in the target cell (cells are convex: the
  /// segment never leaves the cell of its far end), so no crossing needs the o2 test.
  bool exit(std::uint32_t s, bool first, std::uint32_t& w, std::uint32_t& h) {
    if (s == target_) return false;
    out_ = rings_.ring(s);
    slot_ = rings_.slots(s);
    m_ = rings_.size(s);
    s_ = s;
    const bool hull = rings_.hull(s);
    const std::size_t k = hull ? exit_hull_cell(first) : exit_cell(first);
    if (k == kNoEdge) return false;
    const std::uint32_t next = neighbour(k);
    if (!ends_later(next)) return false;
    w = next;
    // The position of the crossed edge in the ring of w, where the walk goes on: the
    // twin of s -> w (none on the hull: then s is w's last neighbour, position m), or,
    // across the last ray of a hull cell, h = w -> s itself.
    if (k < m_) {
      h = out_[k];
      const std::int32_t th = upper_.twin[h];
      entry_ = th >= 0 ? rings_.position(static_cast<std::uint32_t>(th)) : rings_.size(next);
    } else {
      h = prev_he(out_[m_ - 1]);
      entry_ = rings_.position(h);
    }
    h_side_ = hull ? 0 : -1;
    return true;
  }

  /// After exit() returned true: the side (tri_side) of the triangle of h, when the
  /// exit rule fixed it, else 0. An exit edge joins a cell vertex nearer to a (earlier,
  /// counter-clockwise around s) and one nearer to b (later): so the exit rules find it,
  /// and at an inner cell (exit_cell) they ask both. The triangle of h = s -> w (the
  /// ring edge k) is the later vertex, -1; its twin's, the earlier one, +1.
  int h_side() const { return h_side_; }
  std::uint32_t a() const { return ia_; }
  std::uint32_t b() const { return ib_; }
  /// +1 if a is nearer than b to the circumcentre of upper triangle t (cached).
  int side_of(std::uint32_t t) { return tri_side(t); }
  /// The upper cell where the last walk ended.
  std::uint32_t end_cell() const { return end_; }
  void set_end_cell(std::uint32_t s) { end_ = s; }

 private:
  static constexpr std::size_t kNoEdge = static_cast<std::size_t>(-1);

  // Cell edge i of s: the Voronoi edge of (s, neighbour(i)). For an interior s it joins
  // the circumcentres of triangles i-1 and i (cyclically); at a hull vertex edge 0 and
  // edge m are the rays of the two hull edges.
  std::uint32_t neighbour(std::size_t i) const {
    return i < m_ ? slot_[i].neighbour : upper_.corner[prev_he(out_[m_ - 1])];
  }
  // Side of the circumcentre of the triangle of ring edge i.
  int vertex_side(std::size_t i) { return tri_side(slot_[i].tri); }

  // The exit edge of an interior cell, or kNoEdge if the line misses it (the sides never
  // change: not possible for consistent predicates, and then the walk stops here).
  std::size_t exit_cell(bool first) {
    if (first) {
      // Scan from vertex 0 towards the a-to-b change: forwards through a run nearer to
      // a, backwards through a run nearer to b.
      if (vertex_side(0) > 0) {
        for (std::size_t i = 1; i < m_; ++i)
          if (vertex_side(i) < 0) return i;
      } else {
        for (std::size_t i = m_ - 1; i > 0; --i)
          if (vertex_side(i) > 0) return i + 1 == m_ ? 0 : i + 1;
      }
      return kNoEdge;
    }
    const std::size_t j = entry_;
    if (j >= m_) inconsistent("a walk entered an inner cell across a hull edge");
    // Entered across edge j (vertex j-1 nearer to b, vertex j nearer to a): the exit is
    // where the run nearer to a that starts at vertex j ends. (Vertex j is the earlier
    // vertex of the exit edge of the previous cell, asked there: every exit rule finds
    // an a-to-b change, see h_side(), so its side is +1 and need not be looked up.)
    constexpr int entry = 1;
    // The vertices change side twice around the cell (at the entry and at the exit), so
    // the test can start halfway round, where a line through the cell tends to leave it:
    // if that vertex p is still in the run, the exit is the first change after p, else
    // it is just after the last vertex of the run before p.
    std::size_t p = j + m_ / 2;
    if (p >= m_) p -= m_;
    if (vertex_side(p) == entry) {
      for (std::size_t i = p + 1;; ++i) {
        if (i == m_) i = 0;
        if (i == j) return kNoEdge;
        if (vertex_side(i) != entry) return i;
      }
    }
    for (std::size_t i = p;;) {
      const std::size_t before = i == 0 ? m_ - 1 : i - 1;
      if (before == j || vertex_side(before) == entry) return i;
      i = before;
    }
  }

  // The same at a hull vertex: the cell boundary is the chain ray 0, vertices 0 .. m-1,
  // ray m (edge i joins chain positions i and i + 1; positions 0 and m + 1 are the far
  // ends of the rays). A walk entering such a cell may also leave it to infinity.
  int chain_side(std::size_t p) {
    if (p == 0) return ray_side(true);
    if (p == m_ + 1) return ray_side(false);
    return vertex_side(p - 1);
  }
  std::size_t exit_hull_cell(bool first) {
    if (first) {
      for (std::size_t i = 0; i <= m_; ++i)
        if (chain_side(i) > 0 && chain_side(i + 1) < 0) return i;
      return kNoEdge;
    }
    const std::size_t j = entry_;
    if (j > m_) inconsistent("a walk entered a cell across a non-edge");
    for (std::size_t i = j + 1; i <= m_; ++i)
      if (chain_side(i) != chain_side(i + 1)) return i;
    for (std::size_t i = j; i-- > 0;)
      if (chain_side(i) != chain_side(i + 1)) return i;
    return kNoEdge;
  }

  // +1 if a is nearer than b to the circumcentre of upper triangle t, else -1.
  int tri_side(std::uint32_t t) { return stamp_[t] == walk_ ? side_[t] : new_tri_side(t); }
  // = geom::nearer_to_circumcenter_sos(T, a, b): a and b are distinct vertices (distinct
  // ranks), so its first test (the same rank) never answers; then the split filter, and
  // the exact stage out of line (it needs the triangle's corners and ranks, which the
  // filter does not).
  int new_tri_side(std::uint32_t t) {
    int sd = circle_[t].sign(a_, b_, abx_, aby_);
    if (sd == 0) sd = exact_tri_side(t);
    stamp_[t] = walk_;
    side_[t] = static_cast<std::int8_t>(sd);
    return sd;
  }
  STRATA_NO_INLINE int exact_tri_side(std::uint32_t t) const {
    const std::uint32_t* c = &upper_.corner[3 * t];
    // PlaneMesh triangles are counter-clockwise.
    const int sd = geom::detail::nearer_sos_exact(upper_.points[c[0]], upper_.rank(c[0]), upper_.points[c[1]],
                                                  upper_.rank(c[1]), upper_.points[c[2]], upper_.rank(c[2]), a_,
                                                  ra_, b_, rb_, 1);
    if (sd == 0) inconsistent("a circumcentre on both sides of a bisector");
    return sd;
  }
  // Side of the far end of a hull ray of s: the ray of hull edge s -> w (first) or
  // w -> s (last) points to the right of that edge, and far along direction d the
  // nearer of a, b is a iff d . (b - a) < 0, the sign of -(b - a) x (edge). A ray
  // parallel to the bisector stays on the side of its origin.
  int ray_side(bool first) {
    const geom::Point2& ps = upper_.points[s_];
    const int c = first ? geom::fast::cross_of_differences(a_, b_, ps, upper_.points[neighbour(0)])
                        : geom::fast::cross_of_differences(a_, b_, upper_.points[neighbour(m_)], ps);
    if (c != 0) return -c;
    return tri_side(out_[first ? 0 : m_ - 1] / 3);
  }
  // The crossing of the bisectors of ab and sw, which lies ahead of the start (see the
  // class comment), is before the end of ab's Voronoi edge: nearer to a and b than to o2.
  //
  // The exit edge gives cross_of_differences(a, b, s, w) without computing it: -1 (see
  // kExitDirection), so the crossing test takes that factor as given.
  bool ends_later(std::uint32_t w) {
    if (io2_ == kNone || target_ != kNone) return true;
    const geom::Point2 &ps = upper_.points[s_], &pw = upper_.points[w];
    const geom::Point2& o2 = lower_.points[io2_];
    if (!crossing_ready_) {  // the part of the filter fixed by a, b, o2: once per walk
      crossing_ = geom::detail::CrossingFilter(a_, b_, o2);
      crossing_ready_ = true;
    }
    // = geom::fast::crossing_excludes_sos(crossing_, kExitDirection, ...) without its
    // first test (o2 has the rank of a or b): o2, the vertex across ab, is neither.
    const int sd = crossing_.sign(ps, pw);
    if (sd != 0) return sd * kExitDirection > 0;
    return exact_ends_later(ps, pw, w) > 0;
  }
  STRATA_NO_INLINE int exact_ends_later(const geom::Point2& ps, const geom::Point2& pw, std::uint32_t w) const {
    return geom::detail::crossing_sos_exact(a_, ra_, b_, rb_, ps, upper_.rank(s_), pw, upper_.rank(w),
                                            lower_.points[io2_], lower_.rank(io2_), kExitDirection);
  }

  const PlaneMesh& lower_;
  const PlaneMesh& upper_;
  const CellRings rings_;
  std::vector<geom::detail::NearerFilter> circle_;  // per upper triangle
  std::vector<std::int8_t> side_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t walk_ = 0;
  std::uint32_t target_ = kNone;
  std::uint32_t end_ = 0;
  const std::uint32_t* out_ = nullptr;
  const CellRings::Slot* slot_ = nullptr;
  std::uint32_t entry_ = 0;  // after exit() returned true: the ring position the walk enters w at
  int h_side_ = 0;           // after exit() returned true: see h_side()
  std::uint32_t s_ = 0;
  std::size_t m_ = 0;
  std::uint32_t ia_ = 0, ib_ = 0, io2_ = 0;
  geom::Point2 a_, b_;
  geom::Rank ra_ = 0, rb_ = 0;
  double abx_ = 0, aby_ = 0;  // a - b
  geom::detail::CrossingFilter crossing_;  // for a, b, o2 when crossing_ready_
  bool crossing_ready_ = false;
};

/// The t12 along the Voronoi edge of lower half-edge e, from the circumcentre of e's
/// triangle (in the upper cell `apex`, that t1's apex) to the other end (the next
/// triangle's circumcentre, or infinity for a hull edge): each upper Voronoi edge (dual
/// of sw) crossed is the tet a b s w; consecutive tets share the face a b s. Links the
/// chain, ending at the t1 across e (whose apex is walker.end_cell()) or the hull.
/// `target`: that apex when already known (else kNone); the walk stops on reaching it.
void walk_lower_edge(SlabTets& g, const PlaneMesh& lower, const PlaneMesh& upper, EdgeWalker& walker,
                     std::uint32_t e, std::uint32_t apex, std::uint32_t target,
                     std::vector<std::uint32_t>& near_left) {
  const std::uint32_t nl = g.lower_vertices;
  walker.begin(e, target);
  const std::uint32_t ia = walker.a(), ib = walker.b();
  std::uint32_t prev_tet = e / 3;
  int prev_slot = kT1Slot[e % 3];
  std::uint32_t s = apex;
  bool first = true;
  std::uint32_t w = 0, h = 0;
  for (std::size_t steps = 0; walker.exit(s, first, w, h); ++steps) {
    if (steps > upper.vertex_count()) inconsistent("a Voronoi edge walk does not end");
    const std::uint32_t t = static_cast<std::uint32_t>(g.v.size());
    // Positive: orient3d(b, a, s, w) has the sign of (a - b) x (w - s) = -kExitDirection.
    g.v.push_back({ib, ia, nl + s, nl + w});
    g.n.push_back({kUnlinked, kUnlinked, kUnlinked, kUnlinked});
    const std::int32_t th = upper.twin[h];
    const std::uint32_t f = th >= 0 ? std::min(h, static_cast<std::uint32_t>(th)) : h;
    g.t12_lower_edge.push_back(e);
    g.t12_upper_edge.push_back(f);
    // Which of a, b is nearer the circumcentre of the triangle of f: the end of the chain
    // around the upper edge that lies towards that triangle (gives the t2 apexes).
    const int hs = walker.h_side();
    const int side = hs == 0 ? walker.side_of(f / 3) : f == h ? hs : -hs;
    near_left.push_back(side > 0 ? ia : ib);
    link(g, t, 3, prev_tet, prev_slot);  // face a b s, opposite w
    prev_tet = t;
    prev_slot = 2;  // face a b w, opposite s
    first = false;
    s = w;
  }
  walker.set_end_cell(s);
  const std::int32_t te = lower.twin[e];
  if (te >= 0) {
    link(g, prev_tet, prev_slot, static_cast<std::uint32_t>(te) / 3, kT1Slot[te % 3]);
  } else {
    g.n[prev_tet][prev_slot] = kHullFace;
  }
}

}  // namespace

int t1_edge_slot(std::uint32_t e) { return kT1Slot[e % 3]; }
int t2_edge_slot(std::uint32_t e) { return kT2Slot[e % 3]; }

SlabTets build_graph(const PlaneMesh& lower, const PlaneMesh& upper) {
  SlabTets g;
  build_graph(lower, upper, g);
  return g;
}

void build_graph(const PlaneMesh& lower, const PlaneMesh& upper, SlabTets& g) {
  g.v.clear();
  g.n.clear();
  g.t12_lower_edge.clear();
  g.t12_upper_edge.clear();
  g.t1_count = g.t2_count = 0;
  g.lower_vertices = static_cast<std::uint32_t>(lower.vertex_count());
  if (lower.triangle_count() == 0 || upper.triangle_count() == 0) return;
  const std::uint32_t nl = g.lower_vertices;

  // t1 and t2: each plane triangle with the nearest site of the other plane.
  // The apex of each t2 by a greedy walk; the apex of each t1 comes out of the t12
  // walks below (a Voronoi edge walk ends in the cell of the next triangle's apex).
  std::vector<std::uint32_t> apex_lower(lower.triangle_count(), kNone);
  std::vector<std::uint32_t> apex_upper(upper.triangle_count(), kNone);  // from the chains below
  g.t1_count = static_cast<std::uint32_t>(lower.triangle_count());
  g.t2_count = static_cast<std::uint32_t>(upper.triangle_count());
  const std::size_t expected = 3 * (std::size_t{g.t1_count} + g.t2_count);
  g.v.reserve(expected);
  g.n.reserve(expected);
  const std::size_t expected_t12 = expected - g.t1_count - g.t2_count;
  g.t12_lower_edge.reserve(expected_t12);
  g.t12_upper_edge.reserve(expected_t12);
  g.v.resize(std::size_t{g.t1_count} + g.t2_count);
  g.n.assign(g.v.size(), {kUnlinked, kUnlinked, kUnlinked, kPlaneFace});
  {
    std::array<std::uint32_t, 4>* out = g.v.data();
    const std::uint32_t* c = lower.corner.data();
    for (std::uint32_t t = 0; t < g.t1_count; ++t, c += 3) *out++ = {c[0], c[2], c[1], kNone};  // apex set by the walks
    c = upper.corner.data();
    for (std::uint32_t t = 0; t < g.t2_count; ++t, c += 3) *out++ = {nl + c[0], nl + c[1], nl + c[2], kNone};
  }

  // t12: walk along the Voronoi edge of every lower edge ab, from the circumcentre of
  // the triangle on one side (in the upper cell of that t1's apex) to the other (a ray
  // for a hull edge), across the upper Voronoi cells; each upper Voronoi edge (dual of
  // sw) crossed is the tet a b s w. Consecutive tets of the walk share the face a b s.
  EdgeWalker walker(lower, upper);
  std::vector<std::uint32_t> near_left;  // per t12, see walk_lower_edge
  near_left.reserve(expected_t12);
  // Lower triangles in breadth-first order: the first gets its apex by a greedy walk,
  // every other one from the walk along the Voronoi edge it was discovered across.
  std::vector<std::uint32_t> queue;
  queue.reserve(g.t1_count);
  std::vector<std::uint8_t> done(g.t1_count, 0);
  for (std::uint32_t seed = 0; seed < g.t1_count; ++seed) {
    if (apex_lower[seed] != kNone) continue;
    apex_lower[seed] = nearest_site(lower, seed, upper, upper.corner[0]);
    queue.push_back(seed);
    for (std::size_t head = queue.size() - 1; head < queue.size(); ++head) {
      const std::uint32_t tri = queue[head];
      g.v[tri][3] = nl + apex_lower[tri];
      done[tri] = 1;
      for (std::uint32_t e = 3 * tri; e < 3 * tri + 3; ++e) {
        const std::int32_t te = lower.twin[e];
        const std::uint32_t other = te >= 0 ? static_cast<std::uint32_t>(te) / 3 : kNone;
        if (other != kNone && done[other]) continue;  // walked from the other side
        walk_lower_edge(g, lower, upper, walker, e, apex_lower[tri], other == kNone ? kNone : apex_lower[other],
                        near_left);
        if (other == kNone) continue;
        const std::uint32_t end = walker.end_cell();
        if (apex_lower[other] == kNone) {
          apex_lower[other] = end;
          queue.push_back(other);
        } else if (apex_lower[other] != end) {
          inconsistent("a Voronoi edge walk ends in the wrong cell");
        }
      }
    }
  }

  // The t12 of every upper edge (its half-edge f of smaller index) as a list: head[f] the
  // last one (kNone if none), next[t - first_t12] the one before t.
  const std::uint32_t first_t12 = g.t1_count + g.t2_count;
  struct {
    std::vector<std::uint32_t> head, next;
  } chains;
  chains.head.assign(upper.corner.size(), kNone);
  chains.next.resize(g.t12_upper_edge.size());
  for (std::uint32_t k = 0; k < g.t12_upper_edge.size(); ++k) {
    std::uint32_t& head = chains.head[g.t12_upper_edge[k]];
    chains.next[k] = head;
    head = first_t12 + k;
  }
  // Around every upper edge cd: the chain of t12 holding it runs along cd's Voronoi edge
  // across the lower cells u0 ... uk, consecutive t12 sharing the face c d u_i. The ends
  // u0 and uk (a vertex held by one t12 only) are the apexes of the two t2 across cd, and
  // near_left tells which is which: that t2 shares the face c d u with the chain's end.
  // Without t12, cd lies in one lower cell and its two t2 share their apex and the face.
  std::vector<PendingFace> pending(nl);  // per lower vertex, for the long chains
  std::vector<std::uint32_t> flat;  // the inner upper edges without t12 (their half-edge f)
  std::vector<std::uint32_t> chain_ends;  // the lower vertices of the current chain's faces
  auto set_apex = [&](std::uint32_t t, std::uint32_t x) {
    if (apex_upper[t] == kNone) apex_upper[t] = x;
    else if (apex_upper[t] != x) inconsistent("two apexes for one upper triangle");
  };
  // The t2 of the triangle of upper half-edge h (kT2Slot[h % 3] is its face holding h).
  auto t2_tet = [&](std::uint32_t h) { return g.t1_count + h / 3; };
  for (std::uint32_t f = 0; f < upper.corner.size(); ++f) {
    const std::int32_t tf = upper.twin[f];
    if (tf >= 0 && static_cast<std::uint32_t>(tf) < f) continue;
    const std::uint32_t ft = static_cast<std::uint32_t>(tf);  // valid when tf >= 0
    if (chains.head[f] == kNone) {
      if (tf >= 0) {
        link(g, t2_tet(f), kT2Slot[f % 3], t2_tet(ft), kT2Slot[ft % 3]);
        flat.push_back(f);
      } else {
        g.n[t2_tet(f)][kT2Slot[f % 3]] = kHullFace;
      }
      continue;
    }
    // Faces c d u of the chain: a vertex u held by two t12 links them; one held by a
    // single t12 is an end of the chain. (The order along the list does not matter:
    // links are symmetric, and each end is told apart by near_left.)
    bool end_found[2] = {false, false};
    auto chain_end = [&](std::uint32_t tet, int slot, std::uint32_t u) {
      const int side = near_left[tet - first_t12] == u ? 0 : 1;
      if (end_found[side]) inconsistent("a chain around an edge has two ends on one side");
      end_found[side] = true;
      if (side == 0) {
        set_apex(f / 3, u);
        link(g, tet, slot, t2_tet(f), kT2Slot[f % 3]);
      } else if (tf >= 0) {
        set_apex(ft / 3, u);
        link(g, tet, slot, t2_tet(ft), kT2Slot[ft % 3]);
      } else {
        g.n[tet][slot] = kHullFace;
      }
    };
    // A short chain (the usual case: two or three t12) is matched pair by pair, its
    // lower vertices in local arrays; a longer one through `pending` (linear).
    std::uint32_t tets[kShortChain];
    std::uint32_t verts[kShortChain][2];
    std::size_t count = 0;
    std::uint32_t t = chains.head[f];
    for (; t != kNone && count < kShortChain; t = chains.next[t - first_t12], ++count) {
      tets[count] = t;
      verts[count][0] = g.v[t][0];
      verts[count][1] = g.v[t][1];
    }
    if (t == kNone) {
      unsigned matched[kShortChain] = {};  // bit i: vertex i of the tet is linked
      for (std::size_t i = 1; i < count; ++i)
        for (std::size_t j = 0; j < i; ++j)
          for (int x = 0; x < 2; ++x)
            for (int y = 0; y < 2; ++y)
              if (verts[i][x] == verts[j][y]) {
                if ((matched[i] >> x & 1u) || (matched[j] >> y & 1u)) inconsistent("three tets share a face");
                matched[i] |= 1u << x;
                matched[j] |= 1u << y;
                link(g, tets[j], 1 - y, tets[i], 1 - x);  // face c d v_y, opposite v_{1-y}
              }
      for (std::size_t i = 0; i < count; ++i)
        for (int x = 0; x < 2; ++x)
          if (!(matched[i] >> x & 1u)) chain_end(tets[i], 1 - x, verts[i][x]);
    } else {
      chain_ends.clear();
      for (t = chains.head[f]; t != kNone; t = chains.next[t - first_t12]) {
        for (int i = 0; i < 2; ++i) {
          const std::uint32_t u = g.v[t][i];
          const int slot = 1 - i;  // face c d v_i, opposite v_{1-i}
          PendingFace& pf = pending[u];
          if (pf.edge != f) {
            pf = {f, t, slot, false};
            chain_ends.push_back(u);
          } else if (!pf.linked) {
            link(g, pf.tet, pf.slot, t, slot);
            pf.linked = true;
          } else {
            inconsistent("three tets share a face");
          }
        }
      }
      for (std::uint32_t u : chain_ends) {
        const PendingFace& x = pending[u];
        if (!x.linked) chain_end(x.tet, x.slot, u);
      }
    }
    if (!end_found[0] || !end_found[1]) inconsistent("a chain around an edge is not closed");
  }
  {  // Across each inner edge without t12 the two t2 share their apex: check it where
     // both are known, and spread it where one is; a region of such edges with no apex
     // yet (the upper plane within one lower cell) gets one by a greedy walk.
    std::vector<std::uint32_t> queue;
    for (std::uint32_t f : flat) {
      const std::uint32_t x = f / 3, y = static_cast<std::uint32_t>(upper.twin[f]) / 3;
      if (apex_upper[x] != kNone && apex_upper[y] != kNone) {
        if (apex_upper[x] != apex_upper[y]) inconsistent("a Voronoi edge without crossings joins two cells");
      } else if (apex_upper[x] != kNone) {
        queue.push_back(x);
      } else if (apex_upper[y] != kNone) {
        queue.push_back(y);
      }
    }
    for (std::uint32_t seed = 0;; ++seed) {
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::uint32_t t = queue[head];
        for (std::uint32_t e = 3 * t; e < 3 * t + 3; ++e) {
          const std::int32_t te = upper.twin[e];
          if (te < 0) continue;
          const std::uint32_t f = std::min(e, static_cast<std::uint32_t>(te));
          if (chains.head[f] != kNone) continue;
          const std::uint32_t u = static_cast<std::uint32_t>(te) / 3;
          if (apex_upper[u] == kNone) {
            apex_upper[u] = apex_upper[t];
            queue.push_back(u);
          } else if (apex_upper[u] != apex_upper[t]) {
            inconsistent("a Voronoi edge without crossings joins two cells");
          }
        }
      }
      queue.clear();
      while (seed < g.t2_count && apex_upper[seed] != kNone) ++seed;
      if (seed >= g.t2_count) break;
      apex_upper[seed] = nearest_site(upper, seed, lower, lower.corner[0]);
      queue.push_back(seed);
    }
    for (std::uint32_t t = 0; t < g.t2_count; ++t) g.v[g.t1_count + t][3] = apex_upper[t];
  }

  // One test at the end: the loop has no branch (and vectorizes). Each row is read as its
  // own four entries (indexing one std::array past its end would be undefined).
  int unlinked = 0;
  for (const std::array<std::int32_t, 4>& nb : g.n)
    unlinked |= int{nb[0] == kUnlinked} | int{nb[1] == kUnlinked} | int{nb[2] == kUnlinked} | int{nb[3] == kUnlinked};
  if (unlinked) inconsistent("a face has no neighbour");
}

}  // namespace strata::slab3d
