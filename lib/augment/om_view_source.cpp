#include "augment/om_view_source.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "ibr/view_geometry.h"
#include "image/image_io.h"

namespace pv {
namespace {

bool same_direction(const PanTilt& a, const PanTilt& b) {
  return glm::length(pan_tilt_direction(a.pan, a.tilt) - pan_tilt_direction(b.pan, b.tilt)) < 1e-12;
}

// The captured view whose direction is closest to `direction`.
size_t nearest_view(const ObjectMovie& om, const glm::dvec3& direction) {
  size_t best = 0;
  double best_dot = -2.0;
  for (size_t i = 0; i < om.views.size(); ++i) {
    const double d = glm::dot(pan_tilt_direction(om.views[i].pan, om.views[i].tilt), direction);
    if (d > best_dot) best_dot = d, best = i;
  }
  return best;
}

}  // namespace

OmViewSource::OmViewSource(ObjectMovie om, OmViewChoice choice, PrepareWarning warn)
    : om_(std::move(om)), choice_(choice) {
  if (choice_ == OmViewChoice::Morph) {
    NovelViewOptions options;
    options.morph.rotation = MorphRotation::Exact;  // the plate needs the camera that looks at C_O
    novel_ = std::make_unique<NovelViews>(om_, options, std::move(warn));
  }
}

const OmViewImage& OmViewSource::view(const glm::dvec3& direction) {
  PanTilt asked = pan_tilt_of(direction);
  size_t captured = SIZE_MAX;
  if (choice_ == OmViewChoice::Nearest) {
    captured = nearest_view(om_, direction);
    asked = {om_.views[captured].pan, om_.views[captured].tilt};
  }
  for (auto it = held_.begin(); it != held_.end(); ++it)
    if (same_direction(it->direction, asked)) {
      if (it != held_.begin()) {
        OmViewImage keep = std::move(*it);
        held_.erase(it);
        held_.push_front(std::move(keep));
      }
      return held_.front();
    }
  OmViewImage v;
  v.direction = asked;
  if (captured != SIZE_MAX) {
    const OmView& c = om_.views[captured];
    v.image = read_image(om_.folder / c.image);
    v.K = intrinsic_matrix(c.intrinsics);
  } else {
    v.image = novel_->view(asked.pan, asked.tilt);
    v.K = intrinsic_matrix(om_.views[0].intrinsics);  // all views share the size; morph_view uses the triangle's first
    ++morphs_;
  }
  v.R = camera_rotation(asked.pan, asked.tilt);
  v.center = om_.radius * pan_tilt_direction(asked.pan, asked.tilt);
  held_.push_front(std::move(v));
  if (held_.size() > kHeld) held_.pop_back();
  return held_.front();
}

double object_base_z(const ObjectMovie& om) {
  if (om.has_base_z) return om.base_z;
  double lowest_tilt = std::numeric_limits<double>::infinity();
  for (const OmView& v : om.views) lowest_tilt = std::min(lowest_tilt, std::abs(v.tilt));
  double base = 0.0;
  for (const OmView& v : om.views) {
    if (std::abs(v.tilt) > lowest_tilt + 1e-9) continue;
    const Image image = read_image(om.folder / v.image);
    int lowest_row = -1;
    for (int y = image.height - 1; y >= 0 && lowest_row < 0; --y)
      for (int x = 0; x < image.width; ++x)
        if (image.rgba[(size_t(y) * image.width + x) * 4 + 3] > 0.5f) {
          lowest_row = y;
          break;
        }
    if (lowest_row < 0) continue;
    // The camera looks at the origin from tilt t: the ray through that row meets the vertical
    // plane through the origin facing the camera; its ORF z there.
    const glm::dmat3 R = camera_rotation(v.pan, v.tilt);
    const glm::dvec3 C = om.radius * pan_tilt_direction(v.pan, v.tilt);
    const glm::dvec3 ray = glm::transpose(R) * glm::dvec3(0.0, (lowest_row - v.intrinsics.cy) / v.intrinsics.fy, 1.0);
    const glm::dvec3 axis = -glm::normalize(C);
    if (std::hypot(axis.x, axis.y) < 1e-6) continue;  // a view from the pole sees no silhouette bottom
    const glm::dvec3 n = glm::normalize(glm::dvec3(axis.x, axis.y, 0.0));
    const double t = -glm::dot(C, n) / glm::dot(ray, n);
    base = std::min(base, (C + t * ray).z);
  }
  return base;
}

}  // namespace pv
