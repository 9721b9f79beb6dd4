// Test helpers: a test that needs data or a tool setup.sh installs skips only where a developer
// runs a subset by hand. Under CI=true or POLYVIEW_REQUIRE_DATA=1 (scripts/test.sh sets it) a
// missing one is a failure, so a suite without its data cannot pass by skipping.
#pragma once

#include <cstdlib>
#include <cstring>

namespace pv_test {

inline bool data_required() {
  const char* ci = std::getenv("CI");
  const char* required = std::getenv("POLYVIEW_REQUIRE_DATA");
  return (ci && std::strcmp(ci, "true") == 0) || (required && std::strcmp(required, "1") == 0);
}

}  // namespace pv_test

// Skips the test with `message`, or fails it where the data is required. Use as a statement.
#define PV_SKIP_UNLESS_REQUIRED(message)                                                \
  do {                                                                                  \
    if (pv_test::data_required())                                                       \
      GTEST_FAIL() << message << " (required: CI=true or POLYVIEW_REQUIRE_DATA=1)";     \
    else                                                                                \
      GTEST_SKIP() << message;                                                          \
  } while (false)
