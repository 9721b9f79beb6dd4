// The keyframe panorama (lib/camera/keyframe_panorama.h, widgets paper section 11): ROI centers,
// nearest-center clusters, the occlusion check, eq. 5 in its literal and continuous forms, the
// average camera and the destinations, and the diagnostics that name a keyframe.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "camera/keyframe_panorama.h"
#include "core/error.h"
#include "mesh/mesh.h"

namespace pv {
namespace {

PvCamera keyframe(glm::vec3 eye, glm::vec3 center, float aspect = 1.0f) {
  LinearCamera c;
  c.eye = eye;
  c.center = center;
  c.fov_y = 40.0f;
  c.near = 0.1f;
  c.far = 100.0f;
  return make_gpu_camera(c, aspect);
}

// A camera at distance 5 from the origin, `degrees` round the y axis from +z, looking at it.
PvCamera orbit(float degrees, float elevation = 0.0f) {
  const float a = glm::radians(degrees), e = glm::radians(elevation);
  return keyframe(5.0f * glm::vec3(std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)), {0, 0, 0});
}

PanoramaOptions options_for(bool occlusion = false, PanoramaBlend blend = PanoramaBlend::Continuous) {
  PanoramaOptions o;
  o.file = "scene.json";
  o.occlusion = occlusion;
  o.blend = blend;
  return o;
}

float weight(const PvWeights& w, int k) { return glsl::pv_weight_at(w, k); }

// The `points` blend: sum_k w_k * project_point(shifted camera k, p).
glm::vec2 screen(const KeyframePanorama& pano, const PvWeights& w, glm::vec3 p) {
  glm::vec2 s(0.0f);
  for (size_t k = 0; k < pano.view.cameras.size(); ++k)
    s += weight(w, static_cast<int>(k)) * glm::vec2(project_point(pano.view.cameras[k], p));
  return s;
}

TEST(KeyframePanorama, RoiCenterIsTheFirstHitOnTheSphere) {
  const Mesh sphere = make_sphere();
  const RayCaster rc(sphere.positions, sphere.indices);
  const std::vector<PvCamera> keys = {orbit(0), orbit(36.87f, 20.0f)};
  const PanoramaClusters c = cluster_keyframes(keys, sphere.positions, sphere.normals, rc, options_for());
  ASSERT_EQ(c.centers.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    // On the unit sphere (its tessellation lies within 0.005 inside), on the line eye -> origin.
    const glm::vec3 expected = glm::normalize(glm::vec3(keys[i].eye));
    EXPECT_NEAR(glm::length(c.centers[i] - expected), 0.0f, 0.005f) << "keyframe " << i;
  }
}

TEST(KeyframePanorama, ClustersAreTheNearestCenters) {
  const Mesh sphere = make_sphere(24, 12);
  const RayCaster rc(sphere.positions, sphere.indices);
  const std::vector<PvCamera> keys = {orbit(-60), orbit(-10, 25), orbit(40), orbit(95, -30)};
  const PanoramaClusters c = cluster_keyframes(keys, sphere.positions, sphere.normals, rc, options_for());
  EXPECT_EQ(c.switched, 0u);
  EXPECT_TRUE(c.depth_thresholds.empty());
  int used[4] = {0, 0, 0, 0};
  for (size_t v = 0; v < sphere.positions.size(); ++v) {
    int best = 0;
    for (int i = 1; i < 4; ++i)
      if (glm::length(sphere.positions[v] - c.centers[i]) < glm::length(sphere.positions[v] - c.centers[best]))
        best = i;
    ASSERT_EQ(c.nearest[v], best) << "vertex " << v;
    ASSERT_EQ(c.cluster[v], best) << "vertex " << v;
    ++used[best];
  }
  for (int i = 0; i < 4; ++i) EXPECT_GT(used[i], 0) << "keyframe " << i;
}

TEST(KeyframePanorama, WeightsSumToOneAndOnlyNeighboursBlend) {
  const Mesh sphere = make_sphere(48, 24);
  const RayCaster rc(sphere.positions, sphere.indices);
  const std::vector<PvCamera> keys = {orbit(-70), orbit(-20, 15), orbit(30), orbit(80, -10)};
  const PanoramaClusters c = cluster_keyframes(keys, sphere.positions, sphere.normals, rc, options_for());
  for (PanoramaBlend blend : {PanoramaBlend::Continuous, PanoramaBlend::Paper}) {
    const KeyframePanorama pano = make_keyframe_panorama(keys, c, sphere.positions, options_for(false, blend));
    ASSERT_EQ(pano.weights.size(), sphere.positions.size());
    ASSERT_EQ(pano.pairs.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_FLOAT_EQ(pano.pairs[i].distance, glm::length(c.centers[i + 1] - c.centers[i]));
      EXPECT_FLOAT_EQ(pano.pairs[i].r_out, 0.5f * pano.pairs[i].distance);
      EXPECT_FLOAT_EQ(pano.pairs[i].r_in, 0.25f * pano.pairs[i].distance);
    }
    int blended = 0;
    for (size_t v = 0; v < sphere.positions.size(); ++v) {
      float sum = 0.0f;
      for (int k = 0; k < kMaxCameras; ++k) {
        const float w = weight(pano.weights[v], k);
        ASSERT_GE(w, 0.0f);
        if (std::abs(k - c.cluster[v]) > 1) {
          ASSERT_EQ(w, 0.0f) << "vertex " << v << " camera " << k;
        }
        sum += w;
      }
      ASSERT_NEAR(sum, 1.0f, 1e-6f) << "vertex " << v;
      blended += weight(pano.weights[v], c.cluster[v]) < 1.0f;
    }
    EXPECT_GT(blended, 0) << panorama_blend_name(blend);
    // Near its own center (within r_in) a vertex is drawn by its keyframe alone.
    for (size_t v = 0; v < sphere.positions.size(); ++v) {
      const int i = c.cluster[v];
      if (glm::length(sphere.positions[v] - c.centers[i]) < 0.2f * pano.pairs[std::min(i, 2)].distance) {
        EXPECT_FLOAT_EQ(weight(pano.weights[v], i), 1.0f) << "vertex " << v;
      }
    }
  }
}

// With the default radii the continuous share of a neighbour is half the paper's inside a cluster.
TEST(KeyframePanorama, ContinuousShareIsHalfThePapersWithDefaultRadii) {
  const Mesh sphere = make_sphere(48, 24);
  const RayCaster rc(sphere.positions, sphere.indices);
  const std::vector<PvCamera> keys = {orbit(-50), orbit(0), orbit(50)};
  const PanoramaClusters c = cluster_keyframes(keys, sphere.positions, sphere.normals, rc, options_for());
  const KeyframePanorama paper =
      make_keyframe_panorama(keys, c, sphere.positions, options_for(false, PanoramaBlend::Paper));
  const KeyframePanorama cont = make_keyframe_panorama(keys, c, sphere.positions, options_for());
  int compared = 0;
  for (size_t v = 0; v < sphere.positions.size(); ++v) {
    const int i = c.cluster[v];
    for (int j : {i - 1, i + 1}) {
      if (j < 0 || j > 2) continue;
      const float p = weight(paper.weights[v], j), q = weight(cont.weights[v], j);
      if (weight(paper.weights[v], i) < 1e-6f) continue;  // the paper's shares were scaled to sum 1 (section 9.1)
      ASSERT_NEAR(q, 0.5f * p, 1e-6f) << "vertex " << v;
      compared += p > 0.0f;
    }
  }
  EXPECT_GT(compared, 10);
}

// The test: two vertices straddling the border of two ROIs, 2e-4 apart in 3D.
TEST(KeyframePanorama, PaperBlendJumpsAtTheBorderContinuousDoesNot) {
  const Mesh sphere = make_sphere();
  const RayCaster rc(sphere.positions, sphere.indices);
  const std::vector<PvCamera> keys = {orbit(-35), orbit(35)};  // symmetric: the border is the plane x = 0
  const float eps = 1e-4f, y = 0.2f, z = std::sqrt(1.0f - y * y - eps * eps);
  const std::vector<glm::vec3> points = {{-eps, y, z}, {eps, y, z}};
  const PanoramaClusters c = cluster_keyframes(keys, points, {}, rc, options_for());
  ASSERT_EQ(c.cluster[0], 0);
  ASSERT_EQ(c.cluster[1], 1);

  const KeyframePanorama paper = make_keyframe_panorama(keys, c, points, options_for(false, PanoramaBlend::Paper));
  // Eq. 5 as printed: at the border each side is drawn by the opposite camera.
  EXPECT_NEAR(weight(paper.weights[0], 1), 1.0f, 1e-3f);
  EXPECT_NEAR(weight(paper.weights[1], 0), 1.0f, 1e-3f);
  const float paper_gap =
      glm::length(screen(paper, paper.weights[0], points[0]) - screen(paper, paper.weights[1], points[1]));

  const KeyframePanorama cont = make_keyframe_panorama(keys, c, points, options_for());
  for (int v = 0; v < 2; ++v)
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(weight(cont.weights[v], k), 0.5f, 1e-3f) << "vertex " << v;
  const float cont_gap =
      glm::length(screen(cont, cont.weights[0], points[0]) - screen(cont, cont.weights[1], points[1]));
  // The cameras alone put the two points ~1e-4 apart; the jump is the distance between the two
  // shifted cameras' images of the border.
  EXPECT_GT(paper_gap, 0.1f);
  EXPECT_LT(cont_gap, 1e-3f);
}

// Fig. 15 in miniature: a thin slab; keyframe 0 looks at its front, keyframe 1 at its back from
// the side. The back's center is nearer keyframe 0's ROI center but hidden from it.
TEST(KeyframePanorama, OcclusionCheckMovesAFarSideVertex) {
  Mesh slab = make_box();
  for (glm::vec3& p : slab.positions) p.z *= 0.1f;  // [-1, 1]^2 x [-0.1, 0.1]
  const RayCaster rc(slab.positions, slab.indices);
  const std::vector<PvCamera> keys = {keyframe({0, 0, 5}, {0, 0, 0}), keyframe({0.9f, 0, -5}, {0.9f, 0, 0})};
  std::vector<glm::vec3> pos = slab.positions, nrm = slab.normals;
  const size_t back = pos.size(), front = back + 1, seen = back + 2;
  pos.insert(pos.end(), {{0, 0, -0.1f}, {0.5f, 0, 0.1f}, {-0.5f, 0.2f, 0.1f}});
  nrm.insert(nrm.end(), {{0, 0, -1}, {0, 0, 1}, {0, 0, 1}});

  const PanoramaClusters off = cluster_keyframes(keys, pos, nrm, rc, options_for(false));
  EXPECT_NEAR(glm::length(off.centers[0] - glm::vec3(0, 0, 0.1f)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(off.centers[1] - glm::vec3(0.9f, 0, -0.1f)), 0.0f, 1e-5f);
  EXPECT_EQ(off.cluster[back], 0);   // nearest center, though keyframe 0 cannot see it
  EXPECT_EQ(off.cluster[front], 1);  // nearest center, though keyframe 1 cannot see it
  EXPECT_EQ(off.cluster[seen], 0);

  const PanoramaClusters on = cluster_keyframes(keys, pos, nrm, rc, options_for(true));
  ASSERT_EQ(on.depth_thresholds.size(), 2u);
  EXPECT_NEAR(on.depth_thresholds[0], 5.0f, 1e-5f);  // the model center's depth
  EXPECT_NEAR(on.depth_thresholds[1], 5.0f, 1e-5f);
  EXPECT_EQ(on.nearest[back], 0);
  EXPECT_EQ(on.cluster[back], 1);   // deeper than 5 in keyframe 0: the keyframe facing it
  EXPECT_EQ(on.cluster[front], 0);  // likewise the other way round
  EXPECT_EQ(on.cluster[seen], 0);   // in front of the threshold: stays
  EXPECT_GE(on.switched, 2u);
  // A moved vertex is drawn by its new keyframe alone. (Front and back keyframes: the average
  // camera stands inside the slab looking sideways, so the destinations must be given.)
  PanoramaOptions o = options_for(true);
  o.destinations = {{-0.5f, 0.0f}, {0.5f, 0.0f}};
  const KeyframePanorama pano = make_keyframe_panorama(keys, on, pos, o);
  EXPECT_EQ(weight(pano.weights[back], 1), 1.0f);
  EXPECT_EQ(weight(pano.weights[front], 0), 1.0f);
}

TEST(KeyframePanorama, ShiftedKeyframesPutTheirCentersAtTheDestinations) {
  const Mesh sphere = make_sphere();
  const RayCaster rc(sphere.positions, sphere.indices);
  const std::vector<PvCamera> keys = {keyframe({-4, 1, 3}, {-0.3f, 0, 0}, 1.5f), orbit(0, 10),
                                      keyframe({4, -1, 3}, {0.2f, 0.1f, 0}, 1.5f)};
  const PanoramaClusters c = cluster_keyframes(keys, sphere.positions, sphere.normals, rc, options_for());
  const PanoramaCameras initial = panorama_cameras(keys, c, options_for());
  PanoramaOptions widened = options_for();
  widened.destinations = {{-0.8f, 0.1f}, {0.0f, -0.2f}, {0.75f, 0.3f}};
  const PanoramaCameras moved = panorama_cameras(keys, c, widened);
  for (size_t i = 0; i < 3; ++i) {
    // Initial destinations: the centers seen by the average camera.
    EXPECT_NEAR(glm::length(initial.destinations[i] - glm::vec2(project_point(initial.average_camera, c.centers[i]))),
                0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(glm::vec2(project_point(initial.cameras[i], c.centers[i])) - initial.destinations[i]), 0.0f,
                1e-6f);
    EXPECT_NEAR(glm::length(glm::vec2(project_point(moved.cameras[i], c.centers[i])) - widened.destinations[i]), 0.0f,
                1e-6f);
    // Only the cop changes.
    EXPECT_EQ(moved.cameras[i].eye, keys[i].eye);
    EXPECT_EQ(moved.cameras[i].forward, keys[i].forward);
    EXPECT_EQ(moved.cameras[i].lens, keys[i].lens);
  }
  widened.destinations.pop_back();
  EXPECT_THROW(panorama_cameras(keys, c, widened), InputError);
}

// An arc wider than 180 degrees: the average camera still looks at the model from its middle
// (the quaternion signs align to the middle keyframe, not the first).
TEST(KeyframePanorama, AverageCameraOfAWideArcFacesTheModel) {
  PanoramaClusters c;
  c.centers = {{-0.9f, 0, -0.3f}, {0, 0, 1}, {0.9f, 0, -0.3f}};
  const std::vector<PvCamera> arc = {orbit(-100), orbit(0), orbit(100)};
  const PvCamera a = panorama_cameras(arc, c, options_for()).average_camera;
  EXPECT_GT(glm::dot(glm::vec3(a.forward), glm::vec3(0, 0, -1)), 0.99f);
  EXPECT_GT(glsl::pv_view_point(a, glm::vec3(0.0f)).z, 0.0f) << "the model's center in front of it";
}

TEST(KeyframePanorama, AverageCameraOfSymmetricAndIdenticalKeyframes) {
  PanoramaClusters c;
  c.centers = {{-0.6f, 0, 0.8f}, {0.6f, 0, 0.8f}};
  const std::vector<PvCamera> sym = {keyframe({-3, 0, 4}, {0, 0, 0}), keyframe({3, 0, 4}, {0, 0, 0})};
  const PvCamera a = panorama_cameras(sym, c, options_for()).average_camera;
  EXPECT_NEAR(glm::length(glm::vec3(a.eye) - glm::vec3(0, 0, 4)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(glm::vec3(a.forward) - glm::vec3(0, 0, -1)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(glm::vec3(a.right) - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(glm::vec3(a.up) - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  EXPECT_EQ(a.lens, sym[0].lens);
  // Identical keyframes: the average is that keyframe.
  const PvCamera k = keyframe({1, 2, 5}, {0.2f, -0.1f, 0});
  const std::vector<PvCamera> same = {k, k};
  const PvCamera b = panorama_cameras(same, c, options_for()).average_camera;
  const glm::vec4 got[] = {b.eye, b.right, b.up, b.forward, b.lens, b.cop};
  const glm::vec4 want[] = {k.eye, k.right, k.up, k.forward, k.lens, k.cop};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(glm::length(got[i] - want[i]), 0.0f, 1e-6f) << "member " << i;
}

TEST(KeyframePanorama, DiagnosticsNameTheKeyframe) {
  const Mesh sphere = make_sphere(16, 8);
  const RayCaster rc(sphere.positions, sphere.indices);
  const PanoramaOptions o = options_for();
  auto where_of = [&](const std::vector<PvCamera>& keys, const PanoramaOptions& opts) -> std::string {
    try {
      const PanoramaClusters c = cluster_keyframes(keys, sphere.positions, sphere.normals, rc, opts);
      make_keyframe_panorama(keys, c, sphere.positions, opts);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "scene.json");
      return e.where() + ": " + e.message();
    }
    return "no error";
  };
  // A keyframe looking past the model.
  const std::string miss = where_of({orbit(0), keyframe({0, 0, 5}, {0, 5, 5}), orbit(30)}, o);
  EXPECT_EQ(miss.rfind("/panorama/keyframes/1: ", 0), 0u) << miss;
  EXPECT_NE(miss.find("misses the model"), std::string::npos) << miss;
  // A path's keyframes can be named by the caller's pointer.
  PanoramaOptions path = o;
  path.keyframes_pointer = "/panorama/path/samples";
  EXPECT_EQ(where_of({keyframe({0, 0, 5}, {0, 0, 10}), orbit(0)}, path).rfind("/panorama/path/samples/0: ", 0), 0u);
  // Duplicates, too few, radii.
  EXPECT_EQ(where_of({orbit(0), orbit(20), orbit(20)}, o).rfind("/panorama/keyframes/2: ", 0), 0u);
  EXPECT_EQ(where_of({orbit(0)}, o).rfind("/panorama/keyframes: ", 0), 0u);
  PanoramaOptions radii = o;
  radii.r_in = 3.0f;
  EXPECT_EQ(where_of({orbit(0), orbit(20)}, radii).rfind("/panorama/r_in: ", 0), 0u);
  radii.r_out = 4.0f;
  EXPECT_EQ(where_of({orbit(0), orbit(20)}, radii), "no error");
  radii.r_out = -1.0f;
  EXPECT_EQ(where_of({orbit(0), orbit(20)}, radii).rfind("/panorama/r_out: ", 0), 0u);
  // All round the model: some centers are behind the average camera.
  const std::string behind = where_of({orbit(0), orbit(120), orbit(240)}, o);
  EXPECT_NE(behind.find("average camera"), std::string::npos) << behind;
}

}  // namespace
}  // namespace pv
