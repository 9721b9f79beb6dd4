// The t-DBVM morph (eq. 4): the novel camera, the checks, the warp and blend of the rectified
// views (novel_view_warp.cpp, view_mesh_warp.cpp), and de-rectification to the output camera (step 4).
#include "ibr/morph.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "core/error.h"
#include "ibr/novel_view_warp.h"
#include "ibr/view_geometry.h"

namespace pv {
namespace {

constexpr double kCapturedWeight = 1.0 - 1e-9;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", v);
  return text;
}

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

void check_weights(const std::array<double, 3>& w) {
  std::string list = "(";
  for (int k = 0; k < 3; ++k) list.append(k ? ", " : "").append(number(w[k]));
  list.append(")");
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(w[k]) || w[k] < -1e-9)
      throw InputError("", "weights",
                       list + ": weight " + std::to_string(k) + " is " + number(w[k]) +
                           "; expected barycentric weights, each at least 0");
  const double sum = w[0] + w[1] + w[2];
  if (!(std::abs(sum - 1.0) <= 1e-6))
    throw InputError("", "weights",
                     list + " sum to " + number(sum) + "; expected barycentric weights summing to 1 (within 1e-6)");
}

void check_prepared(const PreparedTriangle& p, const Intrinsics& output) {
  const int w = p.rectification.width, h = p.rectification.height;
  const std::string expected = "the rectification's " + size_text(w, h);
  for (int k = 0; k < 3; ++k) {
    const std::string slot = std::to_string(k);
    const Image& o = p.originals[k];
    if (o.width < 1 || o.height < 1 || o.rgba.size() != size_t(o.width) * o.height * 4)
      throw InputError("", "originals/" + slot,
                       "is " + size_text(o.width, o.height) + " with " + std::to_string(o.rgba.size() / 4) +
                           " pixels; expected the view as captured, RGBA");
    const Image& r = p.rectified[k];
    if (r.width != w || r.height != h || r.rgba.size() != size_t(w) * h * 4)
      throw InputError("", "rectified/" + slot,
                       "is " + size_text(r.width, r.height) + " with " + std::to_string(r.rgba.size() / 4) +
                           " pixels; expected " + expected);
    if (p.inverse_depth[k].size() != size_t(w) * h)
      throw InputError("", "inverse_depth/" + slot,
                       "has " + std::to_string(p.inverse_depth[k].size()) + " values; expected " + expected + " (" +
                           std::to_string(size_t(w) * h) + ")");
  }
  if (output.width < 1 || output.height < 1 || !(output.fx > 0.0) || !(output.fy > 0.0))
    throw InputError("", "output",
                     "is " + size_text(output.width, output.height) + " with fx " + number(output.fx) + ", fy " +
                         number(output.fy) + "; expected a size of at least 1x1 and positive focal lengths");
}

// The paper's rotation interpolation: the weighted sum of the views' quaternions, each on the
// same side as the heaviest view's (the short path), normalised.
glm::dmat3 blended_rotation(const std::array<glm::dmat3, 3>& rotations, const std::array<double, 3>& w) {
  int heaviest = 0;
  for (int k = 1; k < 3; ++k)
    if (w[k] > w[heaviest]) heaviest = k;
  const glm::dquat reference = glm::quat_cast(rotations[heaviest]);
  glm::dquat sum(0.0, 0.0, 0.0, 0.0);
  for (int k = 0; k < 3; ++k) {
    const glm::dquat q = glm::quat_cast(rotations[k]);
    sum += (glm::dot(q, reference) < 0.0 ? -w[k] : w[k]) * q;
  }
  return glm::mat3_cast(glm::normalize(sum));
}

}  // namespace

NovelCamera novel_camera(const Rectification& r, const std::array<double, 3>& w, const Intrinsics& output,
                         const MorphOptions& options) {
  NovelCamera c;
  c.center = w[0] * r.centers[0] + w[1] * r.centers[1] + w[2] * r.centers[2];
  const double rho = glm::length(r.centers[0]);  // every center is on the acquisition sphere
  c.scale = options.scale_to_sphere ? glm::length(c.center) / rho : 1.0;
  if (options.rotation == MorphRotation::Exact) {
    const PanTilt d = pan_tilt_of(c.center);
    c.rotation = camera_rotation(d.pan, d.tilt);
  } else {
    c.rotation = blended_rotation(r.view_rotations, w);
  }
  Intrinsics scaled = output;
  scaled.fx *= c.scale;
  scaled.fy *= c.scale;
  c.K = intrinsic_matrix(scaled);
  c.derectification = c.K * c.rotation * glm::transpose(r.rotation) * glm::inverse(r.K);
  return c;
}

std::array<double, 3> weights_in_rectification_order(const ViewTriangle& triangle, const Rectification& r,
                                                     const TriangleHit& hit) {
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k) {
    int slot = -1;
    for (int j = 0; j < 3; ++j)
      if (triangle.views[j] == r.views[k]) slot = j;
    if (slot < 0)
      throw InputError("", "rectification",
                       "view " + std::to_string(r.views[k]) +
                           " is not one of the triangle's views; expected the rectification of this triangle");
    out[k] = hit.weights[slot];
  }
  return out;
}

Image morph_view(const PreparedTriangle& p, const std::array<double, 3>& weights, const Intrinsics& output,
                 const MorphOptions& options) {
  check_weights(weights);
  for (int k = 0; k < 3; ++k)
    if (weights[k] >= kCapturedWeight) return p.originals[k];  // a captured direction: the view itself
  check_prepared(p, output);
  const NovelCamera camera = novel_camera(p.rectification, weights, output, options);
  const Rectification& r = p.rectification;
  std::array<glm::dvec2, 3> shifts;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 baseline = r.rotation * (r.centers[k] - camera.center);
    shifts[k] = glm::dvec2(r.K[0][0] * baseline.x, r.K[1][1] * baseline.y);
  }
  const double magnification = camera.K[0][0] / r.K[0][0];
  return warp_to_novel_view(p, {shifts, camera.derectification, output.width, output.height, magnification}, weights,
                            options);
}

}  // namespace pv
