// SVG pictures of the refined planes (see svg.hpp). Drawing only: every position here is
// a constructed (rounded) point and decides nothing but where ink goes.
#include "strata/io/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>
#include <utility>

namespace strata::io {
namespace {

using delaunay2d::PlaneTriangulation;
using delaunay2d::VertexKind;
using geom::Point2;

// Layout in pixels: a square frame for the plane, a title above, a legend on the right.
constexpr double kFrameX = 20.0;
constexpr double kFrameY = 40.0;
constexpr double kFrame = 800.0;
constexpr double kLegendX = kFrameX + kFrame + 20.0;
constexpr double kWidth = kLegendX + 230.0;
constexpr double kHeight = kFrameY + kFrame + 20.0;

constexpr const char* kStyle =
    ".tri-in{fill:#d6e6fb;stroke:#7f93ab;stroke-width:0.5}"
    ".tri-out{fill:#fafafa;stroke:#c4c4c4;stroke-width:0.5}"
    ".contour{fill:none;stroke:#000;stroke-width:2.5;stroke-linejoin:round}"
    ".ivs{stroke:#c0392b;stroke-width:1.3}"
    ".evs{stroke:#1e8449;stroke-width:1.1;stroke-dasharray:5,3}"
    ".pt-contour{fill:#000}"
    ".pt-containment{fill:#2471a3;stroke:#fff;stroke-width:0.6}"
    ".pt-obtuse{fill:#e67e22;stroke:#fff;stroke-width:0.6}"
    ".pt-skeleton{fill:#8e44ad;stroke:#fff;stroke-width:0.6}"
    ".frame{fill:none;stroke:#888;stroke-width:1}"
    "text{font-family:sans-serif;font-size:14px;fill:#000}";

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// Data coordinates -> pixels: uniform scale, centred in the frame, y up.
class Mapping {
 public:
  explicit Mapping(const delaunay2d::Box& view) {
    const double w = view.hi.x - view.lo.x, h = view.hi.y - view.lo.y;
    double ext = std::max(w, h);
    if (!(ext > 0.0) || !std::isfinite(ext)) ext = 1.0;
    scale_ = 0.92 * kFrame / ext;
    cx_ = 0.5 * (view.lo.x + view.hi.x);
    cy_ = 0.5 * (view.lo.y + view.hi.y);
    if (!std::isfinite(cx_)) cx_ = 0.0;
    if (!std::isfinite(cy_)) cy_ = 0.0;
  }
  Point2 operator()(const Point2& p) const {
    return {kFrameX + 0.5 * kFrame + (p.x - cx_) * scale_,
            kFrameY + 0.5 * kFrame - (p.y - cy_) * scale_};
  }

 private:
  double scale_ = 1.0, cx_ = 0.0, cy_ = 0.0;
};

// Clips p0 + t d, 0 <= t <= tmax (tmax may be infinite: a ray), to the frame (Liang-Barsky).
bool clip_to_frame(const Point2& p0, const Point2& d, double tmax, Point2& a, Point2& b) {
  if (!std::isfinite(p0.x) || !std::isfinite(p0.y) || !std::isfinite(d.x) ||
      !std::isfinite(d.y))
    return false;
  double t0 = 0.0, t1 = tmax;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {p0.x - kFrameX, kFrameX + kFrame - p0.x, p0.y - kFrameY,
                       kFrameY + kFrame - p0.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  if (!std::isfinite(t1)) return false;  // a ray with d = 0
  a = {p0.x + t0 * d.x, p0.y + t0 * d.y};
  b = {p0.x + t1 * d.x, p0.y + t1 * d.y};
  return true;
}

void line(std::ostream& out, const char* cls, const Point2& a, const Point2& b) {
  out << "<line class=\"" << cls << "\" x1=\"" << num(a.x) << "\" y1=\"" << num(a.y)
      << "\" x2=\"" << num(b.x) << "\" y2=\"" << num(b.y) << "\"/>\n";
}

// One marker of the given kind centred at pixel p; cls is its class attribute.
void marker(std::ostream& out, VertexKind kind, const std::string& cls, const Point2& p) {
  const std::string x = num(p.x), y = num(p.y);
  switch (kind) {
    case VertexKind::Contour:
      out << "<circle class=\"" << cls << "\" cx=\"" << x << "\" cy=\"" << y
          << "\" r=\"2\"/>\n";
      return;
    case VertexKind::Containment:
      out << "<rect class=\"" << cls << "\" x=\"" << num(p.x - 3.5) << "\" y=\""
          << num(p.y - 3.5) << "\" width=\"7\" height=\"7\"/>\n";
      return;
    case VertexKind::Obtuse:
      out << "<path class=\"" << cls << "\" d=\"M" << x << ' ' << num(p.y - 4.5) << 'L'
          << num(p.x + 4.5) << ' ' << num(p.y + 3.5) << 'L' << num(p.x - 4.5) << ' '
          << num(p.y + 3.5) << "Z\"/>\n";
      return;
    case VertexKind::Skeleton:
      out << "<path class=\"" << cls << "\" d=\"M" << x << ' ' << num(p.y - 5) << 'L'
          << num(p.x + 5) << ' ' << y << 'L' << x << ' ' << num(p.y + 5) << 'L'
          << num(p.x - 5) << ' ' << y << "Z\"/>\n";
      return;
    case VertexKind::Steiner:  // a cross
      out << "<path class=\"" << cls << "\" d=\"M" << num(p.x - 4) << ' ' << num(p.y - 4) << 'L'
          << num(p.x + 4) << ' ' << num(p.y + 4) << 'M' << num(p.x - 4) << ' ' << num(p.y + 4) << 'L'
          << num(p.x + 4) << ' ' << num(p.y - 4) << "\"/>\n";
      return;
  }
}

const char* kind_class(VertexKind k) {
  switch (k) {
    case VertexKind::Contour: return "pt-contour";
    case VertexKind::Containment: return "pt-containment";
    case VertexKind::Obtuse: return "pt-obtuse";
    case VertexKind::Skeleton: return "pt-skeleton";
    case VertexKind::Steiner: return "pt-steiner";
  }
  return "pt-contour";
}

void text(std::ostream& out, double x, double y, const std::string& s) {
  out << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\">" << s << "</text>\n";
}

void legend(std::ostream& out, const std::size_t (&counts)[4]) {
  out << "<g class=\"legend\">\n";
  double y = kFrameY + 10.0;
  const double x = kLegendX, tx = kLegendX + 34.0;
  auto row = [&](const std::string& label) {
    text(out, tx, y + 5.0, label);
    y += 24.0;
  };
  out << "<rect class=\"legend tri-in\" x=\"" << num(x) << "\" y=\"" << num(y - 7)
      << "\" width=\"24\" height=\"14\"/>\n";
  row("inside triangle");
  out << "<rect class=\"legend tri-out\" x=\"" << num(x) << "\" y=\"" << num(y - 7)
      << "\" width=\"24\" height=\"14\"/>\n";
  row("outside triangle");
  line(out, "legend contour", {x, y}, {x + 24, y});
  row("contour");
  line(out, "legend ivs", {x, y}, {x + 24, y});
  row("internal skeleton (IVS)");
  line(out, "legend evs", {x, y}, {x + 24, y});
  row("external skeleton (EVS)");
  y += 8.0;
  const char* names[4] = {"contour vertex", "containment (b)", "obtuse (c)", "skeleton (d)"};
  for (int k = 0; k < 4; ++k) {
    const auto kind = static_cast<VertexKind>(k);
    marker(out, kind, std::string("legend ") + kind_class(kind), {x + 12, y});
    row(std::string(names[k]) + ": " + std::to_string(counts[k]));
  }
  out << "</g>\n";
}

}  // namespace

SvgWriteError::SvgWriteError(std::string path, const std::string& reason)
    : std::runtime_error("cannot write " + path + ": " + reason), path_(std::move(path)) {}

void write_plane_svg(std::ostream& out, const PlaneTriangulation& plane, std::size_t section,
                     const delaunay2d::Box& view) {
  const Mapping map(view);
  const delaunay2d::Triangulation& tri = plane.triangulation();
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(kWidth) << "\" height=\""
      << num(kHeight) << "\" viewBox=\"0 0 " << num(kWidth) << ' ' << num(kHeight) << "\">\n"
      << "<style>" << kStyle << "</style>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << num(kWidth) << "\" height=\"" << num(kHeight)
      << "\" fill=\"#fff\"/>\n";
  char title[96];
  std::snprintf(title, sizeof title, "section %zu   z = %.6g", section, plane.z());
  text(out, kFrameX, 26.0, title);

  out << "<g class=\"triangles\">\n";  // (a)-(d): the triangulation, classified
  for (delaunay2d::TriangleId t = 0; t < tri.triangle_count(); ++t) {
    if (tri.is_infinite(t)) continue;
    const delaunay2d::Triangle& tr = tri.triangle(t);
    out << "<polygon class=\"" << (plane.is_inside(t) ? "tri-in" : "tri-out")
        << "\" points=\"";
    for (int i = 0; i < 3; ++i) {
      const Point2 p = map(plane.point(tr.v[i]));
      out << (i ? " " : "") << num(p.x) << ',' << num(p.y);
    }
    out << "\"/>\n";
  }
  out << "</g>\n";

  out << "<g class=\"skeletons\">\n";
  for (const delaunay2d::VoronoiEdge& e : plane.internal_skeleton()) {
    const Point2 c0 = map(plane.circumcenter(e.t0)), c1 = map(plane.circumcenter(e.t1));
    Point2 a, b;
    if (clip_to_frame(c0, {c1.x - c0.x, c1.y - c0.y}, 1.0, a, b)) line(out, "ivs", a, b);
  }
  for (const delaunay2d::VoronoiEdge& e : plane.external_skeleton()) {
    const Point2 c0 = map(plane.circumcenter(e.t0));
    Point2 a, b;
    bool drawn;
    if (tri.is_infinite(e.t1)) {  // a ray to the right of a->b (y flips in pixels)
      const Point2 pa = map(plane.point(e.a)), pb = map(plane.point(e.b));
      const double dx = pb.x - pa.x, dy = pb.y - pa.y;
      drawn = clip_to_frame(c0, {-dy, dx}, std::numeric_limits<double>::infinity(), a, b);
    } else {
      const Point2 c1 = map(plane.circumcenter(e.t1));
      drawn = clip_to_frame(c0, {c1.x - c0.x, c1.y - c0.y}, 1.0, a, b);
    }
    if (drawn) line(out, "evs", a, b);
  }
  out << "</g>\n";

  const auto& pieces = plane.contour_edges();  // one path per contour, pieces in order
  if (!pieces.empty()) out << "<path class=\"contour\" d=\"";
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const delaunay2d::ContourEdge& e = pieces[i];
    const bool first = i == 0 || pieces[i - 1].contour != e.contour;
    if (first && i > 0) out << "Z\"/>\n<path class=\"contour\" d=\"";
    if (first || pieces[i - 1].b != e.a) {
      const Point2 a = map(plane.point(e.a));
      out << 'M' << num(a.x) << ' ' << num(a.y);
    }
    const Point2 b = map(plane.point(e.b));
    out << 'L' << num(b.x) << ' ' << num(b.y);
  }
  if (!pieces.empty()) out << "Z\"/>\n";

  std::size_t counts[4] = {0, 0, 0, 0};
  out << "<g class=\"points\">\n";
  for (int k = 0; k < 4; ++k) {  // contour dots first, inserted points on top
    const auto kind = static_cast<VertexKind>(k);
    for (delaunay2d::VertexId v = 0; v < plane.vertex_count(); ++v) {
      if (plane.kind(v) != kind) continue;
      ++counts[k];
      marker(out, kind, kind_class(kind), map(plane.point(v)));
    }
  }
  out << "</g>\n";
  out << "<rect class=\"frame\" x=\"" << num(kFrameX) << "\" y=\"" << num(kFrameY)
      << "\" width=\"" << num(kFrame) << "\" height=\"" << num(kFrame) << "\"/>\n";
  legend(out, counts);
  out << "</svg>\n";
}

void write_section_svgs(const std::string& dir, const geom::ContourStack& stack,
                        bool skeleton_points) {
  const std::vector<PlaneTriangulation> planes = refined_section_planes(stack, skeleton_points);
  delaunay2d::Box view{{0.0, 0.0}, {0.0, 0.0}};
  bool any = false;
  for (const PlaneTriangulation& p : planes) {
    if (p.vertex_count() == 0) continue;
    const delaunay2d::Box b = p.bounding_box();
    if (!any) {
      view = b;
      any = true;
    } else {
      view.lo = {std::min(view.lo.x, b.lo.x), std::min(view.lo.y, b.lo.y)};
      view.hi = {std::max(view.hi.x, b.hi.x), std::max(view.hi.y, b.hi.y)};
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw SvgWriteError(dir, ec.message());
  if (!std::filesystem::is_directory(dir, ec)) throw SvgWriteError(dir, "not a directory");
  for (std::size_t i = 0; i < planes.size(); ++i) {
    char name[48];
    std::snprintf(name, sizeof name, "section_%03zu.svg", i);
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw SvgWriteError(path, "cannot create the file");
    write_plane_svg(out, planes[i], i, view);
    out.close();
    if (!out) throw SvgWriteError(path, "write failed");
  }
}

}  // namespace strata::io
