// Object movie manifests: a round trip, and every bad input located (file + JSON pointer).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "ibr/capture_plan.h"
#include "ibr/object_movie.h"
#include "cli_harness.h"
#include "image/image_io.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

pv::Image rgba_image(int w, int h) {
  pv::Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(static_cast<size_t>(w) * h * 4, 0.0f);
  for (int y = h / 4; y < 3 * h / 4; ++y)
    for (int x = w / 4; x < 3 * w / 4; ++x)
      for (int c = 0; c < 4; ++c) image.rgba[(static_cast<size_t>(y) * w + x) * 4 + c] = c == 3 ? 1.0f : 0.5f;
  return image;
}

class ObjectMovieTest : public pv_test::CliHarness {  // a fresh temporary folder per test
 protected:
  void SetUp() override {
    CliHarness::SetUp();
    om_.folder = dir_;
    om_.manifest = (dir_ / pv::kManifestName).string();
    om_.radius = 4.25;
    om_.frame.origin = {0.125, -0.5, 3.0};
    om_.frame.x = {0.0, 0.0, 1.0};
    om_.frame.z = {0.0, 1.0, 0.0};
    om_.capture = {"mesh.ply", 1.5, 42};
    const auto directions = pv::plan_directions({0, 90, 30}, {0, 60, 30}, 1.5, 42);
    for (size_t i = 0; i < directions.size(); ++i) {
      const std::string name = "view_" + std::to_string(i) + ".png";
      pv::write_image(rgba_image(8, 6), dir_ / name, pv::ImageFormat::Png, 8, {});
      om_.views.push_back({name, directions[i].pan, directions[i].tilt, {7.5, 7.25, 3.5, 2.5, 8, 6}});
    }
    pv::write_manifest(om_);
  }
  Json manifest_json() const { return pv::object_movie_json(om_); }
  void write_manifest_text(const std::string& text) const { std::ofstream(dir_ / pv::kManifestName) << text; }
  // Loading must fail with an InputError at `pointer` of the manifest whose message holds `words`.
  void expect_error(const std::string& pointer, const std::string& words) const {
    try {
      pv::load_object_movie(dir_);
      ADD_FAILURE() << "no error; expected one at " << pointer;
    } catch (const pv::InputError& e) {
      EXPECT_EQ(e.file(), (dir_ / pv::kManifestName).string());
      EXPECT_EQ(e.where(), pointer) << e.what();
      EXPECT_NE(e.message().find(words), std::string::npos) << e.what();
    }
  }
  void expect_json_error(const Json& manifest, const std::string& pointer, const std::string& words) const {
    write_manifest_text(manifest.dump());
    expect_error(pointer, words);
  }

  pv::ObjectMovie om_;
};

TEST_F(ObjectMovieTest, ManifestRoundTripsExactly) {
  const pv::ObjectMovie loaded = pv::load_object_movie(dir_);
  EXPECT_EQ(pv::object_movie_json(loaded), manifest_json());
  ASSERT_EQ(loaded.views.size(), 12u);
  EXPECT_EQ(loaded.views[5].pan, om_.views[5].pan);  // jittered doubles, to the last bit
  EXPECT_EQ(loaded.views[5].tilt, om_.views[5].tilt);
  EXPECT_EQ(loaded.folder, dir_);
  // The manifest file itself also loads when named directly.
  EXPECT_EQ(pv::object_movie_json(pv::load_object_movie(dir_ / pv::kManifestName)), manifest_json());
}

TEST_F(ObjectMovieTest, MissingImageIsLocated) {
  fs::remove(dir_ / "view_3.png");
  expect_error("/views/3/image", "file not found");
}

TEST_F(ObjectMovieTest, ImagesOfDifferentSizesAreRejected) {
  pv::write_image(rgba_image(10, 6), dir_ / "view_2.png", pv::ImageFormat::Png, 8, {});
  expect_error("/views/2/image", "expected every view the same size");
}

TEST_F(ObjectMovieTest, ImageSizeMustMatchIntrinsics) {
  Json m = manifest_json();
  for (Json& v : m["views"]) v["intrinsics"]["width"] = 9;
  expect_json_error(m, "/views/0/image", "intrinsics say 9x6");
}

TEST_F(ObjectMovieTest, ImageWithoutAlphaIsRejected) {
  cv::imwrite((dir_ / "view_1.png").string(), cv::Mat(6, 8, CV_8UC3, cv::Scalar(10, 20, 30)));
  expect_error("/views/1/image", "no alpha");
}

TEST_F(ObjectMovieTest, CorruptImageIsRejected) {
  std::ofstream(dir_ / "view_4.png", std::ios::binary) << "not a png";
  expect_error("/views/4/image", "cannot read");
}

TEST_F(ObjectMovieTest, DuplicateDirectionsAreRejected) {
  Json m = manifest_json();
  m["views"][5]["pan"] = m["views"][4]["pan"];
  m["views"][5]["tilt"] = m["views"][4]["tilt"];
  expect_json_error(m, "/views/5", "same direction as /views/4");
  // At a pole the pan does not matter.
  m = manifest_json();
  m["views"][0]["tilt"] = 90;
  m["views"][7]["tilt"] = 90;
  m["views"][7]["pan"] = 123;
  expect_json_error(m, "/views/7", "same direction as /views/0");
  // The same direction written with another turn of pan.
  m = manifest_json();
  m["views"][6]["pan"] = m["views"][2]["pan"].get<double>() - 360.0;
  m["views"][6]["tilt"] = m["views"][2]["tilt"];
  expect_json_error(m, "/views/6", "same direction as /views/2");
  // Within the 1e-4 degree tolerance but not equal, at many places: the directions are compared
  // through a grid of cells, and a pair straddling a cell boundary must still be found.
  for (int k = 0; k < 200; ++k) {
    SCOPED_TRACE(k);
    m = manifest_json();
    m["views"][3]["pan"] = 0.37 * k;
    m["views"][3]["tilt"] = 0.11 * k - 11.0;
    m["views"][6]["pan"] = 0.37 * k + 6e-5;
    m["views"][6]["tilt"] = 0.11 * k - 11.0 + 6e-5;
    expect_json_error(m, "/views/6", "same direction as /views/3");
  }
}

// Version 1 measured pan counterclockwise seen from above; its pans are read negated, so that an
// object movie captured then keeps its cameras where they were (core/pan_tilt.h).
TEST_F(ObjectMovieTest, VersionOnePansAreReadInTheProgramsConvention) {
  Json m = manifest_json();
  EXPECT_EQ(m["version"], 2);
  m["version"] = 1;
  write_manifest_text(m.dump());
  const pv::ObjectMovie old = pv::load_object_movie(dir_);
  ASSERT_EQ(old.views.size(), om_.views.size());
  bool some_turned = false;
  for (size_t i = 0; i < om_.views.size(); ++i) {
    EXPECT_EQ(old.views[i].pan, -om_.views[i].pan);
    EXPECT_EQ(old.views[i].tilt, om_.views[i].tilt);
    some_turned = some_turned || om_.views[i].pan != 0.0;
  }
  EXPECT_TRUE(some_turned);
}

TEST_F(ObjectMovieTest, AtMostOneHundredThousandViews) {
  Json m = manifest_json();
  const Json first = m["views"][0];
  m["views"] = Json::array();
  for (int i = 0; i <= 100000; ++i) m["views"].push_back(first);
  expect_json_error(m, "/views", "has 100001 views; expected at most 100000");
}

TEST_F(ObjectMovieTest, BadNumbersAreLocated) {
  struct Case {
    std::string pointer;  // JSON pointer to set
    Json value;
    std::string words;
  };
  const std::vector<Case> cases = {
      {"/views/0/pan", "ten", "expected a number"},
      {"/views/0/pan", 400, "[-360, 360]"},
      {"/views/1/tilt", 95, "[-90, 90]"},
      {"/views/2/intrinsics/fx", -3, "> 0"},
      {"/views/2/intrinsics/fy", 0, "> 0"},
      {"/views/3/intrinsics/width", 7.5, "expected an integer"},
      {"/views/3/intrinsics/height", 0, "[1, 16384]"},
      {"/radius", 0, "radius > 0"},
      {"/radius", "far", "expected a number"},
      {"/version", 3, "[1, 2]"},
      {"/format", "om", "expected \"polyview-object-movie\""},
      {"/object_frame/x", Json::array({0, 0, 0}), "zero vector"},
      {"/object_frame/z", Json::array({0, 0, 1}), "not orthogonal"},
      {"/object_frame/origin/1", "y", "expected a number"},
      {"/views/0/image", "", "missing or empty"},
      {"/views", Json::array(), "1 to 100000 views"},
      {"/views/0/tlit", 3, "did you mean \"tilt\""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.pointer);
    Json m = manifest_json();
    m[Json::json_pointer(c.pointer)] = c.value;
    const std::string where = c.pointer == "/object_frame/z" ? "/object_frame/z" : c.pointer;
    expect_json_error(m, where, c.words);
  }
  Json m = manifest_json();
  m["views"][0].erase("intrinsics");
  expect_json_error(m, "/views/0/intrinsics", "is missing");
  m = manifest_json();
  m.erase("radius");
  expect_json_error(m, "/radius", "is missing");
}

TEST_F(ObjectMovieTest, InvalidJsonSaysWhere) {
  write_manifest_text("{\"format\": \"polyview-object-movie\",\n \"radius\": 1,, }");
  try {
    pv::load_object_movie(dir_);
    ADD_FAILURE() << "no error";
  } catch (const pv::InputError& e) {
    EXPECT_EQ(e.where().rfind("line 2, column ", 0), 0u) << e.what();
    EXPECT_NE(e.message().find("invalid JSON"), std::string::npos) << e.what();
  }
}

TEST_F(ObjectMovieTest, MissingManifestIsAnInputError) {
  fs::remove(dir_ / pv::kManifestName);
  EXPECT_THROW(pv::load_object_movie(dir_), pv::InputError);
}

TEST(CapturePlan, RangesExpandAndWrap) {
  const auto d = pv::plan_directions(pv::parse_angle_steps("0:360:30", "--pan"),
                                     pv::parse_angle_steps("-90:90:45", "--tilt"), 0, 0);
  // 12 pans (360 repeats 0) at 3 tilts off the poles, one view at each pole.
  EXPECT_EQ(d.size(), 12u * 3 + 2);
  EXPECT_EQ(d.front().tilt, -90.0);
  EXPECT_EQ(d.back().tilt, 90.0);
  EXPECT_EQ(pv::parse_angle_steps("15", "--tilt").last, 15.0);
  for (const char* bad : {"0:90", "0:90:0", "90:0:10", "a:b:c", "0:90:-5", ""})
    EXPECT_THROW(pv::parse_angle_steps(bad, "--pan"), pv::InputError) << bad;
  EXPECT_THROW(pv::plan_directions({0, 90, 30}, {0, 120, 30}, 0, 0), pv::InputError);  // tilt past 90
  EXPECT_THROW(pv::plan_directions({0, 90, 30}, {0, 60, 30}, 15, 0), pv::InputError);  // jitter >= step / 2
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const pv::InputError& e) {
    return e.what();
  }
  return "no error";
}

// The library names its settings; om capture names its flags (issue 19: no flags in lib/ibr).
TEST(CapturePlan, ErrorsNameTheSettingAsTheCallerCallsIt) {
  EXPECT_EQ(error_of([] { pv::plan_directions({0, 90, 30}, {0, 120, 30}, 0, 0); }).rfind("tilt: has 120", 0), 0u);
  const pv::CaptureNames flags{"--pan", "--tilt", "--jitter", "--size", "--fov", "--radius"};
  EXPECT_EQ(error_of([&] {
              pv::plan_directions({0, 90, 30}, {0, 60, 30}, 15, 0, flags);
            }),
            "--jitter: is 15.000000 degrees; expected less than half of --pan's step (30.000000) so views cannot "
            "swap or meet");
  const fs::path om = fs::temp_directory_path() / ("polyview_capture_names_" + std::to_string(::getpid()));
  const std::string options = " --size 32x24 -o " + om.string();
  pv_test::RunResult r = pv_test::run("om capture sphere --pan 0:90:30 --tilt 0:120:30" + options);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--tilt: has 120.000000; expected tilts in [-90, 90]"), std::string::npos) << r.output;
  r = pv_test::run("om capture sphere --pan 0:90:30 --tilt 0 --fov 200" + options);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--fov: expected degrees in (0, 180)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(om));
}

TEST(CapturePlan, JitterIsSeededAndBounded) {
  const auto a = pv::plan_directions({0, 90, 30}, {0, 60, 30}, 2, 7);
  const auto b = pv::plan_directions({0, 90, 30}, {0, 60, 30}, 2, 7);
  const auto c = pv::plan_directions({0, 90, 30}, {0, 60, 30}, 2, 8);
  const auto exact = pv::plan_directions({0, 90, 30}, {0, 60, 30}, 0, 7);
  ASSERT_EQ(a.size(), exact.size());
  bool differs = false;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pan, b[i].pan);
    EXPECT_LE(std::abs(a[i].pan - exact[i].pan), 2.0);
    EXPECT_LE(std::abs(a[i].tilt - exact[i].tilt), 2.0);
    differs = differs || a[i].pan != c[i].pan;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
