// strata-bench phantom NAME OUT.cnt [--points N] [--sections N] [--seed S] [--json]
// Writes a phantom stack as .cnt text (how examples/ is generated) and prints its counts
// and ground truth. `strata-bench phantom --list` names the generators.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "bench.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/io/cnt.hpp"

namespace {

using strata::phantoms::Phantom;

void usage() {
  std::fprintf(stderr,
               "usage: strata-bench phantom NAME OUT.cnt [--points N] [--sections N] [--seed S] "
               "[--json]\n"
               "       strata-bench phantom --list\n"
               "--points: vertices per contour (scale: vertices in total); default 64\n"
               "--sections: number of sections; default 16 (ignored by the paper-sized ones)\n");
}

bool parse_number(const std::string& text, unsigned long long max, unsigned long long& out) {
  if (text.empty() || text[0] == '-' || text[0] == '+') return false;
  char* end = nullptr;
  out = std::strtoull(text.c_str(), &end, 10);
  return end != nullptr && *end == '\0' && out <= max;
}

std::string number(double v) {
  if (std::isnan(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

int run(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--list" || args[0] == "--help" || args[0] == "-h")) {
    if (args[0] != "--list") {
      usage();
      return 0;
    }
    for (const auto& g : strata::phantoms::generators())
      std::printf("%-18s %s\n", g.name, g.summary);
    return 0;
  }
  if (args.size() < 2) {
    usage();
    return 2;
  }
  const auto* gen = strata::phantoms::find_generator(args[0]);
  if (gen == nullptr) {
    std::fprintf(stderr, "strata-bench phantom: unknown phantom '%s' (try --list)\n",
                 args[0].c_str());
    return 2;
  }
  strata::phantoms::Options options;
  bool json = false;
  for (std::size_t i = 2; i < args.size(); ++i) {
    unsigned long long value = 0;
    const std::string& a = args[i];
    if (a == "--json") {
      json = true;
      continue;
    }
    if (i + 1 >= args.size() || (a != "--points" && a != "--sections" && a != "--seed")) {
      std::fprintf(stderr, "strata-bench phantom: unexpected argument '%s'\n", a.c_str());
      usage();
      return 2;
    }
    const unsigned long long max = a == "--seed" ? ~0ull : 2000000000ull;
    if (!parse_number(args[i + 1], max, value)) {
      std::fprintf(stderr, "strata-bench phantom: %s needs a non-negative integer, got '%s'\n",
                   a.c_str(), args[i + 1].c_str());
      return 2;
    }
    if (a == "--points") options.points = static_cast<int>(value);
    if (a == "--sections") options.sections = static_cast<int>(value);
    if (a == "--seed") options.seed = value;
    ++i;
  }
  Phantom p;
  try {
    p = gen->make(options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "strata-bench phantom: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strata-bench phantom: %s\n", e.what());
    return 1;
  }
  try {
    std::ofstream out(args[1], std::ios::binary);
    if (!out) {
      std::fprintf(stderr, "strata-bench phantom: cannot write '%s'\n", args[1].c_str());
      return 2;
    }
    strata::io::write_cnt(out, p.stack);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strata-bench phantom: %s\n", e.what());
    return 1;
  }
  std::size_t contours = 0, points = 0;
  for (const auto& s : p.stack.sections) {
    contours += s.contours.size();
    for (const auto& c : s.contours) points += c.points.size();
  }
  const auto& t = p.truth;
  if (json) {
    std::printf(
        "{\"phantom\": \"%s\", \"file\": \"%s\", \"sections\": %zu, \"contours\": %zu, \"points\": "
        "%zu, "
        "\"truth\": {\"volume\": %s, \"volume_between_planes\": %s, \"prism_volume\": %s, "
        "\"components\": %d, \"shells\": %d, \"genus\": %d}}\n",
        gen->name, args[1].c_str(), p.stack.sections.size(), contours, points,
        number(t.volume).c_str(), number(t.volume_between_planes).c_str(),
        number(t.prism_volume).c_str(), t.components, t.shells, t.genus);
  } else {
    std::printf(
        "%s -> %s: %zu sections, %zu contours, %zu points; volume %s, between planes %s, "
        "prism %s; components %d, shells %d, genus %d\n",
        gen->name, args[1].c_str(), p.stack.sections.size(), contours, points,
        number(t.volume).c_str(), number(t.volume_between_planes).c_str(),
        number(t.prism_volume).c_str(), t.components, t.shells, t.genus);
  }
  return 0;
}

const strata::bench::Command kCommand{"phantom", "write a phantom stack as .cnt (--list: names)",
                                      &run};

}  // namespace
