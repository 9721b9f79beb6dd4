#include "pano/pano_mapping.h"

#include <cmath>

namespace pv {

glm::vec4 pano_map_of(const Panorama& panorama) {
  const bool cylinder = panorama.projection == PanoProjection::Cylindrical;
  return {cylinder ? 1.0f : 0.0f, cylinder ? static_cast<float>(cylinder_tan_half(panorama)) : 0.0f, 0.0f, 0.0f};
}

}  // namespace pv
