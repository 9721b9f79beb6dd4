#include "camera/widget_cameras.h"

#include <cmath>

namespace pv {

PvCamera unwrap_camera(const PvCamera& base, glm::vec3 center, glm::vec3 normal) {
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 forward = -n;
  // The default camera's up without its part along the new view direction; its forward when the
  // two are parallel (looking straight down or up the normal).
  glm::vec3 up = glm::vec3(base.up) - glm::dot(glm::vec3(base.up), forward) * forward;
  if (glm::length(up) < 1e-4f) up = glm::vec3(base.forward) - glm::dot(glm::vec3(base.forward), forward) * forward;
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::normalize(up)));
  PvCamera c = base;
  c.eye = glm::vec4(center + n * glm::length(center - glm::vec3(base.eye)), 0.0f);
  c.forward = glm::vec4(forward, 0.0f);
  c.right = glm::vec4(right, 0.0f);
  c.up = glm::vec4(glm::cross(right, forward), 0.0f);
  c.cop = glm::vec4(0.0f);
  return c;
}

PvCamera fisheye_camera(const PvCamera& base, glm::vec3 center, float magnification) {
  const glm::vec3 forward(base.forward);
  const float depth = glm::dot(center - glm::vec3(base.eye), forward);  // f_d
  PvCamera c = base;
  c.eye = glm::vec4(glm::vec3(base.eye) + forward * (depth * (1.0f - 1.0f / magnification)), 0.0f);  // eq. 2a-2b
  // Eq. 2c: p - p' in screen units is (sx, sy) times the cop it takes (viewport after the cop).
  const glm::vec2 p(project_point(base, center)), moved(project_point(c, center));
  c.cop += glm::vec4((p - moved) / glm::vec2(base.viewport.x, base.viewport.y), 0.0f, 0.0f);
  return c;
}

}  // namespace pv
