// polyview batch: checking a scene without rendering, as `polyview validate` and the Python
// module's validate() report it: every frame of its animation is planned (so a track that makes
// a late frame bad is found), then its mesh files load, or for an augmented panorama its object
// movies load and its SRFs solve.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "batch/job_plan.h"
#include "scene/scene.h"

namespace pv {

struct MeshCheck {
  size_t vertices = 0, triangles = 0;
  glm::vec3 lo{0.0f}, hi{0.0f};  // world-space bounds (what one needs to aim a camera)
};

struct SrfCheck {
  std::string pointer;  // /augmented_panorama/srfs/i
  std::string id;
  size_t solutions = 0;  // Necker solutions found
};

struct PlacementCheck {
  std::string pointer;  // /augmented_panorama/placements/i
  size_t views = 0;     // of its object movie
  std::string range;    // the directions it covers (ibr/captured_range.h describe_range)
};

struct SceneCheck {
  Scene scene;                             // its first frame, validated
  std::vector<MeshCheck> meshes;           // in scene order; empty when meshes were not loaded
  std::vector<SrfCheck> srfs;              // augmented panoramas
  std::vector<PlacementCheck> placements;  // augmented panoramas
};

// Checks the scene of `job` (its file or document, with -D overrides; `job.output` is ignored).
// Throws InputError naming what is wrong. `load_meshes` false skips the mesh files.
SceneCheck check_scene(const JobOptions& job, bool load_meshes);

}  // namespace pv
