// Harness: a scene file, read as polyview reads it (JSON with located syntax errors) and validated.

#include "core/error.h"
#include "fuzz_entry.h"
#include "scene/json_fields.h"
#include "scene/scene.h"

namespace pv::fuzz {

void feed_scene(const std::uint8_t* data, std::size_t size) {
  const auto path = write_input_file("scene.json", data, size);
  try {
    const nlohmann::json document = read_json_file(path, "scene file");
    parse_scene(document, path.string(), input_dir());
  } catch (const InputError&) {
  }
}

}  // namespace pv::fuzz

PV_FUZZ_TARGET(pv::fuzz::feed_scene)
