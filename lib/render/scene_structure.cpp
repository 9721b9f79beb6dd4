#include "render/scene_structure.h"

#include <sstream>

namespace pv {

std::string scene_structure(const Scene& scene) {
  std::ostringstream s;
  const OutputSettings& o = scene.output;
  s << "output " << o.width << 'x' << o.height << " samples " << o.samples << " format " << static_cast<int>(o.format)
    << " depth " << o.bit_depth << " aovs " << o.aov_weights << o.aov_dominant << '\n';
  for (const MeshItem& m : scene.meshes)
    s << "mesh " << m.file << '|' << m.procedural << " subdivide " << m.subdivide << " adaptive "
      << m.adaptive_tolerance << '/' << m.adaptive_max_levels << " crease " << m.crease_angle << '\n';
  s << "cameras " << scene.cameras.size() << " blend " << static_cast<int>(scene.blend) << '\n';
  for (const ExploratoryCamera& c : scene.cameras)
    s << "painted " << c.painted.enabled << ' ' << c.painted.attribute << '|' << c.painted.file << '\n';
  for (const Widget& w : scene.widgets)
    s << "widget " << static_cast<int>(w.type) << " parent " << w.parent << " chain " << w.chain << '\n';
  s << "mode " << projection_mode_name(scene.mode) << '\n';
  // An augmented scene: what an AugmentedRenderer loads (the panorama, object movies, close-ups).
  if (scene.mode == ProjectionMode::Augmented) {
    const AugmentedScene& a = scene.augmented;
    s << "augmented " << a.panorama << ' ' << a.cylindrical << ' ' << a.vfov << '\n';
    for (const OmPlacement& p : a.placements) s << "om " << p.object_movie << ' ' << static_cast<int>(p.views) << '\n';
    for (const CloseUpSpec& c : a.close_ups) s << "close-up " << c.image << '\n';
  }
  s << "panorama " << scene.panorama.keyframes.size() << '\n';
  return s.str();
}

}  // namespace pv
