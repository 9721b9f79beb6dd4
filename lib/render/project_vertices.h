// polyview render: the projected vertices of a scene as the CPU twin computes them, written as
// CSV (mesh,vertex,x,y,z in canonical screen space); the GPU draws the same positions.
#pragma once

#include <ostream>
#include <vector>

#include "mesh/mesh.h"
#include "scene/scene.h"

namespace pv {

// Writes the header "mesh,vertex,x,y,z" (plus w0..w{n-1}, the weight of each of Singh's n
// cameras, when the scene has "cameras") and one row per vertex of every mesh, in scene order.
void write_projected_vertices_csv(const Scene& scene, const std::vector<Mesh>& meshes, std::ostream& out);

}  // namespace pv
