// polyview render: the projected vertices of a scene as the CPU twin computes them (the GPU draws
// the same positions), and the files `polyview project` writes from them: CSV
// (mesh,vertex,x,y,z[,w0..]), PLY (the projected mesh) and SVG (a flat-shaded vector drawing).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"
#include "scene/scene.h"

namespace pv {

struct ProjectedMesh {
  std::vector<glm::vec3> screen;  // canonical screen space (x_s, y_s, z_s) per vertex
  std::vector<glm::vec3> world;   // world space per vertex
};

// Every mesh's vertices through the scene's camera or Singh's blend, in scene order.
std::vector<ProjectedMesh> project_scene(const Scene& scene, const std::vector<Mesh>& meshes);

// The CSV's columns and rows: one row per vertex of every mesh, in scene order, row-major
// (`values` has rows x columns.size() numbers; mesh and vertex are indices, the rest floats).
struct VertexTable {
  std::vector<std::string> columns;  // mesh, vertex, x, y, z[, w0..]
  std::vector<double> values;
};
VertexTable projected_vertex_table(const Scene& scene, const std::vector<Mesh>& meshes);

// The header "mesh,vertex,x,y,z" (plus w0..w{n-1}: the weight of each of Singh's n cameras, or of
// the default camera (w0) and each widget's local camera (w1.., parents before children),
// when the scene has "cameras" or "widgets") and one row per vertex of every mesh, in scene order.
void write_projected_vertices_csv(const Scene& scene, const std::vector<Mesh>& meshes, std::ostream& out);

// ASCII PLY of all meshes in scene order: vertices at their screen positions (x_s, y_s, z_s)
// with the mesh index as a property, and the meshes' faces (indices offset per mesh).
void write_projected_ply(const Scene& scene, const std::vector<Mesh>& meshes, std::ostream& out);

// SVG of the output's size: every triangle with all three vertices in front (z_s in [0, 1]),
// drawn far to near by their farthest corner's z_s (painter's algorithm: exact for meshes that do
// not interpenetrate or cycle, approximate otherwise), flat-shaded with the scene's lights.
void write_projected_svg(const Scene& scene, const std::vector<Mesh>& meshes, std::ostream& out);

}  // namespace pv
