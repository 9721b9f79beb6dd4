// polyview ibr: the cameras, lights and object frame of an object-movie capture, rendering any
// direction of the acquisition sphere in memory: the captured views, and ground truth for novel ones.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "camera/camera.h"
#include "gpu/context.h"
#include "ibr/capture_settings.h"
#include "ibr/object_movie.h"
#include "ibr/view_geometry.h"
#include "image/image.h"
#include "scene/scene.h"

namespace pv {

class SceneRenderer;

// Throws InputError unless the size (1..16384 per side) and vertical field of view (0..180) are
// valid, naming the setting by settings.names.
void check_view_settings(const CaptureSettings& settings);

class ViewRenderer {
 public:
  // The scene of settings.source (its meshes and lights, or a mesh with three directional lights
  // fixed to the object), its object frame (origin at the center of the meshes' world bounding
  // box; ORF x = world +z, y = world +x, z = world +y) and rho (settings.radius, or the distance
  // at which the bounding sphere fills ~87% of the smaller field of view), with one GL context.
  // Reads source, width, height, radius, fov_y and samples. Throws InputError.
  ViewRenderer(const CaptureSettings& settings, Backend backend);
  ~ViewRenderer();
  ViewRenderer(const ViewRenderer&) = delete;
  ViewRenderer& operator=(const ViewRenderer&) = delete;

  double radius() const { return rho_; }  // rho, ORF (= world) units
  const ObjectFrame& frame() const { return frame_; }
  const Intrinsics& intrinsics() const { return intrinsics_; }  // every view's
  // An object movie of this capture (folder, radius, frame, capture record) with no views yet.
  ObjectMovie object_movie(const CaptureSettings& settings) const;

  // The view from `direction` (ORF; the camera at `distance` from the origin, 0 = rho, on the
  // sphere, looking at the origin as camera_rotation): premultiplied linear RGBA, alpha =
  // coverage (transparent background), and depth = view depth along the camera's axis in ORF
  // units (the ORF is the world moved and turned, same scale), NaN where the pixel shows no
  // surface. Depth is one MSAA sample's. `distance` must exceed the object's bounding radius.
  Image render(const PanTilt& direction, double distance = 0.0);
  // The view of a camera anywhere outside the object: `center` (ORF) and `rotation` (ORF ->
  // camera, rows right, down, forward as camera_rotation), with the capture's intrinsics; as
  // render(direction) otherwise. For the truth of a morph whose camera does not look at the origin.
  Image render(const glm::dvec3& center, const glm::dmat3& rotation);
  // Writes the view last rendered as an 8-bit PNG (atomically) with its camera's metadata;
  // `view` is its index (the metadata's frame number).
  void write_png(int view, const Image& image, const std::filesystem::path& path) const;

 private:
  Scene scene_;
  std::string base_hash_;
  glm::dvec3 object_center_{0.0};  // world
  double base_z_ = 0.0;            // ORF z of the lowest vertex
  double object_radius_ = 0.0;     // of the sphere around object_center_ holding every vertex
  double rho_ = 0.0;
  double fov_y_ = 30.0;
  ObjectFrame frame_;
  Intrinsics intrinsics_;
  std::unique_ptr<SceneRenderer> renderer_;

  Image render_camera(const LinearCamera& camera, const std::string& hash);
};

}  // namespace pv
