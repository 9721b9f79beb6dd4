// glTF 2.0 through tinygltf: the triangles of every mesh in the scene's node tree, node transforms applied, merged.

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include <regex>

#include "core/error.h"
#include "mesh/gltf_accessors.h"
#include "mesh/gltf_files.h"
#include "mesh/mesh_build.h"
#include "mesh/mesh_loaders.h"

namespace pv::mesh_detail {

namespace {

// Images are textures, which we never use: accept them without decoding.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

// tinygltf's messages span lines; a diagnostic is one line.
std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (std::size_t at; (at = s.find('\n')) != std::string::npos;) s.replace(at, 1, "; ");
  return s.empty() ? "tinygltf could not parse the file" : s;
}

// tinygltf's JSON syntax errors say "at line N, column M": that is the place.
std::string json_error_place(const std::string& err) {
  static const std::regex at(R"(line \d+, column \d+)");
  std::smatch m;
  return std::regex_search(err, m, at) ? m.str(0) : "";
}

tinygltf::Model parse_model(const std::vector<unsigned char>& bytes, bool binary, const std::filesystem::path& base_dir,
                            const std::string& file) {
  if (binary) check_glb_sizes(bytes, file);  // tinygltf says only "Invalid glTF binary."
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skip_image, nullptr);
  const std::string folder = base_dir.empty() ? "." : base_dir.string();
  GltfFileAccess access{folder, "", ""};
  loader.SetFsCallbacks(gltf_file_callbacks(access));
  tinygltf::Model model;
  std::string err, warn;
  const auto size = static_cast<unsigned>(bytes.size());  // < 4 GiB, checked when reading
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), size, base_dir.string())
                         : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                                      size, folder);
  if (!ok) {
    // A buffer file that is missing or cannot be read: name the buffer that names it.
    static const std::string not_found = "File not found : ";
    std::string uri;
    if (err.rfind(not_found, 0) == 0) uri = err.substr(not_found.size(), err.find('\n') - not_found.size());
    if (!access.failed.empty() && access.failed.size() > folder.size()) uri = access.failed.substr(folder.size() + 1);
    const std::string place = uri.empty() ? "" : gltf_uri_place(bytes, binary, uri);
    throw InputError(file, place.empty() ? json_error_place(err) : place, "cannot read mesh: " + one_line(err));
  }
  return model;
}

// Material, texture and light extensions change appearance only; anything else that the file
// requires (Draco or meshopt compression, quantisation) changes geometry we cannot decode.
void check_required_extensions(const tinygltf::Model& model, const std::string& file) {
  for (const std::string& ext : model.extensionsRequired) {
    if (ext.rfind("KHR_materials_", 0) == 0 || ext.rfind("KHR_texture_", 0) == 0 || ext == "KHR_lights_punctual")
      continue;
    throw InputError(file, "/extensionsRequired", "cannot read mesh: unsupported required extension " + ext);
  }
}

// Triangle corners for a primitive's mode from its (already range-checked) vertex indices.
std::vector<uint32_t> triangle_corners(int mode, const std::vector<uint32_t>& v, const std::string& where,
                                       const std::string& file) {
  std::vector<uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (v.size() % 3 != 0)
      throw InputError(file, where,
                       "cannot read mesh: " + std::to_string(v.size()) + " triangle corners; expected a multiple of 3");
    return v;
  }
  // glTF 2.0 §3.7.2.1: strip triangle i is (v[i], v[i+1+i%2], v[i+2-i%2]); fan triangle i is (v[i+1], v[i+2], v[0]).
  for (std::size_t i = 0; i + 2 < v.size(); ++i) {
    const bool strip = mode == TINYGLTF_MODE_TRIANGLE_STRIP;
    const uint32_t a = strip ? v[i] : v[i + 1], b = strip ? v[i + 1 + i % 2] : v[i + 2],
                   c = strip ? v[i + 2 - i % 2] : v[0];
    if (a != b && b != c && a != c) out.insert(out.end(), {a, b, c});  // strips use repeats as restarts
  }
  return out;
}

// The custom attributes ("_NAME", glTF 2.0 §3.7.2.1) that are scalars we can read, in name
// order; others (vectors, plain integers) are not per-vertex weights and are left out.
std::vector<VertexScalar> read_custom_scalars(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                              std::size_t vertex_count, const std::string& where,
                                              const std::string& file) {
  std::vector<VertexScalar> scalars;
  for (const auto& [name, accessor] : prim.attributes) {
    if (name.empty() || name[0] != '_' || !is_scalar_attribute_accessor(model, accessor)) continue;
    std::vector<float> values = read_scalar_accessor(model, accessor, file);
    if (values.size() != vertex_count)  // §3.7.2.1: every attribute has POSITION's count
      throw InputError(file, where + "/attributes/" + name,
                       "cannot read mesh: " + std::to_string(values.size()) + " values for " +
                           std::to_string(vertex_count) + " vertices (POSITION's count)");
    scalars.push_back({name, std::move(values)});
  }
  return scalars;
}

// One triangle primitive as a Mesh in its node's space.
Mesh read_primitive(const tinygltf::Model& model, const tinygltf::Primitive& prim, const std::string& where,
                    const std::string& file) {
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) throw InputError(file, where, "cannot read mesh: primitive has no POSITION");
  Mesh part;
  part.positions = read_vec3_accessor(model, position->second, file);
  if (const auto normal = prim.attributes.find("NORMAL"); normal != prim.attributes.end()) {
    part.normals = read_vec3_accessor(model, normal->second, file);
    if (part.normals.size() != part.positions.size()) part.normals.clear();  // unusable: computed instead
  }
  part.scalars = read_custom_scalars(model, prim, part.positions.size(), where, file);
  std::vector<uint32_t> corners;
  if (prim.indices >= 0) {
    corners = read_index_accessor(model, prim.indices, file);
  } else {
    corners.resize(part.positions.size());
    for (std::size_t i = 0; i < corners.size(); ++i) corners[i] = static_cast<uint32_t>(i);
  }
  for (uint32_t c : corners)
    if (c >= part.positions.size())
      throw InputError(file, where,
                       "cannot read mesh: vertex index " + std::to_string(c) + " out of range (" +
                           std::to_string(part.positions.size()) + " vertices); expected an index below that");
  part.indices = triangle_corners(prim.mode, corners, where, file);
  return part;
}

void append_gltf_mesh(const tinygltf::Model& model, int mesh, const glm::dmat4& world, Mesh& out,
                      const std::string& file) {
  if (mesh < 0 || static_cast<std::size_t>(mesh) >= model.meshes.size())
    throw InputError(file, "/meshes/" + std::to_string(mesh), "cannot read mesh: mesh out of range");
  const auto& prims = model.meshes[mesh].primitives;
  for (std::size_t p = 0; p < prims.size(); ++p) {
    const int mode = prims[p].mode;
    const std::string where = "/meshes/" + std::to_string(mesh) + "/primitives/" + std::to_string(p);
    if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP)
      continue;  // points and lines: nothing to shade
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN || mode < 0)
      throw InputError(file, where + "/mode", "cannot read mesh: invalid primitive mode " + std::to_string(mode));
    const Mesh part = read_primitive(model, prims[p], where, file);
    check_same_scalars(out, part, file, where);  // merged primitives must agree: no values are invented
    // Before appending: nodes can instance one large mesh many times over.
    check_mesh_size(out.positions.size() + part.positions.size(), (out.indices.size() + part.indices.size()) / 3, file,
                    where);
    append_transformed(out, part, world);
  }
}

glm::dmat4 local_transform(const tinygltf::Node& node, const std::string& where, const std::string& file) {
  auto fail = [&](const char* what) { throw InputError(file, where, std::string("cannot read mesh: bad ") + what); };
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) fail("matrix");
    return glm::make_mat4(node.matrix.data());  // both column-major
  }
  // M = T * R * S (glTF 2.0 §3.5.3); the quaternion is stored x, y, z, w.
  glm::dmat4 m(1.0);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) fail("translation");
    m = glm::translate(m, glm::make_vec3(node.translation.data()));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) fail("rotation");
    const auto& r = node.rotation;
    const glm::dquat q(r[3], r[0], r[1], r[2]);
    if (!(glm::length(q) > 0.0)) fail("rotation");
    m = m * glm::mat4_cast(glm::normalize(q));
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) fail("scale");
    m = glm::scale(m, glm::make_vec3(node.scale.data()));
  }
  return m;
}

// The default scene's roots; scene 0 when none is named; without scenes, every node that is no node's child.
std::vector<int> root_nodes(const tinygltf::Model& model, const std::string& file) {
  if (!model.scenes.empty()) {
    const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (static_cast<std::size_t>(s) >= model.scenes.size())
      throw InputError(file, "/scene", "cannot read mesh: scene " + std::to_string(s) + " out of range");
    return model.scenes[s].nodes;
  }
  std::vector<bool> is_child(model.nodes.size(), false);
  for (const tinygltf::Node& node : model.nodes)
    for (int c : node.children)
      if (c >= 0 && static_cast<std::size_t>(c) < is_child.size()) is_child[c] = true;
  std::vector<int> roots;
  for (std::size_t n = 0; n < is_child.size(); ++n)
    if (!is_child[n]) roots.push_back(static_cast<int>(n));
  return roots;
}

// Depth-first over the node tree with an explicit stack, so that a deep hierarchy cannot
// overflow the call stack, calling visit(node, world) for each node. glTF requires a strict tree:
// a node reached twice means a cycle (the sample RecursiveNodes) or a shared child, and is an
// error rather than an endless loop.
template <class Visit>
void walk_nodes(const tinygltf::Model& model, const std::string& file, Visit visit) {
  struct Pending {
    int node;
    glm::dmat4 parent;
  };
  std::vector<Pending> stack;
  const std::vector<int> roots = root_nodes(model, file);
  for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.push_back({*r, glm::dmat4(1.0)});
  std::vector<bool> visited(model.nodes.size(), false);
  while (!stack.empty()) {
    const Pending top = stack.back();
    stack.pop_back();
    const std::string where = "/nodes/" + std::to_string(top.node);
    if (top.node < 0 || static_cast<std::size_t>(top.node) >= model.nodes.size())
      throw InputError(file, where, "cannot read mesh: node out of range");
    if (visited[top.node])
      throw InputError(
          file, where,
          "cannot read mesh: node reached twice: the node hierarchy is not a tree (a cycle or a shared child)");
    visited[top.node] = true;
    const tinygltf::Node& node = model.nodes[top.node];
    const glm::dmat4 world = top.parent * local_transform(node, where, file);
    visit(node, world);
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.push_back({*c, world});
  }
}

// The vertices and triangles the scene would have, from the accessors' counts alone (strips and
// fans: at most corners - 2), checked against the limits before any accessor is read: a few
// hundred bytes of nodes can instance one mesh until it is gigabytes.
void check_predicted_size(const tinygltf::Model& model, const std::string& file) {
  std::size_t vertices = 0, triangles = 0;
  walk_nodes(model, file, [&](const tinygltf::Node& node, const glm::dmat4&) {
    if (node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= model.meshes.size()) return;  // reported on reading
    const auto& prims = model.meshes[node.mesh].primitives;
    for (std::size_t p = 0; p < prims.size(); ++p) {
      const tinygltf::Primitive& prim = prims[p];
      if (prim.mode < TINYGLTF_MODE_TRIANGLES || prim.mode > TINYGLTF_MODE_TRIANGLE_FAN) continue;
      const auto position = prim.attributes.find("POSITION");
      const std::size_t n = position == prim.attributes.end() ? 0 : accessor_count(model, position->second);
      const std::size_t corners = prim.indices >= 0 ? accessor_count(model, prim.indices) : n;
      vertices += n;
      triangles += prim.mode == TINYGLTF_MODE_TRIANGLES ? corners / 3 : corners > 2 ? corners - 2 : 0;
      check_mesh_size(vertices, triangles, file,
                      "/meshes/" + std::to_string(node.mesh) + "/primitives/" + std::to_string(p));
    }
  });
}

Mesh collect_scene(const tinygltf::Model& model, const std::string& file) {
  Mesh out;
  walk_nodes(model, file, [&](const tinygltf::Node& node, const glm::dmat4& world) {
    if (node.mesh >= 0) append_gltf_mesh(model, node.mesh, world, out, file);
  });
  return out;
}

}  // namespace

Mesh load_gltf_bytes(const std::vector<unsigned char>& bytes, bool binary, const std::filesystem::path& base_dir,
                     const std::string& file) {
  const tinygltf::Model model = parse_model(bytes, binary, base_dir, file);
  check_required_extensions(model, file);
  check_accessor_claims(model, file);
  check_predicted_size(model, file);
  Mesh mesh = collect_scene(model, file);
  finish_loaded_mesh(mesh, file);
  return mesh;
}

}  // namespace pv::mesh_detail
