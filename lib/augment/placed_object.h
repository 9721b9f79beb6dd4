// polyview augment: where a placed object movie is in the panorama's frame (PRF): its object frame
// (ORF) put on an SRF's x-y plane by position, scale, yaw and its own rotation (the paper's Fig. 11:
// the SRF refers to the PRF, the ORF to the SRF).
#pragma once

#include <glm/glm.hpp>

#include "pano/srf.h"
#include "scene/augmented_scene.h"

namespace pv {

struct PlacedObject {
  glm::dvec3 center{0.0};       // C_O, PRF: the ORF's origin
  glm::dmat3 orientation{1.0};  // ORF -> PRF directions: R_srf Rz(yaw) R_own
  double scale = 1.0;           // PRF units per ORF unit
  glm::dvec3 contact{0.0};      // PRF: the ORF point (0, 0, base_z), on the SRF's x-y plane
};

// C_O is chosen so that the ORF point (0, 0, base_z) lies at `position` on the SRF's x-y plane:
// the object stands on it whatever its scale and rotation.
PlacedObject place_object(const SrfSolution& srf, const OmPlacement& placement, double base_z);

// A PRF direction in the ORF (unit), and an ORF point in the PRF.
glm::dvec3 orf_direction(const PlacedObject& object, const glm::dvec3& prf_direction);
glm::dvec3 prf_point(const PlacedObject& object, const glm::dvec3& orf_point);

// The object-observation direction in the ORF: from C_O towards the panorama's center C_P.
glm::dvec3 observation_direction(const PlacedObject& object);

}  // namespace pv
