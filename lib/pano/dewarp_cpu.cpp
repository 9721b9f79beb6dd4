#include <cmath>

#include "pano/dewarp.h"
#include "pano/pano_mapping.h"

namespace pv {
namespace {

// GL's bilinear lookup at texture coordinates (u, v): texel i's center is at (i + 0.5) / size;
// u repeats, v clamps to the edge texels.
glm::vec4 bilinear(const Image& image, float u, float v) {
  const int w = image.width, h = image.height;
  const float x = u * w - 0.5f, y = v * h - 0.5f;
  const float x0f = std::floor(x), y0f = std::floor(y);
  const float fx = x - x0f, fy = y - y0f;
  const int x0 = static_cast<int>(x0f), y0 = static_cast<int>(y0f);
  auto texel = [&](int i, int j) {
    i = ((i % w) + w) % w;
    j = std::min(std::max(j, 0), h - 1);
    const float* p = &image.rgba[(static_cast<size_t>(j) * w + i) * 4];
    return glm::vec4(p[0], p[1], p[2], p[3]);
  };
  const glm::vec4 top = glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx);
  const glm::vec4 bottom = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx);
  return glm::mix(top, bottom, fy);
}

}  // namespace

Image dewarp_cpu(const Panorama& panorama, const DewarpedView& view) {
  // The same float arithmetic as the fragment program: a float matrix, pv_pano_uv in float.
  const glm::mat3 to_world(pixel_to_world(view_camera(view)));
  const glm::vec4 map = pano_map_of(panorama);
  Image out;
  out.width = view.width;
  out.height = view.height;
  out.rgba.assign(static_cast<size_t>(view.width) * view.height * 4, 0.0f);
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      const glm::vec2 uv = glsl::pv_pano_uv(to_world * glm::vec3(x, y, 1.0f), map);
      if (uv.y < 0.0f || uv.y > 1.0f) continue;  // transparent, as in dewarp.frag
      const glm::vec4 c = bilinear(panorama.image, uv.x, uv.y);
      float* p = &out.rgba[(static_cast<size_t>(y) * view.width + x) * 4];
      for (int k = 0; k < 4; ++k) p[k] = c[k];
    }
  return out;
}

}  // namespace pv
