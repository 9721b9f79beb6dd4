// polyview augment: the object and shadow layers as homographies from an OM view's pixels to the
// browsing view's pixels (docs/AUGMENTED.md). The OM view is a texture plate through C_O facing its
// camera; under parallel light the shadow map's plate is projected along the light onto an SRF plane.
#pragma once

#include <glm/glm.hpp>

#include "augment/om_view_source.h"
#include "augment/placed_object.h"
#include "pano/dewarped_view.h"
#include "pano/srf.h"
#include "scene/augmented_scene.h"

namespace pv {

// OM pixel (x, y, 1) -> the PRF point of the texture plate it shows: the plate is the plane
// through the ORF's origin facing the view's camera, each pixel where its ray meets it, then
// placed by `object`. A 3x3 matrix: the third column carries the translation.
glm::dmat3 plate_points(const PlacedObject& object, const OmViewImage& view);

// OM pixel -> browsing view pixel for the object layer. The plate faces C_P (its camera looks
// from C_O's direction towards C_P) and is slid within its plane so the contact point's pixel
// lands on the ray through the contact point: the object touches its surface however the view
// pans or zooms (the paper's scaled orthographic model holds only approximately otherwise).
glm::dmat3 object_homography(const PinholeCamera& camera, const PlacedObject& object, const OmViewImage& view,
                             double base_z);

// The PRF plane a shadow falls on: through the SRF's origin, normal to one of its axes.
struct ShadowPlaneGeometry {
  glm::dvec3 point{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};
};
ShadowPlaneGeometry shadow_plane(const SrfSolution& srf, ShadowPlane plane);

// Shadow-map pixel (the OM view from the light) -> the PRF point on the plane its plate point is
// cast to along the light (`light`: PRF, towards the light), slid so the contact point's shadow is
// the contact point itself.
glm::dmat3 shadow_points(const PlacedObject& object, const OmViewImage& light_view, const glm::dvec3& light,
                         const ShadowPlaneGeometry& plane, double base_z);

// PRF points (a 3x3 of pixel -> point) seen by the browsing view: K R M.
glm::dmat3 view_homography(const PinholeCamera& camera, const glm::dmat3& points);

}  // namespace pv
