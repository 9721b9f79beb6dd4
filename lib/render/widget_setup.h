// polyview render: a widget scene's cameras and volumes as the GPU and the CPU twin take them:
// the default camera (camera 0) and one local camera per widget (unwrap, clip, fish-eye), laid
// out by the automatic destinations, blended as points (eq. 4) with weights from the volumes.
#pragma once

#include <string>
#include <vector>

#include "camera/singh.h"
#include "camera/widget_layout.h"
#include "mesh/mesh.h"
#include "scene/scene.h"

namespace pv {

struct WidgetSetup {
  PvSingh singh{};          // cameras[0] = the default camera after layout; cameras[1 + k] = widget order[k]'s
  PvWidgetBlock widgets{};  // volumes[1 + k] = widget order[k]'s; relation.x = its default camera's index
  std::vector<int> order;   // scene widget indices, parents before children
  LayoutResult layout;      // the destinations (in scene order) and warnings
  std::string report;       // layout_report(layout): for the log and the image metadata
};

// The setup of the scene's widgets over its meshes (in scene order, as loaded): unwrap normals
// not given are taken from the meshes near the widget's center; the model's box is the meshes'.
// Throws InputError naming the widget when an unwrap normal cannot be found.
WidgetSetup widget_setup(const Scene& scene, const std::vector<Mesh>& meshes);

// The same camera count, relations and clipping flags without meshes: enough to build the
// programs before the meshes are loaded (their contents come with widget_setup).
WidgetSetup widget_program_setup(const Scene& scene);

}  // namespace pv
