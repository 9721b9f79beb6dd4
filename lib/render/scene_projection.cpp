#include "render/scene_projection.h"

#include "core/error.h"
#include "render/painted_weights.h"
#include "render/scene_camera.h"
#include "render/singh_setup.h"

namespace pv {

SceneProjection scene_projection(const Scene& scene, const std::vector<Mesh>* meshes) {
  SceneProjection p;
  p.camera = scene_gpu_camera(scene);
  switch (scene.mode) {
    case ProjectionMode::Linear:
      break;
    case ProjectionMode::Singh:
      p.singh = singh_uniforms(scene);
      p.painted = scene_paints(scene);
      break;
    case ProjectionMode::Widgets:  // camera 0 is the default camera after the layout
      p.widget = meshes ? widget_setup(scene, *meshes) : widget_program_setup(scene);
      p.camera = p.widget.singh.cameras[0];
      p.singh = p.widget.singh;
      p.widgets = true;
      p.keeps_meshes = true;
      p.reports = {{"widgets", p.widget.report}};
      break;
    case ProjectionMode::Panorama:  // the keyframes' weights enter as painted values
      if (meshes) {
        p.panorama = panorama_setup(scene, *meshes);
        p.camera = p.panorama.average_camera;
        p.singh = p.panorama.singh;
      } else {
        p.singh = panorama_program_setup(scene);
      }
      p.painted = true;
      p.keeps_meshes = true;
      p.reports = {{"panorama", p.panorama.report}};
      break;
    case ProjectionMode::Augmented:
      throw RuntimeFailure(scene.file +
                           ": an augmented panorama has no meshes to project (AugmentedRenderer draws it)");
  }
  return p;
}

}  // namespace pv
