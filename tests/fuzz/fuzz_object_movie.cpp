// Harness: an object movie's manifest.json, read and validated (parse_object_movie; the view
// images themselves are the image harness's).

#include "core/error.h"
#include "fuzz_entry.h"
#include "ibr/object_movie.h"
#include "scene/json_fields.h"

namespace pv::fuzz {

void feed_object_movie(const std::uint8_t* data, std::size_t size) {
  const auto path = write_input_file("manifest.json", data, size);
  try {
    const nlohmann::json document = read_json_file(path, "object movie manifest");
    const ObjectMovie om = parse_object_movie(document, path.string(), input_dir());
    object_movie_json(om);
  } catch (const InputError&) {
  }
}

}  // namespace pv::fuzz

PV_FUZZ_TARGET(pv::fuzz::feed_object_movie)
