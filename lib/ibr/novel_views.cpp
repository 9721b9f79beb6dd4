// Novel views direction by direction (see novel_views.h).
#include "ibr/novel_views.h"

#include <algorithm>

namespace pv {

NovelViews::NovelViews(ObjectMovie om, NovelViewOptions options, PrepareWarning warn)
    : om_(std::move(om)), triangulation_(triangulate_views(om_)), options_(options), warn_(std::move(warn)) {}

const PreparedTriangle& NovelViews::triangle(int index) {
  auto it = std::find_if(held_.begin(), held_.end(), [&](const PreparedTriangle& p) { return p.triangle == index; });
  if (it != held_.end()) {
    if (it != held_.begin()) std::rotate(held_.begin(), it, it + 1);  // most recent first
    return held_.front();
  }
  bool computed = false;
  held_.push_front(load_prepared_triangle(om_, triangulation_, index, options_.prepare, warn_, &computed));
  computed_ += computed;
  if (held_.size() > kHeld) held_.pop_back();
  return held_.front();
}

Image NovelViews::view(double pan, double tilt) {
  const TriangleHit hit = locate_direction(triangulation_, pan, tilt);
  const PreparedTriangle& p = triangle(hit.triangle);
  const std::array<double, 3> weights =
      weights_in_rectification_order(triangulation_.triangles[size_t(hit.triangle)], p.rectification, hit);
  return morph_view(p, weights, om_.views[size_t(p.rectification.views[0])].intrinsics, options_.morph);
}

}  // namespace pv
