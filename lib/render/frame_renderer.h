// polyview render: what the batch runner asks of a renderer, whatever the scene draws: meshes
// (SceneRenderer) or an augmented panorama (augment/augmented_renderer.h).
#pragma once

#include "image/image.h"
#include "image/image_io.h"
#include "scene/scene.h"

namespace pv {

class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  // The next frames' scene: a frame or sweep value of the scene the renderer was made for.
  virtual void set_scene(const Scene& scene) = 0;
  virtual Image render(int frame) = 0;
  // The metadata a frame of the current scene is written with (taken before the next set_scene).
  virtual ImageMetadata metadata(int frame) const = 0;
};

}  // namespace pv
