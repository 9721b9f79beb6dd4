// Scene loading, the panorama section: keyframe cameras given in order or sampled from a camera
// path, the occlusion check, the blend form, radii and destination overrides.
#include <cmath>
#include <string>

#include "core/error.h"
#include "scene/scene_readers.h"

namespace pv {
namespace {

constexpr size_t kMaxKeyframes = 16;  // the Singh block's cameras

std::vector<LinearCamera> read_cameras(JsonFields& f, std::string_view key, const ListSize& size) {
  return f.list<LinearCamera>(
      key,
      [](JsonFields& cf) {
        const LinearCamera camera = read_camera(cf);
        cf.finish();
        return camera;
      },
      size);
}

// `samples` cameras evenly along the path's cameras, each parameter linear between neighbours
// (the up vector renormalised).
std::vector<LinearCamera> sample_path(const std::vector<LinearCamera>& path, int samples) {
  std::vector<LinearCamera> out;
  for (int k = 0; k < samples; ++k) {
    const float t = static_cast<float>(k) * static_cast<float>(path.size() - 1) / static_cast<float>(samples - 1);
    const size_t i = std::min(static_cast<size_t>(t), path.size() - 2);
    const float a = t - static_cast<float>(i);
    const LinearCamera &p = path[i], &q = path[i + 1];
    LinearCamera c = p;
    c.eye = glm::mix(p.eye, q.eye, a);
    c.center = glm::mix(p.center, q.center, a);
    c.up = glm::normalize(glm::mix(p.up, q.up, a));
    c.fov_y = glm::mix(p.fov_y, q.fov_y, a);
    c.near = glm::mix(p.near, q.near, a);
    c.far = glm::mix(p.far, q.far, a);
    c.cop = glm::mix(p.cop, q.cop, a);
    out.push_back(c);
  }
  return out;
}

// A keyframe's destination [x, y], canonical screen space.
glm::vec2 read_destination(const Json& xy, const std::string& at, const std::string& file) {
  if (!xy.is_array() || xy.size() != 2 || !xy[0].is_number() || !xy[1].is_number())
    throw InputError(file, at, "expected [x, y] in canonical screen space");
  require_finite(xy[0].get<double>(), file, at + "/0");
  require_finite(xy[1].get<double>(), file, at + "/1");
  return {xy[0].get<float>(), xy[1].get<float>()};
}

}  // namespace

void read_panorama(JsonFields& root, Scene& scene) {
  const Json* value = root.get("panorama");
  if (!value) return;
  for (const char* other : {"camera", "cameras", "widgets"})
    if (root.has(other))
      root.fail("panorama", std::string("cannot be combined with \"") + other +
                                "\"; expected one of them: the keyframes are its cameras");
  JsonFields f(*value, root.pointer("panorama"), root.file());
  PanoramaSettings& p = scene.panorama;
  const bool has_keyframes = f.has("keyframes"), has_path = f.has("path");
  if (has_keyframes == has_path)
    f.fail(has_path ? "keyframes" : "path", "expected exactly one of \"keyframes\" (cameras in order) or \"path\"");
  if (has_keyframes) {
    p.keyframes = read_cameras(f, "keyframes", {.min = 2, .max = kMaxKeyframes, .what = "keyframe cameras"});
  } else {
    JsonFields pf(*f.get("path"), f.pointer("path"), f.file());
    const std::vector<LinearCamera> path = read_cameras(pf, "cameras", {.min = 2, .what = "cameras along the path"});
    if (!pf.has("samples"))
      pf.fail("samples", "is missing; expected the number of keyframes to sample along the path (2 to 16)");
    p.keyframes = sample_path(path, pf.integer("samples", 0, 2, static_cast<int>(kMaxKeyframes)));
    pf.finish();
  }
  p.occlusion = f.boolean("occlusion", false);
  p.paper_blend = f.choice("blend", "continuous", {"continuous", "paper"}) == "paper";
  p.r_out = static_cast<float>(f.number("r_out", 0.0));
  p.r_in = static_cast<float>(f.number("r_in", 0.0));
  if (f.has("r_out") && !(p.r_out > 0.0f))
    f.fail("r_out", "is not positive; expected world units > 0 (leave it out for the default)");
  if (f.has("r_in") && !(p.r_in >= 0.0f)) f.fail("r_in", "is negative; expected world units >= 0");
  if (f.has("r_in") && f.has("r_out") && !(p.r_in < p.r_out))
    f.fail("r_in", "is not less than r_out; expected r_in < r_out");
  const size_t n = p.keyframes.size();
  p.destinations = f.list_values<glm::vec2>(
      "destinations", [&](const Json& xy, const std::string& at) { return read_destination(xy, at, f.file()); },
      {.min = f.has("destinations") ? n : 0, .max = n,
       .what = "one [x, y] per keyframe (" + std::to_string(n) + ")"});
  f.finish();
  scene.mode = ProjectionMode::Panorama;
  scene.camera = p.keyframes[p.keyframes.size() / 2];  // until the average camera replaces it (lighting, metadata)
}

}  // namespace pv
