// OBJ, OFF and STL through Assimp: every triangle of every mesh in the node hierarchy, merged.

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <glm/gtc/type_ptr.hpp>

#include <string>

#include "core/error.h"
#include "mesh/assimp_single_file_io.h"
#include "mesh/mesh_build.h"
#include "mesh/mesh_loaders.h"

namespace pv::mesh_detail {

namespace {

// Assimp's own reasons (some of several lines) folded into one, with what was expected.
[[noreturn]] void fail(const std::string& file, const std::string& why) {
  throw InputError(file, "", "cannot read mesh: " + one_line(why) + "; expected a mesh Assimp reads whole");
}

// Checks what Assimp's loaders hand back before any post-processing touches it: on bad input
// some leave null arrays or empty faces (invalid/OutOfMemory.off), on which Triangulate aborts
// the process through an assertion. Unlike ValidateDataStructure this accepts meshes without
// faces (point clouds, STL/triangle_with_empty_solid.stl), so that one empty part does not
// reject a file and a file of points only ends in "no triangles".
void check_structure(const aiScene& scene, const std::string& file) {
  if (scene.mNumMeshes > 0 && !scene.mMeshes) fail(file, "scene without mesh list");
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (!mesh) fail(file, "missing mesh " + std::to_string(m));
    if ((mesh->mNumVertices > 0 && !mesh->mVertices) || (mesh->mNumFaces > 0 && !mesh->mFaces))
      fail(file, "mesh without vertex or face data");
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || !face.mIndices) fail(file, "face " + std::to_string(f) + " without vertices");
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          fail(file, "vertex index " + std::to_string(face.mIndices[k]) + " out of range (" +
                         std::to_string(mesh->mNumVertices) + " vertices)");
    }
  }
}

// One aiMesh as a Mesh in its own space. Points and lines (faces of 1 or 2 corners, left after
// Triangulate) are dropped; the vertices are kept as they are so that the file's order survives.
Mesh convert_mesh(const aiMesh& in) {
  Mesh out;
  out.positions.resize(in.mNumVertices);
  for (unsigned v = 0; v < in.mNumVertices; ++v)
    out.positions[v] = {in.mVertices[v].x, in.mVertices[v].y, in.mVertices[v].z};
  if (in.mNormals) {
    out.normals.resize(in.mNumVertices);
    for (unsigned v = 0; v < in.mNumVertices; ++v)
      out.normals[v] = {in.mNormals[v].x, in.mNormals[v].y, in.mNormals[v].z};
  }
  out.indices.reserve(std::size_t{in.mNumFaces} * 3);
  for (unsigned f = 0; f < in.mNumFaces; ++f) {
    const aiFace& face = in.mFaces[f];
    if (face.mNumIndices == 3) out.indices.insert(out.indices.end(), face.mIndices, face.mIndices + 3);
  }
  return out;
}

// Assimp's matrices are row-major with translation in the fourth column; glm is column-major.
glm::dmat4 to_glm(const aiMatrix4x4& m) { return glm::transpose(glm::dmat4(glm::make_mat4(&m.a1))); }

// Walks the node tree (Assimp builds a tree) appending each referenced mesh, transformed.
void collect(const aiScene& scene, const aiNode& node, const glm::dmat4& parent, Mesh& out, const std::string& file) {
  const glm::dmat4 world = parent * to_glm(node.mTransformation);
  if (node.mNumMeshes > 0 && !node.mMeshes) fail(file, "node without mesh list");
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const unsigned m = node.mMeshes[i];
    if (m >= scene.mNumMeshes) fail(file, "node refers to missing mesh " + std::to_string(m));
    const aiMesh& part = *scene.mMeshes[m];
    check_mesh_size(out.positions.size() + part.mNumVertices, out.indices.size() / 3 + part.mNumFaces, file,
                    "mesh " + std::to_string(m));
    append_transformed(out, convert_mesh(part), world);
  }
  if (node.mNumChildren > 0 && !node.mChildren) fail(file, "node without child list");
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    if (!node.mChildren[c]) fail(file, "missing child node");
    collect(scene, *node.mChildren[c], world, out, file);
  }
}

Mesh import_assimp(const std::vector<unsigned char>& bytes, const std::string& extension, const std::string& file) {
  if (extension == "off") check_off_text(bytes, file);
  if (extension == "stl") check_stl_sizes(bytes, file);
  Assimp::Importer importer;
  // Not ReadFileFromMemory: its IOSystem let an OBJ's mtllib reread the OBJ as a material file
  // (an out-of-bounds write in Assimp) or open any path (assimp_single_file_io.h).
  const std::string name = "mesh." + extension;
  importer.SetIOHandler(new SingleFileIOSystem(bytes, name));  // the importer owns it
  const aiScene* scene = importer.ReadFile(name, 0);
  if (!scene) fail(file, importer.GetErrorString());
  check_structure(*scene, file);
  // Assimp's OBJ importer gives every face corner its own vertex; joining identical ones restores
  // the shared vertices (smooth normals, a connected mesh for subdivision): the libmujoco-samples
  // mug has 12,676 vertices, not 73,632. Not STL: its per-facet normals would stop the joining
  // anywhere but on flat patches; a facet soup is welded by share_soup_vertices (weld.cpp) with
  // the scene's crease angle instead. (PLY, where joining cost 1.9 s on the dragon, has its own reader.)
  const bool per_corner = extension == "obj";  // OFF keeps its own indexing
  const unsigned steps =
      aiProcess_Triangulate | (per_corner ? static_cast<unsigned>(aiProcess_JoinIdenticalVertices) : 0u);
  scene = importer.ApplyPostProcessing(steps);
  if (!scene) fail(file, importer.GetErrorString());
  if (!scene->mRootNode) fail(file, "no triangles");
  Mesh mesh;
  collect(*scene, *scene->mRootNode, glm::dmat4(1.0), mesh, file);
  finish_loaded_mesh(mesh, file);
  return mesh;
}

}  // namespace

Mesh load_assimp_bytes(const std::vector<unsigned char>& bytes, const std::string& extension, const std::string& file) {
  try {
    return import_assimp(bytes, extension, file);
  } catch (const InputError& e) {
    // Assimp's messages do not say where: name the first line that cannot be right, if any.
    const std::string where = e.where().empty() ? locate_text_mesh_problem(bytes, extension) : "";
    if (where.empty()) throw;
    throw with_context(e, file, where);
  }
}

}  // namespace pv::mesh_detail
