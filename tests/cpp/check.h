// A tiny check helper for the C++ facade tests (no framework): CHECK prints what failed and
// counts it; main() returns report().
#ifndef OCTOSLAM_TESTS_CPP_CHECK_H
#define OCTOSLAM_TESTS_CPP_CHECK_H

#include <cstdio>
#include <string>

#include "octoslam.hpp"

namespace check {

inline int& failures() {
  static int n = 0;
  return n;
}

inline void fail(const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "%s:%d: FAILED: %s\n", file, line, what.c_str());
  ++failures();
}

inline int report(const char* name) {
  if (failures() == 0) {
    std::printf("%s: all checks passed\n", name);
    return 0;
  }
  std::fprintf(stderr, "%s: %d check(s) failed\n", name, failures());
  return 1;
}

}  // namespace check

#define CHECK(cond)                                   \
  do {                                                \
    if (!(cond)) check::fail(__FILE__, __LINE__, #cond); \
  } while (0)

// Runs `stmt`, expecting octoslam::Error with status `code`.
#define CHECK_THROWS_STATUS(stmt, code)                                                    \
  do {                                                                                     \
    try {                                                                                  \
      stmt;                                                                                \
      check::fail(__FILE__, __LINE__, std::string(#stmt) + " did not throw");              \
    } catch (const octoslam::Error& e) {                                                   \
      if (e.status() != (code))                                                            \
        check::fail(__FILE__, __LINE__,                                                    \
                    std::string(#stmt) + " threw status " + std::to_string(e.status()) +   \
                        " (" + e.what() + "), expected " + std::to_string(code));          \
    }                                                                                      \
  } while (0)

// Runs the body of a test, reporting an unexpected exception as a failure.
#define RUN(fn)                                                                     \
  do {                                                                              \
    try {                                                                           \
      fn();                                                                         \
    } catch (const octoslam::Error& e) {                                            \
      check::fail(__FILE__, __LINE__,                                               \
                  std::string(#fn) + ": octoslam::Error " + std::to_string(e.status()) + \
                      ": " + e.what());                                             \
    } catch (const std::exception& e) {                                             \
      check::fail(__FILE__, __LINE__, std::string(#fn) + ": " + e.what());          \
    }                                                                               \
  } while (0)

#endif  // OCTOSLAM_TESTS_CPP_CHECK_H
