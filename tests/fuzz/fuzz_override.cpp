// Harness: a -D override ("/pointer=VALUE") parsed and applied to a small scene document, and its
// pointer compared with another (pointer_within), as the batch's conflict checks do.

#include "core/error.h"
#include "fuzz_entry.h"
#include "scene/scene_source.h"

namespace pv::fuzz {

void feed_override(const std::uint8_t* data, std::size_t size) {
  static const nlohmann::json scene = nlohmann::json::parse(R"({
    "camera": {"eye": [0, 0, 3], "center": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45},
    "meshes": [{"file": "bunny.ply", "color": [0.8, 0.8, 0.8]}],
    "output": {"width": 64, "height": 48, "file": "out.png"}})");
  try {
    const ValueOverride o = parse_override(std::string(data, data + size));
    pointer_within(o.pointer, "/camera");
    pointer_within("/meshes/0", o.pointer);
    nlohmann::json document = scene;
    apply_override(document, o, "scene.json");
  } catch (const InputError&) {
  }
}

}  // namespace pv::fuzz

PV_FUZZ_TARGET(pv::fuzz::feed_override)
