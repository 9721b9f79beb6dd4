// `polyview project` outputs built from the projected vertices: PLY and SVG.
#include <algorithm>
#include <cstdio>

#include "image/srgb.h"
#include "render/destination_frames.h"
#include "render/project_vertices.h"
#include "render/scene_renderer.h"
#include "render/widget_setup.h"

namespace pv {
namespace {

struct ScreenTriangle {
  float depth = 0.0f;     // the farthest corner's z_s: the painter's sort key
  glm::vec2 corners[3];   // pixels, origin top-left
  glm::vec3 color{0.0f};  // linear RGB after flat shading
};

// Flat shading of a world-space triangle, as the fragment program does (two-sided towards the
// master camera's eye, Lambert per light, ambient), without the highlight.
glm::vec3 flat_color(const Scene& scene, const FrameLighting& lighting, const glm::vec3 w[3], glm::vec3 color) {
  glm::vec3 n = glm::cross(w[1] - w[0], w[2] - w[0]);
  if (glm::length(n) < 1e-20f) return color * lighting.ambient;
  n = glm::normalize(n);
  const glm::vec3 centroid = (w[0] + w[1] + w[2]) / 3.0f;
  if (glm::dot(n, scene.camera.eye - centroid) < 0.0f) n = -n;
  glm::vec3 c = color * lighting.ambient;
  for (const DirectionalLight& l : lighting.lights) c += l.radiance * color * std::max(glm::dot(n, l.direction), 0.0f);
  return c;
}

std::string hex_color(glm::vec3 linear) {
  char text[8];
  const auto code = [](float v) {
    return static_cast<int>(std::lround(255.0f * linear_to_srgb(std::clamp(v, 0.0f, 1.0f))));
  };
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", code(linear.r), code(linear.g), code(linear.b));
  return text;
}

}  // namespace

void write_projected_ply(const Scene& scene, const std::vector<Mesh>& meshes, std::ostream& out) {
  const std::vector<ProjectedMesh> projected = project_scene(scene, meshes);
  size_t vertices = 0, faces = 0;
  for (const Mesh& m : meshes) {
    vertices += m.positions.size();
    faces += m.indices.size() / 3;
  }
  out << "ply\nformat ascii 1.0\ncomment polyview project: canonical screen space (x_s, y_s, z_s)\n"
      << "element vertex " << vertices << "\nproperty float x\nproperty float y\nproperty float z\nproperty int mesh\n"
      << "element face " << faces << "\nproperty list uchar int vertex_indices\nend_header\n";
  char line[96];
  for (size_t m = 0; m < projected.size(); ++m)
    for (const glm::vec3& s : projected[m].screen) {
      std::snprintf(line, sizeof(line), "%.9g %.9g %.9g %zu\n", s.x, s.y, s.z, m);
      out << line;
    }
  size_t offset = 0;
  for (const Mesh& m : meshes) {
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
      out << "3 " << offset + m.indices[t] << ' ' << offset + m.indices[t + 1] << ' ' << offset + m.indices[t + 2]
          << '\n';
    offset += m.positions.size();
  }
}

void write_projected_svg(const Scene& scene, const std::vector<Mesh>& meshes, std::ostream& out) {
  const std::vector<ProjectedMesh> projected = project_scene(scene, meshes);
  const FrameLighting lighting = scene_lighting(scene);
  const float width = static_cast<float>(scene.output.width), height = static_cast<float>(scene.output.height);
  std::vector<ScreenTriangle> triangles;
  for (size_t m = 0; m < meshes.size(); ++m) {
    const std::vector<uint32_t>& idx = meshes[m].indices;
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
      ScreenTriangle tri;
      glm::vec3 world[3];
      bool in_front = true;
      for (int k = 0; k < 3; ++k) {
        const glm::vec3 s = projected[m].screen[idx[t + k]];
        in_front = in_front && s.z >= 0.0f && s.z <= 1.0f;
        tri.corners[k] = {(s.x + 1.0f) * 0.5f * width, (1.0f - s.y) * 0.5f * height};
        tri.depth = std::max(tri.depth, s.z);
        world[k] = projected[m].world[idx[t + k]];
      }
      if (!in_front) continue;
      tri.color = flat_color(scene, lighting, world, scene.meshes[m].color);
      triangles.push_back(tri);
    }
  }
  // Far first by the farthest corner (Newell's first test): a large floor under small objects goes
  // behind them, where sorting by the mean depth drew it over them. Stable, so equal depths keep
  // scene order and the output is deterministic.
  std::stable_sort(triangles.begin(), triangles.end(),
                   [](const ScreenTriangle& a, const ScreenTriangle& b) { return a.depth > b.depth; });
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width
      << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n";
  const glm::vec4 bg = scene.output.background;
  if (bg.a > 0.0f)
    out << "<rect width=\"100%\" height=\"100%\" fill=\"" << hex_color(glm::vec3(bg)) << "\" fill-opacity=\"" << bg.a
        << "\"/>\n";
  char corner[64];
  for (const ScreenTriangle& tri : triangles) {
    const std::string fill = hex_color(tri.color);
    out << "<polygon points=\"";
    for (int k = 0; k < 3; ++k) {
      std::snprintf(corner, sizeof(corner), "%s%.2f,%.2f", k ? " " : "", tri.corners[k].x, tri.corners[k].y);
      out << corner;
    }
    // A hairline stroke of the same color hides the seams anti-aliased renderers leave between polygons.
    out << "\" fill=\"" << fill << "\" stroke=\"" << fill << "\" stroke-width=\"0.5\"/>\n";
  }
  if (scene.destination_frames.enabled && scene.mode == ProjectionMode::Widgets)
    out << destination_frames_svg(destination_frame_boxes(widget_setup(scene, meshes).layout),
                                  scene.destination_frames, scene.output.width, scene.output.height);
  out << "</svg>\n";
}

}  // namespace pv
