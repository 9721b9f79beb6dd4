// The camera blend's rotation (shaders/singh.glsl, pv_blend_rotation): the principal eigenvector
// of M = sum w_i q_i q_i^T (Markley 2007) against an exact eigen-solve, blind to each q_i's sign,
// and continuous over a mesh: neighbouring vertices land near each other on screen for rigs whose
// cameras are turned far apart, where aligning signs to each vertex's dominant camera tore the mesh
// (issue 20).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "camera/singh.h"
#include "mesh/mesh.h"
#include "render/cpu_projection.h"
#include "render/project_vertices.h"
#include "render/scene_renderer.h"
#include "render/singh_setup.h"
#include "required_data.h"
#include "scene/scene.h"
#include "symmetric_eigen.h"

namespace pv {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

glm::vec4 random_unit_quaternion(std::mt19937& g) {
  std::normal_distribution<float> n;
  return glm::normalize(glm::vec4(n(g), n(g), n(g), n(g)));
}

// Random weights over n cameras: some zero, the rest exponential, normalised.
PvWeights random_weights(std::mt19937& g, int n) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  PvWeights w = glsl::pv_zero_weights();
  float sum = 0.0f;
  for (int i = 0; i < n; ++i) {
    const float r = u(g) < 0.3f ? 0.0f : -std::log(u(g) + 1e-7f);
    w.w[i / 4][i % 4] = r, sum += r;
  }
  if (sum == 0.0f) w.w[0][0] = sum = 1.0f;
  for (int i = 0; i < n; ++i) w.w[i / 4][i % 4] /= sum;
  return w;
}

// Accuracy against Jacobi on random rigs of 3..8 cameras turned every way (uniform rotations),
// by the ratio lambda_2 / lambda_1 of M's two largest eigenvalues (the power method's rate; at 1
// the principal eigenvector is not defined). Prints the table the squaring count was chosen by.
TEST(SinghRotation, PrincipalEigenvectorAgainstJacobi) {
  std::mt19937 g(2007);
  const double ratios[] = {0.5, 0.8, 0.9, 0.95, 0.97, 0.99};
  constexpr int kRatios = 6, kSquarings = 9;
  std::vector<double> worst(kRatios * kSquarings, 0.0);
  std::vector<int> samples(kRatios, 0);
  for (int trial = 0; trial < 40000; ++trial) {
    PvSingh singh{};
    const int n = 3 + trial % 6;
    singh.setup = glm::ivec4(n, 0, 0, 0);
    for (int i = 0; i < n; ++i) singh.rotations[i] = random_unit_quaternion(g);
    const glm::mat4 m = glsl::pv_rotation_moment(singh, random_weights(g, n));
    const test::Eigen4 e = test::symmetric_eigen(m);
    const double ratio = e.values[1] / e.values[0];
    const int bucket =
        static_cast<int>(std::find_if(ratios, ratios + kRatios, [&](double r) { return ratio <= r; }) - ratios);
    if (bucket == kRatios) continue;
    ++samples[bucket];
    for (int s = 0; s < kSquarings; ++s) {
      const double angle = test::rotation_angle_degrees(glsl::pv_principal_quaternion(m, s), e.vectors[0]);
      for (int b = bucket; b < kRatios; ++b) worst[b * kSquarings + s] = std::max(worst[b * kSquarings + s], angle);
    }
  }
  std::printf("largest rotation error (degrees) by squarings s (2^s power steps), rigs with lambda2/lambda1 <= r\n");
  for (int b = 0; b < kRatios; ++b) {
    std::printf("r <= %.2f (%5d rigs):", ratios[b], samples[b]);
    for (int s = 0; s < kSquarings; ++s) std::printf(" %d: %.1e", s, worst[b * kSquarings + s]);
    std::printf("\n");
  }
  const auto at = [&](double r, int s) {
    return worst[(std::find(ratios, ratios + kRatios, r) - ratios) * kSquarings + s];
  };
  EXPECT_LT(at(0.9, PV_ROTATION_SQUARINGS), 1e-3);  // float rounding only
  EXPECT_LT(at(0.95, PV_ROTATION_SQUARINGS), 0.5);
  EXPECT_GT(at(0.9, PV_ROTATION_SQUARINGS - 1), 1e-2);  // one squaring fewer is visibly off
  EXPECT_GT(samples[3], 100);                           // the harder rigs were drawn
}

// q and -q are one rotation: negating any camera's quaternion leaves M, so the blend, unchanged,
// bit for bit, in the shared source and in the batch twin.
TEST(SinghRotation, SignOfAnyCameraChangesNothing) {
  std::mt19937 g(17);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  for (int trial = 0; trial < 200; ++trial) {
    PvSingh singh{};
    const int n = 2 + trial % 7;
    singh.setup = glm::ivec4(n, 0, 0, 0);
    for (int i = 0; i < n; ++i) {
      LinearCamera c;
      c.eye = glm::vec3(u(g), u(g), u(g));
      c.center = glm::vec3(u(g), u(g), u(g)) * 0.2f;
      singh.cameras[i] = make_gpu_camera(c, 1.5f, Viewport{});
      singh.rotations[i] = camera_rotation(singh.cameras[i]);
      singh.influences[i].center = glm::vec4(c.center, 0.1f);
      singh.influences[i].positional = glm::vec4(1.0f, 3.0f, 1.0f, 1.0f);
    }
    std::vector<glm::vec3> points(300);
    for (glm::vec3& p : points) p = glm::vec3(u(g), u(g), u(g)) * 0.3f;
    const PvWeights w = random_weights(g, n);
    const PvCamera before = glsl::pv_blend_cameras(singh, w);
    std::vector<glm::vec3> batch_before(points.size()), batch_after(points.size());
    project_points(singh.cameras[0], singh, points, {}, batch_before, {});
    PvSingh flipped = singh;
    for (int i = 0; i < n; ++i)
      if (g() % 2 == 0 || i == trial % n) flipped.rotations[i] = -flipped.rotations[i];
    const PvCamera after = glsl::pv_blend_cameras(flipped, w);
    project_points(flipped.cameras[0], flipped, points, {}, batch_after, {});
    ASSERT_EQ(before.right, after.right) << "trial " << trial;
    ASSERT_EQ(before.up, after.up) << "trial " << trial;
    ASSERT_EQ(before.forward, after.forward) << "trial " << trial;
    ASSERT_EQ(batch_before, batch_after) << "trial " << trial;
  }
}

// Two cameras looking opposite ways (q_0 . q_1 = 0 exactly): aligning signs to the dominant
// camera had no sign to pick, and blended the two ways round depending on the sign q_1 was given.
// M's principal eigenvector is the heavier camera's rotation, whichever sign.
TEST(SinghRotation, OppositeCamerasGiveTheHeavierOne) {
  PvSingh singh{};
  singh.setup = glm::ivec4(2, 0, 0, 0);
  singh.rotations[0] = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);  // looking down -z
  singh.rotations[1] = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);  // turned 180 degrees about y: down +z
  PvWeights w = glsl::pv_zero_weights();
  w.w[0] = glm::vec4(0.7f, 0.3f, 0.0f, 0.0f);
  for (float sign : {1.0f, -1.0f}) {
    singh.rotations[1].y = sign;
    const PvCamera c = glsl::pv_blend_cameras(singh, w);
    EXPECT_NEAR(glm::distance(glm::vec3(c.forward), glm::vec3(0, 0, -1)), 0.0f, 1e-6f) << "sign " << sign;
    EXPECT_NEAR(glm::distance(glm::vec3(c.up), glm::vec3(0, 1, 0)), 0.0f, 1e-6f) << "sign " << sign;
  }
  w.w[0] = glm::vec4(0.3f, 0.7f, 0.0f, 0.0f);
  const PvCamera c = glsl::pv_blend_cameras(singh, w);
  EXPECT_NEAR(glm::distance(glm::vec3(c.forward), glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
}

// The edges of a scene's projected meshes (`polyview project`'s positions) that have an end on
// screen (|x|, |y| <= 1, z in [0, 1]) and both ends in front of the cameras that draw them, and
// how many are stretched over `factor` times the median. An edge's stretch is its screen length
// over its world length, times the smaller clip depth w of its ends: a continuous blend draws
// neighbours with nearby cameras, whose magnification is about zoom / w, so only a jump of the
// camera between its ends makes it large. (Screen length alone also grows wherever the blended
// eye, sum w_i eye_i, comes near the mesh, which is Singh's model and no tear.)
struct EdgeStretch {
  std::size_t edges = 0, stretched = 0;
  double longest = 0.0;  // the largest stretch over the median
  double share() const { return edges == 0 ? 0.0 : static_cast<double>(stretched) / static_cast<double>(edges); }
};

bool on_screen(glm::vec3 s) { return std::abs(s.x) <= 1.0f && std::abs(s.y) <= 1.0f && s.z >= 0.0f && s.z <= 1.0f; }

EdgeStretch edge_stretch(const Scene& scene, const std::vector<Mesh>& meshes, double factor) {
  const std::vector<ProjectedMesh> projected = project_scene(scene, meshes);
  const PvSingh singh = singh_uniforms(scene);
  std::vector<double> stretch;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const ProjectedMesh& p = projected[m];
    std::vector<float> depth(p.world.size());  // the clip w of each vertex under its blended camera
    for (std::size_t v = 0; v < p.world.size(); ++v)
      depth[v] = glsl::pv_singh_clip(singh, p.world[v], glsl::pv_zero_weights()).w;
    const std::vector<uint32_t>& index = meshes[m].indices;
    for (std::size_t t = 0; t + 2 < index.size(); t += 3)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = index[t + k], b = index[t + (k + 1) % 3];
        const float world = glm::distance(p.world[a], p.world[b]), w = std::min(depth[a], depth[b]);
        if (!(on_screen(p.screen[a]) || on_screen(p.screen[b])) || !(w > 0.0f) || world == 0.0f) continue;
        stretch.push_back(glm::distance(glm::vec2(p.screen[a]), glm::vec2(p.screen[b])) * w / world);
      }
  }
  EdgeStretch e;
  e.edges = stretch.size();
  if (stretch.empty()) return e;
  std::vector<double> sorted = stretch;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (double x : stretch) {
    e.stretched += x > factor * median;
    e.longest = std::max(e.longest, x / median);
  }
  return e;
}

fs::path data_root() {
  if (const char* env = std::getenv("POLYVIEW_DATA"); env && *env) return env;
  const char* home = std::getenv("HOME");
  return fs::path(home ? home : "/root") / ".cache" / "polyview-data";
}

// A random wide rig round a mesh of bounding box [lo, hi]: 3..8 cameras, eyes in any direction
// (so up to 180 degrees apart), each looking near the middle, with a base weight and, mixed, a
// positional and a directional influence.
json random_wide_rig(std::mt19937& g, glm::vec3 lo, glm::vec3 hi) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::normal_distribution<float> normal;
  const glm::vec3 middle = 0.5f * (lo + hi);
  const float size = glm::distance(lo, hi);
  const auto at = [&](glm::vec3 p) { return json::array({p.x, p.y, p.z}); };
  json cameras = json::array();
  const int n = 3 + static_cast<int>(g() % 6);
  for (int i = 0; i < n; ++i) {
    glm::vec3 d;
    do d = glm::vec3(normal(g), normal(g), normal(g));
    while (glm::length(d) < 1e-3f || std::abs(glm::normalize(d).y) > 0.95f);
    const glm::vec3 center = middle + 0.25f * size * glm::vec3(u(g) - 0.5f, u(g) - 0.5f, u(g) - 0.5f);
    json c = {{"eye", at(center + (1.0f + u(g)) * size * glm::normalize(d))},
              {"center", at(center)},
              {"fov_y", 30.0f + 30.0f * u(g)},
              {"near", 0.01f * size},
              {"far", 10.0f * size},
              {"base", 0.02f + 0.28f * u(g)}};
    if (u(g) < 0.7f)
      c["positional"] = {
          {"intensity", 0.5f + 1.5f * u(g)}, {"radius", (0.3f + 0.5f * u(g)) * size}, {"decay", 1 + g() % 2}};
    if (u(g) < 0.5f)
      c["directional"] = {{"intensity", 0.5f + 1.5f * u(g)}, {"radius", 0.5f + u(g)}, {"decay", 1 + g() % 2}};
    cameras.push_back(c);
  }
  return cameras;
}

// Issue 20: random wide rigs on real scanned meshes, `blend: camera`. With signs aligned to each
// vertex's dominant camera, edges straddling a change of dominant camera were thrown across the
// image (572 edges over 20x the median on one 4-camera rig); the eigenvector blend is continuous,
// so only the few edges near a point where M's two largest eigenvalues meet (the blend's one
// inherent limit, docs/CONVENTIONS.md) may be stretched.
TEST(SinghRotation, WideRigsOnScannedMeshesDoNotTear) {
  const char* files[] = {"bunny.ply", "dragon/dragon_vrip_res2.ply.gz"};
  std::mt19937 g(20);
  std::size_t edges = 0, stretched = 0, rigs = 0;
  double worst_share = 0.0;
  for (const char* file : files) {
    const fs::path path = data_root() / file;
    if (!fs::is_regular_file(path))
      PV_SKIP_UNLESS_REQUIRED("missing test data " << path << ": run scripts/fetch-data.sh");
    json doc = {{"output", {{"width", 640}, {"height", 480}}},
                {"blend", "camera"},
                {"meshes", json::array({{{"file", path.string()}}})}};
    const std::vector<Mesh> meshes = {load_mesh_file(path)};
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : meshes[0].positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    for (int rig = 0; rig < 12; ++rig) {
      doc["cameras"] = random_wide_rig(g, lo, hi);
      const EdgeStretch e = edge_stretch(parse_scene(doc, "rig.json", "."), meshes, 20.0);
      std::printf(
          "%s rig %d (%zu cameras): %zu edges on screen, %zu stretched over 20x the median (%.4f%%), most %.1fx\n",
          file, rig, doc["cameras"].size(), e.edges, e.stretched, 100.0 * e.share(), e.longest);
      edges += e.edges, stretched += e.stretched, ++rigs;
      worst_share = std::max(worst_share, e.share());
    }
  }
  const double share = static_cast<double>(stretched) / static_cast<double>(edges);
  std::printf("%zu rigs: %zu of %zu on-screen edges over 20x the median (%.4f%%), worst rig %.4f%%\n", rigs, stretched,
              edges, 100.0 * share, 100.0 * worst_share);
  EXPECT_GT(edges, 2000000u);
  EXPECT_LT(share, 1e-4);  // signs aligned to the dominant camera: 7.6e-4 on these rigs
}

// Case study II's cube (Figs. 11a, 11b): eight cameras turned every way round one eye. It was
// made with `blend: points`; with `blend: camera` too every vertex of its twelve edges lands on
// screen, and no edge is torn.
TEST(SinghRotation, CaseStudyTwoCubeStaysOnScreen) {
  for (const char* name : {"singh_case2_cube", "singh_case2_cube_inside_out"}) {
    Scene scene = load_scene(fs::path(POLYVIEW_SOURCE_DIR) / "scenes" / (std::string(name) + ".json"));
    scene.blend = BlendMode::Camera;
    const std::vector<Mesh> meshes = load_scene_meshes(scene);
    std::size_t vertices = 0, off = 0;
    for (const ProjectedMesh& m : project_scene(scene, meshes))
      for (const glm::vec3& s : m.screen) vertices += 1, off += !on_screen(s);
    const EdgeStretch e = edge_stretch(scene, meshes, 20.0);
    std::printf("%s, blend camera: %zu of %zu vertices off screen, %zu of %zu edges over 20x the median\n", name, off,
                vertices, e.stretched, e.edges);
    EXPECT_EQ(off, 0u) << name;
    EXPECT_EQ(e.stretched, 0u) << name;
  }
}

// Issue 20's small case: three cameras turned 120 degrees apart round one eye at the built-in
// sphere's center (looking at (-0.866, 0, 0.5), (0.866, 0, 0.5) and (0, 0, -1)), cameras 0 and
// 1 with positional influence (I 1, R 3, k 1), camera 2 with base 0.3, `blend: camera`.
// Vertex 1009, (0, 0, 1), lies where cameras 0 and 1 weigh the same, and vertex 26035 is 0.025
// from it on camera 1's side; with signs aligned to the dominant camera they landed at x = -0.90
// and 0.87 (the issue's own rig, whose eyes and centers it does not give: -6.50 and -0.28).
TEST(SinghRotation, IssueSphereNeighboursLandTogether) {
  json cameras = json::array();
  const float angles[] = {300.0f, 60.0f, 180.0f};
  for (int i = 0; i < 3; ++i) {
    const float a = glm::radians(angles[i]);
    json c = {{"eye", {0, 0, 0}}, {"center", {std::sin(a), 0, std::cos(a)}}};
    if (i < 2)
      c["positional"] = {{"intensity", 1}, {"radius", 3}, {"decay", 1}};
    else
      c["base"] = 0.3;
    cameras.push_back(c);
  }
  const json doc = {{"output", {{"width", 480}, {"height", 320}}},
                    {"cameras", cameras},
                    {"blend", "camera"},
                    {"meshes", json::array({{{"procedural", "sphere"}, {"subdivide", 2}}})}};
  const Scene scene = parse_scene(doc, "issue20.json", ".");
  const std::vector<Mesh> meshes = load_scene_meshes(scene);
  const ProjectedMesh p = project_scene(scene, meshes)[0];
  ASSERT_GT(p.world.size(), 26035u);
  ASSERT_LT(glm::distance(p.world[1009], glm::vec3(0, 0, 1)), 1e-6f);
  ASSERT_NEAR(glm::distance(p.world[1009], p.world[26035]), 0.0245f, 1e-3f);
  const float apart = glm::distance(glm::vec2(p.screen[1009]), glm::vec2(p.screen[26035]));
  std::printf("vertices 1009 and 26035: x = %.3f and %.3f, %.4f apart on screen\n", p.screen[1009].x, p.screen[26035].x,
              apart);
  EXPECT_TRUE(on_screen(p.screen[1009]) && on_screen(p.screen[26035]));
  EXPECT_LT(apart, 0.05f);
  const EdgeStretch e = edge_stretch(scene, meshes, 20.0);
  std::printf("%zu edges on screen, %zu stretched over 20x the median, most %.1fx\n", e.edges, e.stretched, e.longest);
  EXPECT_GT(e.edges, 20000u);
  EXPECT_EQ(e.stretched, 0u);
}

}  // namespace
}  // namespace pv
