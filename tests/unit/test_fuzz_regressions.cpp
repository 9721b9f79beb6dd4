// Every input the fuzzers found a bug with (tests/fuzz/crashers/<target>/) fed again through the
// same harness entry point: each must now end normally (a diagnosed InputError is fine).

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_entry.h"

namespace {

using Feed = void (*)(const std::uint8_t*, std::size_t);

// Feeds every file in the target's crashers folder (none yet is fine); returns how many.
int feed_crashers(const std::string& target, Feed feed) {
  const std::filesystem::path dir = std::filesystem::path(POLYVIEW_SOURCE_DIR) / "tests/fuzz/crashers" / target;
  feed(nullptr, 0);  // the empty input, so that every entry point runs at least once
  if (!std::filesystem::is_directory(dir)) return 0;
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().string());
    const auto start = std::chrono::steady_clock::now();
    feed(bytes.data(), bytes.size());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 5.0) << "a fuzzer's timeout input is still slow";
    ++count;
  }
  return count;
}

}  // namespace

TEST(FuzzRegressions, Scene) { feed_crashers("fuzz_scene", pv::fuzz::feed_scene); }
TEST(FuzzRegressions, SceneSource) { feed_crashers("fuzz_scene_source", pv::fuzz::feed_scene_source); }
TEST(FuzzRegressions, Override) { feed_crashers("fuzz_override", pv::fuzz::feed_override); }
TEST(FuzzRegressions, Mesh) { feed_crashers("fuzz_mesh", pv::fuzz::feed_mesh); }
TEST(FuzzRegressions, ObjectMovie) { feed_crashers("fuzz_object_movie", pv::fuzz::feed_object_movie); }
TEST(FuzzRegressions, Image) { feed_crashers("fuzz_image", pv::fuzz::feed_image); }
TEST(FuzzRegressions, FrameList) { EXPECT_GE(feed_crashers("fuzz_frame_list", pv::fuzz::feed_frame_list), 1); }
