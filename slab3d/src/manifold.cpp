#include "manifold.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <numeric>
#ifdef STRATA_DEBUG_MANIFOLD
#include <cstdio>
#endif

#include "elimination.hpp"
#include "link_cycle.hpp"  // geom (internal): the fast vertex test

namespace strata::slab3d {
namespace {

constexpr std::int32_t kVoid = -1;
constexpr std::uint32_t kNone = 0xFFFFFFFFu;
/// A move that leaves more than this many vertices non-manifold is not followed by fixes.
constexpr std::size_t kDeepVertices = 6;
/// Phase 3 (chain_search) skips a vertex with more toggles than this, and stops after
/// this many rounds.
constexpr std::size_t kChainSearchToggles = 48;
constexpr int kChainSearchRounds = 3;
/// Phase 3's search: up to this many toggles per move, the best this many kept per level.
constexpr int kSearchDepth = 8;
constexpr std::size_t kBeamWidth = 32;
/// Phase 3 evaluates at most this many moves per repair (all vertices, all rounds): it
/// costs at most a few hundred milliseconds whatever the input.
constexpr std::size_t kSearchEvaluations = 4000;

struct Node {
  std::uint32_t slab = 0;
  std::uint32_t tet = 0;
  std::int32_t nb[3] = {kVoid, kVoid, kVoid};  // link neighbours (node index or kVoid)
  std::uint32_t edge[3][2] = {};                // link edge (global vertex ids) per neighbour
  bool kept = false;
  bool admissible = false;  // passes elimination (b): may be kept
};

/// One tet of one slab set to `keep`.
struct Toggle {
  std::uint32_t slab = 0;
  std::uint32_t tet = 0;
  std::uint8_t keep = 0;
};
using Move = std::vector<Toggle>;

struct UnionFind {
  std::vector<std::uint32_t> p;
  explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) p[std::max(a, b)] = std::min(a, b);
  }
};

class Repairer {
 public:
  // Cheap: the per-slab structures of the link tests (prepare()) are built on first use,
  // for the slabs around vertices the fast test (fast_verdicts) cannot clear; a repair that
  // finds nothing to do builds none of them.
  Repairer(const std::vector<PlaneMesh>& planes, std::vector<SlabWork>& slabs, bool audit,
           const std::vector<SlabOutput>* finished, const std::vector<std::uint8_t>* fast_ok)
      : planes_(planes), slabs_(slabs), finished_(finished), given_fast_ok_(fast_ok), audit_(audit) {
    offset_.assign(planes.size() + 1, 0);
    for (std::size_t i = 0; i < planes.size(); ++i)
      offset_[i + 1] = offset_[i] + static_cast<std::uint32_t>(planes[i].vertex_count());
    slot_of_.resize(slabs.size());
    mark_.resize(slabs.size());
    admissible_.resize(slabs.size());
    ready_.assign(slabs.size(), 0);
    result_.changed.assign(slabs.size(), 0);
  }

  ManifoldRepair run() {
#ifdef STRATA_DEBUG_MANIFOLD
    for (const SlabWork& w : slabs_) keep_after_c_.push_back(w.keep);
#endif
    const std::uint32_t total = offset_.back();
    if (given_fast_ok_ && given_fast_ok_->size() == total && finished_) {
      fast_ok_ = *given_fast_ok_;
      for (std::uint8_t ok : fast_ok_) result_.fast_vertices += ok;
      if (audit_) {  // the caller's verdicts are the repair's own
        const std::vector<std::uint8_t> given = std::move(fast_ok_);
        const std::size_t vertices = result_.fast_vertices;
        result_.fast_vertices = 0;
        fast_verdicts();
        for (std::uint32_t v = 0; v < total; ++v) result_.fast_mismatches += given[v] != fast_ok_[v];
        result_.fast_mismatches += vertices != result_.fast_vertices;
      }
    } else {
      fast_verdicts();
    }
    queued_.assign(total, 1);
    failed_.assign(total, 0);
    seed_ = 0;  // the queue starts as every vertex in order (seed_ .. total - 1), then queue_
    // Phase 1: single moves, to a fixed point. Phase 2 (deep_): the vertices still failing
    // may also take a move followed by fixes at the vertices it breaks (try_move). The
    // phases keep phase 1's result where phase 2 finds nothing better.
    std::vector<std::vector<std::uint8_t>> saved_keep;
    std::vector<std::uint8_t> saved_failed;
    ManifoldRepair saved_result;
    for (int phase = 0; phase < 2; ++phase) {
      deep_ = phase == 1;
      if (deep_) {
        if (std::find(failed_.begin(), failed_.end(), 1) == failed_.end() && uncovered_count() == 0) break;
        for (const SlabWork& w : slabs_) saved_keep.push_back(w.keep);
        saved_failed = failed_;
        saved_result = result_;
        for (std::uint32_t v = 0; v < total; ++v)
          if (failed_[v] && !queued_[v]) {
            queued_[v] = 1;
            queue_.push_back(v);
          }
      }
      settle();
      // Phase 2 is kept only if it leaves no defect: otherwise phase 1's result stands
      // (its defects are the ones the Steiner points and section copies are made for).
      if (deep_ && (std::find(failed_.begin(), failed_.end(), 1) != failed_.end() || uncovered_count() > 0)) {
        for (std::size_t k = 0; k < slabs_.size(); ++k) slabs_[k].keep = std::move(saved_keep[k]);
        failed_ = std::move(saved_failed);
        result_ = saved_result;
      }
    }
    chain_search();
    for (std::uint8_t f : failed_) result_.unrepaired_vertices += f;
    result_.steiner.assign(planes_.size(), {});
    result_.copy_above.assign(planes_.size(), 0);
    result_.copy_below.assign(planes_.size(), 0);
    for (std::uint32_t v = 0; v < failed_.size(); ++v) {
      if (!failed_[v]) continue;
      // A vertex with kept tets on one side only (a cap there): a Steiner point would
      // only move the defect to the new point; a copy of the plane on the kept side
      // puts solid on both sides of it. Else: Steiner points under its notches.
      gather(v);
      const std::uint32_t i = plane_of(v);
      bool below = false, above = false;
      for (const Node& node : nodes_) {
        if (!node.kept) continue;
        (node.slab == i ? above : below) = true;
      }
      if (above && !below && i + 1 < planes_.size()) result_.copy_above[i] = 1;
      else if (below && !above && i >= 1) result_.copy_below[i] = 1;
      else {
        const std::size_t before = result_.steiner[i].size();
        propose_steiner(v);
        if (result_.steiner[i].size() == before) propose_slit_split(v);  // no hole to move
      }
      propose_cone_copies(v);
      propose_hole_copies(v);
    }
    propose_cover_copies();
#ifdef STRATA_DEBUG_MANIFOLD
    for (std::uint32_t v = 0; v < failed_.size(); ++v)
        if (failed_[v]) dump(v);
#endif
    return result_;
  }

 private:
  // Slab s's node slots for gather() and which of its tets pass elimination (b).
  void prepare(std::uint32_t s) {
    if (ready_[s]) return;
    ready_[s] = 1;
    const SlabTets& g = tets(s);
    if (g.size() == 0) return;
    slot_of_[s].assign(g.size(), -1);
    mark_[s].assign(g.size(), 0);
    if (slabs_[s].admissible.size() == g.size()) admissible_[s] = slabs_[s].admissible;
    else remove_outside(planes_[s], planes_[s + 1], g, admissible_[s]);  // passes (b)
  }

  // The tets of slab s holding its vertex y (global vertex v; side 0: s = plane(v) - 1,
  // side 1: s = plane(v)), in increasing order. Found by a walk from a tet holding y
  // across the faces through y: the tets of the slab triangulate the convex hull of its
  // two planes' points and y lies on its boundary (in a plane), so the tets around y are
  // connected across faces through y (their link is a disk); and y, a corner of a
  // triangle of its plane (every point of a plane with triangles is one), lies in that
  // triangle's t1 (lower plane: tet = triangle) or t2 (upper plane: t1_count + triangle).
  // Computed once per vertex and side; the audit checks it against a full incidence.
  std::pair<const std::uint32_t*, const std::uint32_t*> star(std::uint32_t v, int side, std::uint32_t s,
                                                              std::uint32_t y) {
    std::array<std::uint32_t, 2>& r = star_range(2 * std::uint64_t{v} + static_cast<std::uint64_t>(side));
    if (r[0] == kNone) {
      prepare(s);
      const SlabTets& g = tets(s);
      const std::uint32_t lv = g.lower_vertices;
      const std::uint32_t first = y < lv ? planes_[s].out_edge[y] / 3 : g.t1_count + planes_[s + 1].out_edge[y - lv] / 3;
      std::vector<std::uint32_t>& mark = mark_[s];
      const std::uint32_t stamp = ++stamp_;
      r[0] = static_cast<std::uint32_t>(star_pool_.size());
      star_pool_.push_back(first);
      mark[first] = stamp;
      for (std::size_t head = r[0]; head < star_pool_.size(); ++head) {
        const std::uint32_t u = star_pool_[head];
        for (int k = 0; k < 4; ++k) {
          const std::int32_t nb = g.n[u][k];
          if (g.v[u][k] == y || nb < 0 || mark[static_cast<std::uint32_t>(nb)] == stamp) continue;
          mark[static_cast<std::uint32_t>(nb)] = stamp;
          star_pool_.push_back(static_cast<std::uint32_t>(nb));
        }
      }
      r[1] = static_cast<std::uint32_t>(star_pool_.size());
      std::sort(star_pool_.begin() + r[0], star_pool_.end());
      if (audit_) audit_star(s, y, r);
    }
    return {star_pool_.data() + r[0], star_pool_.data() + r[1]};
  }

  static constexpr std::uint64_t kNoKey = ~std::uint64_t{0};
  struct StarSlot {
    std::uint64_t key;                   // 2 * vertex + side, or kNoKey
    std::array<std::uint32_t, 2> range;  // star() range in star_pool_
  };
  // star()'s range of (vertex v, side) under key 2v + side, {kNone, 0} when new. Open
  // addressing, kept at most half full: the repair looks at the stars of the few vertices
  // the fast test does not clear, so a table over every vertex would be mostly untouched
  // (fresh memory: 16 bytes per vertex). The reference stays valid until the next call.
  std::array<std::uint32_t, 2>& star_range(std::uint64_t key) {
    if (2 * (star_used_ + 1) > star_slots_.size()) {
      std::vector<StarSlot> old = std::move(star_slots_);
      star_slots_.assign(old.empty() ? 64 : 2 * old.size(), StarSlot{kNoKey, {kNone, 0}});
      for (const StarSlot& slot : old)
        if (slot.key != kNoKey) star_slot(slot.key) = slot;
    }
    StarSlot& slot = star_slot(key);
    if (slot.key == kNoKey) {
      slot.key = key;
      ++star_used_;
    }
    return slot.range;
  }
  StarSlot& star_slot(std::uint64_t key) {
    const std::size_t mask = star_slots_.size() - 1;
    std::size_t i = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & mask;
    while (star_slots_[i].key != kNoKey && star_slots_[i].key != key) i = (i + 1) & mask;
    return star_slots_[i];
  }

  // The audit of star(): the tets of slab s holding y, from the slab's vertex-to-tets
  // incidence, built by one pass over its tets (on the first audit in the slab; it
  // lists each vertex's tets in increasing order, as star() sorts them).
  void audit_star(std::uint32_t s, std::uint32_t y, const std::array<std::uint32_t, 2>& r) {
    const SlabTets& g = tets(s);
    if (audit_start_.size() != slabs_.size()) {
      audit_start_.resize(slabs_.size());
      audit_tets_.resize(slabs_.size());
    }
    std::vector<std::uint32_t>& start = audit_start_[s];
    std::vector<std::uint32_t>& tets = audit_tets_[s];
    if (start.empty()) {
      const std::size_t vertices = planes_[s].vertex_count() + planes_[s + 1].vertex_count();
      start.assign(vertices + 1, 0);
      for (const auto& tv : g.v)
        for (std::uint32_t x : tv) ++start[x + 1];
      for (std::size_t x = 0; x < vertices; ++x) start[x + 1] += start[x];
      tets.resize(start[vertices]);
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::uint32_t t = 0; t < g.size(); ++t)
        for (std::uint32_t x : g.v[t]) tets[fill[x]++] = t;
    }
    const std::uint32_t from = start[y], to = start[y + 1];
    const bool same = to - from == r[1] - r[0] &&
                      std::equal(tets.begin() + from, tets.begin() + to, star_pool_.begin() + r[0]);
    if (!same) ++result_.fast_mismatches;
  }

  // The bounding box of each plane's points (propose_steiner), on first use.
  void prepare_boxes() {
    if (!lo_.empty()) return;
    lo_.assign(planes_.size(), {0, 0});
    hi_.assign(planes_.size(), {0, 0});
    for (std::size_t i = 0; i < planes_.size(); ++i) {
      if (planes_[i].points.empty()) continue;
      lo_[i] = hi_[i] = planes_[i].points[0];
      for (const geom::Point2& q : planes_[i].points) {
        lo_[i] = {std::min(lo_[i].x, q.x), std::min(lo_[i].y, q.y)};
        hi_[i] = {std::max(hi_[i].x, q.x), std::max(hi_[i].y, q.y)};
      }
    }
  }

  // The fast vertex test. quick_manifold(v) collects the boundary edges of v's kept link:
  // per kept tet t around v and face f of t through v whose other side is not kept (a tet
  // not kept, the hull, or a plane face whose twin is missing or not kept), the edge of
  // f's two other vertices; v is manifold iff those edges (as unordered pairs) are none or
  // one simple cycle in which every link vertex has exactly two of them. Every such face f
  // is a face of the surface, and it holds three vertices; one pass over the surface
  // faces of all slabs therefore collects, for every vertex at once, the same edges --
  // each directed as the outward face (p, q, r) orders them: q -> r at p, r -> p at q,
  // p -> q at r. The faces: per slab, those of its kept tets not in a plane whose other
  // side is not kept (finished_[s].faces when given, made from the same keep, else found
  // here), and per plane, the triangles whose t1 or t2, not both, is kept.
  // fast_ok_[v] = 1 when v has no such edge, or when they form one directed cycle
  // (geom::detail::edges_form_one_directed_cycle, which proves it): through distinct
  // vertices, each the tail of one and the head of one, i.e. exactly two edges at every
  // link vertex and one cycle -- what quick_manifold() accepts. So fast_ok_[v] = 1 implies
  // quick_manifold(v); fast_ok_[v] = 0 decides nothing (the full test runs). Outward
  // faces orient the boundary of a region of the link sphere consistently, so every
  // vertex with a disk (or empty, or full) kept link passes, unless it has more than
  // kFastEdges edges. Vertices are decided plane by plane: plane i's edges come from
  // slabs i - 1 and i and plane i's faces, held in two buffers that alternate.
  static constexpr std::uint32_t kFastEdges = 16;
  void fast_verdicts() {
    const std::uint32_t planes = static_cast<std::uint32_t>(planes_.size());
    fast_ok_.assign(offset_.back(), 0);
    std::vector<std::uint8_t> count[2];
    std::vector<std::array<std::uint32_t, 2>> edges[2];
    auto reset = [&](int b, std::uint32_t i) {
      count[b].assign(planes_[i].vertex_count(), 0);
      edges[b].resize(planes_[i].vertex_count() * std::size_t{kFastEdges});
    };
    int cur = 0;
    // Face (global ids) of planes i (buffer cur) and i + 1 (the other buffer).
    std::uint32_t split = 0, lower_offset = 0, upper_offset = 0;
    auto add_face = [&](const std::array<std::uint32_t, 3>& id) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t y = id[k];
        const int b = y < split ? cur : 1 - cur;
        const std::uint32_t x = y - (y < split ? lower_offset : upper_offset);
        std::uint8_t& c = count[b][x];
        if (c < kFastEdges) edges[b][x * std::size_t{kFastEdges} + c] = {id[(k + 1) % 3], id[(k + 2) % 3]};
        if (c <= kFastEdges) ++c;  // kFastEdges + 1: too many, undecided
      }
    };
    if (planes > 0) reset(cur, 0);
    for (std::uint32_t i = 0; i < planes; ++i) {
      if (i + 1 < planes) reset(1 - cur, i + 1);
      split = offset_[i + 1];
      lower_offset = offset_[i];
      upper_offset = offset_[i + 1];
      if (has(i)) {  // slab i: faces of plane i (lower) and plane i + 1 (upper) vertices
        if (finished_) {
          for (const std::array<std::uint32_t, 3>& f : (*finished_)[i].faces) add_face(f);
        } else {
          for_each_surface_face(tets(i), slabs_[i].keep, lower_offset, upper_offset, add_face);
        }
      }
      // Plane i's triangles kept from one side only (a t1 faces down, a t2 up; a t1 / t2
      // whose twin slab is missing counts as kept from one side).
      const PlaneMesh& p = planes_[i];
      const std::uint32_t triangles = static_cast<std::uint32_t>(p.triangle_count());
      const bool above = has(i), below = i >= 1 && has(i - 1);
      if (above || below) {
        const std::uint8_t* up = above ? slabs_[i].keep.data() : nullptr;
        const std::uint8_t* down = below ? slabs_[i - 1].keep.data() + slabs_[i - 1].g.t1_count : nullptr;
        for (std::uint32_t t = 0; t < triangles; ++t) {
          const bool a = up && up[t], b = down && down[t];
          if (a == b) continue;
          const std::uint32_t* c = &p.corner[3 * t];
          const std::uint32_t o = offset_[i];
          if (a) add_face({o + c[0], o + c[2], o + c[1]});
          else add_face({o + c[0], o + c[1], o + c[2]});
        }
      }
      const std::uint32_t nv = static_cast<std::uint32_t>(planes_[i].vertex_count());
      for (std::uint32_t x = 0; x < nv; ++x) {
        const std::uint32_t c = count[cur][x];
        if (c > kFastEdges) continue;
        const bool ok = c == 0 || geom::detail::edges_form_one_directed_cycle(&edges[cur][x * std::size_t{kFastEdges}], c);
        fast_ok_[offset_[i] + x] = ok ? 1 : 0;
        result_.fast_vertices += ok ? 1 : 0;
      }
      cur = 1 - cur;
    }
  }

  // quick_manifold(v), answered by the fast test while it holds (fast_ok_[v]: no tet
  // around v has changed since fast_verdicts(); apply() clears it). Same result and, on
  // true, the same side effect (pinch_ = kNone). With audit_, every fast answer is
  // checked against the full test.
  bool manifold_at(std::uint32_t v) {
    if (!fast_ok_[v]) return quick_manifold(v);
    ++result_.fast_decisions;
    if (audit_ && !quick_manifold(v)) ++result_.fast_mismatches;
    pinch_ = kNone;
    return true;
  }

  std::uint32_t global(std::uint32_t s, std::uint32_t y) const {
    const std::uint32_t lv = slabs_[s].g.lower_vertices;
    return y < lv ? offset_[s] + y : offset_[s + 1] + (y - lv);
  }
  bool has(std::size_t s) const { return s < slabs_.size() && !slabs_[s].keep.empty(); }
  // Slab s's tets. build_solid keeps only their counts (drop_tets): they are built again
  // here (build_graph is deterministic: the same tets), for the slabs the repair examines.
  // (slabs_ is a reference: the lazy load is allowed in const members.)
  const SlabTets& tets(std::size_t s) const {
    SlabWork& w = slabs_[s];
    if (!tets_loaded(w)) w.g = build_graph(planes_[s], planes_[s + 1]);
    return w.g;
  }
  std::uint32_t plane_of(std::uint32_t v) const {
    return static_cast<std::uint32_t>(std::upper_bound(offset_.begin(), offset_.end(), v) - offset_.begin()) - 1;
  }

  bool admissible(std::uint32_t s, std::uint32_t t) {
    prepare(s);
    return admissible_[s][t] != 0;
  }

  // The tet of the adjacent slab across the plane facet of a t1 / t2 (kNone: none).
  std::pair<std::uint32_t, std::uint32_t> twin(std::uint32_t s, std::uint32_t t) const {
    const SlabTets& g = slabs_[s].g;
    if (t < g.t1_count) {
      if (s >= 1 && has(s - 1)) return {s - 1, slabs_[s - 1].g.t1_count + t};
    } else if (t < g.first_t12()) {
      if (has(s + 1)) return {s + 1, t - g.t1_count};
    }
    return {kNone, kNone};
  }
  bool twin_kept(std::uint32_t s, std::uint32_t t) const {
    const auto w = twin(s, t);
    return w.first != kNone && slabs_[w.first].keep[w.second] != 0;
  }
  bool is_facet_tet(std::uint32_t s, std::uint32_t t) const { return t < slabs_[s].g.first_t12(); }

  // The region triangle (plane, triangle) of a t1 / t2, and whether it is covered.
  std::pair<std::uint32_t, std::uint32_t> facet_triangle(std::uint32_t s, std::uint32_t t) const {
    const SlabTets& g = slabs_[s].g;
    return t < g.t1_count ? std::make_pair(s, t) : std::make_pair(s + 1, t - g.t1_count);
  }
  bool covered(std::uint32_t plane, std::uint32_t tri) const {
    if (has(plane) && slabs_[plane].keep[tri]) return true;
    return plane >= 1 && has(plane - 1) && slabs_[plane - 1].keep[slabs_[plane - 1].g.t1_count + tri];
  }

  // A slab not prepared has no node in nodes_ (gather prepares the slabs it takes nodes from).
  std::int32_t lookup(std::uint32_t s, std::uint32_t t) const { return ready_[s] ? slot_of_[s][t] : -1; }

  // Builds nodes_ = the tets around global vertex v with their link adjacency.
  void gather(std::uint32_t v) {
    for (const Node& n : nodes_) slot_of_[n.slab][n.tet] = -1;
    nodes_.clear();
    const std::uint32_t i = plane_of(v);
    const std::uint32_t x = v - offset_[i];
    std::uint32_t sv[2] = {0, 0};  // v's slab vertex id in slab i-1, i
    for (int side = 0; side < 2; ++side) {
      if (side == 0 && i == 0) continue;
      const std::uint32_t s = side == 0 ? i - 1 : i;
      if (!has(s)) continue;
      sv[side] = side == 0 ? slabs_[s].g.lower_vertices + x : x;
      const auto tets = star(v, side, s, sv[side]);
      for (const std::uint32_t* k = tets.first; k != tets.second; ++k) {
        Node n;
        n.slab = s;
        n.tet = *k;
        slot_of_[s][n.tet] = static_cast<std::int32_t>(nodes_.size());
        nodes_.push_back(n);
      }
    }
    for (Node& n : nodes_) {
      const SlabTets& g = tets(n.slab);
      n.kept = slabs_[n.slab].keep[n.tet] != 0;
      n.admissible = admissible(n.slab, n.tet);
      const std::uint32_t me = n.slab + 1 == i ? sv[0] : sv[1];
      const auto& tv = g.v[n.tet];
      int kv = 0;
      while (tv[kv] != me) ++kv;
      int e = 0;
      for (int k = 0; k < 4; ++k) {
        if (k == kv) continue;
        std::uint32_t a[2];
        int m = 0;
        for (int q = 0; q < 4; ++q)
          if (q != k && q != kv) a[m++] = global(n.slab, tv[q]);
        n.edge[e][0] = a[0];
        n.edge[e][1] = a[1];
        const std::int32_t nb = g.n[n.tet][k];
        std::int32_t link = kVoid;
        if (nb >= 0) {
          link = lookup(n.slab, static_cast<std::uint32_t>(nb));
        } else if (nb == kPlaneFace) {
          const auto w = twin(n.slab, n.tet);
          if (w.first != kNone) link = lookup(w.first, w.second);
        }
        n.nb[e++] = link;
      }
    }
  }

  bool bad(std::uint32_t u) { return !manifold_at(u); }

  // The front of the queue: the vertices not yet seeded, in order, then queue_.
  bool pop(std::uint32_t& v) {
    if (seed_ < failed_.size()) {
      v = seed_++;
      return true;
    }
    if (queue_.empty()) return false;
    v = queue_.front();
    queue_.pop_front();
    return true;
  }

  // Phase 1's loop: each queued vertex takes the first of its moves that helps, then the
  // cover pass; until nothing is queued.
  void settle() {
    for (;;) {
      for (std::uint32_t v; pop(v);) {
        queued_[v] = 0;
        if (manifold_at(v)) {
          failed_[v] = 0;
          continue;
        }
        gather(v);
        manifold();  // sets pinch_ for vertex_moves()
        const std::vector<Move> moves = vertex_moves();
        bool done = false;
        for (const Move& m : moves)
          if (try_move(m)) {
            done = true;
            break;
          }
        failed_[v] = done ? 0 : 1;
        if (done && !queued_[v]) {  // look again: one repair may leave a second defect at v
          queued_[v] = 1;
          queue_.push_back(v);
        }
      }
      cover_pass();
      if (seed_ == failed_.size() && queue_.empty()) break;
    }
  }

  // The toggles chain_search may make at vertex u: its kept tets that may leave without
  // uncovering a region triangle, removed; its admissible tets not kept, added. A kept
  // t1 / t2 whose twin is not kept may also be swapped for its twin.
  std::vector<Move> toggles_at(std::uint32_t u) {
    gather(u);
    std::vector<Move> options;
    for (const Node& node : nodes_) {
      if (!node.kept) {
        if (node.admissible) options.push_back(Move{set(node, true)});
      } else if (leavable(node, true)) {
        Move m;
        add_removal(m, node);
        options.push_back(std::move(m));
      }
    }
    return options;
  }

  // Phase 3, for the vertices still failing: chains of toggles (toggles_at), the first
  // at the vertex, each next one at a vertex the chain leaves non-manifold, judged like
  // any move; the best strictly improving chain is applied and phase 1 runs again. Rare
  // (a few vertices per thousand inputs), and bounded: kSearchEvaluations chains per
  // repair, and a vertex with more than kChainSearchToggles toggles is skipped.
  void chain_search() {
    deep_ = false;
    for (int round = 0; round < kChainSearchRounds; ++round) {
      bool applied = false;
      for (std::uint32_t v = 0; v < failed_.size(); ++v) {
        if (!failed_[v]) continue;
        if (manifold_at(v)) {
          failed_[v] = 0;
          continue;
        }
        // Beam search: level k extends each of the best kBeamWidth moves of level k-1 by
        // one toggle at a vertex it leaves non-manifold (at level 1: v).
        struct Candidate {
          Move move;
          long d;
          std::vector<std::uint32_t> bad_after;
        };
        std::vector<Candidate> beam{{Move{}, 0, {v}}};
        long best = 0;
        Move best_move;
        for (int level = 0; level < kSearchDepth && best == 0 && !beam.empty(); ++level) {
          std::vector<Candidate> next;
          for (const Candidate& c : beam) {
            if (c.bad_after.size() > kDeepVertices) continue;
            // The extensions, as toggles_at() sees the state before the chain.
            std::vector<Move> options;
            for (std::uint32_t u : c.bad_after) {
              std::vector<Move> at = toggles_at(u);
              if (at.size() > kChainSearchToggles) continue;
              for (Move& o : at) {
                bool repeat = false;  // a tet toggled twice undoes itself
                for (const Toggle& t : c.move) repeat = repeat || (t.slab == o[0].slab && t.tet == o[0].tet);
                if (!repeat) options.push_back(std::move(o));
              }
            }
            // The chain is applied once; each extension is judged by what it changes on
            // top of it (the two changes add up: each counts from the state it starts in).
            Transaction xc;
            apply(xc, c.move);
            long dv_c = 0, du_c = 0;
            delta_parts(xc, dv_c, du_c);
            for (const Move& o : options) {
              if (search_budget_ == 0) break;
              --search_budget_;
              Transaction y;
              apply(y, o);
              long dv = 0, du = 0;
              delta_parts(y, dv, du);
              rollback(y);
              dv += dv_c;
              du += du_c;
              Move m = c.move;
              m.insert(m.end(), o.begin(), o.end());
              Candidate e{std::move(m), du > 0 ? 1 : dv + du, {}};
              if (e.d < best) {
                best = e.d;
                best_move = e.move;
              }
              next.push_back(std::move(e));
            }
            rollback(xc);
          }
          std::stable_sort(next.begin(), next.end(), [](const Candidate& l, const Candidate& r) { return l.d < r.d; });
          if (next.size() > kBeamWidth) next.resize(kBeamWidth);
          for (Candidate& e : next) {  // where the survivors leave the surface non-manifold
            Transaction x;
            apply(x, e.move);
            for (const auto& w : x.vertices)
              if (bad(w.first)) e.bad_after.push_back(w.first);
            rollback(x);
          }
          beam = std::move(next);
        }
        if (best < 0 && try_move(best_move)) applied = true;
      }
      if (!applied) break;
      settle();
    }
  }

  // manifold() for vertex v without building its link: the boundary edges of the kept
  // link straight from the tets' neighbour arrays (a face containing v separates two
  // tets around v, or lies on the hull or in a plane: then the twin across the plane).
  // The same answer as gather(v) + manifold(), at a fraction of the cost.
  bool quick_manifold(std::uint32_t v) {
    const std::uint32_t i = plane_of(v);
    const std::uint32_t x = v - offset_[i];
    boundary_.clear();
    for (int side = 0; side < 2; ++side) {
      if (side == 0 && i == 0) continue;
      const std::uint32_t s = side == 0 ? i - 1 : i;
      if (!has(s)) continue;
      const SlabTets& g = tets(s);
      const std::vector<std::uint8_t>& keep = slabs_[s].keep;
      const std::uint32_t me = side == 0 ? g.lower_vertices + x : x;
      const auto tets = star(v, side, s, me);
      for (const std::uint32_t* k = tets.first; k != tets.second; ++k) {
        const std::uint32_t t = *k;
        if (!keep[t]) continue;
        const auto& tv = g.v[t];
        int kv = 0;
        while (tv[kv] != me) ++kv;
        for (int f = 0; f < 4; ++f) {
          if (f == kv) continue;
          const std::int32_t nb = g.n[t][f];
          bool other = false;
          if (nb >= 0) {
            other = keep[static_cast<std::uint32_t>(nb)] != 0;
          } else if (nb == kPlaneFace) {
            const auto w = twin(s, t);
            other = w.first != kNone && slabs_[w.first].keep[w.second] != 0;
          }
          if (other) continue;
          std::uint32_t a[2];
          int m = 0;
          for (int q = 0; q < 4; ++q)
            if (q != f && q != kv) a[m++] = global(s, tv[q]);
          boundary_.push_back({a[0], a[1]});
        }
      }
    }
    return boundary_is_one_cycle();
  }

  // Whether boundary_ (edges of the link) is empty or one simple cycle; sets pinch_ to a
  // link vertex with more than two boundary edges, if any.
  bool boundary_is_one_cycle() {
    pinch_ = kNone;
    if (boundary_.empty()) return true;
    ends_.clear();
    for (const auto& b : boundary_) {
      ends_.push_back(b[0]);
      ends_.push_back(b[1]);
    }
    std::sort(ends_.begin(), ends_.end());
    for (std::size_t k = 0; k < ends_.size();) {
      std::size_t m = k;
      while (m < ends_.size() && ends_[m] == ends_[k]) ++m;
      if (m - k != 2 && pinch_ == kNone) pinch_ = ends_[k];
      k = m;
    }
    if (pinch_ != kNone) return false;
    // Every link vertex has two boundary edges: the edges form disjoint cycles; one
    // cycle iff following it from the first edge meets them all. Links are small, so
    // the scan for the next edge is cheaper than a union-find; large ones use it.
    const std::size_t k = boundary_.size();
    if (k <= 64) {
      std::uint64_t used = 1;
      std::uint32_t at = boundary_[0][1];
      std::size_t length = 1;
      for (std::size_t prev = 0;;) {
        std::size_t next = k;
        for (std::size_t j = 0; j < k; ++j)
          if (j != prev && !((used >> j) & 1u) && (boundary_[j][0] == at || boundary_[j][1] == at)) {
            next = j;
            break;
          }
        if (next == k) break;  // back at the first edge
        used |= std::uint64_t{1} << next;
        ++length;
        at = boundary_[next][0] == at ? boundary_[next][1] : boundary_[next][0];
        prev = next;
      }
      return length == k;
    }
    ends_.erase(std::unique(ends_.begin(), ends_.end()), ends_.end());
    UnionFind uf(ends_.size());
    auto id = [&](std::uint32_t a) {
      return static_cast<std::uint32_t>(std::lower_bound(ends_.begin(), ends_.end(), a) - ends_.begin());
    };
    for (const auto& b : boundary_) uf.unite(id(b[0]), id(b[1]));
    for (std::uint32_t k = 0; k < ends_.size(); ++k)
      if (uf.find(k) != 0) return false;  // several cycles
    return true;
  }

  // Components of the complement of the kept link (node nodes_.size() stands for the
  // void: the hull side and missing slabs), and of the kept link itself.
  UnionFind complement_components() const {
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    UnionFind cu(n + 1);
    for (std::uint32_t j = 0; j < n; ++j) {
      if (nodes_[j].kept) continue;
      for (std::int32_t nb : nodes_[j].nb) {
        if (nb == kVoid) cu.unite(j, n);
        else if (!nodes_[static_cast<std::size_t>(nb)].kept) cu.unite(j, static_cast<std::uint32_t>(nb));
      }
    }
    return cu;
  }
  UnionFind kept_components() const {
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    UnionFind ku(n);
    for (std::uint32_t j = 0; j < n; ++j) {
      if (!nodes_[j].kept) continue;
      for (std::int32_t nb : nodes_[j].nb)
        if (kept(nb)) ku.unite(j, static_cast<std::uint32_t>(nb));
    }
    return ku;
  }

  bool kept(std::int32_t j) const { return j != kVoid && nodes_[static_cast<std::size_t>(j)].kept; }

  // Whether the boundary edges of the kept link form one simple cycle (or none). Sets
  // pinch_ to a link vertex with more than two boundary edges, if any.
  bool manifold() {
    boundary_.clear();
    for (const Node& n : nodes_) {
      if (!n.kept) continue;
      for (int e = 0; e < 3; ++e)
        if (!kept(n.nb[e])) boundary_.push_back({n.edge[e][0], n.edge[e][1]});
    }
    return boundary_is_one_cycle();
  }

  // A tentative change: the previous value of every tet it set, and the state before it
  // of every vertex and facet triangle those tets touch (recorded at the first touch, so
  // it is the state before the whole transaction).
  struct Transaction {
    std::vector<Toggle> undo;
    std::vector<std::pair<std::uint32_t, std::uint8_t>> vertices;  // vertex, was bad
    std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::uint8_t>> triangles;  // was uncovered
  };

  std::size_t uncovered_count() const {
    std::size_t c = 0;
    for (std::uint32_t i = 0; i < planes_.size(); ++i)
      for (std::uint32_t t = 0; t < planes_[i].triangle_count(); ++t) c += uncovered({i, t}) ? 1 : 0;
    return c;
  }

  bool uncovered(const std::pair<std::uint32_t, std::uint32_t>& tr) const {
    return planes_[tr.first].inside[tr.second] && !covered(tr.first, tr.second);
  }

  void apply(Transaction& x, const Move& m) {
    for (const Toggle& t : m) {
      std::uint8_t& k = slabs_[t.slab].keep[t.tet];
      if (k == t.keep) continue;
      for (std::uint32_t y : tets(t.slab).v[t.tet]) {
        const std::uint32_t u = global(t.slab, y);
        bool seen = false;
        for (const auto& e : x.vertices) seen = seen || e.first == u;
        if (!seen) x.vertices.push_back({u, static_cast<std::uint8_t>(bad(u) ? 1 : 0)});
        fast_ok_[u] = 0;  // the link of u changes: the fast verdict no longer holds
      }
      if (is_facet_tet(t.slab, t.tet)) {
        const auto tr = facet_triangle(t.slab, t.tet);
        bool seen = false;
        for (const auto& e : x.triangles) seen = seen || e.first == tr;
        if (!seen) x.triangles.push_back({tr, static_cast<std::uint8_t>(uncovered(tr) ? 1 : 0)});
      }
      x.undo.push_back({t.slab, t.tet, k});
      k = t.keep;
    }
  }

  void rollback(Transaction& x, std::size_t to = 0) {
    while (x.undo.size() > to) {
      const Toggle& t = x.undo.back();
      slabs_[t.slab].keep[t.tet] = t.keep;
      x.undo.pop_back();
    }
  }

  // (defects after) - (defects before) over everything the transaction touched.
  // The change in (non-manifold vertices + uncovered region triangles) over everything
  // the transaction touched, or a positive number if it uncovers a region triangle more
  // than it covers: a move never trades slice consistency for manifoldness (a vertex left
  // non-manifold can still get a section copy).
  long delta(const Transaction& x) {
    long dv = 0, du = 0;
    delta_parts(x, dv, du);
    return du > 0 ? 1 : dv + du;
  }
  // The change in non-manifold vertices (dv) and in uncovered region triangles (du).
  void delta_parts(const Transaction& x, long& dv, long& du) {
    dv = du = 0;
    for (const auto& e : x.vertices) dv += (bad(e.first) ? 1 : 0) - e.second;
    for (const auto& e : x.triangles) du += (uncovered(e.first) ? 1 : 0) - e.second;
  }

  // Applies m if it strictly lowers (non-manifold vertices + uncovered region triangles),
  // without uncovering any, over everything it changes (the vertices of its tets, their facets). If it does not,
  // one level deeper: at each vertex the move left non-manifold, the first of that
  // vertex's own moves that makes it manifold is added, and the whole is judged again.
  bool try_move(const Move& m) {
    if (m.empty()) return false;
    Transaction x;
    apply(x, m);
    if (x.undo.empty()) return false;
    long d = delta(x);
    if (d >= 0 && deep_) {
      std::vector<std::uint32_t> now_bad;
      for (const auto& e : x.vertices)
        if (bad(e.first)) now_bad.push_back(e.first);
      if (now_bad.size() <= kDeepVertices) {
        for (std::uint32_t u : now_bad) {
          gather(u);
          if (manifold()) continue;  // fixed by an earlier fix
          const std::vector<Move> fixes = vertex_moves();
          for (const Move& f : fixes) {
            const std::size_t mark = x.undo.size();
            apply(x, f);
            if (!bad(u)) break;
            rollback(x, mark);
          }
        }
        d = delta(x);
      }
    }
#ifdef STRATA_DEBUG_MANIFOLD
    std::fprintf(stderr, "move of %zu tets (%zu with fixes): delta %ld\n", m.size(), x.undo.size(), d);
#endif
    if (d >= 0) {
      rollback(x);
      return false;
    }
    for (const Toggle& t : x.undo) {
      (t.keep ? result_.removed_tets : result_.added_tets) += 1;
      result_.changed[t.slab] = 1;
    }
    for (const auto& e : x.vertices) {
      const std::uint32_t u = e.first;
      failed_[u] = 0;
      if (!queued_[u]) {
        queued_[u] = 1;
        queue_.push_back(u);
      }
    }
    return true;
  }

  Toggle set(const Node& n, bool keep) const { return {n.slab, n.tet, static_cast<std::uint8_t>(keep ? 1 : 0)}; }

  // A kept node may leave the link without uncovering a region triangle (a t12, or a
  // t1 / t2 whose facet the other side covers); with `swap`, also a t1 / t2 whose
  // triangle is then covered from the other side instead.
  bool leavable(const Node& n, bool swap) {
    if (!is_facet_tet(n.slab, n.tet) || twin_kept(n.slab, n.tet)) return true;
    const auto w = twin(n.slab, n.tet);
    return swap && w.first != kNone && admissible(w.first, w.second);  // the twin's apex in the region
  }
  void add_removal(Move& m, const Node& n) {
    m.push_back(set(n, false));
    if (is_facet_tet(n.slab, n.tet) && !twin_kept(n.slab, n.tet)) {
      const auto w = twin(n.slab, n.tet);
      if (w.first != kNone) m.push_back({w.first, w.second, 1});
    }
  }

  // Candidate moves at the current (non-manifold) vertex, most conservative first.
  std::vector<Move> vertex_moves() {
    std::vector<Move> moves;
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    const std::uint32_t void_node = n;
    // Components of the complement (VOID, node n, stands for the hull side / no slab).
    UnionFind cu = complement_components();
    bool void_used = false;
    for (std::uint32_t j = 0; j < n; ++j)
      for (std::int32_t nb : nodes_[j].nb) void_used = void_used || nb == kVoid;
    std::vector<std::uint32_t> comps;
    if (void_used) comps.push_back(cu.find(void_node));
    for (std::uint32_t j = 0; j < n; ++j)
      if (!nodes_[j].kept) comps.push_back(cu.find(j));
    std::sort(comps.begin(), comps.end());
    comps.erase(std::unique(comps.begin(), comps.end()), comps.end());
    const std::uint32_t void_comp = void_used ? cu.find(void_node) : kNone;
    // Components of the kept link.
    UnionFind ku = kept_components();
    std::vector<std::uint32_t> kcomps;
    for (std::uint32_t j = 0; j < n; ++j)
      if (nodes_[j].kept) kcomps.push_back(ku.find(j));
    std::sort(kcomps.begin(), kcomps.end());
    kcomps.erase(std::unique(kcomps.begin(), kcomps.end()), kcomps.end());

    if (comps.size() >= 2) {
      // A hole in the kept link: cut a channel to another complement component through
      // kept nodes, or fill the hole with admissible tets.
      std::uint32_t a = kNone;
      for (std::uint32_t c : comps)
        if (c != void_comp) { a = c; break; }
      auto comp_of = [&](std::int32_t nb) { return cu.find(nb == kVoid ? void_node : static_cast<std::uint32_t>(nb)); };
      for (int swap = 0; swap < 2; ++swap) {
        moves.push_back(channel(a, comp_of, swap != 0));
        if (swap == 0)
          for (std::uint32_t c : comps) {
            if (c == void_comp) continue;
            Move fill;
            bool ok = true;
            for (std::uint32_t j = 0; j < n && ok; ++j)
              if (!nodes_[j].kept && cu.find(j) == c) {
                ok = nodes_[j].admissible;
                fill.push_back(set(nodes_[j], true));
              }
            if (ok) moves.push_back(fill);
          }
      }
    }
    if (kcomps.size() >= 2) {
      // Pieces meeting at the vertex: remove the smallest, or bridge two of them.
      moves.push_back(smallest_group(ku, [](const Node& node) { return node.kept; }, false));
      for (std::uint32_t c : kcomps) moves.push_back(bridge(ku, c));
      moves.push_back(smallest_group(ku, [](const Node& node) { return node.kept; }, true));
    }
    if (pinch_ != kNone) {
      // Fans of kept tets around the edge v-w meeting only along it: remove the smallest
      // fan, or fill a gap between two fans.
      const std::uint32_t w = pinch_;
      auto holds_w = [w](const Node& node) {
        for (const auto& e : node.edge)
          if (e[0] == w || e[1] == w) return true;
        return false;
      };
      UnionFind fu(n), gu(n);
      for (std::uint32_t j = 0; j < n; ++j) {
        const Node& node = nodes_[j];
        if (!holds_w(node)) continue;
        for (int e = 0; e < 3; ++e) {
          if (!(node.edge[e][0] == w || node.edge[e][1] == w) || node.nb[e] == kVoid) continue;
          const std::uint32_t o = static_cast<std::uint32_t>(node.nb[e]);
          if (node.kept && nodes_[o].kept) fu.unite(j, o);
          if (!node.kept && !nodes_[o].kept) gu.unite(j, o);
        }
      }
      moves.push_back(smallest_group(fu, [&](const Node& node) { return node.kept && holds_w(node); }, false));
      std::vector<std::uint32_t> gaps;
      for (std::uint32_t j = 0; j < n; ++j)
        if (!nodes_[j].kept && holds_w(nodes_[j])) gaps.push_back(gu.find(j));
      std::sort(gaps.begin(), gaps.end());
      gaps.erase(std::unique(gaps.begin(), gaps.end()), gaps.end());
      for (std::uint32_t r : gaps) {
        Move fill;
        bool ok = true;
        for (std::uint32_t j = 0; j < n && ok; ++j)
          if (!nodes_[j].kept && holds_w(nodes_[j]) && gu.find(j) == r) {
            ok = nodes_[j].admissible;
            fill.push_back(set(nodes_[j], true));
          }
        if (ok) moves.push_back(fill);
      }
      moves.push_back(smallest_group(fu, [&](const Node& node) { return node.kept && holds_w(node); }, true));
    }
    // Smallest first within the conservative order above is not needed: try_move judges.
    moves.erase(std::remove_if(moves.begin(), moves.end(), [](const Move& m) { return m.empty(); }), moves.end());
    return moves;
  }

  // The shortest path of leavable kept nodes from complement component a to another one.
  template <class CompOf>
  Move channel(std::uint32_t a, CompOf comp_of, bool swap) {
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    std::vector<std::int32_t> parent(n, -2);
    std::deque<std::uint32_t> q;
    for (std::uint32_t j = 0; j < n; ++j) {
      const Node& node = nodes_[j];
      if (!node.kept || !leavable(node, swap)) continue;
      for (std::int32_t nb : node.nb)
        if (!kept(nb) && comp_of(nb) == a) {
          parent[j] = -1;
          q.push_back(j);
          break;
        }
    }
    while (!q.empty()) {
      const std::uint32_t j = q.front();
      q.pop_front();
      for (std::int32_t nb : nodes_[j].nb) {
        if (!kept(nb)) {
          if (comp_of(nb) != a) {
            Move m;
            for (std::int32_t u = static_cast<std::int32_t>(j); u >= 0; u = parent[static_cast<std::size_t>(u)])
              add_removal(m, nodes_[static_cast<std::size_t>(u)]);
            return m;
          }
          continue;
        }
        const std::uint32_t w = static_cast<std::uint32_t>(nb);
        if (parent[w] != -2 || !leavable(nodes_[w], swap)) continue;
        parent[w] = static_cast<std::int32_t>(j);
        q.push_back(w);
      }
    }
    return {};
  }

  // The shortest path of admissible unkept nodes from kept component c (roots of ku) to
  // another kept component, to be added.
  Move bridge(UnionFind& ku, std::uint32_t c) {
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    std::vector<std::int32_t> parent(n, -2);
    std::deque<std::uint32_t> q;
    for (std::uint32_t j = 0; j < n; ++j) {
      const Node& node = nodes_[j];
      if (node.kept || !node.admissible) continue;
      for (std::int32_t nb : node.nb)
        if (kept(nb) && ku.find(static_cast<std::uint32_t>(nb)) == c) {
          parent[j] = -1;
          q.push_back(j);
          break;
        }
    }
    while (!q.empty()) {
      const std::uint32_t j = q.front();
      q.pop_front();
      for (std::int32_t nb : nodes_[j].nb) {
        if (nb == kVoid) continue;
        const std::uint32_t w = static_cast<std::uint32_t>(nb);
        if (nodes_[w].kept) {
          if (ku.find(w) != c) {
            Move m;
            for (std::int32_t u = static_cast<std::int32_t>(j); u >= 0; u = parent[static_cast<std::size_t>(u)])
              m.push_back(set(nodes_[static_cast<std::size_t>(u)], true));
            return m;
          }
          continue;
        }
        if (parent[w] != -2 || !nodes_[w].admissible) continue;
        parent[w] = static_cast<std::int32_t>(j);
        q.push_back(w);
      }
    }
    return {};
  }

  // Among the groups (union-find roots) of the nodes passing `member`, if there are at
  // least two, the removal of the smallest (ties: lowest root) whose nodes are all
  // leavable.
  template <class Member>
  Move smallest_group(UnionFind& uf, Member member, bool swap) {
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    std::vector<std::uint32_t> size(n, 0);
    std::vector<std::uint8_t> ok(n, 1);
    std::size_t groups = 0;
    for (std::uint32_t j = 0; j < n; ++j) {
      if (!member(nodes_[j])) continue;
      const std::uint32_t r = uf.find(j);
      if (size[r]++ == 0) ++groups;
      if (!leavable(nodes_[j], swap)) ok[r] = 0;
    }
    if (groups < 2) return {};
    std::uint32_t best = n;
    for (std::uint32_t r = 0; r < n; ++r)
      if (size[r] > 0 && ok[r] && (best == n || size[r] < size[best])) best = r;
    if (best == n) return {};
    Move m;
    for (std::uint32_t j = 0; j < n; ++j)
      if (member(nodes_[j]) && uf.find(j) == best) add_removal(m, nodes_[j]);
    return m;
  }

  // Region triangles no kept tet covers (elimination (c) removed the t1 / t2 on both
  // sides): put one back, alone or with a bridge at its apex joining it to the solid there.
  void cover_pass() {
    for (std::uint32_t i = 0; i < planes_.size(); ++i) {
      const PlaneMesh& p = planes_[i];
      for (std::uint32_t t = 0; t < p.triangle_count(); ++t) {
        if (!p.inside[t] || covered(i, t)) continue;
        std::vector<Move> moves;
        for (int side = 0; side < 2; ++side) {
          if (side == 0 ? !has(i) : (i == 0 || !has(i - 1))) continue;
          const std::uint32_t s = side == 0 ? i : i - 1;
          const std::uint32_t tet = side == 0 ? t : slabs_[s].g.t1_count + t;
          if (admissible(s, tet)) moves.push_back({Toggle{s, tet, 1}});  // not over an outside apex
        }
        const std::size_t singles = moves.size();
        for (std::size_t k = 0; k < singles; ++k) {
          const Toggle add = moves[k][0];
          // The apex: the tet's vertex off the triangle's plane.
          const SlabTets& g = tets(add.slab);
          const bool is_t1 = add.tet < g.t1_count;
          std::uint32_t apex = kNone;
          for (std::uint32_t y : g.v[add.tet])
            if ((y < g.lower_vertices) != is_t1) apex = global(add.slab, y);
          slabs_[add.slab].keep[add.tet] = 1;
          gather(apex);
          UnionFind ku = kept_components();
          const std::int32_t me = lookup(add.slab, add.tet);
          Move m = me >= 0 ? bridge(ku, ku.find(static_cast<std::uint32_t>(me))) : Move{};
          slabs_[add.slab].keep[add.tet] = 0;
          if (m.empty()) continue;
          m.insert(m.begin(), add);
          moves.push_back(m);
        }
        for (const Move& m : moves)
          if (try_move(m)) break;
      }
    }
  }

  // A piece of the kept link of v made only of t1 / t2 with apex v (a cone hanging from v
  // over triangles of the next plane) that is not the whole kept link: a copy of that
  // plane on v's side covers those triangles with a thin prism instead, so the cone can
  // go. Sets copy_below / copy_above of the cone's plane.
  void propose_cone_copies(std::uint32_t v) {
    gather(v);
    const std::uint32_t i = plane_of(v);
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    UnionFind ku = kept_components();
    std::vector<std::uint8_t> cone(n, 1), used(n, 0);
    std::size_t pieces = 0;
    for (std::uint32_t j = 0; j < n; ++j) {
      const Node& node = nodes_[j];
      if (!node.kept) continue;
      const std::uint32_t r = ku.find(j);
      if (!used[r]) ++pieces;
      used[r] = 1;
      const bool apex_here = is_facet_tet(node.slab, node.tet) && facet_triangle(node.slab, node.tet).first != i;
      if (!apex_here) cone[r] = 0;
    }
    if (pieces < 2) return;
    for (std::uint32_t j = 0; j < n; ++j) {
      const Node& node = nodes_[j];
      if (!node.kept || !cone[ku.find(j)]) continue;
      const std::uint32_t p = facet_triangle(node.slab, node.tet).first;
      (p > i ? result_.copy_below[p] : result_.copy_above[p]) = 1;
    }
  }

  // A region triangle left uncovered because its t1 / t2 hangs from a point strictly
  // outside the other plane's region (a Steiner point a hole asked for: the point takes
  // every tet whose sphere holds it, the hole's and, where the hole is surrounded by t1 /
  // t2 with apex v, some of those too; elimination (b) removes them) and nothing covers it
  // from the other side (e.g. the last section): a copy of its plane on that side covers
  // it from the copy with a prism instead. Sets copy_below / copy_above of its plane.
  void propose_cover_copies() {
    for (std::uint32_t i = 0; i < planes_.size(); ++i) {
      for (std::uint32_t t = 0; t < planes_[i].triangle_count(); ++t) {
        if (!uncovered({i, t})) continue;
        if (i + 1 < planes_.size() && has(i) && !admissible(i, t)) result_.copy_above[i] = 1;  // t1 over t
        if (i >= 1 && has(i - 1) && !admissible(i - 1, slabs_[i - 1].g.t1_count + t)) result_.copy_below[i] = 1;
      }
    }
  }

  // Holes of v's link on both sides of v's plane (exterior reaching v from below and
  // from above, e.g. a hole in each neighbour section centred over v): no point of the
  // plane can take one without the other; a copy of the plane puts a prism between them,
  // so each hole ends at its own copy of v.
  void propose_hole_copies(std::uint32_t v) {
    gather(v);
    const std::uint32_t i = plane_of(v);
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    UnionFind cu = complement_components();
    // Per component: bit 1 = has a node below, bit 2 = above, bit 4 = reaches the void.
    std::vector<std::uint8_t> side(n + 1, 0);
    side[cu.find(n)] |= 4;
    for (std::uint32_t j = 0; j < n; ++j)
      if (!nodes_[j].kept) side[cu.find(j)] |= nodes_[j].slab == i ? 2 : 1;
    bool below = false, above = false;
    for (std::uint32_t r = 0; r <= n; ++r) {
      if (side[r] == 1) below = true;
      if (side[r] == 2) above = true;
    }
    if (!below || !above) return;
    if (i + 1 < planes_.size()) result_.copy_above[i] = 1;
    else if (i >= 1) result_.copy_below[i] = 1;
  }

  // A vertex with solid on both sides pinched at a vertex w of its own plane: the solid
  // is slit along the region edge vw (the t12 over it removed below and above). A
  // Steiner point at the middle of vw replaces that edge. Placement only: the point is
  // located exactly when inserted, and skipped if it falls on a contour.
  void propose_slit_split(std::uint32_t v) {
    gather(v);
    manifold();  // sets pinch_
    if (pinch_ == kNone) return;
    const std::uint32_t i = plane_of(v);
    if (plane_of(pinch_) != i) return;
    const geom::Point2& a = planes_[i].points[v - offset_[i]];
    const geom::Point2& b = planes_[i].points[pinch_ - offset_[i]];
    const geom::Point2 x{a.x * 0.5 + b.x * 0.5, a.y * 0.5 + b.y * 0.5};
    if (geom::in_exact_range(x)) push_steiner(i, x, {});
  }

  // Proposes Steiner point x in plane i, and `alternative` where x adds nothing.
  void push_steiner(std::uint32_t i, const geom::Point2& x, const SteinerAlternative& alternative) {
    result_.steiner[i].push_back({x, alternative});
  }

  // The centroid of the facet triangle of t1 / t2 t of slab s, as a point of the facet's
  // plane (placement only: rounded), or none if out of the exact range.
  SteinerAlternative facet_centroid(std::uint32_t s, std::uint32_t t) const {
    const auto tr = facet_triangle(s, t);
    const PlaneMesh& p = planes_[tr.first];
    const geom::Point2& a = p.points[p.corner[3 * tr.second]];
    const geom::Point2& b = p.points[p.corner[3 * tr.second + 1]];
    const geom::Point2& c = p.points[p.corner[3 * tr.second + 2]];
    const geom::Point2 x{a.x / 3 + b.x / 3 + c.x / 3, a.y / 3 + b.y / 3 + c.y / 3};
    if (!geom::in_exact_range(x)) return {};  // (also false for NaN and infinities)
    return {tr.first, x};
  }

  // The tets of the holes at v (complement components of v's link that reach neither
  // the void nor the outside of v's own plane -- no node there has v in an outside
  // facet): exterior of another plane reaching v only. A component may hold a t1 / t2
  // on an inside triangle at v that (c) or the repair removed (the other side covers the
  // triangle): that is no exterior of v's plane. Each inadmissible tet of a hole is
  // proposed its sphere's centre, projected on v's plane, as a Steiner point: the new
  // point is nearer to that centre than v, so the tet no longer has v as a vertex.
  // Projected centre of a t1 / t2: the circumcentre of its facet; of a t12 ab-cd: where
  // the bisectors of ab and of cd cross. Placement only (rounded); decisions about the
  // new point are exact later. A point outside v's region is fine: elimination (b)
  // removes every tet with its apex there, which opens the hole to the exterior.
  void propose_steiner(std::uint32_t v) {
    prepare_boxes();
    gather(v);
    const std::uint32_t i = plane_of(v);
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    UnionFind cu = complement_components();
    std::vector<std::uint8_t> reaches(n + 1, 0);
    reaches[cu.find(n)] = 1;
    for (std::uint32_t j = 0; j < n; ++j) {
      const Node& node = nodes_[j];
      if (node.kept || !is_facet_tet(node.slab, node.tet)) continue;
      const auto tr = facet_triangle(node.slab, node.tet);
      if (tr.first == i && !planes_[i].inside[tr.second]) reaches[cu.find(j)] = 1;
    }
    bool proposed = false;
    for (std::uint32_t j = 0; j < n; ++j) {
      const Node& node = nodes_[j];
      if (node.kept || node.admissible || reaches[cu.find(j)]) continue;
      geom::Point2 x;
      if (!steiner_candidate(node, i, x)) continue;
      // A t1 / t2 of the hole hangs from v over a facet of the other plane: if v is the
      // facet's circumcentre, x is v itself (inserting it adds nothing; reconstruct.cpp
      // then inserts the alternative): a point inside the facet, in the hole's plane,
      // splits the hole's triangle so that its pieces have other circumcentres.
      const bool hangs = is_facet_tet(node.slab, node.tet) && facet_triangle(node.slab, node.tet).first != i;
      push_steiner(i, x, hangs ? facet_centroid(node.slab, node.tet) : SteinerAlternative{});
      proposed = true;
    }
    if (proposed) return;
    manifold();  // sets pinch_
    if (pinch_ != kNone) return;  // pinched: propose_slit_split's case
    // Holes made only of admissible tets that elimination (c) removed (e.g. t12s on a
    // contour edge ab of the other plane, cut off from ab's own facet tets by an outside
    // edge of v's plane around ab), and that the repair could not fill: each such t12's
    // sphere centre, projected on the other plane, as a Steiner point there. Nearer to
    // that centre than a and b, the point takes the t12 off ab; where it falls outside
    // that plane's region, elimination (b) opens the hole to the exterior there.
    for (std::uint32_t j = 0; j < n; ++j) {
      const Node& node = nodes_[j];
      if (node.kept || !node.admissible || reaches[cu.find(j)] || is_facet_tet(node.slab, node.tet)) continue;
      geom::Point2 x;
      if (!steiner_candidate(node, i, x)) continue;
      push_steiner(node.slab == i ? i + 1 : i - 1, x, {});
    }
  }

  // The projected sphere centre x of the hole tet of `node` (a slab of plane i), as a
  // Steiner point for either of its planes: false if the tet is flat, x is not finite or
  // not in the exact range, or x lies outside the bounding box of the tet's two planes
  // (a hole of the other plane may lie beyond plane i's points: its point is then
  // outside the region in plane i). Needs prepare_boxes().
  bool steiner_candidate(const Node& node, std::uint32_t i, geom::Point2& x) const {
    if (!sphere_centre(node.slab, node.tet, x)) return false;
    if (!geom::in_exact_range(x)) return false;  // (also false for NaN and infinities)
    const std::uint32_t o = node.slab == i ? i + 1 : i - 1;
    const geom::Point2 lo{std::min(lo_[i].x, lo_[o].x), std::min(lo_[i].y, lo_[o].y)};
    const geom::Point2 hi{std::max(hi_[i].x, hi_[o].x), std::max(hi_[i].y, hi_[o].y)};
    return !(x.x < lo.x || x.y < lo.y || x.x > hi.x || x.y > hi.y);
  }

  // The projection of the centre of the sphere through tet t of slab s (false if flat).
  bool sphere_centre(std::uint32_t s, std::uint32_t t, geom::Point2& x) const {
    const SlabTets& g = tets(s);
    auto point = [&](std::uint32_t y) {
      return y < g.lower_vertices ? planes_[s].points[y] : planes_[s + 1].points[y - g.lower_vertices];
    };
    if (is_facet_tet(s, t)) {
      const auto tr = facet_triangle(s, t);
      const PlaneMesh& p = planes_[tr.first];
      const geom::Point2& a = p.points[p.corner[3 * tr.second]];
      const geom::Point2& b = p.points[p.corner[3 * tr.second + 1]];
      const geom::Point2& c = p.points[p.corner[3 * tr.second + 2]];
      const double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
      const double d = 2.0 * (bx * cy - by * cx);
      if (!(d != 0.0)) return false;
      const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
      x = {a.x + (cy * b2 - by * c2) / d, a.y + (bx * c2 - cx * b2) / d};
      return true;
    }
    // t12: slots 0, 1 below (a, b), 2, 3 above (c, d); bisectors of ab and cd, relative to a.
    const geom::Point2 a = point(g.v[t][0]), b = point(g.v[t][1]), c = point(g.v[t][2]), d = point(g.v[t][3]);
    const double ux = b.x - a.x, uy = b.y - a.y, wx = d.x - c.x, wy = d.y - c.y;
    const double cxa = c.x - a.x, cya = c.y - a.y, dxa = d.x - a.x, dya = d.y - a.y;
    const double r1 = 0.5 * (ux * ux + uy * uy);
    const double r2 = 0.5 * ((dxa * dxa + dya * dya) - (cxa * cxa + cya * cya));
    const double det = ux * wy - uy * wx;
    if (!(det != 0.0)) return false;
    x = {a.x + (r1 * wy - uy * r2) / det, a.y + (ux * r2 - r1 * wx) / det};
    return true;
  }

#ifdef STRATA_DEBUG_MANIFOLD
  // Developer aid (compile with -DSTRATA_DEBUG_MANIFOLD): the link of an unrepaired vertex.
  void dump(std::uint32_t v) {
    gather(v);
    manifold();
    const std::uint32_t i = plane_of(v);
    const PlaneMesh& p = planes_[i];
    const std::uint32_t x = v - offset_[i];
    {
      const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
      UnionFind cu(n + 1), ku(n);
      for (std::uint32_t j = 0; j < n; ++j)
        for (std::int32_t nb : nodes_[j].nb) {
          if (nodes_[j].kept) { if (kept(nb)) ku.unite(j, static_cast<std::uint32_t>(nb)); continue; }
          if (nb == kVoid) cu.unite(j, n);
          else if (!nodes_[static_cast<std::size_t>(nb)].kept) cu.unite(j, static_cast<std::uint32_t>(nb));
        }
      std::vector<std::uint32_t> kc, cc;
      int below = 0, above = 0;
      for (std::uint32_t j = 0; j < n; ++j) {
        if (nodes_[j].kept) { kc.push_back(ku.find(j)); (nodes_[j].slab == i ? above : below)++; }
        else cc.push_back(cu.find(j));
      }
      std::sort(kc.begin(), kc.end()); kc.erase(std::unique(kc.begin(), kc.end()), kc.end());
      std::sort(cc.begin(), cc.end()); cc.erase(std::unique(cc.begin(), cc.end()), cc.end());
      std::fprintf(stderr, "SUMMARY v%u plane %u kind %s: kept comps %zu, complement comps %zu, pinch %d, kept below %d above %d\n",
                   v, i, x < planes_[i].points.size() ? "?" : "?", kc.size(), cc.size(), pinch_ == kNone ? 0 : 1, below, above);
    }
    std::fprintf(stderr, "vertex %u plane %u (%g %g) pinch %d nodes %zu\n", v, i, p.points[x].x, p.points[x].y,
                 pinch_ == kNone ? -1 : (int)pinch_, nodes_.size());
    for (std::size_t j = 0; j < nodes_.size(); ++j) {
      const Node& n = nodes_[j];
      const SlabTets& g = tets(n.slab);
      const char* kind = n.tet < g.t1_count ? "t1" : n.tet < g.first_t12() ? "t2" : "t12";
      std::fprintf(stderr, "  [%2zu] slab %u tet %u %-3s %s%s%s tri(", j, n.slab, n.tet, kind, n.kept ? "K" : "-", n.admissible ? "a" : "x",
                   keep_after_c_[n.slab][n.tet] ? "c" : " ");
      for (int e = 0; e < 3; ++e) std::fprintf(stderr, " %u-%u:%d", n.edge[e][0], n.edge[e][1], n.nb[e]);
      std::fprintf(stderr, " )\n");
    }
    std::vector<std::uint32_t> ids;
    for (const Node& n : nodes_)
      for (const auto& e : n.edge) ids.insert(ids.end(), {e[0], e[1]});
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (std::uint32_t u : ids) {
      const std::uint32_t pu = plane_of(u);
      const geom::Point2& q = planes_[pu].points[u - offset_[pu]];
      std::fprintf(stderr, "    %u: plane %u local %u (%g %g)\n", u, pu, u - offset_[pu], q.x, q.y);
    }
  }
#endif

  const std::vector<PlaneMesh>& planes_;
  std::vector<SlabWork>& slabs_;
  const std::vector<SlabOutput>* finished_;  // optional: the slabs' faces (fast_verdicts)
  const std::vector<std::uint8_t>* given_fast_ok_;  // optional: fast_ok_ made by the caller
  std::vector<std::uint32_t> offset_;
  std::vector<geom::Point2> lo_, hi_;  // bounding box of each plane's points
  std::vector<std::vector<std::uint32_t>> mark_;  // per slab, per tet: star()'s walk stamp
  // With audit_, per slab: its vertex-to-tets incidence (CSR), for audit_star().
  std::vector<std::vector<std::uint32_t>> audit_start_, audit_tets_;
  std::uint32_t stamp_ = 0;
  std::vector<StarSlot> star_slots_;  // see star_range
  std::size_t star_used_ = 0;
  std::vector<std::uint32_t> star_pool_;
  std::vector<std::vector<std::int32_t>> slot_of_;
  std::vector<Node> nodes_;
  std::vector<std::array<std::uint32_t, 2>> boundary_;
  std::vector<std::uint32_t> ends_;
  std::uint32_t pinch_ = kNone;
#ifdef STRATA_DEBUG_MANIFOLD
  std::vector<std::vector<std::uint8_t>> keep_after_c_;
#endif
  std::vector<std::vector<std::uint8_t>> admissible_;  // per slab, per tet: passes elimination (b)
  std::vector<std::uint8_t> ready_;                    // per slab: prepare() done
  std::vector<std::uint8_t> fast_ok_;                  // per vertex: see fast_verdicts()
  bool audit_ = false;
  bool deep_ = false;  // phase 2 of run()
  std::size_t search_budget_ = kSearchEvaluations;  // phase 3's moves left to evaluate
  std::vector<std::uint8_t> queued_, failed_;
  std::uint32_t seed_ = 0;  // see run() and pop()
  std::deque<std::uint32_t> queue_;
  ManifoldRepair result_;
};

}  // namespace

ManifoldRepair repair_manifold(const std::vector<PlaneMesh>& planes, std::vector<SlabWork>& slabs, bool audit,
                               const std::vector<SlabOutput>* finished, const std::vector<std::uint8_t>* fast_ok) {
  return Repairer(planes, slabs, audit, finished, fast_ok).run();
}

}  // namespace strata::slab3d
