// Test helpers for augmented panoramas: synthetic object movies whose views are drawn from known
// geometry (a dot at the contact point, a disc), a flat panorama file, and an SRF clicked on a
// known cuboid, so the layers' placement can be checked against the truth.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "ibr/object_movie.h"
#include "ibr/view_geometry.h"
#include "image/image_io.h"
#include "pano/dewarped_view.h"
#include "pano/pano_mapping.h"
#include "scene/scene.h"

namespace pv_test {

// Draws one view: colour (premultiplied RGBA) of pixel (x, y) given the view's camera.
using ViewPainter =
    std::function<glm::vec4(int x, int y, const glm::dmat3& K, const glm::dmat3& R, const glm::dvec3& C)>;

// An OM of 36 views (pan 0..330 step 30, tilt 0, 30, 60), size w x h, fov_y 30, rho = 3.
inline pv::ObjectMovie write_synthetic_om(const std::filesystem::path& folder, int w, int h, const ViewPainter& paint,
                                          double base_z = -1.0) {
  std::filesystem::create_directories(folder);
  pv::ObjectMovie om;
  om.folder = folder;
  om.manifest = (folder / pv::kManifestName).string();
  om.radius = 3.0;
  om.has_base_z = true;
  om.base_z = base_z;
  int index = 0;
  for (int tilt = 0; tilt <= 60; tilt += 30)
    for (int pan = 0; pan < 360; pan += 30) {
      pv::OmView v;
      v.pan = pan;
      v.tilt = tilt;
      v.intrinsics = {0.5 * h / std::tan(glm::radians(15.0)),
                      0.5 * h / std::tan(glm::radians(15.0)),
                      0.5 * (w - 1),
                      0.5 * (h - 1),
                      w,
                      h};
      char name[32];
      std::snprintf(name, sizeof(name), "view_%04d.exr", index++);
      v.image = name;
      const glm::dmat3 K = pv::intrinsic_matrix(v.intrinsics), R = pv::camera_rotation(pan, tilt);
      const glm::dvec3 C = om.radius * pv::pan_tilt_direction(pan, tilt);
      pv::Image image;
      image.width = w;
      image.height = h;
      image.rgba.resize(size_t(w) * h * 4);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const glm::vec4 c = paint(x, y, K, R, C);
          for (int k = 0; k < 4; ++k) image.rgba[(size_t(y) * w + x) * 4 + k] = c[k];
        }
      pv::write_image(image, folder / name, pv::ImageFormat::Exr, 32, {});
      om.views.push_back(v);
    }
  pv::write_manifest(om);
  return om;
}

// A Gaussian dot (sigma 1.5 px, white) at the pixel where the ORF point `at` is seen.
inline ViewPainter dot_at(const glm::dvec3& at) {
  return [at](int x, int y, const glm::dmat3& K, const glm::dmat3& R, const glm::dvec3& C) {
    const glm::dvec2 p = pv::project_to_pixels(K, R, C, at);
    const double d2 = (x - p.x) * (x - p.x) + (y - p.y) * (y - p.y);
    const float a = static_cast<float>(std::exp(-d2 / (2.0 * 1.5 * 1.5)));
    return glm::vec4(a, a, a, a);
  };
}

// A disc of the given colour and radius (px) at the image's center.
inline ViewPainter disc(glm::vec3 color, double radius) {
  return [=](int x, int y, const glm::dmat3& K, const glm::dmat3&, const glm::dvec3&) {
    const double d = std::hypot(x - K[2][0], y - K[2][1]);
    const float a = static_cast<float>(std::clamp(radius + 0.5 - d, 0.0, 1.0));
    return glm::vec4(color * a, a);
  };
}

// The silhouette of a ball of radius r at the ORF's origin, seen from rho = 3.
inline ViewPainter ball(glm::vec3 color, double r) {
  return [=](int x, int y, const glm::dmat3& K, const glm::dmat3& R, const glm::dvec3& C) {
    return disc(color, K[0][0] * r / std::sqrt(glm::dot(C, C) - r * r))(x, y, K, R, C);
  };
}

// A uniform equirectangular panorama (linear grey `value`), 256x128.
inline std::string write_flat_panorama(const std::filesystem::path& path, float value) {
  pv::Image p;
  p.width = 256;
  p.height = 128;
  p.rgba.assign(size_t(p.width) * p.height * 4, value);
  for (size_t i = 3; i < p.rgba.size(); i += 4) p.rgba[i] = 1.0f;
  pv::write_image(p, path, pv::ImageFormat::Exr, 32, {});
  return path.string();
}

// An SRF clicked on the cuboid with corner O = 1000 pan_tilt_direction(pan, tilt), edges of `edge`
// units along the PRF's x, y and z, in the view (pan, tilt + 5, fov 60, 640x480).
inline pv::SrfSpec srf_on_axes(double pan, double tilt, double edge) {
  pv::SrfSpec s;
  s.id = "floor";
  s.view = {pan, tilt + 5.0, 60.0, 0.0, 640, 480};
  pv::DewarpedView v{s.view.pan, s.view.tilt, s.view.fov_y, 0.0, 640, 480};
  const pv::PinholeCamera camera = pv::view_camera(v);
  const glm::dvec3 o = 1000.0 * pv::pan_tilt_direction(pan, tilt);
  const glm::dvec3 ends[4] = {o, o + glm::dvec3(edge, 0, 0), o + glm::dvec3(0, edge, 0), o + glm::dvec3(0, 0, edge)};
  for (int i = 0; i < 4; ++i) s.points[size_t(i)] = *pv::pixel_of_direction(camera, ends[i]);
  return s;
}

}  // namespace pv_test
