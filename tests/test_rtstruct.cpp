// RT Structure Sets: the real files against the inventory in tests/data/rtstruct/README.md
// (counts from an independent toolkit), and the preparation for reconstruction: every
// prepared section checked against the input rules by brute force with geom::orient2d.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "strata/geom/predicates.hpp"
#include "strata/io/rtstruct.hpp"

using namespace strata::io;
using strata::geom::orient2d;
using strata::geom::Point2;
using strata::geom::Point3;

namespace {

RtStructSet load(const char* name) {
  return read_rtstruct(std::string(STRATA_TEST_DATA_DIR) + "/rtstruct/" + name);
}

const RtRoi& roi_named(const RtStructSet& s, const std::string& name) {
  for (const RtRoi& r : s.rois)
    if (r.name == name) return r;
  throw std::runtime_error("no ROI " + name);
}

std::size_t point_count(const RtRoi& r) {
  std::size_t n = 0;
  for (const auto& c : r.contours) n += c.points.size();
  return n;
}

// Contours per plane, by exact z (all the real files are axial).
std::map<double, std::size_t> per_plane(const RtRoi& r) {
  std::map<double, std::size_t> m;
  for (const auto& c : r.contours) m[c.points.at(0).z] += 1;
  return m;
}

double shoelace(const std::vector<Point2>& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % p.size()];
    s += a.x * b.y - b.x * a.y;
  }
  return 0.5 * s;
}

bool within(const Point2& p, const Point2& q, const Point2& r) {  // r in the box of pq
  return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
         r.y <= std::max(p.y, q.y);
}

bool closed_segments_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int d1 = orient2d(c, d, a), d2 = orient2d(c, d, b);
  const int d3 = orient2d(a, b, c), d4 = orient2d(a, b, d);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && within(c, d, a)) || (d2 == 0 && within(c, d, b)) ||
         (d3 == 0 && within(a, b, c)) || (d4 == 0 && within(a, b, d));
}

// Point strictly inside a polygon (the point is not on it), by counting crossings of the
// upward ray... here the leftward horizontal ray, decided with orient2d.
bool inside(const Point2& p, const std::vector<Point2>& poly) {
  int crossings = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    Point2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if (a.y > b.y) std::swap(a, b);
    if (!(a.y <= p.y && p.y < b.y)) continue;
    if (orient2d(a, b, p) < 0) ++crossings;  // a below b: edge is left of p
  }
  return crossings % 2 == 1;
}

// The input rules of geom::ContourStack, by brute force: sections strictly increasing in z;
// contours of >= 3 points; no two edges of a section meet except consecutive edges of one
// contour at their shared point (without folding back); outer contours clockwise, holes
// (odd nesting depth) counter-clockwise. Returns the number of violations.
int violations(const strata::geom::ContourStack& st, std::size_t* holes = nullptr) {
  int bad = 0;
  for (std::size_t s = 0; s < st.sections.size(); ++s) {
    if (s > 0 && !(st.sections[s].z > st.sections[s - 1].z)) ++bad;
    const auto& cs = st.sections[s].contours;
    struct E { std::size_t c, i; Point2 a, b; };
    std::vector<E> edges;
    for (std::size_t c = 0; c < cs.size(); ++c) {
      const auto& p = cs[c].points;
      if (p.size() < 3) ++bad;
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (!strata::geom::in_exact_range(p[i])) ++bad;
        edges.push_back({c, i, p[i], p[(i + 1) % p.size()]});
      }
    }
    for (std::size_t e = 0; e < edges.size(); ++e)
      for (std::size_t f = e + 1; f < edges.size(); ++f) {
        const E& x = edges[e];
        const E& y = edges[f];
        if (x.c == y.c) {
          const std::size_t n = cs[x.c].points.size();
          const bool next = (x.i + 1) % n == y.i, prev = (y.i + 1) % n == x.i;
          if (next || prev) {
            // x.b == y.a (or y.b == x.a): only the shared point, no overlap.
            const Point2 a = next ? x.a : y.a, m = next ? x.b : y.b, c = next ? y.b : x.b;
            if (orient2d(a, m, c) == 0 && (within(a, m, c) || within(m, c, a))) ++bad;
            continue;
          }
        }
        if (closed_segments_meet(x.a, x.b, y.a, y.b)) ++bad;
      }
    for (std::size_t c = 0; c < cs.size(); ++c) {
      std::size_t depth = 0;
      for (std::size_t d = 0; d < cs.size(); ++d)
        if (d != c && inside(cs[c].points[0], cs[d].points)) ++depth;
      const bool hole = depth % 2 == 1;
      if (holes && hole) ++*holes;
      const double a = shoelace(cs[c].points);
      if (hole ? !(a > 0) : !(a < 0)) ++bad;
    }
  }
  return bad;
}

PrepareOptions keep_all() {
  PrepareOptions o;
  o.min_area_mm2 = 1e-9;
  return o;
}

}  // namespace

STRATA_TEST(the_brute_force_checker_sees_violations) {
  using strata::geom::Contour;
  using strata::geom::ContourStack;
  using strata::geom::Section;
  const Contour cw{{{0, 0}, {0, 4}, {4, 4}, {4, 0}}};
  auto stack = [](std::vector<Section> s) { return ContourStack{std::move(s)}; };
  CHECK_EQ(violations(stack({Section{0, {cw}}})), 0);
  CHECK(violations(stack({Section{0, {Contour{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}}}}})) > 0);  // ccw
  CHECK(violations(stack({Section{0, {cw}}, Section{0, {cw}}})) > 0);                   // same z
  CHECK(violations(stack({Section{0, {cw, Contour{{{2, 2}, {2, 6}, {6, 6}, {6, 2}}}}}})) > 0);
  CHECK(violations(stack({Section{0, {cw, Contour{{{4, 4}, {4, 6}, {6, 6}, {6, 4}}}}}})) > 0);
  CHECK(violations(stack({Section{0, {Contour{{{0, 0}, {0, 4}, {4, 4}, {4, 0}, {6, 0}, {5, 0}}}}}})) > 0);
  CHECK(violations(stack({Section{0, {Contour{{{0, 0}, {0, 4}, {4, 0}, {4, 4}}}}}})) > 0);
  // A hole must run counter-clockwise.
  const Contour hole_ccw{{{1, 1}, {3, 1}, {3, 3}, {1, 3}}};
  const Contour hole_cw{{{1, 1}, {1, 3}, {3, 3}, {3, 1}}};
  std::size_t holes = 0;
  CHECK_EQ(violations(stack({Section{0, {cw, hole_ccw}}}), &holes), 0);
  CHECK_EQ(holes, std::size_t{1});
  CHECK(violations(stack({Section{0, {cw, hole_cw}}})) > 0);
}

// ---- The inventory of the README -----------------------------------------------------

STRATA_TEST(pydicom_inventory) {
  const RtStructSet s = load("pydicom_rtstruct.dcm");
  CHECK(!s.has_preamble);
  REQUIRE(s.rois.size() == 3);
  CHECK_EQ(s.rois[0].name, "patient");
  CHECK_EQ(s.rois[1].name, "Isocenter 1");
  CHECK_EQ(s.rois[2].name, "Isocenter 2");
  CHECK_EQ(s.rois[0].contours.size(), std::size_t{3});
  CHECK_EQ(point_count(s.rois[0]), std::size_t{17});
  const RoiPlanes planes = roi_planes(s.rois[0]);
  CHECK(planes.positions == (std::vector<double>{-200, -190, -180}));
  CHECK(planes.frame.orientation == PlaneOrientation::Axial);
  for (int k = 1; k < 3; ++k) {
    REQUIRE(s.rois[k].contours.size() == 1);
    CHECK(s.rois[k].contours[0].type == ContourType::Point);
    CHECK_EQ(s.rois[k].contours[0].points.size(), std::size_t{1});
    const PreparedRoi p = prepare_roi(s.rois[k]);
    CHECK(p.stack.sections.empty());
    CHECK_EQ(p.stats.skipped_contours, std::size_t{1});
    REQUIRE(p.warnings.size() == 2);
    CHECK_EQ(p.warnings[0], "ROI " + std::to_string(k + 1) + " '" + s.rois[k].name +
                                "': 1 contour(s) not reconstructed (only CLOSED_PLANAR are): 1 POINT");
  }
  const PreparedRoi p = prepare_roi(s.rois[0]);
  CHECK_EQ(p.stack.sections.size(), std::size_t{3});
  CHECK_EQ(p.stats.min_spacing, 10.0);
  CHECK_EQ(p.stats.max_spacing, 10.0);
  CHECK_EQ(violations(p.stack), 0);
}

STRATA_TEST(dicompyler_inventory) {
  const RtStructSet s = load("dicompyler_rtss.dcm");
  const std::vector<std::pair<std::string, std::size_t>> want = {
      {"BODY", 141}, {"Areola", 0}, {"Borders", 2}, {"Breast", 48}, {"Heart", 33},
      {"Lt Lung", 165}, {"Nodes", 4}, {"Scar", 6}, {"Tumor Bed", 18}, {"Tumor Bed Block", 24}};
  REQUIRE(s.rois.size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    CHECK_EQ(s.rois[i].name, want[i].first);
    CHECK_EQ(s.rois[i].contours.size(), want[i].second);
    for (const auto& c : s.rois[i].contours) CHECK(c.type == ContourType::ClosedPlanar);
  }
  const RtRoi& body = roi_named(s, "BODY");
  const RtRoi& lung = roi_named(s, "Lt Lung");
  CHECK_EQ(point_count(body), std::size_t{51846});
  CHECK_EQ(point_count(lung), std::size_t{19956});
  CHECK_EQ(roi_planes(body).positions.size(), std::size_t{98});
  CHECK_EQ(roi_planes(lung).positions.size(), std::size_t{80});
  CHECK_EQ(per_plane(body).size(), std::size_t{98});  // the same, counted by exact z

  const PreparedRoi pb = prepare_roi(body, keep_all());
  const PreparedRoi pl = prepare_roi(lung, keep_all());
  CHECK_EQ(pb.stats.max_contours_per_section, std::size_t{4});
  CHECK_EQ(pl.stats.max_contours_per_section, std::size_t{7});
  CHECK_EQ(pb.stats.holes, std::size_t{2});
  CHECK_EQ(pl.stats.holes, std::size_t{77});
  CHECK(pb.stats.max_spacing - pb.stats.min_spacing < 1e-9);  // decimal z: 3 mm up to rounding
  CHECK(std::fabs(pb.stats.min_spacing - 3.0) < 1e-9);

  // The README's "4-point contours of zero area" are those below 1 mm^2 (its toolkit
  // rounds areas to whole mm^2): with that threshold exactly 14, 19 and 1 are dropped, and
  // all of them have 4 points.
  PrepareOptions one;
  one.min_area_mm2 = 1.0;
  for (const auto& [name, dropped] :
       std::vector<std::pair<std::string, std::size_t>>{{"BODY", 14}, {"Lt Lung", 19}, {"Breast", 1}}) {
    const RtRoi& r = roi_named(s, name);
    const PreparedRoi p = prepare_roi(r, one);
    CHECK_EQ(p.stats.dropped_tiny, dropped);
    std::size_t small4 = 0;
    for (const auto& c : r.contours) {
      std::vector<Point2> q;
      for (const auto& v : c.points) q.push_back({v.x, v.y});
      if (std::fabs(shoelace(q)) < 1.0) {
        ++small4;
        CHECK_EQ(c.points.size(), std::size_t{4});
      }
    }
    CHECK_EQ(small4, dropped);
  }
}

STRATA_TEST(rtutils_inventory) {
  const RtStructSet a = load("rtutils_rt.dcm");
  REQUIRE(a.rois.size() == 1);
  const RtRoi& r = a.rois[0];
  REQUIRE(r.contours.size() == 2);
  CHECK_EQ(r.contours[0].points.size(), std::size_t{4});
  CHECK_EQ(r.contours[1].points.size(), std::size_t{8});
  CHECK_EQ(roi_planes(r).positions.size(), std::size_t{1});
  const PreparedRoi p = prepare_roi(r);
  CHECK_EQ(p.stats.duplicate_points, std::size_t{1});  // the repeated vertex of the hole
  CHECK_EQ(p.stats.outer_contours, std::size_t{1});
  CHECK_EQ(p.stats.holes, std::size_t{1});
  CHECK_EQ(violations(p.stack), 0);

  const RtStructSet d = load("rtutils_dummy_rt.dcm");
  REQUIRE(d.rois.size() == 4);
  const std::size_t points[4] = {356, 418, 315, 1015};
  const std::size_t revisiting[4] = {0, 1, 0, 3};
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK_EQ(d.rois[i].name, "ROI-" + std::to_string(i + 1));
    CHECK_EQ(point_count(d.rois[i]), points[i]);
    CHECK(roi_planes(d.rois[i]).positions == (std::vector<double>{60, 65, 70}));
    // Contours that visit a point twice (counted here directly).
    std::size_t twice = 0;
    for (const auto& c : d.rois[i].contours) {
      std::set<std::pair<double, double>> seen;
      bool again = false;
      for (std::size_t k = 0; k < c.points.size(); ++k) {
        const auto key = std::make_pair(c.points[k].x, c.points[k].y);
        const bool repeat_of_previous =
            k > 0 && c.points[k].x == c.points[k - 1].x && c.points[k].y == c.points[k - 1].y;
        if (seen.count(key) && !repeat_of_previous) again = true;
        seen.insert(key);
      }
      twice += again;
    }
    CHECK_EQ(twice, revisiting[i]);
    // They are MIM keyholes: a channel into a hole and back along the same segment.
    const PreparedRoi p = prepare_roi(d.rois[i]);
    CHECK_EQ(p.stats.keyholes_split, revisiting[i]);
    CHECK_EQ(p.stats.holes, revisiting[i]);
    CHECK_EQ(violations(p.stack), 0);
    // Splitting a keyhole keeps the region: the keyhole contour's area is outer - hole.
    double in = 0, out = 0;
    for (const auto& c : d.rois[i].contours) {
      std::vector<Point2> q;
      for (const auto& v : c.points) q.push_back({v.x, v.y});
      in += std::fabs(shoelace(q));
    }
    for (const auto& sec : p.stack.sections)
      for (const auto& c : sec.contours) out -= shoelace(c.points);  // outer cw: positive
    CHECK(std::fabs(in - out) < 1e-9 * in);
  }
}

STRATA_TEST(every_prepared_roi_obeys_the_input_rules) {
  std::size_t rois = 0;
  for (const char* f : {"pydicom_rtstruct.dcm", "dicompyler_rtss.dcm", "rtutils_rt.dcm",
                        "rtutils_dummy_rt.dcm"}) {
    for (const RtRoi& r : load(f).rois) {
      const PreparedRoi p = prepare_roi(r);
      CHECK_EQ(violations(p.stack), 0);
      ++rois;
    }
  }
  CHECK_EQ(rois, std::size_t{18});
}

STRATA_TEST(unrepaired_sections_keep_exactly_their_points) {
  // BODY and Lt Lung need no repair: each prepared section holds exactly the points of
  // its plane (orientation may be reversed, nothing added, lost or moved).
  const RtStructSet s = load("dicompyler_rtss.dcm");
  for (const char* name : {"BODY", "Lt Lung", "Heart"}) {
    const RtRoi& r = roi_named(s, name);
    std::map<double, std::vector<std::pair<double, double>>> in;
    for (const auto& c : r.contours)
      for (const auto& v : c.points) in[v.z].push_back({v.x, v.y});
    const PreparedRoi p = prepare_roi(r, keep_all());
    REQUIRE(p.stack.sections.size() == in.size());
    auto it = in.begin();
    for (const auto& sec : p.stack.sections) {
      CHECK_EQ(sec.z, it->first);
      std::vector<std::pair<double, double>> got;
      for (const auto& c : sec.contours)
        for (const auto& v : c.points) got.push_back({v.x, v.y});
      std::sort(got.begin(), got.end());
      std::sort(it->second.begin(), it->second.end());
      CHECK(got == it->second);
      ++it;
    }
  }
}

// ---- Synthetic structures --------------------------------------------------------------

namespace {

RtContour closed(const std::vector<Point3>& pts, ContourType t = ContourType::ClosedPlanar) {
  RtContour c;
  c.type = t;
  c.geometric_type = t == ContourType::ClosedPlanar ? "CLOSED_PLANAR" : "OTHER";
  c.points = pts;
  c.declared_points = static_cast<long>(pts.size());
  return c;
}

RtContour axial(const std::vector<Point2>& pts, double z) {
  std::vector<Point3> p;
  for (const auto& q : pts) p.push_back({q.x, q.y, z});
  return closed(p);
}

RtRoi roi_of(std::vector<RtContour> cs) {
  RtRoi r;
  r.number = 5;
  r.name = "S";
  r.has_contour_item = true;
  r.contours = std::move(cs);
  return r;
}

std::string geometry_error(const RtRoi& r) {
  try {
    prepare_roi(r);
  } catch (const RtGeometryError& e) {
    return e.what();
  }
  return "no error";
}

double region_area(const strata::geom::Section& s) {
  double a = 0;
  for (const auto& c : s.contours) a -= shoelace(c.points);
  return a;
}

}  // namespace

STRATA_TEST(sagittal_and_coronal_planes_are_exact_permutations) {
  const std::vector<Point2> sq = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  std::vector<RtContour> sag, cor;
  for (double h : {-2.5, 0.5, 3.5}) {
    std::vector<Point3> a, b;
    for (const auto& q : sq) {
      a.push_back({h, q.x + 0.1, q.y - 0.3});  // x = h
      b.push_back({q.y + 0.7, h, q.x - 0.9});  // y = h
    }
    sag.push_back(closed(a));
    cor.push_back(closed(b));
  }
  const PreparedRoi ps = prepare_roi(roi_of(sag));
  const PreparedRoi pc = prepare_roi(roi_of(cor));
  CHECK(ps.frame.orientation == PlaneOrientation::Sagittal);
  CHECK(pc.frame.orientation == PlaneOrientation::Coronal);
  for (const PreparedRoi* p : {&ps, &pc}) {
    REQUIRE(p->stack.sections.size() == 3);
    CHECK_EQ(p->stack.sections[0].z, -2.5);
    CHECK_EQ(p->stack.sections[2].z, 3.5);
    CHECK_EQ(violations(p->stack), 0);
    for (const auto& s : p->stack.sections) {
      CHECK_EQ(s.contours.size(), std::size_t{1});
      // Local (x, y) are the input coordinates, bit for bit.
      for (const auto& v : s.contours[0].points) {
        const Point3 back = p->frame.to_patient({v.x, v.y, s.z});
        CHECK(p->frame.to_local(back) == (Point3{v.x, v.y, s.z}));
      }
    }
  }
  // A mesh in the local frame maps back, its orientation kept (signed volume unchanged).
  strata::geom::SurfaceMesh tet;
  tet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  auto volume = [](const strata::geom::SurfaceMesh& m) {
    double v = 0;
    for (const auto& t : m.triangles) {
      const Point3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
      v += a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
    }
    return v / 6;
  };
  const double v0 = volume(tet);
  CHECK(v0 > 0);
  for (const PreparedRoi* p : {&ps, &pc}) {
    strata::geom::SurfaceMesh m = tet;
    to_patient(p->frame, m);
    CHECK_EQ(volume(m), v0);
    CHECK(m.vertices[1] == p->frame.to_patient({1, 0, 0}));
  }
  // Sagittal local (x, y) = patient (y, z).
  std::set<std::pair<double, double>> want, got;
  for (const auto& v : sag[0].points) want.insert({v.y, v.z});
  for (const auto& v : ps.stack.sections[0].contours[0].points) got.insert({v.x, v.y});
  CHECK(want == got);
}

STRATA_TEST(oblique_planes_are_rotated_to_z_const) {
  // Axial squares of side 10 every 2 mm, rotated by 30 degrees about (1, 1, 0)/sqrt 2.
  const double pi = std::acos(-1.0);
  const double c = std::cos(pi / 6), s = std::sin(pi / 6), k = 1 / std::sqrt(2.0);
  auto rot = [&](Point3 p) {  // Rodrigues
    const Point3 a{k, k, 0};
    const double d = a.x * p.x + a.y * p.y + a.z * p.z;
    const Point3 x{a.y * p.z - a.z * p.y, a.z * p.x - a.x * p.z, a.x * p.y - a.y * p.x};
    return Point3{p.x * c + x.x * s + a.x * d * (1 - c), p.y * c + x.y * s + a.y * d * (1 - c),
                  p.z * c + x.z * s + a.z * d * (1 - c)};
  };
  std::vector<RtContour> cs;
  for (int i = 0; i < 5; ++i) {
    std::vector<Point3> pts;
    for (const auto& q : std::vector<Point2>{{0, 0}, {10, 0}, {10, 10}, {0, 10}})
      pts.push_back(rot({q.x + 3 * i, q.y, 2.0 * i}));
    cs.push_back(closed(pts));
  }
  const PreparedRoi p = prepare_roi(roi_of(cs));
  CHECK(p.frame.orientation == PlaneOrientation::Oblique);
  const Point3 n = rot({0, 0, 1});
  const double align = p.frame.n.x * n.x + p.frame.n.y * n.y + p.frame.n.z * n.z;
  CHECK(std::fabs(std::fabs(align) - 1) < 1e-12);
  REQUIRE(p.stack.sections.size() == 5);
  CHECK(std::fabs(p.stats.min_spacing - 2) < 1e-9 && std::fabs(p.stats.max_spacing - 2) < 1e-9);
  CHECK_EQ(violations(p.stack), 0);
  for (const auto& sec : p.stack.sections) {
    CHECK(std::fabs(region_area(sec) - 100) < 1e-9);
    for (const auto& v : sec.contours[0].points) {
      const Point3 q = p.frame.to_patient({v.x, v.y, sec.z});
      const Point3 l = p.frame.to_local(q);
      CHECK(std::fabs(l.x - v.x) < 1e-12 && std::fabs(l.y - v.y) < 1e-12 &&
            std::fabs(l.z - sec.z) < 1e-12);
    }
  }
  // Every input point comes back to itself through the local frame.
  for (const auto& ct : cs)
    for (const auto& v : ct.points) {
      const Point3 q = p.frame.to_patient(p.frame.to_local(v));
      CHECK(std::fabs(q.x - v.x) < 1e-12 && std::fabs(q.y - v.y) < 1e-12 &&
            std::fabs(q.z - v.z) < 1e-12);
    }
}

STRATA_TEST(planes_that_are_not_parallel_are_refused) {
  const RtRoi r = roi_of({axial({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 0),
                          closed({{0, 0, 5}, {10, 0, 5}, {10, 10, 8}, {0, 10, 8}})});
  const std::string e = geometry_error(r);
  CHECK(e.find("ROI 5 'S': contour ") == 0);
  CHECK(e.find("is not in a plane perpendicular to the common normal") != std::string::npos);
  CHECK(e.find("the planes of a structure must be parallel") != std::string::npos);
  try {
    prepare_roi(r);
  } catch (const strata::io::InputError& base) {  // the CLI's usual catch
    CHECK_EQ(base.file(), "ROI 5 'S'");
    CHECK(base.message().find("contour 0 (item at byte 0) is not in a plane") == 0);
  }
}

STRATA_TEST(keyhole_becomes_outer_and_hole) {
  const RtRoi r = roi_of({axial({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 5}, {3, 5}, {3, 7},
                                 {7, 7}, {7, 3}, {3, 3}, {3, 5}, {0, 5}},
                                1)});
  const PreparedRoi p = prepare_roi(r);
  CHECK_EQ(p.stats.keyholes_split, std::size_t{1});
  REQUIRE(p.stack.sections.size() == 1);
  CHECK_EQ(p.stack.sections[0].contours.size(), std::size_t{2});
  std::size_t holes = 0;
  CHECK_EQ(violations(p.stack, &holes), 0);
  CHECK_EQ(holes, std::size_t{1});
  CHECK_EQ(region_area(p.stack.sections[0]), 84.0);
  CHECK(p.warnings.empty());
}

STRATA_TEST(figure_eight_pinch_is_split_and_separated) {
  const RtRoi r =
      roi_of({axial({{0, 0}, {2, 0}, {2, 2}, {4, 2}, {4, 4}, {2, 4}, {2, 2}, {0, 2}}, 0)});
  const PreparedRoi p = prepare_roi(r);
  CHECK_EQ(p.stats.pinches_split, std::size_t{1});
  CHECK_EQ(p.stats.pinch_cuts, std::size_t{1});
  REQUIRE(p.stack.sections.size() == 1);
  CHECK_EQ(p.stack.sections[0].contours.size(), std::size_t{2});
  std::size_t holes = 0;
  CHECK_EQ(violations(p.stack, &holes), 0);
  CHECK_EQ(holes, std::size_t{0});
  const double a = region_area(p.stack.sections[0]);
  CHECK(a < 8 && a > 8 - 1e-3);
  REQUIRE(p.warnings.size() == 2);
  CHECK_EQ(p.warnings[0], "ROI 5 'S': plane at 0 mm: contour 0 visits (2, 2) twice; split there");
  CHECK_EQ(p.warnings[1], "ROI 5 'S': plane at 0 mm: contour 0 touches another piece at (2, 2); "
                          "the vertex is cut off by up to 0.01 mm");
}

STRATA_TEST(pinched_in_hole_becomes_a_hole) {
  const RtRoi r = roi_of(
      {axial({{0, 0}, {10, 0}, {10, 10}, {5, 10}, {4, 6}, {6, 6}, {5, 10}, {0, 10}}, 0)});
  const PreparedRoi p = prepare_roi(r);
  CHECK_EQ(p.stats.pinches_split, std::size_t{1});
  std::size_t holes = 0;
  CHECK_EQ(violations(p.stack, &holes), 0);
  CHECK_EQ(holes, std::size_t{1});
  const double a = region_area(p.stack.sections[0]);
  CHECK(a > 96 && a < 96 + 1e-3);
}

STRATA_TEST(contours_touching_at_a_corner_are_separated) {
  const RtRoi r = roi_of({axial({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 0),
                          axial({{2, 2}, {5, 2}, {5, 5}, {2, 5}}, 0)});
  const PreparedRoi p = prepare_roi(r);
  CHECK_EQ(p.stats.pinch_cuts, std::size_t{1});
  CHECK_EQ(violations(p.stack), 0);
}

namespace {
// Even-odd membership of p in the region of the rings.
bool in_region(const std::vector<std::vector<Point2>>& rings, const Point2& p) {
  bool in = false;
  for (const auto& r : rings) in ^= inside(p, r);
  return in;
}
// Compares the even-odd region of the input contours with the prepared section on a grid
// of points off every line of the test shapes (step 0.25, offset 0.125). Returns mismatches.
int region_mismatches(const RtRoi& r, const strata::geom::Section& sec, double lo, double hi) {
  std::vector<std::vector<Point2>> in, out;
  for (const auto& c : r.contours) {
    std::vector<Point2> q;
    for (const auto& v : c.points) q.push_back({v.x, v.y});
    in.push_back(q);
  }
  for (const auto& c : sec.contours) out.push_back(c.points);
  int bad = 0, inside_points = 0;
  for (double x = lo + 0.125; x < hi; x += 0.25)
    for (double y = lo + 0.125; y < hi; y += 0.25) {
      const bool a = in_region(in, {x, y});
      bad += a != in_region(out, {x, y});
      inside_points += a;
    }
  return inside_points > 0 ? bad : -1;
}
}  // namespace

STRATA_TEST(crossing_and_overlapping_contours_are_combined_by_xor) {
  const RtRoi crossing = roi_of({axial({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 2),
                                 axial({{2, 2}, {6, 2}, {6, 6}, {2, 6}}, 2)});
  PreparedRoi p = prepare_roi(crossing);
  CHECK_EQ(p.stats.xor_sections, std::size_t{1});
  REQUIRE(p.stack.sections.size() == 1);
  CHECK_EQ(violations(p.stack), 0);
  CHECK_EQ(region_mismatches(crossing, p.stack.sections[0], -1, 7), 0);
  CHECK(std::fabs(region_area(p.stack.sections[0]) - 24) < 1e-3);  // 16 + 16 - 2 * 4
  REQUIRE(!p.warnings.empty());
  CHECK(p.warnings[0].find("ROI 5 'S': plane at 2 mm: contours 0 and 1 cross, touch or overlap "
                           "near") == 0);
  CHECK(p.warnings[0].find("; the plane's contours are combined by XOR (even-odd)") != std::string::npos);

  // A vertex on another contour's edge; a self-crossing bow-tie; a contour inside another
  // that crosses it; squares sharing an edge (which cancels: one rectangle).
  const RtRoi t_touch = roi_of({axial({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 0),
                                axial({{4, 2}, {6, 1}, {6, 3}}, 0)});
  const RtRoi bowtie = roi_of({axial({{0, 0}, {4, 4}, {4, 0}, {0, 2}}, 0)});
  const RtRoi poke = roi_of({axial({{0, 0}, {6, 0}, {6, 6}, {0, 6}}, 0),
                             axial({{1, 1}, {3, 1}, {3, 7}, {1, 5}}, 0),
                             axial({{4, 4}, {5, 4}, {5, 5}}, 0)});
  const RtRoi shared = roi_of({axial({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 0),
                               axial({{2, 0}, {4, 0}, {4, 2}, {2, 2}}, 0)});
  for (const RtRoi* r : {&t_touch, &bowtie, &poke, &shared}) {
    p = prepare_roi(*r);
    CHECK_EQ(p.stats.xor_sections, std::size_t{1});
    REQUIRE(p.stack.sections.size() == 1);
    CHECK_EQ(violations(p.stack), 0);
    CHECK_EQ(region_mismatches(*r, p.stack.sections[0], -1, 8), 0);
  }
  p = prepare_roi(shared);
  REQUIRE(p.stack.sections[0].contours.size() == 1);
  CHECK_EQ(region_area(p.stack.sections[0]), 8.0);
  CHECK_EQ(p.stack.sections[0].contours[0].points.size(), std::size_t{6});
}

STRATA_TEST(tiny_contours_are_dropped_and_leave_an_empty_section) {
  const RtRoi r = roi_of({axial({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 0),
                          axial({{5, 5}, {5.2, 5}, {5.2, 5.2}, {5, 5.2}}, 2),
                          axial({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 4),
                          axial({{1, 1}, {2, 2}, {3, 3}, {2, 2}}, 4)});
  const PreparedRoi p = prepare_roi(r);
  REQUIRE(p.stack.sections.size() == 3);
  CHECK(p.stack.sections[1].contours.empty());
  CHECK_EQ(p.stack.sections[1].z, 2.0);
  CHECK_EQ(p.stack.sections[2].contours.size(), std::size_t{1});
  CHECK_EQ(p.stats.dropped_tiny, std::size_t{2});
  REQUIRE(p.warnings.size() == 2);
  CHECK_EQ(p.warnings[0], "ROI 5 'S': plane at 2 mm: contour 1 (item at byte 0) of area 0.04 "
                          "mm^2 is below 0.1 mm^2; dropped");
  CHECK_EQ(p.warnings[1], "ROI 5 'S': plane at 4 mm: contour 3 (item at byte 0) has no area; dropped");
}

STRATA_TEST(spikes_and_repeated_points_are_removed) {
  const RtRoi r = roi_of({axial({{0, 0}, {10, 0}, {10, 0}, {10, 5}, {15, 5}, {12, 5}, {10, 10},
                                 {0, 10}, {0, 0}},
                                0)});
  const PreparedRoi p = prepare_roi(r);
  CHECK_EQ(p.stats.duplicate_points, std::size_t{2});
  REQUIRE(p.stack.sections.size() == 1);
  REQUIRE(p.stack.sections[0].contours.size() == 1);
  CHECK_EQ(p.stack.sections[0].contours[0].points.size(), std::size_t{6});
  CHECK_EQ(violations(p.stack), 0);
  CHECK_EQ(region_area(p.stack.sections[0]), 105.0);
}

STRATA_TEST(only_closed_planar_contours_are_used) {
  RtRoi r = roi_of({axial({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 0)});
  RtContour open = closed({{0, 0, 1}, {1, 1, 1}});
  open.type = ContourType::OpenPlanar;
  RtContour point = closed({{0, 0, 1}});
  point.type = ContourType::Point;
  r.contours.push_back(open);
  r.contours.push_back(point);
  r.contours.push_back(point);
  const PreparedRoi p = prepare_roi(r);
  CHECK_EQ(p.stats.skipped_contours, std::size_t{3});
  CHECK_EQ(p.stack.sections.size(), std::size_t{1});
  REQUIRE(!p.warnings.empty());
  CHECK_EQ(p.warnings[0], "ROI 5 'S': 3 contour(s) not reconstructed (only CLOSED_PLANAR are): "
                          "1 OPEN_PLANAR, 2 POINT");
}

STRATA_TEST_MAIN()
