// polyview augment: the object movie's view for a direction in its object frame, with the camera
// that took it: a captured view (the nearest), or a t-DBVM novel view looking at the object's
// center (ibr/novel_views.h). The last few are kept: a pan or zoom of the browsing view does not
// change the object-observation direction, so a pan sequence morphs each object once.
#pragma once

#include <deque>
#include <memory>

#include <glm/glm.hpp>

#include "ibr/novel_views.h"
#include "image/image.h"
#include "scene/augmented_scene.h"

namespace pv {

// An OM view and its pinhole camera in the ORF: a point X is seen at K R (X - center).
struct OmViewImage {
  Image image;  // premultiplied linear RGBA, alpha = the object's mask
  glm::dmat3 K{1.0};
  glm::dmat3 R{1.0};
  glm::dvec3 center{0.0};
  PanTilt direction;  // of the camera center from the ORF's origin, degrees
};

class OmViewSource {
 public:
  // `warn` receives the cache's notes (a triangle computed because it was not prepared).
  OmViewSource(ObjectMovie om, OmViewChoice choice, PrepareWarning warn);
  // The view from the unit ORF direction `direction`. Throws InputError (naming the manifest and
  // the captured range) when a novel view is asked for outside the captured range.
  const OmViewImage& view(const glm::dvec3& direction);
  const ObjectMovie& object_movie() const { return om_; }
  int morphs() const { return morphs_; }  // novel views made so far (the rest came from the cache)

 private:
  ObjectMovie om_;
  OmViewChoice choice_;
  std::unique_ptr<NovelViews> novel_;
  std::deque<OmViewImage> held_;  // most recent first
  int morphs_ = 0;
  static constexpr size_t kHeld = 4;
};

// The ORF z of the object's lowest point: the manifest's base_z, else estimated from the masks of
// the views nearest the horizon (the lowest silhouette row taken at the object's center depth,
// which puts a flat base slightly too low).
double object_base_z(const ObjectMovie& om);

}  // namespace pv
