// core/process_exit.h: the exit code survives library teardown, and nothing written is lost.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "core/process_exit.h"
#include "image/oiio_module.h"

namespace {

struct ChildResult {
  int status = -1;     // waitpid's status
  std::string output;  // what the child wrote to its stdout
};

// Runs body in a forked child whose stdout is a pipe; body must end the process itself.
template <typename Body>
ChildResult run_in_child(Body body) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fds[0]);
    dup2(fds[1], STDOUT_FILENO);
    body();
    std::_Exit(99);  // body returned: the test fails on this code
  }
  close(fds[1]);
  ChildResult result;
  char buffer[256];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) result.output.append(buffer, size_t(n));
  close(fds[0]);
  waitpid(pid, &result.status, 0);
  return result;
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "signal " + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

TEST(ProcessExit, FlushesBufferedCAndCppOutputAndKeepsTheCode) {
  const ChildResult child = run_in_child([] {
    std::printf("from printf, no newline;");  // a pipe is fully buffered: still in the FILE buffer
    std::cout << " from cout";
    pv::exit_without_teardown(7);
  });
  EXPECT_EQ(describe(child.status), "exit 7");
  EXPECT_EQ(child.output, "from printf, no newline; from cout");
}

// The failure this guards against: the process ends while OpenImageIO (and OpenVDB's log4cplus
// with its thread pool) is still loading on the preload thread, or just after, and library
// teardown crashes (seen as exit 139 in CI). With std::exit in place of std::_Exit this test failed
// in 3 of 4 runs; each delay below is one run, spread over the whole load.
TEST(ProcessExit, EndsWithItsCodeWhileTheImageModuleLoads) {
  const ChildResult timing = run_in_child([] {
    const auto start = std::chrono::steady_clock::now();
    pv::image_module();
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
    std::printf("%lld", static_cast<long long>(ms.count()));
    pv::exit_without_teardown(0);
  });
  ASSERT_EQ(describe(timing.status), "exit 0") << "the image module must load for this test";
  const int load_ms = std::stoi(timing.output);
  constexpr int kRuns = 16;
  for (int run = 0; run < kRuns; ++run) {
    const int delay_ms = load_ms * run * 5 / (4 * (kRuns - 1));  // 0 to 1.25x the load time
    const ChildResult child = run_in_child([delay_ms] {
      pv::preload_image_module();
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      pv::exit_without_teardown(2);
    });
    EXPECT_EQ(describe(child.status), "exit 2") << "ended " << delay_ms << " ms into a " << load_ms << " ms load";
  }
}

}  // namespace
