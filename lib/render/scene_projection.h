// polyview render: what a scene's vertices are projected with in its projection mode, in the one
// form the GPU renderer (SceneRenderer) and the CPU twin (project_scene) both take.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "camera/singh.h"
#include "mesh/mesh.h"
#include "render/panorama_setup.h"
#include "render/widget_setup.h"
#include "scene/scene.h"

namespace pv {

struct SceneProjection {
  PvCamera camera{};  // the linear camera: linear scenes draw with it, every frame is lit and written with it
  PvSingh singh{};    // Singh's block (setup.x = 0: the linear camera alone)
  bool painted =
      false;  // per-vertex painted values enter the weights (Singh's painted influence, the keyframe weights)
  bool widgets = false;       // the weights come from widget.widgets' volumes (shaders/widgets.glsl), not from singh's
  bool keeps_meshes = false;  // the set-up reads the meshes: a renderer keeps them for the next frames' set-ups
  WidgetSetup widget;         // widget scenes: cameras, volumes, layout
  PanoramaSetup panorama;     // panorama scenes: its weights, per mesh, are the meshes' painted values
  std::vector<std::pair<std::string, std::string>> reports;  // {"widgets" | "panorama", JSON}: metadata and log
};

// The set-up of the scene's projection mode (Scene::mode) over its meshes (as loaded, in scene
// order): Singh's cameras, the widgets' layout, the panorama's keyframes and weights. `meshes` =
// nullptr: before they load, only the shape the programs are built from (camera counts, blend,
// flags). Throws InputError as widget_setup and panorama_setup do, and RuntimeFailure for an
// augmented panorama, which has no meshes (AugmentedRenderer draws it).
SceneProjection scene_projection(const Scene& scene, const std::vector<Mesh>* meshes);

}  // namespace pv
