// Issue 19: a test that needs data or a tool skips only by hand; under CI=true or
// POLYVIEW_REQUIRE_DATA=1 the same absence is a failure (required_data.h, tests/skip_or_fail.sh).

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "required_data.h"

namespace {

void missing_data() { PV_SKIP_UNLESS_REQUIRED("/nowhere/data.exr is absent"); }

// Runs tests/skip_or_fail.sh's function in a shell with `env` set; returns its exit code.
int shell_skip_or_fail(const std::string& env) {
  const std::string script = std::string(POLYVIEW_SOURCE_DIR) + "/tests/skip_or_fail.sh";
  const std::string command =
      "env -u CI -u POLYVIEW_REQUIRE_DATA " + env + " bash -c '. " + script + "; skip_or_fail absent' >/dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class RequiredData : public ::testing::Test {
 protected:
  void TearDown() override {
    unsetenv("CI");
    unsetenv("POLYVIEW_REQUIRE_DATA");
  }
};

TEST_F(RequiredData, MissingDataFailsWhereRequired) {
  setenv("POLYVIEW_REQUIRE_DATA", "1", 1);
  EXPECT_FATAL_FAILURE(missing_data(), "required: CI=true or POLYVIEW_REQUIRE_DATA=1");
  unsetenv("POLYVIEW_REQUIRE_DATA");
  setenv("CI", "true", 1);
  EXPECT_FATAL_FAILURE(missing_data(), "/nowhere/data.exr is absent");
}

TEST_F(RequiredData, ShellScriptsFailWhereRequiredAndSkipOtherwise) {
  EXPECT_EQ(shell_skip_or_fail("CI=true"), 1);
  EXPECT_EQ(shell_skip_or_fail("POLYVIEW_REQUIRE_DATA=1"), 1);
  EXPECT_EQ(shell_skip_or_fail("CI=false"), 77);
}

}  // namespace
