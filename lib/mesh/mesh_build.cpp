// Merging mesh parts under a transform, and the checks that end every loader.

#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "core/resource_limits.h"
#include "mesh/mesh_build.h"

namespace pv::mesh_detail {

namespace {

const VertexScalar* find_scalar(const Mesh& mesh, const std::string& name) {
  for (const VertexScalar& s : mesh.scalars)
    if (s.name == name) return &s;
  return nullptr;
}

// Part's scalar values after out's `base` vertices, matched by name; the first part with
// vertices sets the names. A gap is a caller's bug here: loaders diagnose it beforehand.
void append_scalars(Mesh& out, const Mesh& part, std::size_t base) {
  for (const VertexScalar& s : part.scalars)
    if (s.values.size() != part.positions.size())
      throw std::invalid_argument("append_transformed: scalar " + s.name + " has " + std::to_string(s.values.size()) +
                                  " values for " + std::to_string(part.positions.size()) + " vertices");
  if (base == 0) {
    out.scalars = part.scalars;
    return;
  }
  if (part.positions.empty()) return;
  if (out.scalars.size() != part.scalars.size())
    throw std::invalid_argument("append_transformed: parts with different scalars");
  for (VertexScalar& s : out.scalars) {
    const VertexScalar* from = find_scalar(part, s.name);
    if (!from) throw std::invalid_argument("append_transformed: part lacks scalar " + s.name);
    s.values.insert(s.values.end(), from->values.begin(), from->values.end());
  }
}

}  // namespace

void check_same_scalars(const Mesh& out, const Mesh& part, const std::string& file, const std::string& where) {
  if (out.positions.empty() || part.positions.empty()) return;
  for (const VertexScalar& s : out.scalars)
    if (!find_scalar(part, s.name))
      throw InputError(
          file, where,
          "cannot read mesh: no vertex attribute " + s.name +
              " here, which earlier primitives have; expected the same attributes in every merged primitive");
  for (const VertexScalar& s : part.scalars)
    if (!find_scalar(out, s.name))
      throw InputError(
          file, where,
          "cannot read mesh: vertex attribute " + s.name +
              " here, which earlier primitives lack; expected the same attributes in every merged primitive");
}

void append_mesh(Mesh& out, const Mesh& part) { append_transformed(out, part, glm::dmat4(1.0)); }

void append_transformed(Mesh& out, const Mesh& part, const glm::dmat4& transform) {
  const auto base = static_cast<uint32_t>(out.positions.size());
  append_scalars(out, part, base);
  // Normals transform by the inverse transpose so that they stay perpendicular under
  // non-uniform scale; they are renormalised in finish_loaded_mesh.
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(transform)));
  out.positions.reserve(out.positions.size() + part.positions.size());
  for (const glm::vec3& p : part.positions)
    out.positions.push_back(glm::vec3(transform * glm::dvec4(glm::dvec3(p), 1.0)));
  out.normals.resize(base);  // parts without normals leave zeros, filled in later
  for (std::size_t v = 0; v < part.positions.size(); ++v)
    out.normals.push_back(v < part.normals.size() ? glm::vec3(normal_matrix * glm::dvec3(part.normals[v]))
                                                  : glm::vec3(0.0f));
  // glTF 2.0 §3.7.2.1: a negative determinant makes the faces clockwise; swap two corners
  // so that every triangle of the merged mesh is counter-clockwise seen from outside.
  const bool mirrored = glm::determinant(glm::dmat3(transform)) < 0.0;
  out.indices.reserve(out.indices.size() + part.indices.size());
  for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    out.indices.push_back(base + part.indices[t]);
    out.indices.push_back(base + part.indices[t + (mirrored ? 2 : 1)]);
    out.indices.push_back(base + part.indices[t + (mirrored ? 1 : 2)]);
  }
}

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check_geometry(const Mesh& mesh, const std::string& file) {
  if (mesh.indices.empty()) throw InputError(file, "", "cannot read mesh: no triangles; expected at least one");
  if (mesh.indices.size() % 3 != 0)
    throw InputError(file, "", "cannot read mesh: index count not a multiple of 3; expected triangles");
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (!finite(mesh.positions[v]))
      throw InputError(file, "vertex " + std::to_string(v),
                       "cannot read mesh: position is not finite; expected finite coordinates");
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= mesh.positions.size())
      throw InputError(file, "triangle " + std::to_string(i / 3),
                       "cannot read mesh: vertex index " + std::to_string(mesh.indices[i]) + " out of range (" +
                           std::to_string(mesh.positions.size()) + " vertices); expected an index below that");
  for (const VertexScalar& s : mesh.scalars)  // an internal invariant, checked as cheaply as the indices
    if (s.values.size() != mesh.positions.size())
      throw InputError(file, "vertex attribute " + s.name,
                       "cannot read mesh: " + std::to_string(s.values.size()) + " values for " +
                           std::to_string(mesh.positions.size()) + " vertices; expected one per vertex");
}

}  // namespace

void check_mesh_size(std::size_t vertices, std::size_t triangles, const std::string& file, const std::string& where) {
  const ResourceLimits& limits = resource_limits();
  if (vertices > static_cast<std::size_t>(limits.mesh_vertices))
    throw InputError(file, where,
                     "cannot read mesh: " + std::to_string(vertices) + " vertices, more than " +
                         limit_text("mesh_vertices", limits.mesh_vertices));
  if (triangles > static_cast<std::size_t>(limits.mesh_triangles))
    throw InputError(file, where,
                     "cannot read mesh: " + std::to_string(triangles) + " triangles, more than " +
                         limit_text("mesh_triangles", limits.mesh_triangles));
}

void finish_loaded_mesh(Mesh& mesh, const std::string& file) {
  check_mesh_size(mesh.positions.size(), mesh.indices.size() / 3, file, "");
  check_geometry(mesh, file);
  // Files may lack normals, or carry zero or broken ones (the glTF sample BoxBadNormals):
  // keep every usable file normal, normalised, and compute the rest.
  if (mesh.normals.size() != mesh.positions.size()) mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
  bool any_bad = false;
  for (glm::vec3& n : mesh.normals) {
    const float len = glm::length(n);
    const bool ok = finite(n) && len > 1e-20f && std::isfinite(len);
    n = ok ? n / len : glm::vec3(0.0f);
    any_bad = any_bad || !ok;
  }
  if (!any_bad) return;
  Mesh computed{mesh.positions, {}, mesh.indices, {}};
  compute_normals(computed);
  for (std::size_t v = 0; v < mesh.normals.size(); ++v)
    if (mesh.normals[v] == glm::vec3(0.0f)) mesh.normals[v] = computed.normals[v];
}

}  // namespace pv::mesh_detail
