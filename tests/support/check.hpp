// A minimal test harness (no dependencies): CHECK records a failure and goes on,
// REQUIRE stops the test case. Every test executable ends with STRATA_TEST_MAIN().
//
//   STRATA_TEST(empty_circle_holds) { CHECK(validate(t).ok); CHECK_EQ(t.size(), 6u); }
//   STRATA_TEST_MAIN()
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace strata::test {

struct Case {
  const char* name;
  std::function<void()> body;
};

inline std::vector<Case>& registry() {
  static std::vector<Case> cases;
  return cases;
}
inline int& failures() {
  static int count = 0;
  return count;
}
struct Registrar {
  Registrar(const char* name, std::function<void()> body) {
    registry().push_back({name, std::move(body)});
  }
};
struct RequireFailed {};

inline void report(const char* file, int line, const std::string& what) {
  ++failures();
  std::fprintf(stderr, "%s:%d: check failed: %s\n", file, line, what.c_str());
}

template <class A, class B>
std::string describe_pair(const char* ea, const char* eb, const A& a, const B& b) {
  std::ostringstream s;
  s << ea << " == " << eb << " (" << a << " vs " << b << ")";
  return s.str();
}

/// Runs the cases whose name contains argv[1] (all without an argument). Exit status 0
/// only if every check passed and at least one case ran.
inline int run_all(int argc, char** argv) {
  const std::string filter = argc > 1 ? argv[1] : "";
  int ran = 0;
  int failed_cases = 0;
  for (const Case& c : registry()) {
    if (!filter.empty() && std::string(c.name).find(filter) == std::string::npos) continue;
    const int before = failures();
    try {
      c.body();
    } catch (const RequireFailed&) {
    } catch (const std::exception& e) {
      report(c.name, 0, std::string("unexpected exception: ") + e.what());
    }
    ++ran;
    const bool ok = failures() == before;
    if (!ok) ++failed_cases;
    std::fprintf(stderr, "[%s] %s\n", ok ? " ok " : "FAIL", c.name);
  }
  std::fprintf(stderr, "%d passed, %d failed\n", ran - failed_cases, failed_cases);
  return (failures() == 0 && ran > 0) ? 0 : 1;
}

}  // namespace strata::test

#define STRATA_CONCAT_INNER(a, b) a##b
#define STRATA_CONCAT(a, b) STRATA_CONCAT_INNER(a, b)
#define STRATA_TEST(name)                                                               \
  static void strata_test_##name();                                                     \
  static const ::strata::test::Registrar STRATA_CONCAT(strata_registrar_, name){#name,  \
                                                                   &strata_test_##name}; \
  static void strata_test_##name()

#define CHECK(cond)                                                           \
  do {                                                                        \
    if (!(cond)) ::strata::test::report(__FILE__, __LINE__, #cond);           \
  } while (0)
#define REQUIRE(cond)                                                         \
  do {                                                                        \
    if (!(cond)) {                                                            \
      ::strata::test::report(__FILE__, __LINE__, #cond);                      \
      throw ::strata::test::RequireFailed{};                                  \
    }                                                                         \
  } while (0)
#define CHECK_EQ(a, b)                                                                  \
  do {                                                                                  \
    const auto& strata_a_ = (a);                                                        \
    const auto& strata_b_ = (b);                                                        \
    if (!(strata_a_ == strata_b_))                                                      \
      ::strata::test::report(__FILE__, __LINE__,                                        \
                             ::strata::test::describe_pair(#a, #b, strata_a_, strata_b_)); \
  } while (0)
#define CHECK_THROWS(expr)                                                              \
  do {                                                                                  \
    bool strata_threw_ = false;                                                         \
    try {                                                                               \
      (void)(expr);                                                                     \
    } catch (...) {                                                                     \
      strata_threw_ = true;                                                             \
    }                                                                                   \
    if (!strata_threw_) ::strata::test::report(__FILE__, __LINE__, "no exception: " #expr); \
  } while (0)

#define STRATA_TEST_MAIN() \
  int main(int argc, char** argv) { return ::strata::test::run_all(argc, argv); }
