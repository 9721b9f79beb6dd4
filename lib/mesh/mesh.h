// polyview mesh: the triangle mesh every renderer path consumes, and the functions that make one.
// Loaders read files (glTF via tinygltf; PLY with our own reader; OBJ/OFF/STL via Assimp; .gz for any); generators
// build the papers' shapes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace pv {

// A named scalar per vertex, read from the mesh file (a PLY vertex property other than the
// position and normal, a glTF custom attribute "_NAME"); Singh's painted weights come from these.
struct VertexScalar {
  std::string name;           // as the file spells it
  std::vector<float> values;  // one per position
};

// An indexed triangle mesh in its own (object) space.
struct Mesh {
  std::vector<glm::vec3> positions;   // object space
  std::vector<glm::vec3> normals;     // object space, unit length, one per position
  std::vector<uint32_t> indices;      // three per triangle, each < positions.size()
  std::vector<VertexScalar> scalars;  // per-vertex scalars; subdivision interpolates them
};

// How load_mesh_file treats a triangle soup (see share_soup_vertices).
struct MeshLoadOptions {
  float crease_angle = 60.0f;  // degrees, 0..180: an edge whose faces turn more than this stays hard
};

// Reads a mesh file; the format comes from the extension (.gltf .glb .ply .obj .off .stl, each
// optionally followed by .gz). glTF node transforms are applied. Missing normals are computed.
// A triangle soup (is_triangle_soup: STL files are, any other file may be) is welded by
// share_soup_vertices with options.crease_angle; other meshes keep the file's vertices.
// Scalars: every PLY vertex property but x y z nx ny nz (list properties skipped; values as
// stored, converted to float, not normalised), and every glTF custom attribute "_NAME" that is a
// SCALAR of FLOAT or normalized UNSIGNED_BYTE/SHORT (mapped to [0, 1]); others are left out.
// Merged glTF primitives must all carry the same such attributes. OBJ, OFF and STL give none.
// Scalar values are not checked for NaN or infinity: the user of a scalar checks it.
// Throws InputError naming the file and what failed for a missing, corrupt or truncated file.
Mesh load_mesh_file(const std::filesystem::path& path, const MeshLoadOptions& options = {});

// True when the name ends in an extension load_mesh_file reads (the list above, .gz or not);
// `polyview render` takes such a file as a quick look instead of a scene.
bool is_mesh_file_name(const std::filesystem::path& path);

// Area-weighted vertex normals (sum of unnormalised face normals), replacing any present.
void compute_normals(Mesh& mesh);

// Triangle soups. A soup: at least two triangles, no vertex used by two corners, and at most half
// as many distinct positions as corners (a faceted surface, not triangles that merely touch).
bool is_triangle_soup(const Mesh& mesh);
// True when every triangle's three normals agree (facet normals, as STL has), or there are none.
bool has_facet_normals(const Mesh& mesh);
// Welds equal positions (bit for bit, -0 = +0) and gives each corner the angle-weighted sum of the
// unit normals of the faces round its position that turn at most crease_degrees from its own face
// (a degenerate face takes the first proper face round the position as its own; past 256 corners
// round one position all are summed). Corners with equal position, normal and scalars share one
// vertex, numbered in the order the corners first use them; unused vertices are dropped. 180
// smooths every edge, 0 keeps every face flat.
Mesh weld_with_creases(const Mesh& mesh, float crease_degrees);
// Welds corners of equal position, normal and scalars, keeping the normals (a soup whose file
// normals are its own, e.g. smooth normals written per corner).
Mesh weld_identical(const Mesh& mesh);
// What load_mesh_file does to every mesh it reads: a soup with facet normals (or none) ->
// weld_with_creases; a soup with normals of its own -> weld_identical; any other mesh as it is.
Mesh share_soup_vertices(Mesh mesh, float crease_degrees);

// Axis-aligned bounds of the positions; both zero for an empty mesh.
struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
};
Bounds mesh_bounds(const Mesh& mesh);

// Uniform subdivision, `levels` times: each triangle becomes four through its edge midpoints
// (shared between neighbours). The original vertices keep their indices; each level appends one
// vertex per edge, with the normalised mean of its end normals and the mean of its end scalars.
// Straight edges between non-linearly projected vertices bend wrongly on coarse meshes; this is
// the remedy. Throws std::invalid_argument for a mesh whose arrays disagree in length.
Mesh subdivide_uniform(const Mesh& mesh, int levels);

// Adaptive subdivision for a non-linear projection. `to_pixels` maps an object-space point to
// pixels. Each pass decides once per edge, for every triangle on it (so no T-junctions or cracks):
//  1. an edge (a, b) is marked when |to_pixels((a + b) / 2) - (to_pixels(a) + to_pixels(b)) / 2|
//     exceeds tolerance_px: the chord the rasteriser draws misses the edge's image;
//  2. closure: a triangle with a marked edge also marks its longest edge in object space, if 3 allows
//     (Rivara's longest-edge refinement), repeated until nothing changes. Without it an edge
//     that passes step 1 by symmetry is never split, and bisecting its neighbours makes slivers
//     whose error stops shrinking;
//  3. an edge is never marked when an end or its midpoint projects to a non-finite point, or its
//     ends lie at the same position.
// Edges are identified by their ends' positions, so seams of repeated vertices (make_box's
// corners) split alike on both sides; each side still gets its own midpoint vertex.
// A triangle with 1 or 2 marked edges is bisected from the midpoint of its longest marked edge
// to the opposite corner, then (2) its half holding the other marked edge likewise: 2 or 3
// children; with 3 it becomes the 4 triangles of subdivide_uniform. Children keep the parent's
// winding. Passes repeat until none marks an edge or `max_levels` passes ran; a pass that would
// make more than max_triangles triangles is not made (the mesh of the pass before is returned).
// New vertices are appended (originals keep their indices), with mean positions and scalars and
// normalised mean normals. With no edge marked the mesh is returned unchanged. Throws
// std::invalid_argument like subdivide_uniform, and for a tolerance_px that is not positive and
// finite; max_levels <= 0 makes no pass.
Mesh subdivide_adaptive(const Mesh& mesh, const std::function<glm::vec2(const glm::vec3&)>& to_pixels,
                        float tolerance_px, int max_levels, size_t max_triangles);

// Built-in procedural meshes, centred at the origin.
Mesh make_sphere(int segments = 64, int rings = 32);  // radius 1
Mesh make_box();                                      // the cube [-1, 1]^3, flat normals per face
Mesh make_helix();        // the widgets paper's helix: a tube wound round the y axis (about 13k vertices)
Mesh make_knotted_mug();  // the widgets paper's mug: a knotted tube inside, a knotted handle

// The one name table of the built-in meshes ("sphere", "box", "helix", "knotted_mug"), shared by
// the scene loader's validation and make_procedural_mesh.
const std::vector<std::string>& procedural_mesh_names();
// The built-in mesh of that name with its default parameters; an unknown name gives an empty mesh.
Mesh make_procedural_mesh(const std::string& name);

}  // namespace pv
