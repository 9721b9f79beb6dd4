// The simple built-in shapes: UV sphere, cube, and the widgets paper's helix tube.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/mesh.h"
#include "mesh/procedural_tube.h"

namespace pv {

Mesh make_sphere(int segments, int rings) {
  // Fewer than 3 segments or 2 rings has no volume; clamp rather than fail (no input file to blame).
  segments = std::max(segments, 3);
  rings = std::max(rings, 2);
  Mesh m;
  // Poles plus (rings - 1) latitude rings; theta from the north pole (+y), phi round the y axis.
  m.positions.push_back({0.0f, 1.0f, 0.0f});
  for (int i = 1; i < rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / segments;
      m.positions.push_back(
          glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)));
    }
  }
  m.positions.push_back({0.0f, -1.0f, 0.0f});
  m.normals = m.positions;  // unit sphere: the normal is the position
  // With theta running south and phi east, (d theta) x (d phi) points outward, so a corner
  // order of (i, j), (i+1, j), (i+1, j+1) is counter-clockwise seen from outside.
  auto at = [&](int i, int j) { return static_cast<uint32_t>(1 + (i - 1) * segments + (j % segments)); };
  const auto south = static_cast<uint32_t>(m.positions.size() - 1);
  for (int j = 0; j < segments; ++j) {
    m.indices.insert(m.indices.end(), {0u, at(1, j), at(1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i)
      m.indices.insert(m.indices.end(),
                       {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    m.indices.insert(m.indices.end(), {at(rings - 1, j), south, at(rings - 1, j + 1)});
  }
  return m;
}

Mesh make_box() {
  // Per face: outward normal n and in-plane axes u, v with u x v = n, so that the corners
  // n - u - v, n + u - v, n + u + v, n - u + v run counter-clockwise seen from outside.
  struct Face {
    glm::vec3 n, u, v;
  };
  static const Face faces[6] = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}};
  Mesh m;
  for (const Face& f : faces) {
    const auto base = static_cast<uint32_t>(m.positions.size());
    for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      m.positions.push_back(f.n + c.x * f.u + c.y * f.v);
      m.normals.push_back(f.n);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return m;
}

Mesh make_helix() {
  // The widgets paper's helix has 13,248 vertices and 27,689 faces. We match the vertex count
  // exactly: 552 rings of 24 vertices. A closed tube cannot match the face count (it is odd; a
  // closed triangle mesh has an even count): 2 * 24 * 551 side triangles + 2 * 22 cap triangles
  // = 26,492 faces. Centre line: 5.5 turns of radius 0.75 round the y axis; tube radius 0.12;
  // the centre line rises from y = -0.88 to 0.88, so the tube spans y in [-1, 1].
  constexpr int rings = 552, sides = 24;
  constexpr double turns = 5.5, radius = 0.75, tube = 0.12, half_height = 1.0 - tube;
  mesh_detail::TubeSpec spec;
  spec.radius = tube;
  spec.sides = sides;
  for (int i = 0; i < rings; ++i) {
    const double t = static_cast<double>(i) / (rings - 1);
    const double a = 2.0 * std::numbers::pi * turns * t;
    spec.centre.push_back({radius * std::cos(a), -half_height + 2.0 * half_height * t, radius * std::sin(a)});
  }
  return mesh_detail::sweep_tube(spec);
}

const std::vector<std::string>& procedural_mesh_names() {
  static const std::vector<std::string> names = {"sphere", "box", "helix", "knotted_mug"};
  return names;
}

Mesh make_procedural_mesh(const std::string& name) {
  if (name == "sphere") return make_sphere();
  if (name == "box") return make_box();
  if (name == "helix") return make_helix();
  if (name == "knotted_mug") return make_knotted_mug();
  return {};
}

}  // namespace pv
