// The reconstruction report (JSON keys and values, read back by a small JSON parser
// written here), the Figure 17 table, and the internal JSON writer.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "check.hpp"
#include "json.hpp"
#include "strata/io/report.hpp"

namespace io = strata::io;

namespace {

// A strict little JSON parser for the tests: objects keep their key order.
struct Value {
  enum Kind { Null, Bool, Number, String, Array, Object } kind = Null;
  bool b = false;
  double n = 0;
  std::string s;
  std::vector<Value> items;
  std::vector<std::pair<std::string, Value>> members;
  const Value* get(const std::string& key) const {
    for (const auto& [k, v] : members)
      if (k == key) return &v;
    return nullptr;
  }
};

struct Parser {
  const std::string& t;
  std::size_t i = 0;
  bool ok = true;
  void ws() {
    while (i < t.size() && (t[i] == ' ' || t[i] == '\n' || t[i] == '\t' || t[i] == '\r')) ++i;
  }
  bool eat(char c) {
    ws();
    if (i < t.size() && t[i] == c) {
      ++i;
      return true;
    }
    return false;
  }
  std::string str() {
    std::string out;
    if (!eat('"')) {
      ok = false;
      return out;
    }
    while (i < t.size() && t[i] != '"') {
      if (t[i] == '\\') {
        ++i;
        if (i >= t.size()) break;
        const char e = t[i];
        if (e == 'n') out += '\n';
        else if (e == 't') out += '\t';
        else if (e == 'r') out += '\r';
        else if (e == 'u') {
          out += static_cast<char>(std::strtol(t.substr(i + 1, 4).c_str(), nullptr, 16));
          i += 4;
        } else out += e;
        ++i;
      } else {
        out += t[i++];
      }
    }
    if (!eat('"')) ok = false;
    return out;
  }
  Value value() {
    Value v;
    ws();
    if (i >= t.size()) {
      ok = false;
      return v;
    }
    if (t[i] == '{') {
      ++i;
      v.kind = Value::Object;
      if (eat('}')) return v;
      do {
        std::string k = str();
        if (!eat(':')) ok = false;
        v.members.emplace_back(k, value());
      } while (ok && eat(','));
      if (!eat('}')) ok = false;
    } else if (t[i] == '[') {
      ++i;
      v.kind = Value::Array;
      if (eat(']')) return v;
      do v.items.push_back(value());
      while (ok && eat(','));
      if (!eat(']')) ok = false;
    } else if (t[i] == '"') {
      v.kind = Value::String;
      v.s = str();
    } else if (t.compare(i, 4, "true") == 0) {
      v.kind = Value::Bool;
      v.b = true;
      i += 4;
    } else if (t.compare(i, 5, "false") == 0) {
      v.kind = Value::Bool;
      i += 5;
    } else if (t.compare(i, 4, "null") == 0) {
      i += 4;
    } else {
      char* end = nullptr;
      v.kind = Value::Number;
      v.n = std::strtod(t.c_str() + i, &end);
      if (end == t.c_str() + i) ok = false;
      i = static_cast<std::size_t>(end - t.c_str());
    }
    return v;
  }
};

Value parse_json(const std::string& text, bool& ok) {
  Parser p{text};
  Value v = p.value();
  p.ws();
  ok = p.ok && p.i == text.size();
  return v;
}

io::ReconstructionReport pelvis() {
  io::ReconstructionReport r;
  r.name = "pelvis";
  r.sections = 23;
  r.contours = 84;
  r.points = 2059;
  r.added_points = {400, 200, 22};
  r.tets = {5000, 4800, 9000, 12000};
  r.surface_triangles = 5518;
  r.stage_seconds = {{"read", 0.01}, {"triangulate", 2.5}, {"slabs", 3.99}};
  r.total_seconds = 6.5;
  r.repair.removed_tets = 3;
  r.repair.added_tets = 2;
  r.repair.inserted_sections = 1;
  r.checks.closed = true;
  r.checks.manifold = true;
  r.checks.oriented = false;
  r.volume = 1234.5;
  r.area = 0.1;
  return r;
}

double number(const Value* v) { return v && v->kind == Value::Number ? v->n : std::nan(""); }

}  // namespace

STRATA_TEST(report_json_has_the_keys_and_values) {
  const std::string text = io::report_json(pelvis());
  bool ok = false;
  const Value v = parse_json(text, ok);
  REQUIRE(ok);
  REQUIRE(v.kind == Value::Object);
  const char* keys[] = {"sections", "contours", "points", "added_points", "tets", "surface_triangles",
                        "repair", "seconds", "checks", "volume", "area"};
  REQUIRE(v.members.size() == std::size(keys));
  for (std::size_t k = 0; k < std::size(keys); ++k) CHECK_EQ(v.members[k].first, std::string(keys[k]));
  CHECK_EQ(number(v.get("sections")), 23.0);
  CHECK_EQ(number(v.get("contours")), 84.0);
  CHECK_EQ(number(v.get("points")), 2059.0);
  const Value* added = v.get("added_points");
  REQUIRE(added);
  CHECK_EQ(number(added->get("containment")), 400.0);
  CHECK_EQ(number(added->get("obtuse")), 200.0);
  CHECK_EQ(number(added->get("skeleton")), 22.0);
  CHECK_EQ(number(added->get("total")), 622.0);
  const Value* tets = v.get("tets");
  REQUIRE(tets);
  CHECK_EQ(number(tets->get("t1")), 5000.0);
  CHECK_EQ(number(tets->get("t2")), 4800.0);
  CHECK_EQ(number(tets->get("t12")), 9000.0);
  CHECK_EQ(number(tets->get("kept")), 12000.0);
  CHECK_EQ(number(v.get("surface_triangles")), 5518.0);
  const Value* repair = v.get("repair");
  REQUIRE(repair && repair->members.size() == 5u);
  CHECK_EQ(number(repair->get("removed_tets")), 3.0);
  CHECK_EQ(number(repair->get("added_tets")), 2.0);
  CHECK_EQ(number(repair->get("inserted_sections")), 1.0);
  CHECK_EQ(number(repair->get("nonmanifold_vertices")), 0.0);
  CHECK_EQ(number(repair->get("uncovered_region_triangles")), 0.0);
  CHECK_EQ(number(added->get("steiner")), 0.0);
  const Value* sec = v.get("seconds");
  REQUIRE(sec && sec->members.size() == 4u);
  CHECK_EQ(sec->members[0].first, std::string("read"));
  CHECK_EQ(sec->members[1].first, std::string("triangulate"));
  CHECK_EQ(number(sec->get("slabs")), 3.99);
  CHECK_EQ(number(sec->get("total")), 6.5);
  const Value* checks = v.get("checks");
  REQUIRE(checks);
  CHECK(checks->get("closed")->kind == Value::Bool && checks->get("closed")->b);
  CHECK(checks->get("manifold")->b);
  CHECK(checks->get("oriented")->kind == Value::Bool && !checks->get("oriented")->b);
  CHECK(checks->get("slice_consistent")->kind == Value::Null);
  CHECK_EQ(number(v.get("volume")), 1234.5);
  CHECK_EQ(number(v.get("area")), 0.1);
  CHECK(text.find("0.1\n") != std::string::npos);  // shortest digits, not 0.10000000000000001
  CHECK_EQ(text.back(), '\n');
}

STRATA_TEST(report_slice_consistency_and_non_finite) {
  io::ReconstructionReport r = pelvis();
  r.checks.slice_consistent = true;
  r.volume = std::nan("");
  bool ok = false;
  const Value v = parse_json(io::report_json(r), ok);
  REQUIRE(ok);
  CHECK(v.get("checks")->get("slice_consistent")->kind == Value::Bool);
  CHECK(v.get("checks")->get("slice_consistent")->b);
  CHECK(v.get("volume")->kind == Value::Null);
}

STRATA_TEST(report_rejects_bad_stage_names) {
  io::ReconstructionReport r = pelvis();
  r.stage_seconds.push_back({"total", 1.0});
  CHECK_THROWS(io::report_json(r));
  r = pelvis();
  r.stage_seconds.push_back({"read", 1.0});
  CHECK_THROWS(io::report_json(r));
}

STRATA_TEST(report_file) {
  const std::string path = "strata_test_report.json";
  io::write_report_json(path, pelvis());
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text == io::report_json(pelvis()));
  std::remove(path.c_str());
  CHECK_THROWS(io::write_report_json("/nonexistent-dir/strata/r.json", pelvis()));
}

STRATA_TEST(figure17_row_matches_the_paper) {
  // The paper's pelvis row: 23 sections, 84 contours, 2059 points, 622 added, 6.50 s,
  // 5518 tiles; time per point = CPU time / input points = 3.16 ms (the paper prints 3.15).
  io::ReconstructionReport knee;
  knee.name = "knee";
  knee.sections = 42;
  knee.contours = 106;
  knee.points = 2028;
  knee.added_points = {191, 0, 0};
  knee.total_seconds = 5.33;
  knee.surface_triangles = 4386;
  const std::string table = io::figure17_table({pelvis(), knee});
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = table.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(table.substr(start, nl - start));
  REQUIRE(lines.size() == 4u);
  CHECK_EQ(start, table.size());
  const auto words = [](const std::string& line) {
    std::vector<std::string> w;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && line[i] == ' ') ++i;
      const std::size_t j = line.find(' ', i);
      const std::size_t e = j == std::string::npos ? line.size() : j;
      if (e > i) w.push_back(line.substr(i, e - i));
      i = e;
    }
    return w;
  };
  CHECK(words(lines[1]) == (std::vector<std::string>{"sections", "contours", "points", "points", "time",
                                                      "point", "tiles"}));
  CHECK(words(lines[2]) == (std::vector<std::string>{"pelvis", "23", "84", "2059", "622", "6.50s",
                                                      "3.16ms", "5518"}));
  CHECK(words(lines[3]) == (std::vector<std::string>{"knee", "42", "106", "2028", "191", "5.33s",
                                                      "2.63ms", "4386"}));
  // Columns are right-aligned: every row has the same length up to the last column.
  CHECK_EQ(lines[2].size(), lines[3].size());
  CHECK_EQ(lines[1].size(), lines[2].size());
}

STRATA_TEST(report_from_a_reconstruction) {
  strata::geom::ContourStack stack;
  for (int k = 0; k < 3; ++k) {
    strata::geom::Section s;
    s.z = k;
    s.contours.push_back({{{0, 0}, {0, 4}, {4, 4}, {4, 0}}});  // clockwise square
    stack.sections.push_back(s);
  }
  const strata::slab3d::Reconstruction rec = strata::slab3d::reconstruct(stack);
  const strata::geom::SurfaceCheck check = strata::geom::check_surface(rec.surface);
  const io::ReconstructionReport r = io::make_report("box", rec.stats, check);
  CHECK_EQ(r.name, std::string("box"));
  CHECK_EQ(r.sections, 3u);
  CHECK_EQ(r.contours, 3u);
  CHECK_EQ(r.points, 12u);
  CHECK_EQ(r.tets.kept, rec.stats.tets_kept.total());
  CHECK_EQ(r.tets.t1 + r.tets.t2 + r.tets.t12, rec.stats.tets_graph.total());
  CHECK_EQ(r.surface_triangles, rec.surface.triangles.size());
  CHECK(r.checks.closed && r.checks.manifold && r.checks.oriented);
  CHECK(!r.checks.slice_consistent.has_value());
  CHECK_EQ(r.volume, 32.0);  // 4 x 4 x 2
  CHECK_EQ(r.area, 2 * 16.0 + 4 * 8.0);
  REQUIRE(r.stage_seconds.size() == 4u);
  CHECK_EQ(r.stage_seconds[0].first, std::string("planes"));
  bool ok = false;
  parse_json(io::report_json(r), ok);
  CHECK(ok);
}

STRATA_TEST(json_writer_escapes_and_nests) {
  strata::io::detail::JsonWriter w;
  w.begin_object();
  w.key("s").value("a\"b\\c\n\x01");
  w.key("empty").begin_array().end_array();
  w.key("o").begin_object().end_object();
  w.key("list").begin_array().value(1).value(-2).value(0.5).value(true).null().end_array();
  w.key("third").value(1.0 / 3.0);
  w.key("big").value(std::uint64_t{18446744073709551615u});
  w.end_object();
  bool ok = false;
  const Value v = parse_json(w.str(), ok);
  REQUIRE(ok);
  CHECK_EQ(v.get("s")->s, std::string("a\"b\\c\n\x01"));
  CHECK(v.get("empty")->kind == Value::Array && v.get("empty")->items.empty());
  CHECK(v.get("o")->kind == Value::Object && v.get("o")->members.empty());
  REQUIRE(v.get("list")->items.size() == 5u);
  CHECK_EQ(v.get("list")->items[1].n, -2.0);
  CHECK(v.get("list")->items[4].kind == Value::Null);
  CHECK_EQ(v.get("third")->n, 1.0 / 3.0);  // round trip of the shortest form
  CHECK(w.str().find("18446744073709551615") != std::string::npos);
  strata::io::detail::JsonWriter bad;
  bad.begin_object();
  CHECK_THROWS(bad.value(1));  // a value without a key
  CHECK_THROWS(bad.str());     // unclosed
  CHECK_THROWS(bad.end_array());
}

STRATA_TEST(shortest_doubles_round_trip) {
  for (const double d : {0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 123456.789, 5e-324, 1.7976931348623157e308, -0.0}) {
    const std::string s = strata::io::detail::format_double_shortest(d);
    CHECK_EQ(std::strtod(s.c_str(), nullptr), d);
    CHECK(s.size() <= 24u);
  }
  CHECK_EQ(strata::io::detail::format_double_shortest(0.1), std::string("0.1"));
}

STRATA_TEST_MAIN()
