// The keyframe panorama of the widgets paper, section 11: ROI centers, clusters, eq. 5 weights,
// the average camera and the keyframe cameras shifted to their destinations.
#include "camera/keyframe_panorama.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/error.h"

namespace pv {
namespace {

std::string keyframe_where(const PanoramaOptions& o, size_t i) { return o.keyframes_pointer + "/" + std::to_string(i); }

std::string format_point(glm::vec3 p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", p.x, p.y, p.z);
  return buf;
}

glm::vec3 bounds_center(std::span<const glm::vec3> positions, float& diagonal) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  if (positions.empty()) lo = hi = glm::vec3(0.0f);
  diagonal = glm::length(hi - lo);
  return 0.5f * (lo + hi);
}

// Section 11.2: the first hit of the ray from the eye along the view direction. The ray starts at
// the near plane (what is nearer is clipped, so the keyframe does not see it at its center).
std::vector<glm::vec3> roi_centers(std::span<const PvCamera> keyframes, const RayCaster& caster,
                                   const PanoramaOptions& o, float model_diagonal) {
  std::vector<glm::vec3> centers;
  for (size_t i = 0; i < keyframes.size(); ++i) {
    const PvCamera& k = keyframes[i];
    const RayHit hit = caster.first_hit(glm::vec3(k.eye), glm::vec3(k.forward), k.lens.z);
    if (!hit.hit)
      throw InputError(o.file, keyframe_where(o, i),
                       "the ray from its eye " + format_point(glm::vec3(k.eye)) + " along its view direction " +
                           format_point(glm::vec3(k.forward)) +
                           " misses the model, so it has no ROI center; expected a keyframe aimed at the model");
    for (size_t j = 0; j < i; ++j)
      if (glm::length(hit.point - centers[j]) <= 1e-6f * model_diagonal)
        throw InputError(o.file, keyframe_where(o, i),
                         "its ROI center " + format_point(hit.point) + " is that of keyframe " + std::to_string(j) +
                             " (zero distance between centers); expected distinct keyframes (remove the duplicate)");
    centers.push_back(hit.point);
  }
  return centers;
}

// The keyframe whose view direction is most opposed to the normal: smallest dot(normal, forward)
// (section 11.2, i_bestdotcam; the first on ties).
int best_dot_camera(std::span<const PvCamera> keyframes, glm::vec3 normal) {
  int best = 0;
  float best_dot = std::numeric_limits<float>::infinity();
  for (size_t k = 0; k < keyframes.size(); ++k) {
    const float d = glm::dot(normal, glm::vec3(keyframes[k].forward));
    if (d < best_dot) {
      best_dot = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

// Eq. 5b (eq. 3's fall-off g(x) = (x^2 - 1)^2 along LV): 1 up to r_in, 0 beyond r_out.
float falloff(float lv, const PanoramaPair& p) {
  if (lv < p.r_in) return 1.0f;
  if (lv > p.r_out) return 0.0f;
  return glsl::pv_falloff((lv - p.r_in) / (p.r_out - p.r_in));
}

}  // namespace

const char* panorama_blend_name(PanoramaBlend blend) { return blend == PanoramaBlend::Paper ? "paper" : "continuous"; }

PanoramaClusters cluster_keyframes(std::span<const PvCamera> keyframes, std::span<const glm::vec3> positions,
                                   std::span<const glm::vec3> normals, const RayCaster& caster,
                                   const PanoramaOptions& options) {
  const size_t n = keyframes.size();
  if (n < 2 || n > static_cast<size_t>(kMaxCameras))
    throw InputError(options.file, options.keyframes_pointer,
                     "has " + std::to_string(n) + " keyframes; expected 2 to " + std::to_string(kMaxCameras));
  if (options.occlusion && normals.size() != positions.size())
    throw std::invalid_argument("cluster_keyframes: " + std::to_string(normals.size()) + " normals for " +
                                std::to_string(positions.size()) + " positions");
  PanoramaClusters out;
  float diagonal = 0.0f;
  const glm::vec3 box_center = bounds_center(positions, diagonal);
  out.model_center = options.model_center.value_or(box_center);
  out.centers = roi_centers(keyframes, caster, options, diagonal);
  // Depth threshold depth_i: the model center's depth under keyframe i. The paper compares the
  // projected z; view depth orders points in front of the camera the same way and stays
  // meaningful behind it (a point behind the eye is never "deeper").
  if (options.occlusion)
    for (const PvCamera& k : keyframes) out.depth_thresholds.push_back(glsl::pv_view_point(k, out.model_center).z);

  out.nearest.resize(positions.size());
  out.cluster.resize(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) {
    const glm::vec3 p = positions[v];
    int nearest = 0;
    float best = std::numeric_limits<float>::infinity();
    for (size_t i = 0; i < n; ++i) {
      const glm::vec3 d = p - out.centers[i];
      const float d2 = glm::dot(d, d);
      if (d2 < best) {
        best = d2;
        nearest = static_cast<int>(i);
      }
    }
    out.nearest[v] = nearest;
    int cluster = nearest;
    // Occlusion check: i_bestdotcam is used only if the vertex lies deeper than depth_(i_closestcam).
    if (options.occlusion) {
      const PvCamera& k = keyframes[nearest];
      const float depth = glm::dot(p - glm::vec3(k.eye), glm::vec3(k.forward));
      const glm::vec3 nrm = normals[v];
      if (depth > out.depth_thresholds[nearest] && glm::dot(nrm, nrm) > 0.0f) cluster = best_dot_camera(keyframes, nrm);
    }
    out.cluster[v] = cluster;
    out.switched += cluster != nearest;
  }
  return out;
}

std::vector<PanoramaPair> panorama_pairs(const PanoramaClusters& clusters, const PanoramaOptions& options) {
  if (options.r_out && !(*options.r_out > 0.0f))
    throw InputError(options.file, options.pointer + "/r_out", "is not positive; expected world units > 0");
  if (options.r_in && !(*options.r_in >= 0.0f))
    throw InputError(options.file, options.pointer + "/r_in", "is negative; expected world units >= 0");
  std::vector<PanoramaPair> pairs;
  for (size_t i = 0; i + 1 < clusters.centers.size(); ++i) {
    PanoramaPair p;
    p.distance = glm::length(clusters.centers[i + 1] - clusters.centers[i]);
    p.r_out = options.r_out.value_or(0.5f * p.distance);  // the paper's finding: half the distance
    p.r_in = options.r_in.value_or(0.5f * p.r_out);       // and half of that
    if (!(p.r_in < p.r_out)) {
      const bool blame_in = options.r_in.has_value();
      throw InputError(options.file, options.pointer + (blame_in ? "/r_in" : "/r_out"),
                       "r_in (" + std::to_string(p.r_in) + ") is not less than r_out (" + std::to_string(p.r_out) +
                           ") for keyframes " + std::to_string(i) + " and " + std::to_string(i + 1) +
                           " (their ROI centers are " + std::to_string(p.distance) + " apart); expected r_in < r_out");
    }
    pairs.push_back(p);
  }
  return pairs;
}

// Eq. 5 per vertex (the rules are in the header). Its "LV > 0" condition is implied: f = 1 below
// r_in >= 0, so the paper's share is 0 there, and the continuous one too as long as r_out <= d.
std::vector<PvWeights> panorama_weights(const PanoramaClusters& clusters, std::span<const PanoramaPair> pairs,
                                        std::span<const glm::vec3> positions, PanoramaBlend blend) {
  const int n = static_cast<int>(clusters.centers.size());
  if (pairs.size() + 1 != clusters.centers.size() || positions.size() != clusters.cluster.size() ||
      clusters.nearest.size() != clusters.cluster.size())
    throw std::invalid_argument("panorama_weights: the pairs, positions and clusters do not belong together");
  // Unit directions towards the next center (the previous one is its negation).
  std::vector<glm::vec3> to_next(pairs.size());
  for (size_t i = 0; i < pairs.size(); ++i)
    to_next[i] = (clusters.centers[i + 1] - clusters.centers[i]) / pairs[i].distance;
  const bool paper = blend == PanoramaBlend::Paper;
  auto share = [&](glm::vec3 p, int i, int j) {
    const PanoramaPair& pair = pairs[std::min(i, j)];
    const glm::vec3 u = j > i ? to_next[i] : -to_next[j];
    const float lv = glm::dot(p - clusters.centers[i], u);
    return paper ? 1.0f - falloff(lv, pair) : 0.5f * (1.0f - falloff(lv, pair) + falloff(pair.distance - lv, pair));
  };
  std::vector<PvWeights> weights(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) {
    PvWeights& w = weights[v];
    for (glm::vec4& q : w.w) q = glm::vec4(0.0f);
    const int i = clusters.cluster[v];
    if (clusters.cluster[v] != clusters.nearest[v]) {
      w.w[i / 4][i % 4] = 1.0f;
      continue;
    }
    const float s_prev = i > 0 ? share(positions[v], i, i - 1) : 0.0f;
    const float s_next = i + 1 < n ? share(positions[v], i, i + 1) : 0.0f;
    const float scale = s_prev + s_next > 1.0f ? 1.0f / (s_prev + s_next) : 1.0f;
    if (i > 0) w.w[(i - 1) / 4][(i - 1) % 4] = s_prev * scale;
    if (i + 1 < n) w.w[(i + 1) / 4][(i + 1) % 4] = s_next * scale;
    w.w[i / 4][i % 4] = 1.0f - (s_prev + s_next) * scale;
  }
  return weights;
}

PanoramaCameras panorama_cameras(std::span<const PvCamera> keyframes, const PanoramaClusters& clusters,
                                 const PanoramaOptions& options) {
  const size_t n = keyframes.size();
  if (n != clusters.centers.size() || n > static_cast<size_t>(kMaxCameras))
    throw std::invalid_argument("panorama_cameras: the keyframes and clusters do not belong together");
  PanoramaCameras out;
  // Section 11.4: every parameter averaged, the rotation by quaternion: Singh's interpolated
  // camera with equal weights (shaders/singh.glsl), whose rotation is the principal eigenvector
  // of sum q_i q_i^T, blind to the quaternions' signs (an arc wider than 180 degrees once
  // flipped its far end when signs were aligned to the first keyframe). The middle keyframe
  // still goes first, so the order of the other parameters' sums is as before.
  PvSingh singh{};
  PvWeights equal{};
  for (size_t i = 0; i < n; ++i) {
    const size_t k = (i + n / 2) % n;
    singh.cameras[i] = keyframes[k];
    singh.rotations[i] = camera_rotation(keyframes[k]);
    equal.w[i / 4][i % 4] = 1.0f / static_cast<float>(n);
  }
  singh.setup = glm::ivec4(static_cast<int>(n), 0, 1, 0);
  out.average_camera = glsl::pv_blend_cameras(singh, equal);

  if (!options.destinations.empty() && options.destinations.size() != n)
    throw InputError(options.file, options.pointer + "/destinations",
                     "has " + std::to_string(options.destinations.size()) +
                         " entries; expected one [x, y] per keyframe (" + std::to_string(n) + ")");
  out.destinations = options.destinations;
  if (out.destinations.empty()) {
    for (size_t i = 0; i < n; ++i) {
      const float depth = glsl::pv_view_point(out.average_camera, clusters.centers[i]).z;
      if (!(depth > 0.0f))
        throw InputError(options.file, keyframe_where(options, i),
                         "its ROI center " + format_point(clusters.centers[i]) +
                             " is not in front of the average camera (depth " + std::to_string(depth) +
                             "), so it has no initial destination; expected \"destinations\" given");
      out.destinations.push_back(glm::vec2(project_point(out.average_camera, clusters.centers[i])));
    }
  }
  // x_s = sx (x / w + cop_x) + tx is affine in the cop with slope sx: one step puts the center at
  // its destination; a second removes the rounding of the first.
  for (size_t i = 0; i < n; ++i) {
    PvCamera c = keyframes[i];
    for (int step = 0; step < 2; ++step) {
      const glm::vec2 at(project_point(c, clusters.centers[i]));
      if (c.viewport.x != 0.0f) c.cop.x += (out.destinations[i].x - at.x) / c.viewport.x;
      if (c.viewport.y != 0.0f) c.cop.y += (out.destinations[i].y - at.y) / c.viewport.y;
    }
    out.cameras.push_back(c);
  }
  return out;
}

KeyframePanorama make_keyframe_panorama(std::span<const PvCamera> keyframes, const PanoramaClusters& clusters,
                                        std::span<const glm::vec3> positions, const PanoramaOptions& options) {
  KeyframePanorama out;
  out.pairs = panorama_pairs(clusters, options);
  out.weights = panorama_weights(clusters, out.pairs, positions, options.blend);
  out.view = panorama_cameras(keyframes, clusters, options);
  return out;
}

}  // namespace pv
