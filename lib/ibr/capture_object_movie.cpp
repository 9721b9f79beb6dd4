// Object movie capture: a Scene built around the object, one camera per view, frames on disk.
#include "ibr/capture_object_movie.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "image/image_io.h"
#include "image/oiio_module.h"
#include "mesh/mesh.h"
#include "render/scene_renderer.h"
#include "scene/scene.h"
#include "scene/scene_hash.h"

namespace pv {
namespace {

// ORF axes in world coordinates (columns): x = world +z, y = world +x, z = world +y.
const glm::dmat3 kOrfToWorld(glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0));

bool is_scene_file(const std::string& source) {
  std::string ext = std::filesystem::path(source).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".json";
}

// The scene to render: the given scene's meshes and lights, or the mesh with fixed lights.
Scene capture_scene(const CaptureSettings& s) {
  Scene scene;
  if (is_scene_file(s.source)) {
    scene = load_scene(s.source);
    if (!scene.cameras.empty() || !scene.widgets.empty() || scene.has_panorama)
      std::fprintf(stderr, "warning: %s: an object movie uses linear cameras; the scene's cameras, widgets "
                   "and panorama are not used\n", s.source.c_str());
    scene.cameras.clear();
    scene.widgets.clear();
    scene.has_panorama = false;
  } else {
    MeshItem item;
    if (std::filesystem::exists(s.source)) {
      item.file = s.source;
    } else {
      const auto& names = procedural_mesh_names();
      if (std::find(names.begin(), names.end(), s.source) == names.end())
        throw InputError(s.source, "", "not found; expected a scene (.json), a mesh file or a built-in mesh "
                         "(sphere, box, helix, knotted_mug)");
      item.procedural = s.source;
    }
    scene.file = s.source;
    scene.meshes = {item};
    scene.lights = {{LightType::Directional, {0.4f, 1.0f, 0.6f}, {1.0f, 0.96f, 0.9f}, 1.0f},
                    {LightType::Directional, {-0.7f, 0.2f, -0.5f}, {0.6f, 0.7f, 1.0f}, 0.45f},
                    {LightType::Directional, {0.1f, -0.8f, 0.3f}, glm::vec3(1.0f), 0.2f}};
  }
  scene.output.width = s.width;
  scene.output.height = s.height;
  scene.output.samples = s.samples;
  scene.output.background = glm::vec4(0.0f);  // transparent: alpha = coverage, the object's mask
  scene.output.format = ImageFormat::Png;
  scene.output.bit_depth = 8;
  return scene;
}

struct ObjectBounds {
  glm::dvec3 center{0.0};
  double radius = 0.0;  // of the sphere around center holding every vertex
};

ObjectBounds world_bounds(const Scene& scene, const std::vector<Mesh>& meshes) {
  glm::dvec3 lo(1e300), hi(-1e300);
  std::vector<glm::dvec3> points;
  for (size_t m = 0; m < meshes.size(); ++m)
    for (const glm::vec3& p : meshes[m].positions) {
      const glm::dvec3 w(scene.meshes[m].transform * glm::vec4(p, 1.0f));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
      points.push_back(w);
    }
  if (points.empty()) throw InputError(scene.file, "/meshes", "has no vertices; expected an object to capture");
  ObjectBounds b{0.5 * (lo + hi), 0.0};
  for (const glm::dvec3& w : points) b.radius = std::max(b.radius, glm::length(w - b.center));
  return b;
}

double choose_radius(const CaptureSettings& s, double object_radius) {
  const double half_y = glm::radians(s.fov_y) / 2.0;
  const double half_x = std::atan(std::tan(half_y) * s.width / s.height);
  if (s.radius == 0.0) return 1.15 * object_radius / std::sin(std::min(half_x, half_y));
  if (!(s.radius > object_radius))
    throw InputError("--radius", "", "is " + std::to_string(s.radius) + "; expected more than the object's "
                     "bounding sphere radius (" + std::to_string(object_radius) + ")");
  return s.radius;
}

// The view's camera in world space: on the sphere, looking at the center, up = d dir / d tilt.
LinearCamera view_camera(const PanTilt& d, const ObjectBounds& object, double rho, double fov_y) {
  const double p = glm::radians(d.pan), t = glm::radians(d.tilt);
  const glm::dvec3 up_orf(-std::sin(t) * std::cos(p), -std::sin(t) * std::sin(p), std::cos(t));
  LinearCamera camera;
  camera.eye = glm::vec3(object.center + rho * (kOrfToWorld * view_direction(d.pan, d.tilt)));
  camera.center = glm::vec3(object.center);
  camera.up = glm::vec3(kOrfToWorld * up_orf);
  camera.fov_y = static_cast<float>(fov_y);
  camera.near = static_cast<float>(std::max(rho - 1.02 * object.radius, 1e-3 * rho));
  camera.far = static_cast<float>(rho + 1.02 * object.radius);
  return camera;
}

}  // namespace

ObjectMovie capture_object_movie(const CaptureSettings& s, Backend backend, const std::function<void(int, int)>& on_view) {
  if (s.width < 1 || s.height < 1 || s.width > kMaxImageSize || s.height > kMaxImageSize)
    throw InputError("--size", "", "expected WxH with sides in 1..16384");
  if (!(s.fov_y > 0.0 && s.fov_y < 180.0)) throw InputError("--fov", "", "expected degrees in (0, 180)");
  const std::vector<PanTilt> directions = plan_directions(s.pan, s.tilt, s.jitter, s.seed);
  Scene scene = capture_scene(s);
  const std::vector<Mesh> meshes = load_scene_meshes(scene);
  const ObjectBounds object = world_bounds(scene, meshes);
  const double rho = choose_radius(s, object.radius);
  preload_image_module();
  SceneRenderer renderer(scene, meshes, backend);  // one GL context for every view
  const std::string base_hash = scene.hash;

  ObjectMovie om;
  om.folder = s.output;
  om.manifest = (s.output / kManifestName).string();
  om.radius = rho;
  om.frame = {object.center, kOrfToWorld[0], kOrfToWorld[2]};
  om.capture = {s.source, s.jitter, static_cast<int>(s.seed & 0x7fffffffu)};
  Intrinsics k;
  k.fy = k.fx = 0.5 * s.height / std::tan(glm::radians(s.fov_y) / 2.0);
  k.cx = 0.5 * (s.width - 1);
  k.cy = 0.5 * (s.height - 1);
  k.width = s.width;
  k.height = s.height;
  for (size_t i = 0; i < directions.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "view_%04zu.png", i);
    scene.camera = view_camera(directions[i], object, rho, s.fov_y);
    // The renderer keeps its own copy of the scene and takes a new one when its hash changes:
    // the view's hash is that of the source scene's hash with the view's angles.
    scene.hash = scene_hash({{"scene", base_hash}, {"pan", directions[i].pan}, {"tilt", directions[i].tilt}});
    renderer.set_scene(scene);
    renderer.write(static_cast<int>(i), renderer.render(static_cast<int>(i)), s.output / name);
    om.views.push_back({name, directions[i].pan, directions[i].tilt, k});
    if (on_view) on_view(static_cast<int>(i) + 1, static_cast<int>(directions.size()));
  }
  write_manifest(om);  // last: a folder with a manifest is complete
  return om;
}

}  // namespace pv
