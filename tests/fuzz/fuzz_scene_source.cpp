// Harness: a scene with a -D override and its animation, as a batch reads it. The input's first
// line is the override ("/camera/fov_y=40"; empty: none), the rest is the scene file; the frames
// rendered are the animation's first, middle and last.

#include <algorithm>

#include "core/error.h"
#include "fuzz_entry.h"
#include "scene/scene_source.h"

namespace pv::fuzz {

void feed_scene_source(const std::uint8_t* data, std::size_t size) {
  const std::uint8_t* newline = std::find(data, data + size, std::uint8_t{'\n'});
  const std::string first_line(data, newline);
  const std::uint8_t* scene = newline == data + size ? newline : newline + 1;
  const auto path = write_input_file("scene.json", scene, static_cast<std::size_t>(data + size - scene));
  try {
    std::vector<ValueOverride> overrides;
    if (!first_line.empty()) overrides.push_back(parse_override(first_line));
    const SceneSource source = load_scene_source(path, overrides);
    const Animation& a = source.animation;
    frame_scene(source, a.start);
    if (a.present) {
      frame_scene(source, a.start + (a.end - a.start) / 2);
      frame_scene(source, a.end);
    }
  } catch (const InputError&) {
  }
}

}  // namespace pv::fuzz

PV_FUZZ_TARGET(pv::fuzz::feed_scene_source)
