// `polyview om prepare` as users see it: the first run computes every
// triangle's depth maps, a second run with nothing changed does nothing, a
// damaged cache entry is recomputed with a warning, and a changed view
// recomputes the triangles that use it. And `polyview morph`: a view, a
// captured direction giving that view's image, a path of frames, and bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "cli_harness.h"
#include "image/image_read.h"

namespace {

namespace fs = std::filesystem;

using pv_test::RunResult;
using Prepare = pv_test::CliHarness;  // a fresh temporary folder per test
RunResult run_polyview(const std::string& args) { return pv_test::run(args); }

// "N triangles: C computed (R repaired), U up to date" -> {N, C, R, U}.
std::array<int, 4> summary(const std::string& output) {
  std::smatch m;
  const std::regex line(R"((\d+) triangles: (\d+) computed \((\d+) repaired\), (\d+) up to date)");
  if (!std::regex_search(output, m, line)) return {-1, -1, -1, -1};
  return {std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4])};
}

TEST_F(Prepare, CachesRepairsAndRecomputesWhatChanged) {
  const fs::path om = dir_ / "om";
  RunResult r = run_polyview("om capture knotted_mug --pan 0:60:30 --tilt 0:30:30 --size 96x72 -o " + om.string());
  ASSERT_EQ(r.code, 0) << r.output;
  r = run_polyview("om prepare " + om.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto first = summary(r.output);
  ASSERT_GT(first[0], 0) << r.output;
  EXPECT_EQ(first[1], first[0]) << r.output;
  const fs::path exr = om / "prepared" / "triangle_0000.exr", record = om / "prepared" / "triangle_0000.json";
  ASSERT_TRUE(fs::exists(exr));
  ASSERT_TRUE(fs::exists(record));
  const auto written = fs::last_write_time(exr);

  // Nothing changed: nothing computed, nothing written.
  r = run_polyview("om prepare " + om.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(summary(r.output), (std::array<int, 4>{first[0], 0, 0, first[0]})) << r.output;
  EXPECT_EQ(fs::last_write_time(exr), written);
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;

  // A damaged EXR: recomputed, with a warning that names it.
  fs::resize_file(exr, fs::file_size(exr) / 2);
  r = run_polyview("om prepare " + om.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(summary(r.output), (std::array<int, 4>{first[0], 1, 1, first[0] - 1})) << r.output;
  EXPECT_NE(r.output.find("warning: " + exr.string() + " does not match its record's sha256; recomputing triangle 0"),
            std::string::npos)
      << r.output;
  // A record that is not JSON: the same.
  std::ofstream(record) << "{not json";
  r = run_polyview("om prepare " + om.string());
  EXPECT_EQ(summary(r.output), (std::array<int, 4>{first[0], 1, 1, first[0] - 1})) << r.output;
  EXPECT_NE(r.output.find("warning: " + record.string() + " is not JSON"), std::string::npos) << r.output;

  // A view's image changed: the triangles using it are recomputed, silently.
  fs::copy_file(om / "view_0001.png", om / "view_0000.png", fs::copy_options::overwrite_existing);
  r = run_polyview("om prepare " + om.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto changed = summary(r.output);
  EXPECT_GT(changed[1], 0) << r.output;
  EXPECT_LT(changed[1], first[0]) << r.output;
  EXPECT_EQ(changed[2], 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;

  // --force recomputes all.
  r = run_polyview("om prepare --force " + om.string());
  EXPECT_EQ(summary(r.output)[1], first[0]) << r.output;
}

TEST_F(Prepare, BadObjectMovieExitsTwo) {
  RunResult r = run_polyview("om prepare " + (dir_ / "none").string());
  EXPECT_EQ(r.code, 2) << r.output;
  r = run_polyview("om prepare " + (dir_ / "none").string() + " --max-disparities 8");
  EXPECT_EQ(r.code, 2) << r.output;
}

TEST_F(Prepare, MorphWritesViewsAndPathsAndRejectsBadInput) {
  const fs::path om = dir_ / "om";
  RunResult r = run_polyview("om capture knotted_mug --pan 0:60:30 --tilt 0:30:30 --size 96x72 -o " + om.string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(run_polyview("om prepare " + om.string()).code, 0);

  // A novel view: the OM's size, with the object in it.
  r = run_polyview("morph " + om.string() + " --pan 17 --tilt 12 -o " + (dir_ / "view.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("not prepared"), std::string::npos) << r.output;
  const pv::Image view = pv::read_image(dir_ / "view.png");
  EXPECT_EQ(view.width, 96);
  EXPECT_EQ(view.height, 72);
  double coverage = 0;
  for (size_t i = 3; i < view.rgba.size(); i += 4) coverage += view.rgba[i];
  EXPECT_GT(coverage, 0.05 * 96 * 72);

  // A captured direction gives that view's image.
  r = run_polyview("morph " + om.string() + " --pan 30 --tilt 0 -o " + (dir_ / "captured.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const pv::Image captured = pv::read_image(dir_ / "captured.png"), original = pv::read_image(om / "view_0001.png");
  ASSERT_EQ(captured.rgba.size(), original.rgba.size());
  EXPECT_EQ(captured.rgba, original.rgba);

  // A path: one file per frame.
  r = run_polyview("morph " + om.string() + " --path 5:5,55:25 --frames 4 -o " +
                   (dir_ / "seq" / "m_####.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (int f = 0; f < 4; ++f)
    EXPECT_TRUE(fs::exists(dir_ / "seq" / ("m_000" + std::to_string(f) + ".png"))) << r.output;

  // Outside the captured range: exit 2, the range stated, nothing written (also
  // for a path that leaves it after frames inside).
  r = run_polyview("morph " + om.string() + " --pan 200 --tilt 10 -o " + (dir_ / "out.png").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("is outside the captured range (pan 0..60"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
  r = run_polyview("morph " + om.string() + " --path 5:5,120:10 --frames 5 -o " +
                   (dir_ / "seq2" / "m_####.png").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "seq2"));
  // Bad options.
  EXPECT_EQ(run_polyview("morph " + om.string() + " --pan 10 --tilt 10 -o " + (dir_ / "v.jpg").string()).code, 2);
  EXPECT_EQ(
      run_polyview("morph " + om.string() + " --path 5:5,55:25 --frames 3 -o " + (dir_ / "one.png").string()).code, 2);
  EXPECT_EQ(
      run_polyview("morph " + om.string() + " --path 5:5,abc --frames 3 -o " + (dir_ / "m_####.png").string()).code, 2);
  EXPECT_EQ(run_polyview("morph " + om.string() + " -o " + (dir_ / "v.png").string()).code, 2);
}

}  // namespace
