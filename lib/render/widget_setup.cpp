#include "render/widget_setup.h"

#include <algorithm>
#include <limits>

#include "camera/widget_cameras.h"
#include "core/error.h"
#include "render/scene_camera.h"

namespace pv {
namespace {

// Scene widget indices with every parent before its children (scene order otherwise).
std::vector<int> parents_first(const std::vector<Widget>& widgets) {
  std::vector<int> order;
  std::vector<bool> placed(widgets.size(), false);
  while (order.size() < widgets.size()) {
    for (size_t i = 0; i < widgets.size(); ++i) {
      const int p = widgets[i].parent;
      if (!placed[i] && (p < 0 || placed[static_cast<size_t>(p)])) {
        placed[i] = true;
        order.push_back(static_cast<int>(i));
      }
    }
  }
  return order;
}

// The corners of the volume's box (a sphere: the cube of r_out), world.
std::vector<glm::vec3> volume_corners(const WidgetVolume& v) {
  const glm::vec3 half = v.box ? v.half_size : glm::vec3(v.r_out);
  const glm::mat3 axes = v.box ? v.axes : glm::mat3(1.0f);
  std::vector<glm::vec3> out;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 s(k & 1 ? 1.0f : -1.0f, k & 2 ? 1.0f : -1.0f, k & 4 ? 1.0f : -1.0f);
    out.push_back(v.center + axes * (s * half));
  }
  return out;
}

std::vector<glm::vec3> model_corners(const Scene& scene, const std::vector<Mesh>& meshes) {
  std::vector<glm::vec3> out;
  for (size_t m = 0; m < meshes.size(); ++m) {
    const Bounds b = mesh_bounds(meshes[m]);
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 p(k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y, k & 4 ? b.max.z : b.min.z);
      out.push_back(glm::vec3(scene.meshes[m].transform * glm::vec4(p, 1.0f)));
    }
  }
  return out;
}

// The meshes' vertices in world space, thinned to about `most` points: the surface the layout
// checks eq. 4's shells against (drawn in front of it or hidden behind it).
std::vector<glm::vec3> model_surface(const Scene& scene, const std::vector<Mesh>& meshes, size_t most = 40000) {
  size_t total = 0;
  for (const Mesh& m : meshes) total += m.positions.size();
  const size_t stride = std::max<size_t>(1, (total + most - 1) / most);
  std::vector<glm::vec3> out;
  for (size_t m = 0; m < meshes.size(); ++m)
    for (size_t v = 0; v < meshes[m].positions.size(); v += stride)
      out.push_back(glm::vec3(scene.meshes[m].transform * glm::vec4(meshes[m].positions[v], 1.0f)));
  return out;
}

// The surface normal near `center`: the mean of the (world) vertex normals within `radius`, or
// the normal of the nearest vertex when none is that close.
glm::vec3 mesh_normal_near(const Scene& scene, const std::vector<Mesh>& meshes, glm::vec3 center, float radius,
                           size_t widget) {
  glm::vec3 sum(0.0f), nearest_normal(0.0f);
  float nearest = std::numeric_limits<float>::max();
  for (size_t m = 0; m < meshes.size(); ++m) {
    const glm::mat4& model = scene.meshes[m].transform;
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
    for (size_t v = 0; v < meshes[m].positions.size(); ++v) {
      const float d = glm::length(glm::vec3(model * glm::vec4(meshes[m].positions[v], 1.0f)) - center);
      const glm::vec3 n = normal_matrix * meshes[m].normals[v];
      if (d <= radius) sum += n;
      if (d < nearest) nearest = d, nearest_normal = n;
    }
  }
  const glm::vec3 n = glm::length(sum) > 1e-6f ? sum : nearest_normal;
  if (glm::length(n) < 1e-6f)
    throw InputError(scene.file, "/widgets/" + std::to_string(widget) + "/normal",
                     "cannot be taken from the meshes near the center (no normals there); expected \"normal\" given");
  return glm::normalize(n);
}

PvVolume gpu_volume(const WidgetVolume& v, bool hard, int parent_camera) {
  PvVolume g{};
  g.center = glm::vec4(v.center, v.box ? 2.0f : 1.0f);
  g.radii = glm::vec4(v.r_in, v.r_out, v.falloff, hard ? 1.0f : 0.0f);
  g.axis_x = glm::vec4(v.axes[0], v.half_size.x);
  g.axis_y = glm::vec4(v.axes[1], v.half_size.y);
  g.axis_z = glm::vec4(v.axes[2], v.half_size.z);
  g.relation = glm::ivec4(parent_camera, 0, 0, 0);
  return g;
}

}  // namespace

WidgetSetup widget_program_setup(const Scene& scene) {
  WidgetSetup s;
  s.order = parents_first(scene.widgets);
  std::vector<int> camera_of(scene.widgets.size(), 0);
  for (size_t k = 0; k < s.order.size(); ++k) camera_of[static_cast<size_t>(s.order[k])] = static_cast<int>(k) + 1;
  for (size_t k = 0; k < s.order.size(); ++k) {
    const Widget& w = scene.widgets[static_cast<size_t>(s.order[k])];
    const int parent_camera = w.parent < 0 ? 0 : camera_of[static_cast<size_t>(w.parent)];
    s.widgets.volumes[k + 1] = gpu_volume(w.volume, w.type == WidgetKind::Clip, parent_camera);
  }
  s.singh.setup = glm::ivec4(static_cast<int>(scene.widgets.size()) + 1, 0, 1, 0);  // eq. 4: a blend of points
  for (size_t k = 0; k <= s.order.size(); ++k) s.singh.cameras[k] = scene_gpu_camera(scene);  // until the layout
  return s;
}

WidgetSetup widget_setup(const Scene& scene, const std::vector<Mesh>& meshes) {
  WidgetSetup s = widget_program_setup(scene);
  const PvCamera given = scene_gpu_camera(scene);
  // 1. Local cameras before layout (unwrap: rotated; clip: the default camera), each from its
  //    default camera as given: the scene's, or its parent's.
  std::vector<LayoutWidget> layout(scene.widgets.size());
  for (int i : s.order) {
    const Widget& w = scene.widgets[static_cast<size_t>(i)];
    LayoutWidget& l = layout[static_cast<size_t>(i)];
    const PvCamera& base = w.parent < 0 ? given : layout[static_cast<size_t>(w.parent)].local;
    l.kind = w.type;
    l.automatic = w.auto_destination;
    l.fixed_center = w.destination_center;
    l.fixed_scale = w.destination_scale;
    l.parent = w.parent;
    l.chain = w.chain;
    l.volume_points = volume_corners(w.volume);
    l.volume = gpu_volume(w.volume, w.type == WidgetKind::Clip, 0);
    if (w.type == WidgetKind::Unwrap) {
      const float near_radius =
          w.volume.box ? glm::length(w.volume.half_size) : std::max(w.volume.r_in, 0.25f * w.volume.r_out);
      const glm::vec3 normal =
          w.has_normal ? w.normal
                       : mesh_normal_near(scene, meshes, w.volume.center, near_radius, static_cast<size_t>(i));
      l.local = unwrap_camera(base, w.volume.center, normal);
    } else if (w.type == WidgetKind::Clip) {
      l.local = base;
      l.local.cop = glm::vec4(0.0f);
    } else {
      l.local = fisheye_camera(base, w.volume.center, w.magnification);
    }
  }
  // 2. Destinations, and the default camera panned and zoomed out until they fit.
  LayoutOptions options;
  options.model_surface = model_surface(scene, meshes);
  s.layout = layout_destinations(given, model_corners(scene, meshes), layout, options);
  // 3. Fish-eyes from their final default cameras (they stay where those show their centers).
  std::vector<PvCamera> local(scene.widgets.size());
  for (int i : s.order) {
    const Widget& w = scene.widgets[static_cast<size_t>(i)];
    const PvCamera& base = w.parent < 0 ? s.layout.default_camera : local[static_cast<size_t>(w.parent)];
    WidgetDestination& d = s.layout.widgets[static_cast<size_t>(i)];
    if (w.type == WidgetKind::Fisheye)
      d.local = fisheye_camera(base, w.volume.center, w.magnification);  // the report says what is drawn
    local[static_cast<size_t>(i)] = d.local;
  }
  s.singh.cameras[0] = s.layout.default_camera;
  for (size_t k = 0; k < s.order.size(); ++k) s.singh.cameras[k + 1] = local[static_cast<size_t>(s.order[k])];
  for (size_t k = 0; k <= s.order.size(); ++k) s.singh.rotations[k] = camera_rotation(s.singh.cameras[k]);
  s.singh.viewer_rotation = s.singh.rotations[0];  // the default camera D
  s.report = layout_report(s.layout);
  return s;
}

}  // namespace pv
