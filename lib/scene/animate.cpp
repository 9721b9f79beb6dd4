// Animation tracks evaluated at a frame: key values interpolated by their shape (numbers, vectors,
// rotations and cameras by quaternion slerp), then orbits applied to their cameras.
#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "core/error.h"
#include "scene/animation.h"
#include "scene/json_fields.h"
#include "scene/scene_source.h"

namespace pv {
namespace {

using Json = nlohmann::json;

glm::vec3 to_vec3(const Json& v, glm::vec3 fallback) {
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number()) return fallback;
  return {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
}
Json from_vec3(const glm::vec3& v) { return Json::array({v.x, v.y, v.z}); }

bool is_rotation(const Json& v) {
  if (!v.is_object() || !v.contains("degrees")) return false;
  for (auto it = v.begin(); it != v.end(); ++it)
    if (it.key() != "axis" && it.key() != "degrees") return false;
  return v["degrees"].is_number();
}
bool is_camera(const Json& v) { return v.is_object() && v.contains("eye") && v.contains("center"); }

glm::quat rotation_quat(const Json& r) {
  const glm::vec3 axis = to_vec3(r.value("axis", Json()), {0.0f, 1.0f, 0.0f});
  if (glm::length(axis) < 1e-12f) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  return glm::angleAxis(glm::radians(r["degrees"].get<float>()), glm::normalize(axis));
}

// Rotation keys: slerp on the short path (glm::slerp flips a quaternion whose dot is negative).
Json slerp_rotation(const Json& a, const Json& b, double t) {
  const glm::quat q = glm::slerp(rotation_quat(a), rotation_quat(b), static_cast<float>(t));
  const float degrees = glm::degrees(glm::angle(q));
  glm::vec3 axis = to_vec3(a.value("axis", Json()), {0.0f, 1.0f, 0.0f});
  if (degrees > 1e-4f) axis = glm::axis(q);
  return Json{{"axis", from_vec3(axis)}, {"degrees", degrees > 180.0f ? degrees - 360.0f : degrees}};
}

// A camera's orientation as a quaternion: columns right, up, -forward (the look-at frame).
glm::quat camera_orientation(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up) {
  const glm::vec3 forward = glm::normalize(center - eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, up));
  return glm::quat_cast(glm::mat3(right, glm::cross(right, forward), -forward));
}

// Camera keys: the look-at point and the distance to it interpolate linearly, the orientation by
// slerp, so the camera turns at an even rate instead of cutting through the scene.
void slerp_camera(const Json& a, const Json& b, double t, Json& out) {
  const glm::vec3 up0 = to_vec3(a.value("up", Json()), {0.0f, 1.0f, 0.0f}), up1 = to_vec3(b.value("up", Json()), up0);
  const glm::vec3 e0 = to_vec3(a["eye"], {}), c0 = to_vec3(a["center"], {}), e1 = to_vec3(b["eye"], {}),
                  c1 = to_vec3(b["center"], {});
  if (glm::length(c0 - e0) < 1e-12f || glm::length(c1 - e1) < 1e-12f) return;  // the loader reports it
  const float s = static_cast<float>(t);
  const glm::mat3 frame =
      glm::mat3_cast(glm::slerp(camera_orientation(e0, c0, up0), camera_orientation(e1, c1, up1), s));
  const glm::vec3 center = glm::mix(c0, c1, s);
  const float distance = glm::mix(glm::length(c0 - e0), glm::length(c1 - e1), s);
  out["center"] = from_vec3(center);
  out["eye"] = from_vec3(center + frame[2] * distance);  // frame[2] = -forward
  out["up"] = from_vec3(frame[1]);
}

}  // namespace

Json interpolate_values(const Json& a, const Json& b, double t, Interpolation mode) {
  if (mode == Interpolation::Step || t <= 0.0) return a;
  if (t >= 1.0) return b;
  if (a.is_number() && b.is_number()) {
    // Always a real number, though both keys are integers: "fov_y": 30 must animate smoothly.
    // Values the loader wants whole (a master camera's index) need "step".
    return a.get<double>() + (b.get<double>() - a.get<double>()) * t;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    Json out = Json::array();
    for (size_t i = 0; i < a.size(); ++i) out.push_back(interpolate_values(a[i], b[i], t, mode));
    return out;
  }
  if (is_rotation(a) && is_rotation(b)) return slerp_rotation(a, b, t);
  if (a.is_object() && b.is_object()) {  // key-wise; keys in one only step
    Json out = a;
    for (auto it = a.begin(); it != a.end(); ++it)
      if (b.contains(it.key())) out[it.key()] = interpolate_values(*it, b[it.key()], t, mode);
    if (is_camera(a) && is_camera(b)) slerp_camera(a, b, t, out);
    return out;
  }
  return a;  // strings, booleans, shapes that differ: step
}

namespace {

// The track's value at `frame`: held before the first key and after the last.
Json track_value(const Track& track, int frame) {
  const auto& keys = track.keys;
  if (frame <= keys.front().frame) return keys.front().value;
  if (frame >= keys.back().frame) return keys.back().value;
  const auto next =
      std::upper_bound(keys.begin(), keys.end(), frame, [](int f, const TrackKey& k) { return f < k.frame; });
  const TrackKey& k1 = *next;
  const TrackKey& k0 = *(next - 1);
  double t = static_cast<double>(frame - k0.frame) / static_cast<double>(k1.frame - k0.frame);
  if (track.interpolation == Interpolation::Smooth) t = t * t * (3.0 - 2.0 * t);  // ease in and out of each key
  return interpolate_values(k0.value, k1.value, t, track.interpolation);
}

void apply_orbit(const Orbit& orbit, int frame, Json& document, const std::string& file) {
  const Json::json_pointer at(orbit.camera);
  if (!json_contains(document, at) || !document.at(at).is_object())
    throw InputError(file, orbit.where + "/camera",
                     "\"" + orbit.camera + "\" is not a camera object at frame " + std::to_string(frame) +
                         "; expected a camera there at every frame");
  Json& camera = document.at(at);
  const double t = std::clamp(static_cast<double>(frame - orbit.start) / (orbit.end - orbit.start), 0.0, 1.0);
  const glm::quat q = glm::angleAxis(glm::radians(static_cast<float>(orbit.degrees * t)), orbit.axis);
  const glm::vec3 eye = to_vec3(camera.value("eye", Json()), glm::vec3(0.0f, 0.0f, 5.0f));
  const glm::vec3 look = to_vec3(camera.value("center", Json()), glm::vec3(0.0f));
  const glm::vec3 up = to_vec3(camera.value("up", Json()), glm::vec3(0.0f, 1.0f, 0.0f));
  camera["eye"] = from_vec3(orbit.center + q * (eye - orbit.center));
  camera["center"] = from_vec3(orbit.center + q * (look - orbit.center));
  camera["up"] = from_vec3(q * up);
}

}  // namespace

Json animate_document(const Json& document, const Animation& animation, int frame, const std::string& file) {
  if (!animation.present) return document;
  if (frame < animation.start || frame > animation.end)
    throw InputError(file, "/animation",
                     "frame " + std::to_string(frame) + " is outside the animation's range " +
                         std::to_string(animation.start) + "-" + std::to_string(animation.end) +
                         "; expected a frame in it");
  // Everything but the animation: copying the whole document (its keys included) for every frame
  // made planning grow with frames x keys (10,000 keys: 75 s on this VM, docs/BENCHMARKS.md).
  Json out = Json::object();
  for (auto it = document.begin(); it != document.end(); ++it)
    if (it.key() != "animation") out[it.key()] = *it;
  for (const Track& track : animation.tracks) {
    if (track.overwritten) continue;  // a later track writes over it (load_animation.cpp)
    const Json::json_pointer at(track.target);
    if (!json_contains(out, at.parent_pointer()))
      throw InputError(file, track.where + "/target",
                       "\"" + track.target + "\" points to nothing at frame " + std::to_string(frame) +
                           "; expected a value there at every frame");
    out[at] = track_value(track, frame);
  }
  for (const Orbit& orbit : animation.orbits) apply_orbit(orbit, frame, out, file);
  return out;
}

std::string animation_source_at(const Animation& animation, const std::string& pointer) {
  for (const Track& t : animation.tracks)  // an overwritten track wrote nothing: its overwriter follows
    if (!t.overwritten && (pointer_within(pointer, t.target) || pointer_within(t.target, pointer))) return t.where;
  for (const Orbit& o : animation.orbits)  // an orbit writes its camera's eye, center and up
    for (const char* key : {"/eye", "/center", "/up"})
      if (pointer_within(pointer, o.camera + key) || pointer_within(o.camera + key, pointer)) return o.where;
  return "";
}

}  // namespace pv
