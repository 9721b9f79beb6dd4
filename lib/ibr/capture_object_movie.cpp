// Object movie capture: the planned directions rendered by one ViewRenderer, frames on disk.
#include "ibr/capture_object_movie.h"

#include <cstdio>

#include "ibr/view_renderer.h"

namespace pv {

ObjectMovie capture_object_movie(const CaptureSettings& s, Backend backend,
                                 const std::function<void(int, int)>& on_view) {
  check_view_settings(s);  // the size first, then the directions, then the source
  const std::vector<PanTilt> directions = plan_directions(s.pan, s.tilt, s.jitter, s.seed, s.names);
  ViewRenderer renderer(s, backend);
  ObjectMovie om = renderer.object_movie(s);
  for (size_t i = 0; i < directions.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "view_%04zu.png", i);
    renderer.write_png(static_cast<int>(i), renderer.render(directions[i]), s.output / name);
    om.views.push_back({name, directions[i].pan, directions[i].tilt, renderer.intrinsics()});
    if (on_view) on_view(static_cast<int>(i) + 1, static_cast<int>(directions.size()));
  }
  write_manifest(om);  // last: a folder with a manifest is complete
  return om;
}

}  // namespace pv
