// The phantom generators: every output obeys the input rules (exact brute force), the
// same seed gives the same stack, the paper-sized stand-ins hit the paper's counts, and
// the section areas approach the analytic volumes as the resolution grows.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "phantom_rules.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/io/cnt.hpp"
#include "phantoms/support.hpp"

using namespace strata;
using phantoms::Options;
using phantoms::Phantom;

namespace {

struct Counts {
  std::size_t sections = 0, contours = 0, points = 0;
};
Counts counts(const geom::ContourStack& st) {
  Counts c;
  c.sections = st.sections.size();
  for (const auto& s : st.sections) {
    c.contours += s.contours.size();
    for (const auto& k : s.contours) c.points += k.points.size();
  }
  return c;
}

bool identical(const geom::ContourStack& a, const geom::ContourStack& b) {
  if (a.sections.size() != b.sections.size()) return false;
  for (std::size_t i = 0; i < a.sections.size(); ++i) {
    const auto& s = a.sections[i];
    const auto& t = b.sections[i];
    if (s.z != t.z || s.contours.size() != t.contours.size()) return false;
    for (std::size_t c = 0; c < s.contours.size(); ++c) {
      if (s.contours[c].points.size() != t.contours[c].points.size()) return false;
      for (std::size_t k = 0; k < s.contours[c].points.size(); ++k) {
        if (s.contours[c].points[k] != t.contours[c].points[k]) return false;
      }
    }
  }
  return true;
}

// Sum of region areas times the section's share of z, computed here from nesting depths
// (independent of the generator's orientation and of phantoms::prism_volume).
double prism_sum(const geom::ContourStack& st) {
  const auto& s = st.sections;
  double v = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double lo = i == 0 ? s[0].z - 0.5 * (s[1].z - s[0].z) : 0.5 * (s[i - 1].z + s[i].z);
    const double hi =
        i + 1 == s.size() ? s[i].z + 0.5 * (s[i].z - s[i - 1].z) : 0.5 * (s[i].z + s[i + 1].z);
    v += test::region_area(s[i]) * (hi - lo);
  }
  return v;
}

void check_rules(const char* name, const Phantom& p) {
  const std::string why = test::check_stack_rules(p.stack);
  if (!why.empty()) std::fprintf(stderr, "%s: %s\n", name, why.c_str());
  CHECK(why.empty());
}

const char* const kAnalytic[] = {
    "sphere",          "ellipsoid", "cylinder",      "sheared_cylinder", "torus",  "spindle_torus",
    "merging_spheres", "trouser",   "hollow_sphere", "nested_spheres",   "islands"};
const char* const kPaper[] = {"pelvis", "knee", "heart", "head"};
const char* const kPixel[] = {"pixel_torus", "pixel_spheres", "pixel_organ"};

Phantom make(const std::string& name, int points, int sections, std::uint64_t seed = 1) {
  const auto* g = phantoms::find_generator(name);
  if (g == nullptr) throw std::runtime_error("no generator " + name);
  Options o;
  o.points = points;
  o.sections = sections;
  o.seed = seed;
  return g->make(o);
}

}  // namespace

STRATA_TEST(every_generator_is_listed_and_valid_at_default_options) {
  std::size_t n = 0;
  for (const auto& g : phantoms::generators()) {
    ++n;
    Options o;
    if (std::string(g.name) == "scale") o.points = 2000;
    const Phantom p = g.make(o);
    CHECK(!p.stack.sections.empty());
    check_rules(g.name, p);
    CHECK_EQ(phantoms::find_generator(g.name), &g);
  }
  CHECK_EQ(n, std::size_t{19});
  CHECK(phantoms::find_generator("no_such_phantom") == nullptr);
}

STRATA_TEST(analytic_generators_are_valid_over_a_range_of_resolutions) {
  const int resolutions[][2] = {{6, 10}, {7, 11}, {40, 57}, {300, 12}, {1000, 10}};
  for (const char* name : kAnalytic) {
    for (const auto& r : resolutions) {
      for (std::uint64_t seed : {1ull, 77ull}) check_rules(name, make(name, r[0], r[1], seed));
    }
  }
  // Many thin sections: the polar contours of the balls and the thin top rings of the
  // torus, close to the transitions where two discs merge.
  for (const char* name :
       {"sphere", "torus", "spindle_torus", "merging_spheres", "trouser", "nested_spheres"}) {
    check_rules(name, make(name, 64, 801));
  }
}

STRATA_TEST(paper_sized_stand_ins_hit_the_paper_counts) {
  struct Row {
    const char* name;
    std::size_t sections, contours, points;
  };
  const Row rows[] = {{"pelvis", 23, 84, 2059},
                      {"knee", 42, 106, 2028},
                      {"heart", 29, 58, 1222},
                      {"head", 17, 25, 856}};
  for (const Row& r : rows) {
    for (std::uint64_t seed : {1ull, 2ull, 12345ull}) {
      const Phantom p = make(r.name, 64, 16, seed);
      const Counts c = counts(p.stack);
      CHECK_EQ(c.sections, r.sections);
      CHECK_EQ(c.contours, r.contours);
      CHECK_EQ(c.points, r.points);
      check_rules(r.name, p);
      // Several contours per section somewhere, holes, and a change of the number of
      // outer contours between adjacent sections (branching or an island).
      std::size_t most = 0, holes = 0, changes = 0, last_outer = 0;
      for (std::size_t i = 0; i < p.stack.sections.size(); ++i) {
        const auto& s = p.stack.sections[i];
        most = std::max(most, s.contours.size());
        std::size_t outer = 0;
        for (int d : test::nesting_depths(s)) (d % 2 ? holes : outer) += 1;
        if (i > 0 && outer != last_outer) ++changes;
        last_outer = outer;
      }
      CHECK(most >= 2);
      CHECK(holes >= 1);
      CHECK(changes >= 1);
    }
  }
}

STRATA_TEST(stand_ins_are_valid_for_many_seeds) {
  for (std::uint64_t seed = 100; seed < 140; ++seed) {
    for (const char* name : kPaper) check_rules(name, make(name, 0, 0, seed));
  }
}

STRATA_TEST(same_seed_same_stack_other_seed_other_stack) {
  for (const auto& g : phantoms::generators()) {
    Options o;
    o.points = std::string(g.name) == "scale" ? 3000 : 24;
    o.sections = 12;
    o.seed = 99;
    const Phantom a = g.make(o);
    const Phantom b = g.make(o);
    CHECK(identical(a.stack, b.stack));
    CHECK(a.truth.prism_volume == b.truth.prism_volume);
    o.seed = 100;
    const Phantom c = g.make(o);
    if (identical(a.stack, c.stack)) std::fprintf(stderr, "%s ignores the seed\n", g.name);
    CHECK(!identical(a.stack, c.stack));
  }
}

STRATA_TEST(section_areas_approach_the_analytic_volume) {
  // Relative error of the prism sum (each section extruded over its share of z) against
  // the volume of the ideal solid, and of the trapezoid sum against the volume between
  // the end planes. Both come from the chords of the contours (error ~ 1/points^2) and
  // the spacing (~ 1/sections^2, worse at poles, where the area has a square-root edge).
  for (const char* name : kAnalytic) {
    for (int level = 0; level < 3; ++level) {
      const int np = 16 << (2 * level);  // 16, 64, 256
      const int ns = 8 << (2 * level);   // 8, 32, 128
      const Phantom p = make(name, np, ns < 10 ? 10 : ns);
      REQUIRE(!std::isnan(p.truth.volume));
      const double err = std::fabs(prism_sum(p.stack) - p.truth.volume) / p.truth.volume;
      const double err_between = std::fabs(test::trapezoid_sum(p.stack) - p.truth.volume_between_planes) /
                                 p.truth.volume_between_planes;
      // Four times the points and sections: the error must shrink about 16 times.
      const double tol = 0.1 / (1 << (4 * level));  // 0.1, 0.00625, 0.00039
      if (std::getenv("PHANTOM_VERBOSE") || err > tol || err_between > tol) {
        std::fprintf(stderr, "%s level %d: error %g, between planes %g, tolerance %g\n", name,
                     level, err, err_between, tol);
      }
      CHECK(err <= tol);
      CHECK(err_between <= tol);
      // The library's prism_volume agrees with the sum computed here.
      CHECK(std::fabs(p.truth.prism_volume - prism_sum(p.stack)) <= 1e-9 * p.truth.volume);
    }
  }
}

STRATA_TEST(analytic_topology_is_reported) {
  struct Row {
    const char* name;
    int components, shells, genus;
  };
  const Row rows[] = {{"sphere", 1, 1, 0},          {"torus", 1, 1, 1},
                      {"hollow_sphere", 1, 2, 0},   {"nested_spheres", 2, 3, 0},
                      {"islands", 6, 6, 0},         {"trouser", 1, 1, 0},
                      {"merging_spheres", 1, 1, 0}, {"pixel_torus", 1, 1, 1},
                      {"pixel_organ", 2, 3, 0},     {"spindle_torus", 1, 1, 0}};
  for (const Row& r : rows) {
    const Phantom p = make(r.name, 64, 20);
    CHECK_EQ(p.truth.components, r.components);
    CHECK_EQ(p.truth.shells, r.shells);
    CHECK_EQ(p.truth.genus, r.genus);
  }
  // Contours deep enough where they should be: annuli in the torus, three deep in the
  // nested balls, 1 -> 2 -> 3 contours up the trouser.
  const Phantom t = make("torus", 32, 9);
  for (const auto& s : t.stack.sections) CHECK_EQ(s.contours.size(), std::size_t{2});
  const Phantom n = make("nested_spheres", 32, 21);
  int deepest = 0;
  for (const auto& s : n.stack.sections) {
    for (int d : test::nesting_depths(s)) deepest = std::max(deepest, d);
  }
  CHECK_EQ(deepest, 2);
  const Phantom tr = make("trouser", 32, 40);
  CHECK_EQ(tr.stack.sections.front().contours.size(), std::size_t{1});
  CHECK_EQ(tr.stack.sections.back().contours.size(), std::size_t{3});
  bool two = false;
  for (const auto& s : tr.stack.sections) two = two || s.contours.size() == 2;
  CHECK(two);
  // The spindle torus: rings at both ends, a disc in the middle.
  const Phantom sp = make("spindle_torus", 32, 21);
  CHECK_EQ(sp.stack.sections.front().contours.size(), std::size_t{2});
  CHECK_EQ(sp.stack.sections[10].contours.size(), std::size_t{1});
  CHECK_EQ(sp.stack.sections.back().contours.size(), std::size_t{2});
  // Every island ball meets at least two planes.
  const Phantom is = make("islands", 16, 10);
  std::size_t contours = 0;
  for (const auto& s : is.stack.sections) contours += s.contours.size();
  CHECK(contours >= 10 + 5 * 2);
}

STRATA_TEST(pixel_traced_vertices_lie_on_the_half_integer_grid) {
  for (const char* name : kPixel) {
    for (int np : {16, 100, 400}) {
      const Phantom p = make(name, np, 13, 5);
      check_rules(name, p);
      bool collinear_run = false;
      for (const auto& s : p.stack.sections) {
        for (const auto& c : s.contours) {
          const std::size_t n = c.points.size();
          for (std::size_t k = 0; k < n; ++k) {
            const auto& v = c.points[k];
            // One coordinate an integer, the other an integer plus a half.
            const bool hx = v.x - std::floor(v.x) == 0.5, hy = v.y - std::floor(v.y) == 0.5;
            CHECK(hx != hy);
            CHECK((hx ? std::floor(v.y) == v.y : std::floor(v.x) == v.x));
            if (geom::orient2d(c.points[(k + n - 1) % n], v, c.points[(k + 1) % n]) == 0) {
              collinear_run = true;
            }
          }
        }
      }
      CHECK(collinear_run || np == 16);
    }
  }
}

STRATA_TEST(pixel_traced_areas_approach_the_analytic_volume) {
  for (const char* name : kPixel) {
    for (int np : {64, 192, 576}) {
      const Phantom p = make(name, np, np / 8);
      const double err = std::fabs(prism_sum(p.stack) - p.truth.volume) / p.truth.volume;
      // The outline is off by up to half a pixel, on average much less: the error must
      // shrink at least as fast as the pixel does relative to the object.
      const double tol = 2.0 / np;
      const double err_between = std::fabs(test::trapezoid_sum(p.stack) - p.truth.volume_between_planes) /
                                 p.truth.volume_between_planes;
      if (std::getenv("PHANTOM_VERBOSE") || err > tol || err_between > 2.0 * tol) {
        std::fprintf(stderr, "%s at %d points: error %g, between planes %g, tolerance %g\n", name,
                     np, err, err_between, tol);
      }
      CHECK(err <= tol);
      CHECK(err_between <= 2.0 * tol);  // plus the trapezoid rule's error
    }
  }
}

STRATA_TEST(scale_hits_the_vertex_count_exactly) {
  std::size_t previous_sections = 0;
  for (std::uint64_t n : {100ull, 1000ull, 4321ull, 10000ull, 54321ull}) {
    const Phantom p = phantoms::scale(n, 3);
    const Counts c = counts(p.stack);
    CHECK_EQ(c.points, static_cast<std::size_t>(n));
    CHECK(c.sections >= previous_sections);
    previous_sections = c.sections;
    std::size_t per = p.stack.sections.front().contours.size();
    for (const auto& s : p.stack.sections) CHECK_EQ(s.contours.size(), per);
    if (n <= 10000) check_rules("scale", p);
  }
  const Phantom small = phantoms::scale(1000);
  CHECK_EQ(small.stack.sections.size(), std::size_t{9});
  CHECK_EQ(small.stack.sections[0].contours.size(), std::size_t{3});
  CHECK_EQ(phantoms::scale(1778).stack.sections[0].contours.size(), std::size_t{3});
  CHECK_EQ(phantoms::scale(1779).stack.sections[0].contours.size(), std::size_t{4});
  CHECK_THROWS(phantoms::scale(99));
}

STRATA_TEST(invalid_options_throw) {
  CHECK_THROWS(make("sphere", 5, 16));
  CHECK_THROWS(make("sphere", 64, 1));
  CHECK_THROWS(make("islands", 64, 9));
  CHECK_THROWS(make("pixel_torus", 15, 16));
  CHECK_THROWS(make("torus", 2000000, 16));
  CHECK_THROWS(make("torus", 100000, 1001));
  CHECK_THROWS(make("pixel_organ", 20000, 100));
  CHECK_THROWS(phantoms::trace_mask(std::vector<std::uint8_t>(5), 2, 2));
}

// A minimal .cnt reader, independent of io: tokens separated by white space.
geom::ContourStack read_cnt(const std::string& text, std::string& error) {
  std::istringstream in(text);
  geom::ContourStack st;
  std::string tok;
  std::size_t sections = 0;
  if (!(in >> tok) || tok != "s" || !(in >> sections)) {
    error = "header";
    return st;
  }
  for (std::size_t i = 0; i < sections; ++i) {
    std::size_t count = 0;
    std::string v, z;
    geom::Section s;
    if (!(in >> v >> count >> z) || v != "v" || z != "z") {
      error = "section header";
      return st;
    }
    in >> tok;
    s.z = std::strtod(tok.c_str(), nullptr);
    std::size_t got = 0;
    while (got < count) {
      if (!(in >> tok) || tok != "{") {
        error = "contour start";
        return st;
      }
      geom::Contour c;
      while (in >> tok && tok != "}") {
        std::string y;
        in >> y;
        c.points.push_back({std::strtod(tok.c_str(), nullptr), std::strtod(y.c_str(), nullptr)});
      }
      got += c.points.size();
      s.contours.push_back(std::move(c));
    }
    st.sections.push_back(std::move(s));
  }
  if (in >> tok) error = "trailing text";
  return st;
}

STRATA_TEST(cnt_text_reads_back_to_the_same_stack) {
  for (const char* name : {"pelvis", "torus", "pixel_organ", "ellipsoid"}) {
    const Phantom p = make(name, 40, 12, 8);
    std::ostringstream out;
    strata::io::write_cnt(out, p.stack);
    std::string error;
    const geom::ContourStack back = read_cnt(out.str(), error);
    CHECK_EQ(error, std::string());
    CHECK(identical(p.stack, back));
  }
  // Numbers are written short: the millimetre generators round to 0.001.
  const Phantom p = make("sphere", 8, 2);
  std::ostringstream out;
  strata::io::write_cnt(out, p.stack);
  CHECK(out.str().find("0000000") == std::string::npos);
  CHECK(out.str().find('e') == std::string::npos);
  CHECK_EQ(out.str().substr(0, 4), std::string("s 2\n"));
  // Arbitrary doubles of the exact range survive too (a clockwise outer contour, which
  // the writer keeps as it is).
  geom::ContourStack odd;
  odd.sections.push_back({0.1 + 0.2,
                          {geom::Contour{{{1.0 / 3.0, -2e-7}, {0x1p-140, 123456789012345.6},
                                          {1e40, 5.0}}}}});
  std::ostringstream out2;
  strata::io::write_cnt(out2, odd);
  std::string error;
  CHECK(identical(odd, read_cnt(out2.str(), error)));
}

STRATA_TEST(examples_are_what_their_documented_commands_write) {
  // examples/README.md gives these commands; the files must still be their output.
  struct Row {
    const char* file;
    const char* name;
    int points, sections;
  };
  const Row rows[] = {{"pelvis.cnt", "pelvis", 64, 16},
                      {"torus.cnt", "torus", 48, 12},
                      {"merging_spheres.cnt", "merging_spheres", 48, 16},
                      {"trouser.cnt", "trouser", 40, 24},
                      {"nested_spheres.cnt", "nested_spheres", 40, 15},
                      {"pixel_organ.cnt", "pixel_organ", 160, 16}};
  for (const Row& r : rows) {
    std::ifstream in(std::string(STRATA_EXAMPLES_DIR) + "/" + r.file, std::ios::binary);
    REQUIRE(in.good());
    std::ostringstream file;
    file << in.rdbuf();
    std::ostringstream generated;
    strata::io::write_cnt(generated, make(r.name, r.points, r.sections).stack);
    if (file.str() != generated.str()) std::fprintf(stderr, "examples/%s is stale\n", r.file);
    CHECK(file.str() == generated.str());
  }
}

STRATA_TEST(own_sine_and_cosine_match_libm) {
  double worst = 0.0;
  for (int i = -3000; i <= 3000; ++i) {
    const double t = i / 977.0;
    double s = 0.0, c = 0.0;
    phantoms::detail::sincos_turns(t, s, c);
    const double a = 2.0 * phantoms::detail::kPi * t;
    worst = std::max({worst, std::fabs(s - std::sin(a)), std::fabs(c - std::cos(a))});
  }
  CHECK(worst < 4e-15);
  double s = 1.0, c = 0.0;
  phantoms::detail::sincos_turns(0.25, s, c);
  CHECK_EQ(s, 1.0);
  CHECK_EQ(c, 0.0);
}

STRATA_TEST(point_allocation_is_exact_and_proportional) {
  const std::vector<int> a = phantoms::detail::allocate(100, {1.0, 1.0, 2.0}, 6);
  CHECK_EQ(a[0] + a[1] + a[2], 100);
  CHECK(a[2] > a[0]);
  CHECK(a[0] >= 6);
  CHECK_THROWS(phantoms::detail::allocate(10, {1.0, 1.0}, 6));
}

STRATA_TEST_MAIN()
