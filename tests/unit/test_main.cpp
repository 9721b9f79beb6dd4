// Unit-test entry point: GoogleTest's usual main, ended the way polyview ends
// (core/process_exit.h). ctest runs every test as its own process, and a test that loaded the image
// module would otherwise meet log4cplus's exit-time teardown once per test.
#include <gtest/gtest.h>

#include "core/process_exit.h"

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  pv::exit_without_teardown(RUN_ALL_TESTS());
}
