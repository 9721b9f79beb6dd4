#include "camera/singh.h"

#include <glm/gtc/quaternion.hpp>

namespace pv {

glm::vec4 camera_rotation(const PvCamera& camera) {
  // Columns: where camera x, y and z (= -forward) go in world space.
  const glm::mat3 basis(glm::vec3(camera.right), glm::vec3(camera.up), -glm::vec3(camera.forward));
  const glm::quat q = glm::normalize(glm::quat_cast(basis));
  return {q.x, q.y, q.z, q.w};
}

PvWeights camera_weights(const std::array<PvCamera, kMaxCameras>& cameras,
                         const std::array<PvInfluence, kMaxCameras>& influences, int n, int master, glm::vec3 p,
                         const std::array<float, kMaxCameras>& painted) {
  PvWeights raw{};
  for (int i = 0; i < n; ++i) raw.w[i / 4][i % 4] = glsl::pv_raw_weight(cameras[i], influences[i], p, painted[i]);
  return glsl::pv_normalize_weights(raw, n, master);
}

}  // namespace pv
