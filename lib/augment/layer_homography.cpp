#include "augment/layer_homography.h"

#include "ibr/view_geometry.h"

namespace pv {
namespace {

glm::dmat3 with_translation(const glm::dmat3& m, const glm::dvec3& t) {
  glm::dmat3 out = m;
  out[2] += t;  // (x, y, 1): the third column is added once
  return out;
}

// The plate point of the ORF point `orf` as the view's camera sees it.
glm::dvec3 plate_point_of(const glm::dmat3& plate, const OmViewImage& view, const glm::dvec3& orf) {
  const glm::dvec2 pixel = project_to_pixels(view.K, view.R, view.center, orf);
  return plate * glm::dvec3(pixel, 1.0);
}

}  // namespace

glm::dmat3 plate_points(const PlacedObject& object, const OmViewImage& view) {
  // ORF: X(p) = rho R^T K^-1 p + C (depth rho: the plane through the origin facing the camera).
  const double rho = glm::length(view.center);
  const glm::dmat3 orf = with_translation(rho * glm::transpose(view.R) * glm::inverse(view.K), view.center);
  return with_translation(object.scale * object.orientation * orf, object.center);
}

glm::dmat3 object_homography(const PinholeCamera& camera, const PlacedObject& object, const OmViewImage& view,
                             double base_z) {
  const glm::dmat3 plate = plate_points(object, view);
  const glm::dvec3 q = plate_point_of(plate, view, glm::dvec3(0.0, 0.0, base_z));
  const glm::dvec3 normal = object.orientation * glm::normalize(view.center);  // the plate's, PRF
  const glm::dvec3 ray = glm::normalize(object.contact);                       // from C_P (the origin)
  const glm::dvec3 on_ray = ray * (glm::dot(normal, object.center) / glm::dot(normal, ray));
  return view_homography(camera, with_translation(plate, on_ray - q));
}

ShadowPlaneGeometry shadow_plane(const SrfSolution& srf, ShadowPlane plane) {
  const int axis = plane == ShadowPlane::YZ ? 0 : plane == ShadowPlane::XZ ? 1 : 2;
  return {srf.origin, srf.rotation[axis]};
}

glm::dmat3 shadow_points(const PlacedObject& object, const OmViewImage& light_view, const glm::dvec3& light,
                         const ShadowPlaneGeometry& plane, double base_z) {
  const glm::dmat3 plate = plate_points(object, light_view);
  // S = W - L (n . (W - P0)) / (n . L): linear in W, so in the map's pixel (x, y, 1).
  const double nl = glm::dot(plane.normal, light);
  const glm::dmat3 cast = glm::dmat3(1.0) - glm::outerProduct(light, plane.normal) / nl;
  const glm::dmat3 onto = with_translation(cast * plate, light * (glm::dot(plane.normal, plane.point) / nl));
  const glm::dvec3 contact = prf_point(object, glm::dvec3(0.0, 0.0, base_z));
  const glm::dvec3 contact_shadow =
      onto *
      glm::dvec3(project_to_pixels(light_view.K, light_view.R, light_view.center, glm::dvec3(0.0, 0.0, base_z)), 1.0);
  // The slide is along the plane (both points lie on it when the contact is on the plane).
  const glm::dvec3 slide = contact - contact_shadow;
  return with_translation(onto, slide - plane.normal * glm::dot(plane.normal, slide));
}

glm::dmat3 view_homography(const PinholeCamera& camera, const glm::dmat3& points) {
  return camera.K * camera.R * points;
}

}  // namespace pv
