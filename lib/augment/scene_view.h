// polyview augment: a scene's view (scene/augmented_scene.h, plain numbers) as the pano module's
// dewarped view.
#pragma once

#include "pano/dewarped_view.h"
#include "scene/augmented_scene.h"

namespace pv {

inline DewarpedView dewarped_view(const AugmentedView& v) {
  return {v.pan, v.tilt, v.fov_y, v.focal_px, v.width, v.height};
}

}  // namespace pv
