// The batch CPU twin (render/cpu_projection.h) against the per-point twin (shaders/singh.glsl and
// widgets.glsl through pv::glsl), for every projection mode: random Singh setups of 1..16 cameras
// in both blend modes, random influences and decays, painted values, points behind cameras, the
// master fallback, the linear camera, threads; random widget rigs (nested, soft and hard spheres
// and boxes); keyframe panoramas as panorama_setup builds them on a sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "camera/singh.h"
#include "core/error.h"
#include "mesh/mesh.h"
#include "render/cpu_projection.h"
#include "render/panorama_setup.h"
#include "scene/scene.h"

namespace pv {
namespace {

constexpr float kAspect = 1.5f;
// 1e-5 canonical units on and near the image (|x_s|, |y_s| <= 2, z_s in [-1, 2]). Far off it,
// a screen position is x / w with a small depth w, and a rounding error e in w moves it by about
// e * M^2, M its largest coordinate (the divide's conditioning, not the blend's): there the
// tolerance is 1e-5 * M^2.
constexpr float kTolerance = 1e-5f;

class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(engine_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  bool chance(float p) { return uniform(0.0f, 1.0f) < p; }
  glm::vec3 vec3(float lo, float hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }

 private:
  std::mt19937 engine_;
};

// Integer decays take the products, the others pow.
float random_decay(Random& r) {
  const float decays[] = {1.0f, 2.0f, 3.0f, 4.0f, 0.5f, 1.7f, 2.5f};
  return decays[r.integer(0, 6)];
}

glm::vec4 random_falloff(Random& r, float radius_lo, float radius_hi) {
  return {r.uniform(0.0f, 2.0f), r.uniform(radius_lo, radius_hi), random_decay(r), r.chance(0.7f) ? 1.0f : 0.0f};
}

// n cameras round the origin, looking at points near it (most points lie behind some of them),
// with random lenses, cops, mirrored viewports, depth ranges (some inverted) and influences.
PvSingh random_setup(Random& r, int n, int blend) {
  PvSingh s{};
  for (int i = 0; i < n; ++i) {
    LinearCamera c;
    do {
      c.eye = r.vec3(-3.0f, 3.0f);
      c.center = r.vec3(-1.0f, 1.0f);
    } while (glm::length(glm::cross(glm::normalize(c.center - c.eye), c.up)) < 0.1f);
    c.fov_y = r.uniform(20.0f, 100.0f);
    c.near = r.uniform(0.05f, 0.5f);
    c.far = r.uniform(5.0f, 50.0f);
    c.cop = {r.uniform(-0.2f, 0.2f), r.uniform(-0.2f, 0.2f)};
    Viewport v;
    v.sx = r.uniform(0.5f, 1.5f) * (r.chance(0.3f) ? -1.0f : 1.0f);
    v.sy = r.uniform(0.5f, 1.5f) * (r.chance(0.3f) ? -1.0f : 1.0f);
    v.tx = r.uniform(-0.3f, 0.3f);
    v.ty = r.uniform(-0.3f, 0.3f);
    v.z0 = r.uniform(0.0f, 0.3f);
    v.z1 = r.uniform(0.7f, 1.0f);
    if (r.chance(0.2f)) std::swap(v.z0, v.z1);
    s.cameras[i] = make_gpu_camera(c, kAspect, v);
    s.rotations[i] = camera_rotation(s.cameras[i]);
    s.influences[i].center = glm::vec4(c.center, r.chance(0.5f) ? 0.0f : r.uniform(0.0f, 0.5f));
    s.influences[i].positional = random_falloff(r, 0.2f, 3.0f);
    s.influences[i].directional = random_falloff(r, 0.3f, 2.0f);
    s.influences[i].painted = glm::vec4(r.uniform(0.0f, 2.0f), 0.0f, 0.0f, r.chance(0.5f) ? 1.0f : 0.0f);
  }
  s.setup = glm::ivec4(n, r.integer(0, n - 1), blend, 0);
  return s;
}

std::vector<glm::vec3> random_points(Random& r, size_t count) {
  std::vector<glm::vec3> points(count);
  for (glm::vec3& p : points) p = r.vec3(-4.0f, 4.0f);
  return points;
}

std::vector<PvWeights> random_painted(Random& r, size_t count) {
  std::vector<PvWeights> painted(count);
  for (PvWeights& w : painted)
    for (int i = 0; i < 4; ++i) w.w[i] = glm::vec4(r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1));
  return painted;
}

bool near_the_image(glm::vec3 s) {
  return std::abs(s.x) <= 2.0f && std::abs(s.y) <= 2.0f && s.z >= -1.0f && s.z <= 2.0f;
}

// The error of `got` in units of the tolerance's scale at `want` (1 near the image, M^2 off it).
float screen_error(glm::vec3 got, glm::vec3 want) {
  const float m = std::max({1.0f, std::abs(want.x), std::abs(want.y), std::abs(want.z)});
  const float scale = near_the_image(want) ? 1.0f : m * m;
  const glm::vec3 d = glm::abs(got - want);
  return std::max({d.x, d.y, d.z}) / scale;
}

struct Comparison {
  size_t near_image = 0, off_image = 0, ill_conditioned = 0, fallbacks = 0;
  size_t blended = 0;  // points no camera has alone (weights of two or more cameras)
  float max_near_error = 0.0f, max_off_error = 0.0f, max_weight_error = 0.0f;
  void add(const Comparison& c) {
    near_image += c.near_image, off_image += c.off_image, ill_conditioned += c.ill_conditioned;
    fallbacks += c.fallbacks, blended += c.blended;
    max_near_error = std::max(max_near_error, c.max_near_error);
    max_off_error = std::max(max_off_error, c.max_off_error);
    max_weight_error = std::max(max_weight_error, c.max_weight_error);
  }
};

// The smallest |depth| a screen position of p divides by: the blended camera's (weights w), or in
// `points` mode every camera's.
float smallest_depth(const PvSingh& singh, const PvCamera& linear, glm::vec3 p, const PvWeights& w) {
  if (singh.setup.x == 0) return std::abs(glsl::pv_clip_from_world(linear, p).w);
  if (singh.setup.z == 0) return std::abs(glsl::pv_singh_clip_weighted(singh, w, p).w);
  float depth = INFINITY;
  for (int i = 0; i < singh.setup.x; ++i) depth = std::min(depth, std::abs(glsl::pv_view_point(singh.cameras[i], p).z));
  return depth;
}

// Runs project_points (with `widgets`: their overload) and compares every point with the per-point
// twin. A point within 1e-3 of a depth-0 plane it is divided by is ill-conditioned (rounding could
// flip the sign of its depth): counted, not compared.
Comparison compare(const PvSingh& singh, const std::vector<glm::vec3>& points, const std::vector<PvWeights>& painted,
                   unsigned threads = 1, const PvWidgetBlock* widgets = nullptr) {
  const PvCamera linear = singh.cameras[0];
  std::vector<glm::vec3> screen(points.size());
  std::vector<PvWeights> weights(points.size());
  if (widgets != nullptr)
    project_points(singh, *widgets, points, screen, weights, threads);
  else
    project_points(linear, singh, points, painted, screen, weights, threads);
  Comparison c;
  for (size_t j = 0; j < points.size(); ++j) {
    const glm::vec3 p = points[j];
    const PvWeights paint = painted.empty() ? glsl::pv_zero_weights() : painted[j];
    // pv_singh_clip is pv_singh_clip_weighted of pv_singh_weights; the widgets' weights replace those.
    const PvWeights want_w =
        widgets != nullptr ? glsl::pv_widget_weights(singh, *widgets, p) : glsl::pv_singh_weights(singh, p, paint);
    const glm::vec3 want = singh.setup.x == 0
                               ? glsl::pv_screen_from_clip(glsl::pv_clip_from_world(linear, p))
                               : glsl::pv_screen_from_clip(glsl::pv_singh_clip_weighted(singh, want_w, p));
    int weighing = 0;
    for (int i = 0; i < singh.setup.x; ++i) weighing += glsl::pv_weight_at(want_w, i) > 0.0f;
    if (weighing > 1) ++c.blended;
    for (int i = 0; i < kMaxCameras; ++i)
      c.max_weight_error =
          std::max(c.max_weight_error, std::abs(glsl::pv_weight_at(weights[j], i) - glsl::pv_weight_at(want_w, i)));
    float sum = 0.0f;
    for (int i = 0; i < singh.setup.x; ++i)
      sum += glsl::pv_raw_weight(singh.cameras[i], singh.influences[i], p, glsl::pv_weight_at(paint, i));
    if (widgets == nullptr && singh.setup.x > 0 && sum < 1e-6f) ++c.fallbacks;
    if (smallest_depth(singh, linear, p, want_w) < 1e-3f) {
      ++c.ill_conditioned;
      continue;
    }
    const float e = screen_error(screen[j], want);
    if (near_the_image(want)) {
      ++c.near_image;
      c.max_near_error = std::max(c.max_near_error, e);
    } else {
      ++c.off_image;
      c.max_off_error = std::max(c.max_off_error, e);
    }
    if (e > kTolerance)
      ADD_FAILURE() << "point " << j << " (" << p.x << ", " << p.y << ", " << p.z << "): batch (" << screen[j].x << ", "
                    << screen[j].y << ", " << screen[j].z << "), per-point twin (" << want.x << ", " << want.y << ", "
                    << want.z << ")";
  }
  return c;
}

void report(const char* what, const Comparison& c) {
  std::printf(
      "%s: %zu points near the image (max error %.3g), %zu off it (max error / M^2 %.3g), %zu ill-conditioned, "
      "%zu master fallbacks, %zu blended, max weight error %.3g\n",
      what, c.near_image, c.max_near_error, c.off_image, c.max_off_error, c.ill_conditioned, c.fallbacks, c.blended,
      c.max_weight_error);
}

// A random unit vector.
glm::vec3 random_direction(Random& r) {
  glm::vec3 v;
  do v = r.vec3(-1.0f, 1.0f);
  while (glm::length(v) < 0.2f || glm::length(v) > 1.0f);
  return glm::normalize(v);
}

// Random widget volumes over a rig of n cameras, camera 0 the default camera and 1..n-1 the
// widgets' local cameras, as widget_setup gives them to widgets.glsl: spheres and boxes (soft,
// or hard: clipping), some nested in an earlier widget (parents come before children).
PvWidgetBlock random_widgets(Random& r, int n) {
  PvWidgetBlock block{};
  for (int i = 1; i < n; ++i) {
    PvVolume& v = block.volumes[i];
    const bool box = r.chance(0.5f);
    v.center = glm::vec4(r.vec3(-2.0f, 2.0f), box ? 2.0f : 1.0f);
    if (box) {
      const glm::vec3 x = random_direction(r);
      glm::vec3 y;
      do y = glm::cross(x, random_direction(r));
      while (glm::length(y) < 0.2f);
      y = glm::normalize(y);
      v.axis_x = glm::vec4(x, r.uniform(0.2f, 1.2f));
      v.axis_y = glm::vec4(y, r.uniform(0.2f, 1.2f));
      v.axis_z = glm::vec4(glm::cross(x, y), r.uniform(0.2f, 1.2f));
      const bool hard = r.chance(0.3f);
      v.radii = glm::vec4(0.0f, 0.0f, hard ? 0.0f : r.uniform(0.05f, 1.0f), hard ? 1.0f : 0.0f);
    } else {
      const float inner = r.uniform(0.0f, 1.0f);
      v.radii = glm::vec4(inner, inner + r.uniform(0.1f, 1.5f), 0.0f, 0.0f);
    }
    v.relation = glm::ivec4(r.chance(0.4f) ? r.integer(0, i - 1) : 0, 0, 0, 0);
  }
  return block;
}

TEST(CpuProjection, MatchesThePerPointTwinOnRandomSetups) {
  Random r(20261214);
  Comparison total;
  for (int blend = 0; blend <= 1; ++blend) {
    for (int n = 1; n <= kMaxCameras; ++n) {
      for (int trial = 0; trial < 4; ++trial) {
        SCOPED_TRACE(testing::Message() << "blend " << blend << ", " << n << " cameras, trial " << trial);
        const PvSingh singh = random_setup(r, n, blend);
        const std::vector<glm::vec3> points = random_points(r, 500 + static_cast<size_t>(r.integer(0, 63)));
        const std::vector<PvWeights> painted =
            trial % 2 == 0 ? random_painted(r, points.size()) : std::vector<PvWeights>{};
        const Comparison c = compare(singh, points, painted);
        EXPECT_LE(c.max_weight_error, 1e-6f);
        total.add(c);
      }
    }
  }
  report("random setups", total);
  EXPECT_GT(total.near_image, 15000u);
  EXPECT_LT(total.ill_conditioned, (total.near_image + total.off_image) / 100);
  EXPECT_GT(total.fallbacks, 0u);  // some points weigh nothing in some setups: the master's
}

// Every raw weight 0 (no base, small positional spheres far from the points): the master alone.
TEST(CpuProjection, FallsBackToTheMasterWhenNothingWeighs) {
  Random r(7);
  for (int blend = 0; blend <= 1; ++blend) {
    PvSingh singh = random_setup(r, 5, blend);
    for (int i = 0; i < 5; ++i) {
      singh.influences[i].center.w = 0.0f;
      singh.influences[i].positional = glm::vec4(1.0f, 0.01f, 2.0f, 1.0f);
      singh.influences[i].directional.w = 0.0f;
      singh.influences[i].painted.w = 0.0f;
    }
    singh.setup.y = 3;
    std::vector<glm::vec3> points = random_points(r, 200);
    for (glm::vec3& p : points) p += glm::vec3(20.0f, 0.0f, 0.0f);
    std::vector<glm::vec3> screen(points.size());
    std::vector<PvWeights> weights(points.size());
    project_points(singh.cameras[0], singh, points, {}, screen, weights);
    for (size_t j = 0; j < points.size(); ++j) {
      for (int i = 0; i < kMaxCameras; ++i) ASSERT_EQ(glsl::pv_weight_at(weights[j], i), i == 3 ? 1.0f : 0.0f);
      EXPECT_LE(screen_error(screen[j], project_point(singh.cameras[3], points[j])), kTolerance);
    }
    const Comparison c = compare(singh, points, {});
    EXPECT_EQ(c.fallbacks, points.size());
  }
}

TEST(CpuProjection, LinearCameraWhenThereAreNoSinghCameras) {
  Random r(11);
  PvSingh singh = random_setup(r, 1, 0);
  singh.setup.x = 0;
  singh.setup.y = 0;
  const std::vector<glm::vec3> points = random_points(r, 1000);
  const Comparison c = compare(singh, points, {});
  EXPECT_EQ(c.max_near_error, 0.0f);
  EXPECT_EQ(c.max_off_error, 0.0f);
  EXPECT_EQ(c.max_weight_error, 0.0f);  // as pv_singh_weights gives with no cameras
}

// Many points over several threads and chunks, a count that is no multiple of the block.
TEST(CpuProjection, ThreadsGiveTheSameResult) {
  Random r(3);
  for (int blend = 0; blend <= 1; ++blend) {
    const PvSingh singh = random_setup(r, 8, blend);
    const std::vector<glm::vec3> points = random_points(r, 100003);
    const std::vector<PvWeights> painted = random_painted(r, points.size());
    std::vector<glm::vec3> one(points.size()), four(points.size());
    project_points(singh.cameras[0], singh, points, painted, one, {}, 1);
    project_points(singh.cameras[0], singh, points, painted, four, {}, 4);
    for (size_t j = 0; j < points.size(); ++j) ASSERT_EQ(one[j], four[j]) << "point " << j;
    report("threads", compare(singh, points, painted, 3));
  }
}

// The widgets' overload: random rigs of 2..16 cameras (the widgets' set-up blends points; the
// camera blend is checked too), their weights exactly pv_widget_weights', the positions within the
// tolerance of pv_singh_clip_weighted's.
TEST(CpuProjection, WidgetsMatchThePerPointTwinOnRandomRigs) {
  Random r(20261221);
  Comparison total;
  for (int blend = 0; blend <= 1; ++blend) {
    for (int n = 2; n <= kMaxCameras; ++n) {
      for (int trial = 0; trial < 4; ++trial) {
        SCOPED_TRACE(testing::Message() << "blend " << blend << ", " << n << " cameras, trial " << trial);
        PvSingh singh = random_setup(r, n, blend);
        singh.setup.y = 0;  // the default camera is the master
        const PvWidgetBlock widgets = random_widgets(r, n);
        const std::vector<glm::vec3> points = random_points(r, 500 + static_cast<size_t>(r.integer(0, 63)));
        const Comparison c = compare(singh, points, {}, 1, &widgets);
        EXPECT_EQ(c.max_weight_error, 0.0f);  // the shared source's own weights
        total.add(c);
      }
    }
  }
  report("widget rigs", total);
  EXPECT_GT(total.near_image, 10000u);
  EXPECT_GT(total.blended, total.near_image / 20);  // the volumes' fall-offs are crossed
  EXPECT_LT(total.ill_conditioned, (total.near_image + total.off_image) / 100);
  // Threads and chunks give the one-thread result.
  PvSingh singh = random_setup(r, 6, 1);
  singh.setup.y = 0;
  const PvWidgetBlock widgets = random_widgets(r, 6);
  const std::vector<glm::vec3> points = random_points(r, 50003);
  std::vector<glm::vec3> one(points.size()), four(points.size());
  project_points(singh, widgets, points, one, {}, 1);
  project_points(singh, widgets, points, four, {}, 4);
  for (size_t j = 0; j < points.size(); ++j) ASSERT_EQ(one[j], four[j]) << "point " << j;
}

// Keyframe panoramas as the renderer projects them: panorama_setup's shifted keyframe cameras and
// per-vertex weights (Singh's painted values) for random rigs of 2..16 keyframes round a sphere,
// continuous or paper blend, occlusion check on or off; the points blend the panorama draws with,
// and the camera blend.
TEST(CpuProjection, KeyframePanoramasMatchThePerPointTwin) {
  Random r(5021);
  const Mesh sphere = make_sphere(40, 20);
  Comparison total;
  for (int n = 2; n <= kMaxCameras; ++n) {
    for (int trial = 0; trial < 2; ++trial) {
      SCOPED_TRACE(testing::Message() << n << " keyframes, trial " << trial);
      Scene scene;
      scene.file = "random_panorama.json";
      scene.output.width = 320;
      scene.output.height = 200;
      scene.meshes.push_back(MeshItem{});
      for (int k = 0; k < n; ++k) {  // along an arc of 150 degrees, looking at the sphere
        const float azimuth =
            glm::radians(-75.0f + 150.0f * static_cast<float>(k) / static_cast<float>(n - 1) + r.uniform(-2.0f, 2.0f));
        const float elevation = glm::radians(r.uniform(-25.0f, 25.0f));
        LinearCamera c;
        c.eye = r.uniform(3.0f, 5.0f) * glm::vec3(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                                                  std::cos(azimuth) * std::cos(elevation));
        c.center = r.vec3(-0.3f, 0.3f);
        c.fov_y = r.uniform(20.0f, 60.0f);
        scene.panorama.keyframes.push_back(c);
      }
      scene.panorama.occlusion = r.chance(0.5f);
      scene.panorama.paper_blend = r.chance(0.5f);
      const PanoramaSetup setup = panorama_setup(scene, {sphere});
      ASSERT_EQ(setup.singh.setup.z, 1);  // eq. 5c: a blend of points
      for (int blend = 1; blend >= 0; --blend) {
        PvSingh singh = setup.singh;
        singh.setup.z = blend;
        const Comparison c = compare(singh, sphere.positions, setup.weights[0]);
        EXPECT_LE(c.max_weight_error, 1e-6f);
        total.add(c);
      }
    }
  }
  report("keyframe panoramas", total);
  EXPECT_GT(total.near_image, 20000u);
  EXPECT_GT(total.blended, total.near_image / 20);  // vertices between two regions of interest
  EXPECT_EQ(total.fallbacks, 0u);                   // every vertex's weights sum to 1
}

TEST(CpuProjection, SpanSizesMustMatch) {
  Random r(5);
  const PvSingh singh = random_setup(r, 2, 0);
  const std::vector<glm::vec3> points = random_points(r, 10);
  std::vector<glm::vec3> screen(9);
  EXPECT_THROW(project_points(singh.cameras[0], singh, points, {}, screen), RuntimeFailure);
  screen.resize(10);
  std::vector<PvWeights> painted(3);
  EXPECT_THROW(project_points(singh.cameras[0], singh, points, painted, screen), RuntimeFailure);
  std::vector<PvWeights> weights(11);
  EXPECT_THROW(project_points(singh.cameras[0], singh, points, {}, screen, weights), RuntimeFailure);
  EXPECT_NO_THROW(project_points(singh.cameras[0], singh, std::span<const glm::vec3>{}, {}, std::span<glm::vec3>{}));
}

}  // namespace
}  // namespace pv
