// The capture's renderer: a Scene built around the object, one camera per direction, frames in memory.
#include "core/event_log.h"
#include "ibr/view_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "camera/field_of_view.h"
#include "camera/lens.h"
#include "core/error.h"
#include "core/file_name.h"
#include "core/input_file.h"
#include "image/image_io.h"
#include "image/oiio_module.h"
#include "mesh/mesh.h"
#include "render/scene_renderer.h"
#include "scene/scene_hash.h"

namespace pv {
namespace {

// ORF axes in world coordinates (columns): x = world +z, y = world +x, z = world +y.
const glm::dmat3 kOrfToWorld(glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0));

bool is_scene_file(const std::string& source) { return lower_extension(source) == ".json"; }

// The scene to render: the given scene's meshes and lights, or the mesh with fixed lights.
Scene capture_scene(const CaptureSettings& s) {
  Scene scene;
  if (is_scene_file(s.source)) {
    scene = load_scene(s.source);
    if (scene.mode == ProjectionMode::Singh || scene.mode == ProjectionMode::Widgets ||
        scene.mode == ProjectionMode::Panorama) {
      log_note("warning", s.source +
                              ": an object movie uses linear cameras; the scene's cameras, widgets and panorama "
                              "are not used");
      scene.cameras.clear();
      scene.widgets.clear();
      scene.mode = ProjectionMode::Linear;
    }
  } else {
    MeshItem item;
    if (std::filesystem::exists(s.source)) {
      require_regular_file(s.source, "a scene (.json) or a mesh file");
      item.file = s.source;
    } else {
      const auto& names = procedural_mesh_names();
      if (std::find(names.begin(), names.end(), s.source) == names.end())
        throw InputError(s.source, "",
                         "not found; expected a scene (.json), a mesh file or a built-in mesh "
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
  // EXR half makes the renderer read depth back; the colour target is the same as for 8-bit
  // PNG (RGBA16F), and write_png writes PNG whatever the scene says.
  scene.output.format = ImageFormat::Exr;
  scene.output.bit_depth = 16;
  return scene;
}

struct ObjectBounds {
  glm::dvec3 center{0.0};
  double radius = 0.0;  // of the sphere around center holding every vertex
  double base_z = 0.0;  // ORF z (world y) of the lowest vertex, from the center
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
  ObjectBounds b{0.5 * (lo + hi), 0.0, 0.5 * (lo.y - hi.y)};
  for (const glm::dvec3& w : points) b.radius = std::max(b.radius, glm::length(w - b.center));
  return b;
}

double choose_radius(const CaptureSettings& s, double object_radius) {
  const double half_y = glm::radians(s.fov_y) / 2.0;
  const double half_x = std::atan(std::tan(half_y) * s.width / s.height);
  if (s.radius == 0.0) return 1.15 * object_radius / std::sin(std::min(half_x, half_y));
  if (!(s.radius > object_radius))
    throw InputError(s.names.radius, "",
                     "is " + std::to_string(s.radius) +
                         "; expected more than the object's "
                         "bounding sphere radius (" +
                         std::to_string(object_radius) + ")");
  return s.radius;
}

// The view's camera in world space: on the sphere, looking at the center, up = d dir / d tilt.
LinearCamera view_camera(const PanTilt& d, const glm::dvec3& center, double object_radius, double rho, double fov_y) {
  const glm::dvec3 up_orf = pan_tilt_up(d.pan, d.tilt);
  LinearCamera camera;
  camera.eye = glm::vec3(center + rho * (kOrfToWorld * pan_tilt_direction(d.pan, d.tilt)));
  camera.center = glm::vec3(center);
  camera.up = glm::vec3(kOrfToWorld * up_orf);
  camera.fov_y = static_cast<float>(fov_y);
  camera.near = static_cast<float>(std::max(rho - 1.02 * object_radius, 1e-3 * rho));
  camera.far = static_cast<float>(rho + 1.02 * object_radius);
  return camera;
}

}  // namespace

void check_view_settings(const CaptureSettings& s) {
  if (s.width < 1 || s.height < 1 || s.width > kMaxImageSide || s.height > kMaxImageSide)
    throw InputError(s.names.size, "", "expected WxH with sides in 1.." + std::to_string(kMaxImageSide));
  if (!is_field_of_view(s.fov_y)) throw InputError(s.names.fov_y, "", "expected degrees in (0, 180)");
}

ViewRenderer::ViewRenderer(const CaptureSettings& s, Backend backend) {
  check_view_settings(s);
  scene_ = capture_scene(s);
  const std::vector<Mesh> meshes = load_scene_meshes(scene_);
  const ObjectBounds object = world_bounds(scene_, meshes);
  object_center_ = object.center;
  object_radius_ = object.radius;
  base_z_ = object.base_z;
  rho_ = choose_radius(s, object.radius);
  fov_y_ = s.fov_y;
  frame_ = {object.center, kOrfToWorld[0], kOrfToWorld[2]};
  intrinsics_.fy = intrinsics_.fx = focal_from_fov(s.fov_y, double(s.height));
  intrinsics_.cx = 0.5 * (s.width - 1);
  intrinsics_.cy = 0.5 * (s.height - 1);
  intrinsics_.width = s.width;
  intrinsics_.height = s.height;
  preload_image_module();
  renderer_ = std::make_unique<SceneRenderer>(scene_, meshes, backend);  // one GL context for every view
  base_hash_ = scene_.hash;
}

ViewRenderer::~ViewRenderer() = default;

ObjectMovie ViewRenderer::object_movie(const CaptureSettings& s) const {
  ObjectMovie om;
  om.folder = s.output;
  om.manifest = (s.output / kManifestName).string();
  om.radius = rho_;
  om.has_base_z = true;
  om.base_z = base_z_;
  om.frame = frame_;
  om.capture = {s.source, s.jitter, static_cast<int>(s.seed & 0x7fffffffu)};
  return om;
}

Image ViewRenderer::render(const PanTilt& direction, double distance) {
  if (distance == 0.0) distance = rho_;
  if (!(distance > object_radius_))
    throw InputError("", "distance",
                     "is " + std::to_string(distance) +
                         "; expected more than the object's bounding "
                         "sphere radius (" +
                         std::to_string(object_radius_) + ")");
  // The view's hash is that of the source scene's hash with the view's angles.
  nlohmann::json key = {{"scene", base_hash_}, {"pan", direction.pan}, {"tilt", direction.tilt}};
  if (distance != rho_) key["distance"] = distance;
  return render_camera(view_camera(direction, object_center_, object_radius_, distance, fov_y_), scene_hash(key));
}

Image ViewRenderer::render(const glm::dvec3& center, const glm::dmat3& rotation) {
  const double distance = glm::length(center);
  if (!(distance > object_radius_))
    throw InputError("", "center",
                     "is " + std::to_string(distance) +
                         " from the object's center; expected more than "
                         "its bounding sphere radius (" +
                         std::to_string(object_radius_) + ")");
  const glm::dmat3 to_orf = glm::transpose(rotation);  // columns: right, down, forward
  LinearCamera camera;
  camera.eye = glm::vec3(object_center_ + kOrfToWorld * center);
  camera.center = glm::vec3(object_center_ + kOrfToWorld * (center + distance * to_orf[2]));
  camera.up = glm::vec3(kOrfToWorld * -to_orf[1]);
  camera.fov_y = static_cast<float>(fov_y_);
  camera.near = static_cast<float>(std::max(distance - 1.02 * object_radius_, 1e-3 * distance));
  camera.far = static_cast<float>(distance + 1.02 * object_radius_);
  nlohmann::json key = {
      {"scene", base_hash_}, {"center", {center.x, center.y, center.z}}, {"rotation", nlohmann::json::array()}};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) key["rotation"].push_back(rotation[c][r]);
  return render_camera(camera, scene_hash(key));
}

Image ViewRenderer::render_camera(const LinearCamera& camera, const std::string& hash) {
  scene_.camera = camera;
  scene_.hash = hash;  // the renderer keeps its own copy of the scene and takes a new one when its hash changes
  renderer_->set_scene(scene_);
  Image image = renderer_->render(0);
  // The background reports the far plane, which lies beyond every vertex (distance + 1.02 r).
  const float background = camera.far * (1.0f - 1e-5f);
  for (float& d : image.depth)
    if (!(d < background)) d = std::numeric_limits<float>::quiet_NaN();
  return image;
}

void ViewRenderer::write_png(int view, const Image& image, const std::filesystem::path& path) const {
  write_image(image, path, ImageFormat::Png, 8, renderer_->metadata(view));
}

}  // namespace pv
