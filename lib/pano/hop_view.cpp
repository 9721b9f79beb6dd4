// The view of a hop from a wide view to a close-up (the paper's browsing module): pan, tilt and
// focal length interpolated linearly from the wide view's to the close-up's.
#include <algorithm>
#include <cmath>

#include "camera/lens.h"
#include "pano/close_up.h"

namespace pv {

DewarpedView hop_view(const DewarpedView& from, const DewarpedView& close_up, double t) {
  t = std::clamp(t, 0.0, 1.0);
  if (t == 0.0) return from;
  // The close-up's vertical fov at from's height: f scales with the height for the same fov.
  const double f0 = focal_length_px(from);
  const double f1 = focal_length_px(close_up) * from.height / close_up.height;
  const double turn = std::remainder(close_up.pan - from.pan, 360.0);  // the short way, in [-180, 180]
  DewarpedView v = from;
  v.pan = t == 1.0 ? close_up.pan : from.pan + t * turn;
  if (v.pan > 180.0) v.pan -= 360.0;
  if (v.pan <= -180.0) v.pan += 360.0;
  v.tilt = (1.0 - t) * from.tilt + t * close_up.tilt;
  v.focal_px = (1.0 - t) * f0 + t * f1;
  v.fov_y = fov_from_focal(v.focal_px, double(from.height));
  return v;
}

}  // namespace pv
