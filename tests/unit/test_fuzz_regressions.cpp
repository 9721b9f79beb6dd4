// Every committed input fed through every fuzz harness's entry point, in the normal build: the
// fuzzers' crashers (tests/fuzz/crashers/<target>/), their committed corpora
// (tests/fuzz/corpus/<target>/) and the project's own input files (scenes, golden cases, the
// bad-input suite's scenes, meshes and manifests). Each must end normally: a diagnosed InputError
// is the expected end of a bad input; a crash, a sanitizer report or another exception is a bug.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "fuzz_entry.h"

namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;
using Feed = void (*)(const std::uint8_t*, std::size_t);

struct Harness {
  const char* target;
  Feed feed;
};

constexpr Harness kHarnesses[] = {
    {"fuzz_scene", pv::fuzz::feed_scene},
    {"fuzz_scene_source", pv::fuzz::feed_scene_source},
    {"fuzz_override", pv::fuzz::feed_override},
    {"fuzz_mesh", pv::fuzz::feed_mesh},
    {"fuzz_object_movie", pv::fuzz::feed_object_movie},
    {"fuzz_image", pv::fuzz::feed_image},
    {"fuzz_frame_list", pv::fuzz::feed_frame_list},
};

// Test names and failure messages show the harness's name, not its bytes.
void PrintTo(const Harness& h, std::ostream* os) { *os << h.target; }

const fs::path kSource = POLYVIEW_SOURCE_DIR;

// Larger files are seeds of no harness (none of the committed inputs is this large today).
constexpr std::uintmax_t kMaxInputBytes = 1 << 20;

Bytes read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The regular files under `dir` (recursively), sorted; none when it does not exist.
std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.file_size() <= kMaxInputBytes) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The inputs as a harness's fuzzer stores them (its framing bytes included).
std::vector<fs::path> fuzzer_inputs(const std::string& kind) {
  std::vector<fs::path> all;
  for (const Harness& h : kHarnesses)
    for (const fs::path& p : files_under(kSource / "tests/fuzz" / kind / h.target)) all.push_back(p);
  return all;
}

// The project's own input files, as they are on disk.
std::vector<fs::path> project_inputs() {
  std::vector<fs::path> all;
  for (const char* dir : {"scenes", "tests/golden", "tests/known_answer", "tests/bad_inputs/scenes",
                          "tests/bad_inputs/meshes", "tests/bad_inputs/manifests"})
    for (const fs::path& p : files_under(kSource / dir)) all.push_back(p);
  return all;
}

// A project file framed as the harness for its kind expects (first byte: the extension's index in
// the harness's list; scene_source: an empty override line), so that a real mesh or image reaches
// its real reader, not only whatever reader its first byte picks.
std::vector<Bytes> framings(const fs::path& path, const Bytes& bytes, const std::string& target) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  auto prefixed = [&](std::initializer_list<std::uint8_t> head) {
    Bytes out(head);
    out.insert(out.end(), bytes.begin(), bytes.end());
    return out;
  };
  std::vector<Bytes> out = {bytes};
  if (target == "fuzz_mesh") {
    const std::vector<std::string> meshes = {".ply", ".obj", ".off", ".stl", ".gltf", ".glb"};
    const auto it = std::find(meshes.begin(), meshes.end(), ext);
    if (it != meshes.end()) out.push_back(prefixed({static_cast<std::uint8_t>(it - meshes.begin()), 0}));
  } else if (target == "fuzz_image") {
    const std::vector<std::string> images = {".png", ".exr", ".hdr", ".jpg"};
    const auto it = std::find(images.begin(), images.end(), ext);
    if (it != images.end()) out.push_back(prefixed({static_cast<std::uint8_t>(it - images.begin())}));
  } else if (target == "fuzz_scene_source" && ext == ".json") {
    out.push_back(prefixed({'\n'}));
  }
  return out;
}

// Feeds one input and returns the seconds it took.
double feed_timed(Feed feed, const Bytes& bytes) {
  const auto start = std::chrono::steady_clock::now();
  feed(bytes.data(), bytes.size());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class EveryHarness : public ::testing::TestWithParam<Harness> {};

// The fuzzers' own finds (and corpora) through every harness, each within the fuzzers' 10 s.
TEST_P(EveryHarness, TakesEveryFuzzerInput) {
  const Harness h = GetParam();
  h.feed(nullptr, 0);
  int fed = 0;
  for (const char* kind : {"crashers", "corpus"})
    for (const fs::path& path : fuzzer_inputs(kind)) {
      SCOPED_TRACE(path.string());
      EXPECT_LT(feed_timed(h.feed, read_bytes(path)), 10.0) << "a fuzzer's input is slow through " << h.target;
      ++fed;
    }
  EXPECT_GE(fed, 9) << "the committed crashers are gone: " << (kSource / "tests/fuzz/crashers").string();
}

TEST_P(EveryHarness, TakesEveryProjectInput) {
  const Harness h = GetParam();
  const std::vector<fs::path> inputs = project_inputs();
  ASSERT_GE(inputs.size(), 100u) << "the project's input files were not found under " << kSource.string();
  for (const fs::path& path : inputs) {
    SCOPED_TRACE(path.string());
    const Bytes bytes = read_bytes(path);
    for (const Bytes& framed : framings(path, bytes, h.target)) h.feed(framed.data(), framed.size());
  }
}

// gtest's names are letters and digits: fuzz_mesh -> fuzzmesh.
std::string harness_name(const ::testing::TestParamInfo<Harness>& param) {
  std::string name = param.param.target;
  name.erase(std::remove(name.begin(), name.end(), '_'), name.end());
  return name;
}

INSTANTIATE_TEST_SUITE_P(FuzzRegressions, EveryHarness, ::testing::ValuesIn(kHarnesses), harness_name);

// A crasher through its own harness: what the fuzzer reported, now fixed, and fast (a timeout
// input once took > 10 s).
TEST(FuzzRegressions, CrashersOfTheirOwnHarnessAreFixed) {
  int fed = 0;
  for (const Harness& h : kHarnesses)
    for (const fs::path& path : files_under(kSource / "tests/fuzz/crashers" / h.target)) {
      SCOPED_TRACE(path.string());
      EXPECT_LT(feed_timed(h.feed, read_bytes(path)), 5.0) << "a fuzzer's timeout input is still slow";
      ++fed;
    }
  EXPECT_GE(fed, 9);
}

}  // namespace
