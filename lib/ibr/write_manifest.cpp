// Object movie manifest: ObjectMovie -> JSON -> manifest.json, written atomically.
#include "core/atomic_file.h"
#include "ibr/object_movie.h"

namespace pv {
namespace {

nlohmann::json vector_json(const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

}  // namespace

nlohmann::json object_movie_json(const ObjectMovie& om) {
  nlohmann::json views = nlohmann::json::array();
  for (const OmView& v : om.views) {
    const Intrinsics& k = v.intrinsics;
    views.push_back(
        {{"image", v.image},
         {"pan", v.pan},
         {"tilt", v.tilt},
         {"intrinsics",
          {{"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}, {"width", k.width}, {"height", k.height}}}});
  }
  nlohmann::json out = {
      {"format", kManifestFormat},
      {"version", kManifestVersion},
      {"radius", om.radius},
      {"object_frame",
       {{"origin", vector_json(om.frame.origin)}, {"x", vector_json(om.frame.x)}, {"z", vector_json(om.frame.z)}}}};
  if (om.has_base_z) out["base_z"] = om.base_z;
  if (!om.capture.source.empty())
    out["capture"] = {{"source", om.capture.source}, {"jitter", om.capture.jitter}, {"seed", om.capture.seed}};
  out["views"] = std::move(views);
  return out;
}

void write_manifest(const ObjectMovie& om) {
  write_text_atomically(om.folder / kManifestName, object_movie_json(om).dump(2) + "\n", "the manifest");
}

}  // namespace pv
