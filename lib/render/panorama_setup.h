// polyview render: a keyframe panorama scene as the GPU and the CPU twin take it: the keyframe
// cameras (cop-shifted to their destinations) blended as points, with each vertex's weights
// (its ROI's keyframe and the neighbour's, eq. 5) entering as Singh's painted values.
#pragma once

#include <string>
#include <vector>

#include "camera/keyframe_panorama.h"
#include "mesh/mesh.h"
#include "scene/scene.h"

namespace pv {

struct PanoramaSetup {
  PvSingh singh{};                              // cameras = the shifted keyframes; painted influence (intensity 1) each
  std::vector<std::vector<PvWeights>> weights;  // per mesh, per vertex: the keyframes' weights
  PvCamera average_camera{};                    // lights and metadata
  PanoramaClusters clusters;                    // ROI centers and the clustering (mesh and keyframes only)
  std::string report;                           // JSON: centers, destinations, vertices the occlusion check moved
};

// Ray casts the keyframes' ROI centers on the meshes (world), clusters the vertices, blends and
// places the cameras. Throws InputError naming a keyframe whose ray misses the model.
PanoramaSetup panorama_setup(const Scene& scene, const std::vector<Mesh>& meshes);

// The Singh block's shape for a panorama (camera count, points blend, painted on), without the
// meshes: enough to build the programs before they load.
PvSingh panorama_program_setup(const Scene& scene);

}  // namespace pv
