// polyview mesh (internal): the vertex in the middle of an edge, shared by uniform and adaptive subdivision.
// Its position and scalars are the means of the edge's ends, its normal their normalised mean.
#pragma once

#include <cstdint>

#include "mesh/mesh.h"

namespace pv::mesh_detail {

// Appends the midpoint of vertices a and b of `mesh` to it and returns the new index. Normals
// are appended only when the mesh has one per position.
uint32_t append_edge_midpoint(Mesh& mesh, uint32_t a, uint32_t b);

// Throws std::invalid_argument naming `caller` unless the indices are whole triangles in range, and every scalar
// (and the normals, when present) has one value per position: subdivision indexes them all.
void check_vertex_arrays(const Mesh& mesh, const char* caller);

}  // namespace pv::mesh_detail
