#include "manifold.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <numeric>

namespace strata::slab3d {
namespace {

constexpr std::int32_t kVoid = -1;

struct Node {
  std::uint32_t slab = 0;
  std::uint32_t tet = 0;
  std::int32_t nb[3] = {kVoid, kVoid, kVoid};  // link neighbours (node index or kVoid)
  std::uint32_t edge[3][2] = {};                // link edge (global vertex ids) per neighbour
  bool kept = false;
  bool removable = false;
};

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
  Repairer(const std::vector<PlaneMesh>& planes, std::vector<SlabWork>& slabs) : slabs_(slabs) {
    offset_.assign(planes.size() + 1, 0);
    for (std::size_t i = 0; i < planes.size(); ++i)
      offset_[i + 1] = offset_[i] + static_cast<std::uint32_t>(planes[i].vertex_count());
    // Vertex -> tets incidence per slab (CSR over slab vertex ids).
    start_.resize(slabs.size());
    list_.resize(slabs.size());
    slot_of_.resize(slabs.size());
    for (std::size_t s = 0; s < slabs.size(); ++s) {
      const SlabTets& g = slabs[s].g;
      if (g.size() == 0) continue;
      const std::size_t nv = planes[s].vertex_count() + planes[s + 1].vertex_count();
      std::vector<std::uint32_t>& st = start_[s];
      st.assign(nv + 1, 0);
      for (const auto& t : g.v)
        for (std::uint32_t x : t) ++st[x + 1];
      for (std::size_t x = 0; x < nv; ++x) st[x + 1] += st[x];
      list_[s].resize(st[nv]);
      std::vector<std::uint32_t> fill(st.begin(), st.end() - 1);
      for (std::uint32_t t = 0; t < g.size(); ++t)
        for (std::uint32_t x : g.v[t]) list_[s][fill[x]++] = t;
      slot_of_[s].assign(g.size(), -1);
    }
  }

  ManifoldRepair run() {
    const std::uint32_t total = offset_.back();
    std::vector<std::uint8_t> queued(total, 1), failed(total, 0);
    std::deque<std::uint32_t> queue(total);
    std::iota(queue.begin(), queue.end(), 0u);
    ManifoldRepair result;
    std::vector<std::uint32_t> touched;
    while (!queue.empty()) {
      const std::uint32_t v = queue.front();
      queue.pop_front();
      queued[v] = 0;
      gather(v);
      if (manifold()) {
        failed[v] = 0;
        continue;
      }
      const std::vector<std::uint32_t> chosen = choose();
      if (chosen.empty()) {
        failed[v] = 1;
        continue;
      }
      // Apply the choice only if it lowers the number of non-manifold vertices among
      // those of the removed tets (the only links that change); else undo it.
      std::vector<Node> picked;  // copied: bad() below rebuilds nodes_
      for (std::uint32_t j : chosen) picked.push_back(nodes_[j]);
      touched.clear();
      for (const Node& n : picked)
        for (std::uint32_t y : slabs_[n.slab].g.v[n.tet]) touched.push_back(global(n.slab, y));
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      std::size_t bad_before = 0, bad_after = 0;
      for (std::uint32_t u : touched) bad_before += bad(u) ? 1 : 0;
      // Removed one at a time: a t1 and the t2 across its facet are never both removed.
      std::vector<std::pair<std::uint32_t, std::uint32_t>> applied;  // (slab, tet)
      for (const Node& n : picked) {
        if (!still_removable(n)) continue;  // its partner across the plane went first
        slabs_[n.slab].keep[n.tet] = 0;
        applied.push_back({n.slab, n.tet});
      }
      for (std::uint32_t u : touched) bad_after += bad(u) ? 1 : 0;
      if (applied.empty() || bad_after >= bad_before) {
        for (const auto& a : applied) slabs_[a.first].keep[a.second] = 1;
        failed[v] = 1;
        continue;
      }
      failed[v] = 0;
      result.removed_tets += applied.size();
      for (std::uint32_t u : touched) {
        failed[u] = 0;
        if (!queued[u]) {
          queued[u] = 1;
          queue.push_back(u);
        }
      }
      if (!queued[v]) {  // look again: one repair may leave a second defect at v
        queued[v] = 1;
        queue.push_back(v);
      }
    }
    for (std::uint8_t f : failed) result.unrepaired_vertices += f;
    return result;
  }

 private:
  std::uint32_t global(std::uint32_t s, std::uint32_t y) const {
    const std::uint32_t lv = slabs_[s].g.lower_vertices;
    return y < lv ? offset_[s] + y : offset_[s + 1] + (y - lv);
  }
  bool has(std::size_t s) const { return s < slabs_.size() && slabs_[s].g.size() > 0; }

  std::int32_t lookup(std::uint32_t s, std::uint32_t t) const { return slot_of_[s][t]; }

  // Builds nodes_ = the tets around global vertex v with their link adjacency.
  void gather(std::uint32_t v) {
    for (const Node& n : nodes_) slot_of_[n.slab][n.tet] = -1;
    nodes_.clear();
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(offset_.begin(), offset_.end(), v) - offset_.begin()) - 1;
    const std::uint32_t x = v - offset_[i];
    std::uint32_t sv[2] = {0, 0};  // v's slab vertex id in slab i-1, i
    for (int side = 0; side < 2; ++side) {
      if (side == 0 && i == 0) continue;
      const std::uint32_t s = static_cast<std::uint32_t>(side == 0 ? i - 1 : i);
      if (!has(s)) continue;
      sv[side] = side == 0 ? slabs_[s].g.lower_vertices + x : x;
      for (std::uint32_t k = start_[s][sv[side]]; k < start_[s][sv[side] + 1]; ++k) {
        Node n;
        n.slab = s;
        n.tet = list_[s][k];
        slot_of_[s][n.tet] = static_cast<std::int32_t>(nodes_.size());
        nodes_.push_back(n);
      }
    }
    for (Node& n : nodes_) {
      const SlabTets& g = slabs_[n.slab].g;
      const auto& keep = slabs_[n.slab].keep;
      n.kept = keep[n.tet] != 0;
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
          if (g.kind[n.tet] == geom::TetKind::T1 && n.slab >= 1 && has(n.slab - 1))
            link = lookup(n.slab - 1, slabs_[n.slab - 1].g.t1_count + n.tet);
          else if (g.kind[n.tet] == geom::TetKind::T2 && has(n.slab + 1))
            link = lookup(n.slab + 1, n.tet - g.t1_count);
        }
        n.nb[e++] = link;
      }
      n.removable = still_removable(n);
    }
  }

  // A t12, or a t1 / t2 whose facet the kept tet of the adjacent slab covers too.
  bool still_removable(const Node& n) const {
    const SlabTets& g = slabs_[n.slab].g;
    if (g.kind[n.tet] == geom::TetKind::T12) return true;
    if (g.kind[n.tet] == geom::TetKind::T1)
      return n.slab >= 1 && has(n.slab - 1) && slabs_[n.slab - 1].keep[slabs_[n.slab - 1].g.t1_count + n.tet] != 0;
    return has(n.slab + 1) && slabs_[n.slab + 1].keep[n.tet - g.t1_count] != 0;
  }

  bool bad(std::uint32_t u) {
    gather(u);
    return !manifold();
  }

  bool kept(std::int32_t j) const { return j != kVoid && nodes_[static_cast<std::size_t>(j)].kept; }

  // Whether the boundary edges of the kept link form one simple cycle (or none).
  bool manifold() {
    boundary_.clear();
    for (const Node& n : nodes_) {
      if (!n.kept) continue;
      for (int e = 0; e < 3; ++e)
        if (!kept(n.nb[e])) boundary_.push_back({n.edge[e][0], n.edge[e][1]});
    }
    if (boundary_.empty()) return true;
    ends_.clear();
    for (const auto& b : boundary_) {
      ends_.push_back(b[0]);
      ends_.push_back(b[1]);
    }
    std::sort(ends_.begin(), ends_.end());
    pinch_ = 0xFFFFFFFFu;
    for (std::size_t k = 0; k < ends_.size();) {
      std::size_t m = k;
      while (m < ends_.size() && ends_[m] == ends_[k]) ++m;
      if (m - k != 2 && pinch_ == 0xFFFFFFFFu) pinch_ = ends_[k];
      k = m;
    }
    if (pinch_ != 0xFFFFFFFFu) return false;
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

  // The tets to remove at the current vertex (empty: no removable repair).
  std::vector<std::uint32_t> choose() {
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    const std::uint32_t void_node = n;
    // Complement components (VOID included as node n).
    UnionFind cu(n + 1);
    for (std::uint32_t j = 0; j < n; ++j) {
      if (nodes_[j].kept) continue;
      for (std::int32_t nb : nodes_[j].nb) {
        if (nb == kVoid) cu.unite(j, void_node);
        else if (!nodes_[static_cast<std::size_t>(nb)].kept) cu.unite(j, static_cast<std::uint32_t>(nb));
      }
    }
    auto comp_of = [&](std::int32_t nb) { return cu.find(nb == kVoid ? void_node : static_cast<std::uint32_t>(nb)); };
    bool void_used = false;
    for (const Node& node : nodes_)
      for (std::int32_t nb : node.nb) void_used = void_used || nb == kVoid;
    std::vector<std::uint32_t> comps;
    if (void_used) comps.push_back(cu.find(void_node));
    for (std::uint32_t j = 0; j < n; ++j)
      if (!nodes_[j].kept) comps.push_back(cu.find(j));
    std::sort(comps.begin(), comps.end());
    comps.erase(std::unique(comps.begin(), comps.end()), comps.end());
    if (comps.size() >= 2) {
      // 1. Join a complement component A (not VOID's) to another: BFS through removable
      // kept tets.
      std::uint32_t a = void_used ? 0xFFFFFFFFu : comps[0];
      if (void_used) {
        const std::uint32_t vc = cu.find(void_node);
        for (std::uint32_t c : comps)
          if (c != vc) { a = c; break; }
      }
      std::vector<std::int32_t> parent(n, -2);
      std::deque<std::uint32_t> q;
      for (std::uint32_t j = 0; j < n; ++j) {
        const Node& node = nodes_[j];
        if (!node.kept || !node.removable) continue;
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
            if (comp_of(nb) != a) {  // reached another component: the path
              std::vector<std::uint32_t> path;
              for (std::int32_t u = static_cast<std::int32_t>(j); u >= 0; u = parent[static_cast<std::size_t>(u)])
                path.push_back(static_cast<std::uint32_t>(u));
              return path;
            }
            continue;
          }
          const std::uint32_t w = static_cast<std::uint32_t>(nb);
          if (parent[w] != -2 || !nodes_[w].removable) continue;
          parent[w] = static_cast<std::int32_t>(j);
          q.push_back(w);
        }
      }
      return {};
    }
    // Components of the kept link.
    UnionFind ku(n);
    for (std::uint32_t j = 0; j < n; ++j) {
      if (!nodes_[j].kept) continue;
      for (std::int32_t nb : nodes_[j].nb)
        if (kept(nb)) ku.unite(j, static_cast<std::uint32_t>(nb));
    }
    std::vector<std::uint32_t> kcomp;
    for (std::uint32_t j = 0; j < n; ++j)
      if (nodes_[j].kept) kcomp.push_back(ku.find(j));
    std::sort(kcomp.begin(), kcomp.end());
    kcomp.erase(std::unique(kcomp.begin(), kcomp.end()), kcomp.end());
    if (kcomp.size() >= 2) return smallest_removable_group(ku, [](const Node& node) { return node.kept; });
    // 3. A pinch at link vertex pinch_: fans of kept tets around the edge v-pinch_.
    const std::uint32_t w = pinch_;
    auto holds_w = [w](const Node& node) {
      for (const auto& e : node.edge)
        if (e[0] == w || e[1] == w) return true;
      return false;
    };
    UnionFind fu(n);
    for (std::uint32_t j = 0; j < n; ++j) {
      const Node& node = nodes_[j];
      if (!node.kept || !holds_w(node)) continue;
      for (int e = 0; e < 3; ++e)
        if ((node.edge[e][0] == w || node.edge[e][1] == w) && kept(node.nb[e]))
          fu.unite(j, static_cast<std::uint32_t>(node.nb[e]));
    }
    return smallest_removable_group(fu, [&](const Node& node) { return node.kept && holds_w(node); });
  }

  // Among the groups (union-find roots) of the nodes passing `member`, the smallest
  // (ties: lowest root) whose nodes are all removable, if there are at least two groups.
  template <class Member>
  std::vector<std::uint32_t> smallest_removable_group(UnionFind& uf, Member member) {
    const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
    std::vector<std::uint32_t> size(n, 0);
    std::vector<std::uint8_t> ok(n, 1);
    std::size_t groups = 0;
    for (std::uint32_t j = 0; j < n; ++j) {
      if (!member(nodes_[j])) continue;
      const std::uint32_t r = uf.find(j);
      if (size[r]++ == 0) ++groups;
      if (!nodes_[j].removable) ok[r] = 0;
    }
    if (groups < 2) return {};
    std::uint32_t best = n;
    for (std::uint32_t r = 0; r < n; ++r)
      if (size[r] > 0 && ok[r] && (best == n || size[r] < size[best])) best = r;
    if (best == n) return {};
    std::vector<std::uint32_t> out;
    for (std::uint32_t j = 0; j < n; ++j)
      if (member(nodes_[j]) && uf.find(j) == best) out.push_back(j);
    return out;
  }

  std::vector<SlabWork>& slabs_;
  std::vector<std::uint32_t> offset_;
  std::vector<std::vector<std::uint32_t>> start_, list_;
  std::vector<std::vector<std::int32_t>> slot_of_;
  std::vector<Node> nodes_;
  std::vector<std::array<std::uint32_t, 2>> boundary_;
  std::vector<std::uint32_t> ends_;
  std::uint32_t pinch_ = 0xFFFFFFFFu;
};

}  // namespace

ManifoldRepair repair_manifold(const std::vector<PlaneMesh>& planes, std::vector<SlabWork>& slabs) {
  return Repairer(planes, slabs).run();
}

}  // namespace strata::slab3d
