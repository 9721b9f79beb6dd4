// polyview render: Singh's painted influence, from the meshes' vertex scalars or weights files to
// the per-vertex values (one per camera) the vertex program and the CPU twin read.
#pragma once

#include <string>
#include <vector>

#include "camera/singh.h"
#include "mesh/mesh.h"
#include "scene/scene.h"

namespace pv {

// Whether any camera of the scene has a painted influence.
bool scene_paints(const Scene& scene);

// The scalar a camera's painted values live in: its "attribute", or for a weights file the
// reserved name "polyview.painted.<camera>" that attach_painted_files gives it.
std::string painted_scalar_name(const Scene& scene, int camera);

// Reads every camera's weights file (one value per vertex of all meshes in scene order) into a
// scalar of each mesh, before subdivision, so subdivision interpolates it like any other.
// Throws InputError naming the file (count, syntax, NaN) or the camera's pointer.
void attach_painted_files(const Scene& scene, std::vector<Mesh>& meshes);

// Throws InputError at /cameras/i/painted/attribute when no mesh has that scalar (naming those
// there are), or at the mesh when a painted value is NaN or infinite.
void check_painted_values(const Scene& scene, const std::vector<Mesh>& meshes);

// Per vertex of `mesh`, each camera's painted value (0 where the mesh lacks the scalar or the
// camera paints nothing); empty when the scene paints nothing.
std::vector<PvWeights> painted_values(const Scene& scene, const Mesh& mesh);

}  // namespace pv
