// polyview mesh (internal): assembling one Mesh from the parts a file holds, and the checks every loader ends with.
// Shared by the glTF and Assimp loaders and by the procedural generators.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace pv::mesh_detail {

// Appends `part` to `out`, positions by `transform` and normals by its inverse transpose.
// A mirroring transform (negative determinant) reverses the winding so that faces stay CCW.
// Scalars are matched by name: while `out` has no vertices it takes part's scalars; after that
// both must carry the same names (loaders call check_same_scalars first, for a diagnostic), else
// std::invalid_argument.
void append_transformed(Mesh& out, const Mesh& part, const glm::dmat4& transform);

// Throws InputError at `where` naming the first scalar that `part` or `out` has and the other
// lacks; a part merged into an empty `out` always passes. Values are never invented for a gap.
void check_same_scalars(const Mesh& out, const Mesh& part, const std::string& file, const std::string& where);

// Throws InputError at `where` when a mesh of this many vertices or triangles is more than the
// mesh_vertices or mesh_triangles limit (core/resource_limits.h). Loaders call it with the counts
// a header claims before they allocate, and with out + part before appending a part: a small
// glTF can instance one large mesh from thousands of nodes.
void check_mesh_size(std::size_t vertices, std::size_t triangles, const std::string& file, const std::string& where);

// Appends `part` unchanged (indices offset past out's vertices).
void append_mesh(Mesh& out, const Mesh& part);

// The last step of every loader: requires at least one triangle, finite positions and indices
// in range, then normalises the normals, computing those missing, zero or not finite.
void finish_loaded_mesh(Mesh& mesh, const std::string& file);

}  // namespace pv::mesh_detail
