// `polyview dewarp`, `polyview srf` and `polyview render` of augmented scenes: outputs, exposure,
// JSON, overlays, and bad input (exit 2, a located one-line message, no output file).
#include <gtest/gtest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "image/image_io.h"
#include "image/srgb.h"
#include "pano/dewarp.h"
#include "pano_fixtures.h"

namespace pv_test {
namespace {

class PanoCli : public CliHarness {
 protected:
  // The smooth panorama, darkened by `scale`, as an EXR in the test's folder.
  std::string smooth_exr(float scale = 1.0f) {
    pv::Panorama p = smooth_panorama(256, 128);
    for (size_t i = 0; i < p.image.rgba.size(); ++i)
      if (i % 4 != 3) p.image.rgba[i] *= scale;
    const fs::path path = dir_ / "smooth.exr";
    pv::write_image(p.image, path, pv::ImageFormat::Exr, 32, pv::ImageMetadata{});
    return path.string();
  }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }
};

nlohmann::json json_of(const std::string& output) { return nlohmann::json::parse(output.substr(output.find('{'))); }

TEST_F(PanoCli, DewarpWritesPngAndLinearExr) {
  const std::string pano = smooth_exr();
  RunResult r = run("dewarp " + pano + " --view 30,-10,60 --size 160x120 -o " + out("view.png"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(out("view.png")), std::string::npos);
  EXPECT_NE(r.output.find("mip levels"), std::string::npos) << r.output;
  const pv::Image png = pv::read_image(out("view.png"));
  EXPECT_EQ(png.width, 160);
  EXPECT_EQ(png.height, 120);
  r = run("dewarp " + pano + " --view 30,-10,60 --size 160x120 -o " + out("view.exr"));
  ASSERT_EQ(r.code, 0) << r.output;
  const pv::Image exr = pv::read_image(out("view.exr"));
  pv::DewarpedView v;
  v.pan = 30;
  v.tilt = -10;
  v.fov_y = 60;
  v.width = 160;
  v.height = 120;
  const pv::Image cpu = pv::dewarp_cpu(pv::load_panorama(pano, pv::PanoProjection::Equirectangular), v);
  const size_t center = (60 * 160 + 80) * 4;
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(exr.rgba[center + c], cpu.rgba[center + c], 1e-3);
}

TEST_F(PanoCli, ExposureScalesBeforeTheSrgbEncoding) {
  const std::string pano = smooth_exr(0.45f);  // at most ~0.43: twice that still below 1
  ASSERT_EQ(run("dewarp " + pano + " --view 0,0,50 --size 64x48 -o " + out("ev0.png")).code, 0);
  ASSERT_EQ(run("dewarp " + pano + " --view 0,0,50 --size 64x48 --exposure 1 -o " + out("ev1.png")).code, 0);
  const pv::Image a = pv::read_image(out("ev0.png")), b = pv::read_image(out("ev1.png"));
  for (size_t i = 0; i < a.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (a.rgba[i + c] > 0.05f) {
        EXPECT_NEAR(b.rgba[i + c] / a.rgba[i + c], 2.0f, 0.05f) << i;  // 8-bit steps
      }
}

TEST_F(PanoCli, DewarpBadInputIsLocated) {
  const std::string pano = smooth_exr();
  RunResult r = run("dewarp " + pano + " --view 30,-10 --size 160x120 -o " + out("a.png"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--view: \"30,-10\" has 2 numbers; expected PAN,TILT,FOV"), std::string::npos) << r.output;
  r = run("dewarp " + pano + " --view 30,95,60 --size 160x120 -o " + out("a.png"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--view: tilt: is 95; expected degrees in [-90, 90]"), std::string::npos) << r.output;
  r = run("dewarp " + pano + " --view 0,0,60 --size 160 -o " + out("a.png"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--size: \"160\" is not WxH"), std::string::npos) << r.output;
  r = run("dewarp " + pano + " --view 0,0,60 --size 16x16 --exposure 1 -o " + out("a.exr"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--exposure: applies to 8-bit output only"), std::string::npos) << r.output;
  r = run("dewarp " + pano + " --view 0,0,60 --size 16x16 --projection cylindrical --vfov 200 -o " + out("a.png"));
  EXPECT_EQ(r.code, 2) << r.output;
  r = run("dewarp " + out("missing.exr") + " --view 0,0,60 --size 16x16 -o " + out("a.png"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output.rfind(out("missing.exr"), 0), 0u) << r.output;
  pv::Image strip;
  strip.width = 90;
  strip.height = 30;
  strip.rgba.assign(90 * 30 * 4, 0.5f);
  pv::write_image(strip, dir_ / "strip.png", pv::ImageFormat::Png, 8, pv::ImageMetadata{});
  r = run("dewarp " + out("strip.png") + " --view 0,0,60 --size 16x16 -o " + out("a.png"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(
      r.output.find(out("strip.png") + ": an equirectangular panorama is 2:1 (360 x 180 degrees), found 90x30 (3:1)"),
      std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "a.png"));
  EXPECT_FALSE(fs::exists(dir_ / "a.exr"));
  // A cylinder takes any aspect.
  r = run("dewarp " + out("strip.png") + " --projection cylindrical --view 0,0,60 --size 16x16 -o " + out("c.png"));
  EXPECT_EQ(r.code, 0) << r.output;
}

// A box standing on the floor below the view, turned 25 degrees about z: its clicks to 1e-6 pixel.
struct SyntheticBox {
  std::string points;
  glm::dmat3 axes;
};

SyntheticBox box_clicks() {
  pv::DewarpedView v;
  v.pan = 30;
  v.tilt = -20;
  v.fov_y = 60;
  v.width = 320;
  v.height = 240;
  const pv::PinholeCamera camera = pv::view_camera(v);
  const double t = glm::radians(25.0);
  SyntheticBox box;
  box.axes = glm::dmat3(glm::dvec3(std::cos(t), std::sin(t), 0), glm::dvec3(-std::sin(t), std::cos(t), 0),
                        glm::dvec3(0, 0, 1));
  const glm::dvec3 o = 3.0 * pv::pan_tilt_direction(32, -30);
  const glm::dvec3 corners[4] = {o, o + 0.8 * box.axes[0], o + 0.5 * box.axes[1], o + 0.6 * box.axes[2]};
  for (const glm::dvec3& c : corners) {
    const glm::dvec2 p = *pv::pixel_of_direction(camera, c);
    char s[64];
    std::snprintf(s, sizeof(s), "%s%.6f,%.6f", box.points.empty() ? "" : ",", p.x, p.y);
    box.points += s;
  }
  return box;
}

TEST_F(PanoCli, SrfJsonAndOverlays) {
  const std::string pano = smooth_exr();
  const SyntheticBox box = box_clicks();
  const std::string args = "srf --pano " + pano + " --view 30,-20,60 --size 320x240 --points " + box.points;
  RunResult r = run(args + " --json -o " + out("srf"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = json_of(r.output);
  ASSERT_EQ(j["solutions"].size(), 2u) << r.output;
  const nlohmann::json& first = j["solutions"][0];
  EXPECT_TRUE(first["default"].get<bool>());
  EXPECT_EQ(first["handedness"], "right");
  EXPECT_EQ(j["solutions"][1]["handedness"], "left");
  EXPECT_FALSE(j["solutions"][1]["default"].get<bool>());
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(first["rotation"][i][k].get<double>(), box.axes[k][i], 1e-5) << i << k;
  const glm::dvec3 origin(first["origin"][0], first["origin"][1], first["origin"][2]);
  EXPECT_NEAR(glm::length(origin), 1000.0, 1e-6);
  EXPECT_NEAR(first["edge_lengths"]["OX"].get<double>(), 800.0 / 3.0, 1e-3);
  // One overlay per solution, each showing its own half-cuboid.
  ASSERT_TRUE(fs::exists(out("srf_right.png")));
  ASSERT_TRUE(fs::exists(out("srf_left.png")));
  EXPECT_EQ(first["overlay"], out("srf_right.png"));
  const pv::Image a = pv::read_image(out("srf_right.png")), b = pv::read_image(out("srf_left.png"));
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  int differing = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) differing += std::abs(a.rgba[i] - b.rgba[i]) > 0.02f;
  EXPECT_GT(differing, 200);
  // The text form names the default.
  r = run(args);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("solution 1 (default): right-handed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("solution 2: left-handed"), std::string::npos) << r.output;
}

TEST_F(PanoCli, SrfDegenerateClicksExitTwo) {
  const std::string pano = smooth_exr();
  const std::string args = "srf --pano " + pano + " --view 0,0,60 --size 640x480 -o " + out("bad") + " --points ";
  RunResult r = run(args + "320,240,320,240,200,300,330,100");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--points: OX: repeated point: O (320, 240) and X (320, 240)"), std::string::npos)
      << r.output;
  r = run(args + "320,240,420,240,520,240,330,100");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--points: OXY: collinear points"), std::string::npos) << r.output;
  r = run(args + "320,240,420,250,410,200,400,160");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--points: no cuboid fits these clicks"), std::string::npos) << r.output;
  r = run(args + "320,240,420,250,410,200");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--points: \"320,240,420,250,410,200\" has 6 numbers; expected eight"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "bad_right.png"));
}

TEST_F(PanoCli, SrfOnTheInteriorDesk) {
  PV_REQUIRE_INTERIOR_EXR();
  // docs/PANORAMAS.md: the desk top's front right corner O, along its side edge towards the wall
  // (X) and its front edge (Y), and up the line of the cabinet's front right edge (Z), read off
  // the view's pixels. The desk is level, so the default's z should be near the PRF's up.
  const RunResult r =
      run(std::string("srf --pano ") + kInteriorExr +
          " --view -58,-32,50 --size 640x480 --points 536.5,272.5,517,240,300,279,564,162.5 --json -o " + out("desk"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = json_of(r.output);
  ASSERT_EQ(j["solutions"].size(), 2u);
  const nlohmann::json& chosen = j["solutions"][0];
  EXPECT_EQ(chosen["handedness"], "right");
  auto tilt_of_z = [](const nlohmann::json& s) {  // degrees between the SRF's z and the PRF's up
    return glm::degrees(std::acos(s["rotation"][2][2].get<double>()));
  };
  EXPECT_LT(tilt_of_z(chosen), 5.0) << r.output;              // measured 2.0
  EXPECT_GT(tilt_of_z(j["solutions"][1]), 45.0) << r.output;  // the Necker twin: 113
  EXPECT_TRUE(fs::exists(out("desk_right.png")));
  EXPECT_TRUE(fs::exists(out("desk_left.png")));
}

// An augmented scene (augmented_panorama.srfs[0] clicked as `points`, "x,y,..." in the 320x240 view
// pan 30, tilt -20, fov 60) with `placements` (a JSON array), rendering to `output`.
std::string augmented_scene(const std::string& pano, const std::string& points, const std::string& placements,
                            const std::string& output) {
  nlohmann::json clicks = nlohmann::json::array();
  std::stringstream text(points);
  for (std::string x, y; std::getline(text, x, ',') && std::getline(text, y, ',');)
    clicks.push_back({std::stod(x), std::stod(y)});
  nlohmann::json scene = {
      {"output", {{"width", 160}, {"height", 120}, {"path", output}}},
      {"augmented_panorama",
       {{"panorama", pano},
        {"view", {{"pan", 30}, {"tilt", -20}, {"fov_y", 60}}},
        {"srfs",
         nlohmann::json::array({{{"id", "box"},
                                 {"view", {{"pan", 30}, {"tilt", -20}, {"fov_y", 60}, {"width", 320}, {"height", 240}}},
                                 {"points", clicks}}})},
        {"placements", nlohmann::json::parse(placements)}}}};
  return scene.dump(2);
}

TEST_F(PanoCli, RenderAugmentedDegenerateSrfExitsTwo) {
  const std::string pano = smooth_exr();
  // O, X and Y on one line: the face OXY is seen edge-on.
  const fs::path scene =
      write("collinear.json", augmented_scene(pano, "100,100,150,100,200,100,120,40", "[]", out("a.png")));
  const RunResult r = run("render " + scene.string() + " -o " + out("a.png"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(scene.string() + ": /augmented_panorama/srfs/0/points: collinear points: O, X and Y"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "a.png"));
  // The clicks of a real box render.
  const fs::path good = write("box.json", augmented_scene(pano, box_clicks().points, "[]", out("b.png")));
  const RunResult ok = run("render " + good.string() + " -o " + out("b.png"));
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_TRUE(fs::exists(dir_ / "b.png"));
}

TEST_F(PanoCli, RenderAugmentedObjectMovieWithoutManifestExitsTwo) {
  const std::string pano = smooth_exr();
  fs::create_directories(dir_ / "om");  // a folder, but no manifest.json in it
  const fs::path scene =
      write("no_manifest.json",
            augmented_scene(pano, box_clicks().points, R"([{"object_movie": "om", "srf": "box"}])", out("a.png")));
  const RunResult r = run("render " + scene.string() + " -o " + out("a.png"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find((dir_ / "om" / "manifest.json").string() +
                          ": file not found; expected a regular file (the object movie manifest)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("placement /augmented_panorama/placements/0 of " + scene.string()), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "a.png"));
}

}  // namespace
}  // namespace pv_test
