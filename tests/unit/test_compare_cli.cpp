// polyview compare as idiff's users and the golden tests see it: idiff's exit codes (0 pass, 1
// warn, 2 fail, 3 different sizes, 4 a file that cannot be read), its single-dash spellings on the
// command line and in tolerance files, messages on stderr, and the perceptual tests (FLIP, SSIM).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <functional>

#include "cli_harness.h"

namespace {

namespace fs = std::filesystem;

using pv_test::run;
using pv_test::RunResult;

struct SplitResult {
  int code = -1;
  std::string out, err;  // stdout, stderr
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

class CompareCli : public pv_test::CliHarness {
 protected:
  // Runs polyview with stdout and stderr kept apart.
  SplitResult run_split(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const int status =
        std::system((std::string(POLYVIEW_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string()).c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(out), read_file(err)};
  }
  // A binary PPM (P6, RGB) or PGM (P5, grey) of 48x40 pixels (or w x h) with the given codes.
  fs::path pnm(const std::string& name, const std::function<int(int, int, int)>& code, int channels = 3, int w = 48,
               int h = 40) {
    std::string bytes =
        std::string(channels == 3 ? "P6" : "P5") + "\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < channels; ++c) bytes += static_cast<char>(code(x, y, c));
    return write(name, bytes);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
};

// The pair of tests/unit/test_image_metrics.cpp.
int pattern(int x, int y, int c) { return (x * 7 + y * 3 + c * 50 + ((x / 8 + y / 8) % 2) * 60) % 256; }
int perturbed(int x, int y, int c) {
  return std::clamp(pattern(x, y, c) + (x * 13 + y * 29 + c * 7) % 31 - 15, 0, 255);
}

TEST_F(CompareCli, ExitCodesFollowIdiff) {
  const std::string a = pnm("a.ppm", pattern).string(), b = pnm("b.ppm", perturbed).string();
  EXPECT_EQ(run("compare " + a + " " + a).code, 0);
  EXPECT_EQ(run("compare " + a + " " + b).code, 2);
  EXPECT_EQ(run("compare " + a + " " + b + " --fail 1 --warn 0.001").code, 1);
  EXPECT_EQ(run("compare " + a + " " + pnm("small.ppm", pattern, 3, 32, 40).string()).code, 3);
  EXPECT_EQ(run("compare " + a + " " + pnm("grey.pgm", pattern, 1).string()).code, 3);  // 3 channels vs 1
  EXPECT_EQ(run("compare " + a + " " + path("missing.png")).code, 4);
  EXPECT_EQ(run("compare " + write("text.png", "hello").string() + " " + a).code, 4);
  const std::string whole = read_file(a);
  EXPECT_EQ(run("compare " + a + " " + write("cut.ppm", whole.substr(0, whole.size() / 2)).string()).code, 4);
}

TEST_F(CompareCli, ProblemsAreOneLineOnStderrAndTheReportStaysOnStdout) {
  const std::string a = pnm("a.ppm", pattern).string(), small = pnm("small.ppm", pattern, 3, 32, 40).string();
  const SplitResult size = run_split("compare " + a + " " + small);
  EXPECT_EQ(size.code, 3);
  EXPECT_EQ(size.err, a + ": is 48x40 pixels; expected 32x40, the size of " + small + "\n");
  EXPECT_NE(size.out.find("FAILURE"), std::string::npos) << size.out;
  EXPECT_EQ(size.out.find("pixels;"), std::string::npos) << size.out;
  const std::string missing = path("missing.png");
  const SplitResult file = run_split("compare " + a + " " + missing + " --json");
  EXPECT_EQ(file.code, 4);
  EXPECT_EQ(file.err, missing + ": file not found; expected a regular file (an image to compare)\n");
  EXPECT_EQ(nlohmann::json::parse(file.out).at("verdict"), "file-error");
  const std::string text = write("text.png", "hello").string();
  const SplitResult unreadable = run_split("compare " + text + " " + a);
  EXPECT_EQ(unreadable.code, 4);
  EXPECT_EQ(unreadable.err.rfind(text + ": header: cannot read the image: ", 0), 0u) << unreadable.err;
  EXPECT_EQ(std::count(unreadable.err.begin(), unreadable.err.end(), '\n'), 1) << unreadable.err;
  EXPECT_NE(unreadable.err.find("; expected an image file"), std::string::npos) << unreadable.err;
  // A comparison that only differs is a report, with nothing on stderr.
  const SplitResult differ = run_split("compare " + a + " " + pnm("b.ppm", perturbed).string());
  EXPECT_EQ(differ.code, 2);
  EXPECT_EQ(differ.err, "");
  EXPECT_NE(differ.out.find("Mean error"), std::string::npos) << differ.out;
}

TEST_F(CompareCli, AcceptsIdiffSingleDashSpellings) {
  const std::string a = pnm("a.ppm", pattern).string(), b = pnm("b.ppm", perturbed).string();
  EXPECT_EQ(run("compare " + a + " " + b + " -fail 1 -warn 0.001").code, 1);
  EXPECT_EQ(run("compare " + a + " " + b + " -fail 1 -warn 0.001 -warnpercent 100").code, 0);
  EXPECT_EQ(run("compare " + a + " " + b + " -failpercent 100 -warn 1").code, 0);
  EXPECT_EQ(run("compare " + a + " " + b + " -failpercent 100 -warn 1 -hardfail 0.01").code, 2);
  const RunResult diff = run("compare " + a + " " + b + " -fail 1 -warn 1 -o " + path("diff.ppm") + " -scale 8");
  EXPECT_EQ(diff.code, 0) << diff.output;
  EXPECT_TRUE(fs::exists(dir_ / "diff.ppm"));
  // -p: the mean FLIP of this pair is 0.0725, above -p's default of 0.01.
  EXPECT_EQ(run("compare " + a + " " + b + " -fail 1 -warn 1 -p").code, 2);
  EXPECT_EQ(run("compare " + a + " " + b + " -fail 1 -warn 1 -p --flip-fail 0.1").code, 0);
  // Only compare's arguments are rewritten: elsewhere a single dash is still an error.
  EXPECT_EQ(run("info -fail 1").code, 2);
}

TEST_F(CompareCli, PerceptualMetricsWithTheirThresholds) {
  const std::string a = pnm("a.ppm", pattern).string(), b = pnm("b.ppm", perturbed).string();
  const std::string pass = " --fail 1 --warn 1";
  const nlohmann::json plain = nlohmann::json::parse(run("compare --json " + a + " " + b).output);
  EXPECT_FALSE(plain.contains("flip"));
  EXPECT_FALSE(plain.contains("ssim"));
  const nlohmann::json j = nlohmann::json::parse(run("compare --json --flip --ssim " + a + " " + b + pass).output);
  EXPECT_NEAR(j.at("flip").at("mean").get<double>(), 0.072490, 2e-5);  // the authors' tool's value
  EXPECT_NEAR(j.at("ssim").get<double>(), 0.9571114306464129, 1e-9);   // skimage's
  EXPECT_EQ(j.at("verdict"), "pass");
  const RunResult text = run("compare --flip --ssim " + a + " " + b + pass);
  EXPECT_NE(text.output.find("  Mean FLIP = 0.0724"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("  SSIM = 0.957111"), std::string::npos) << text.output;
  EXPECT_EQ(run("compare " + a + " " + b + pass + " --flip-fail 0.07").code, 2);
  EXPECT_EQ(run("compare " + a + " " + b + pass + " --flip-fail 0.08").code, 0);
  EXPECT_EQ(run("compare " + a + " " + b + pass + " --flip-warn 0.07").code, 1);
  EXPECT_EQ(run("compare " + a + " " + b + pass + " --ssim-fail 0.96").code, 2);
  EXPECT_EQ(run("compare " + a + " " + b + pass + " --ssim-fail 0.95").code, 0);
  EXPECT_EQ(run("compare " + a + " " + b + pass + " --ssim-warn 0.96").code, 1);
  EXPECT_EQ(run("compare " + a + " " + b + pass + " --flip-ppd 0").code, 2);  // bad option
}

TEST_F(CompareCli, FlipDiffMapIsMagma) {
  const std::string a = pnm("a.ppm", pattern).string();
  const std::string black = pnm("black.ppm", [](int, int, int) { return 0; }).string();
  const std::string white = pnm("white.ppm", [](int, int, int) { return 255; }).string();
  const std::string header = "P6\n48 40\n255\n";
  // Identical: every pixel magma(0) = (0.001462, 0.000466, 0.013866) -> (0, 0, 4).
  ASSERT_EQ(run("compare " + a + " " + a + " --diff-map flip -o " + path("same.ppm")).code, 0);
  const std::string same = read_file(dir_ / "same.ppm");
  ASSERT_EQ(same.size(), header.size() + 48 * 40 * 3);
  for (size_t i = header.size(); i < same.size(); i += 3) ASSERT_EQ(same.substr(i, 3), std::string("\0\0\4", 3)) << i;
  // Flat white against black: FLIP 0.9674, magma entry round(255 * 0.9674) = 247 =
  // (0.989815, 0.934329, 0.690198) -> (252, 238, 176), as the authors' tool writes it.
  ASSERT_EQ(run("compare " + white + " " + black + " --diff-map flip -o " + path("wb.ppm")).code, 2);
  const std::string wb = read_file(dir_ / "wb.ppm");
  ASSERT_EQ(wb.size(), header.size() + 48 * 40 * 3);
  EXPECT_EQ(wb.substr(header.size(), 3), std::string("\xfc\xee\xb0", 3));
  EXPECT_EQ(wb.substr(wb.size() - 3), std::string("\xfc\xee\xb0", 3));
}

const char* kScene = R"({"output": {"width": 64, "height": 48}, "meshes": [{"procedural": "sphere"}]})";

TEST_F(CompareCli, CheckReadsIdiffSpellingsAndRefusesUnreadableReferences) {
  const fs::path golden = dir_ / "golden";
  fs::create_directories(golden / "sphere");
  write("golden/sphere/scene.json", kScene);
  write("golden/sphere/tolerance", "# idiff's spellings\n-fail 0.1 -failpercent 0.5\n-warn 0.004 -warnpercent 0 -p\n");
  ASSERT_EQ(
      run("render " + (golden / "sphere/scene.json").string() + " -o " + (golden / "sphere/reference.png").string())
          .code,
      0);
  const RunResult pass = run("check " + golden.string());
  EXPECT_EQ(pass.code, 0) << pass.output;
  EXPECT_EQ(pass.output.rfind("PASS sphere: max 0,", 0), 0u) << pass.output;
  EXPECT_NE(pass.output.find(", mean FLIP 0"), std::string::npos) << pass.output;
  // A reference that cannot be read is bad input: one line naming it and exit 2, before any case
  // renders (issue 18), not a failed case.
  write("golden/sphere/reference.png", "not a png");
  const RunResult broken = run("check " + golden.string());
  EXPECT_EQ(broken.code, 2) << broken.output;
  EXPECT_EQ(broken.output.rfind((golden / "sphere/reference.png").string() + ": header: cannot read the image", 0), 0u)
      << broken.output;
  EXPECT_EQ(std::count(broken.output.begin(), broken.output.end(), '\n'), 1) << broken.output;
}

}  // namespace
