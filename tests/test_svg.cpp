// The per-section SVG pictures: files exist, are well-formed XML, and draw exactly what the
// refined planes hold (triangles, contours, skeleton edges, points by kind).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "strata/delaunay2d/plane.hpp"
#include "strata/io/svg.hpp"
#include "strata/slab3d/reconstruct.hpp"
#include "support/check.hpp"
#include "support/d2d_shapes.hpp"

namespace fs = std::filesystem;
using namespace strata;
using delaunay2d::PlaneTriangulation;
using delaunay2d::VertexKind;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

// A tiny XML check: tags balance, attribute quotes pair up, no stray '<' or '&' in text.
bool well_formed(const std::string& s, std::string& why) {
  std::vector<std::string> open;
  std::size_t i = 0;
  bool root_seen = false;
  while (i < s.size()) {
    if (s[i] != '<') {
      if (s[i] == '&' || s[i] == '>') return why = "stray character in text", false;
      if (open.empty() && !std::isspace(static_cast<unsigned char>(s[i])))
        return why = "text outside the root", false;
      ++i;
      continue;
    }
    const std::size_t end = s.find('>', i);
    if (end == std::string::npos) return why = "unterminated tag", false;
    const std::string tag = s.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) return why = "empty tag", false;
    if (count(tag, "\"") % 2 != 0 || tag.find('<') != std::string::npos)
      return why = "bad attributes in <" + tag + ">", false;
    if (tag[0] == '?') {
      if (tag.back() != '?' || root_seen) return why = "bad declaration", false;
      continue;
    }
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return why = "unbalanced </" + tag, false;
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (open.empty() && root_seen) return why = "second root element", false;
    root_seen = true;
    if (tag.back() != '/') open.push_back(name);
  }
  if (!open.empty()) return why = "unclosed <" + open.back() + ">", false;
  if (!root_seen) return why = "no element", false;
  return true;
}

geom::Section section(double z, std::vector<geom::Contour> contours) {
  geom::Section s;
  s.z = z;
  s.contours = std::move(contours);
  return s;
}

// One big disk under two small disks under a star and a disk: branchings, so step (d)
// puts skeleton points; the star's spikes need containment and obtuse points. Plus an
// empty section on top.
geom::ContourStack branching_stack() {
  geom::ContourStack st;
  st.sections.push_back(section(0.0, {test::circle(0, 0, 10, 48)}));
  st.sections.push_back(section(1.0, {test::circle(-5, 0, 3.5, 24), test::circle(5, 0, 3.5, 24)}));
  st.sections.push_back(section(2.0, {test::star(-5, 0, 2, 4.5, 7, 25, 2), test::circle(5, 0, 3, 20)}));
  st.sections.push_back(section(3.0, {}));
  return st;
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("strata_test_svg_" + name);
  fs::remove_all(p);
  return p;
}

std::size_t kind_count(const PlaneTriangulation& p, VertexKind k) {
  std::size_t n = 0;
  for (delaunay2d::VertexId v = 0; v < p.vertex_count(); ++v) n += p.kind(v) == k;
  return n;
}

}  // namespace

STRATA_TEST(refined_planes_match_the_reconstruction) {
  const geom::ContourStack st = branching_stack();
  for (bool skeleton : {false, true}) {
    const auto planes = io::refined_section_planes(st, skeleton);
    REQUIRE(planes.size() == st.sections.size());
    std::size_t b = 0, c = 0, d = 0;
    for (const auto& p : planes) {
      CHECK(p.validate().ok);
      b += p.stats().added_containment;
      c += p.stats().added_obtuse;
      d += p.stats().added_skeleton;
    }
    slab3d::ReconstructOptions opt;
    opt.skeleton_points = skeleton;
    opt.threads = 2;
    const slab3d::Reconstruction r = slab3d::reconstruct(st, opt);
    CHECK_EQ(b, r.stats.added_containment);
    CHECK_EQ(c, r.stats.added_obtuse);
    CHECK_EQ(d, r.stats.added_skeleton);
    CHECK(b + c > 0);
    CHECK(skeleton ? d > 0 : d == 0);
  }
}

STRATA_TEST(every_section_drawn_with_what_its_plane_holds) {
  const geom::ContourStack st = branching_stack();
  const fs::path dir = scratch("sections") / "nested";  // parents are created
  io::write_section_svgs(dir.string(), st, true);
  const auto planes = io::refined_section_planes(st, true);
  // The view shared by all pictures and the part of it the frame shows (svg.cpp: the
  // larger extent of the view fills 92% of the square frame, centred).
  double lox = 1e300, loy = 1e300, hix = -1e300, hiy = -1e300;
  for (const auto& p : planes) {
    if (p.vertex_count() == 0) continue;
    const delaunay2d::Box b = p.bounding_box();
    lox = std::min(lox, b.lo.x), loy = std::min(loy, b.lo.y);
    hix = std::max(hix, b.hi.x), hiy = std::max(hiy, b.hi.y);
  }
  const double half = 0.5 * std::max(hix - lox, hiy - loy) / 0.92 * 0.999;
  const double cx = 0.5 * (lox + hix), cy = 0.5 * (loy + hiy);

  std::size_t skeleton_markers = 0;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    char name[48];
    std::snprintf(name, sizeof name, "section_%03zu.svg", i);
    const fs::path file = dir / name;
    REQUIRE(fs::is_regular_file(file));
    const std::string svg = slurp(file);
    std::string why;
    CHECK(well_formed(svg, why));
    if (!why.empty()) std::fprintf(stderr, "%s: %s\n", name, why.c_str());

    const PlaneTriangulation& p = planes[i];
    const delaunay2d::Triangulation& tri = p.triangulation();
    std::size_t inside = 0;
    for (delaunay2d::TriangleId t = 0; t < tri.triangle_count(); ++t)
      inside += !tri.is_infinite(t) && p.is_inside(t);
    CHECK_EQ(count(svg, "<polygon "), tri.finite_triangle_count());
    CHECK_EQ(count(svg, "class=\"tri-in\""), inside);
    CHECK_EQ(count(svg, "class=\"tri-out\""), tri.finite_triangle_count() - inside);

    std::set<std::uint32_t> contours;
    for (const auto& e : p.contour_edges()) contours.insert(e.contour);
    CHECK_EQ(contours.size(), st.sections[i].contours.size());
    CHECK_EQ(count(svg, "class=\"contour\""), contours.size());

    CHECK_EQ(p.stats().unresolved_obtuse, 0u);  // then the IVS lies inside: all drawn
    CHECK_EQ(count(svg, "class=\"ivs\""), p.internal_skeleton().size());
    // EVS: every edge with a circumcentre in the frame is drawn, none twice.
    const auto evs = p.external_skeleton();
    std::size_t surely = 0;
    for (const auto& e : evs) {
      const geom::Point2 c = p.circumcenter(e.t0);
      surely += std::abs(c.x - cx) < half && std::abs(c.y - cy) < half;
    }
    const std::size_t dashed = count(svg, "class=\"evs\"");
    CHECK(dashed >= surely);
    CHECK(dashed <= evs.size());
    if (!evs.empty()) CHECK(surely > 0);

    CHECK_EQ(count(svg, "class=\"pt-contour\""), kind_count(p, VertexKind::Contour));
    CHECK_EQ(count(svg, "class=\"pt-contour\""), p.stats().contour_vertices);
    CHECK_EQ(count(svg, "class=\"pt-containment\""), p.stats().added_containment);
    CHECK_EQ(count(svg, "class=\"pt-obtuse\""), p.stats().added_obtuse);
    CHECK_EQ(count(svg, "class=\"pt-skeleton\""), p.stats().added_skeleton);
    CHECK_EQ(count(svg, "class=\"pt-skeleton\""), kind_count(p, VertexKind::Skeleton));
    skeleton_markers += count(svg, "class=\"pt-skeleton\"");
    // The legend shows one sample of each kind with its count.
    CHECK_EQ(count(svg, "class=\"legend pt-obtuse\""), 1u);
    CHECK_EQ(count(svg, "obtuse (c): " + std::to_string(p.stats().added_obtuse) + "<"), 1u);
  }
  CHECK(skeleton_markers > 0);
  CHECK(!fs::exists(dir / "section_004.svg"));
  fs::remove_all(scratch("sections"));
}

STRATA_TEST(every_evs_edge_of_an_annulus_is_drawn) {
  // Regular polygons: all outside circumcentres are the centre of the hole, every ray
  // starts inside the region, so nothing is clipped away.
  const PlaneTriangulation p({test::circle(0, 0, 10, 24), test::circle(0, 0, 4, 8)}, 0.0);
  std::ostringstream out;
  io::write_plane_svg(out, p, 7, p.bounding_box());
  const std::string svg = out.str();
  std::string why;
  CHECK(well_formed(svg, why));
  const auto evs = p.external_skeleton();
  REQUIRE(!evs.empty());
  CHECK_EQ(count(svg, "class=\"evs\""), evs.size());
  CHECK_EQ(count(svg, "class=\"ivs\""), p.internal_skeleton().size());
  CHECK_EQ(count(svg, "class=\"contour\""), 2u);
  CHECK(svg.find("section 7 ") != std::string::npos);
  // The well-formedness check itself must be able to fail.
  CHECK(!well_formed("<svg><g></svg>", why));
  CHECK(!well_formed("<svg a=\"1></svg>", why));
  CHECK(!well_formed(svg.substr(0, svg.size() - 8), why));
}

STRATA_TEST(output_is_deterministic) {
  const geom::ContourStack st = branching_stack();
  const fs::path a = scratch("det_a"), b = scratch("det_b");
  io::write_section_svgs(a.string(), st, true);
  io::write_section_svgs(b.string(), st, true);
  for (const char* f : {"section_000.svg", "section_001.svg", "section_002.svg", "section_003.svg"})
    CHECK(slurp(a / f) == slurp(b / f));
  fs::remove_all(a);
  fs::remove_all(b);
}

STRATA_TEST(unwritable_directory_is_a_typed_error_naming_the_path) {
  const fs::path base = scratch("blocked");
  fs::create_directories(base);
  { std::ofstream(base / "file") << "x"; }
  const std::string dir = (base / "file" / "sub").string();
  bool thrown = false;
  try {
    io::write_section_svgs(dir, branching_stack(), false);
  } catch (const io::SvgWriteError& e) {
    thrown = true;
    CHECK(e.path().find("file") != std::string::npos);
    CHECK(std::string(e.what()).find(e.path()) != std::string::npos);
  }
  CHECK(thrown);
  fs::remove_all(base);
}

STRATA_TEST(invalid_contours_throw_before_anything_is_written) {
  geom::ContourStack st;
  geom::Contour line;
  line.points = {{0, 0}, {1, 1}, {2, 2}};  // collinear: degenerate
  st.sections.push_back(section(0.0, {line}));
  const fs::path dir = scratch("invalid");
  CHECK_THROWS(io::write_section_svgs(dir.string(), st, true));
  CHECK(!fs::exists(dir));
}

STRATA_TEST_MAIN()
