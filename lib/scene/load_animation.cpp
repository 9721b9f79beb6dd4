// Scene loading, the animation section: tracks (a JSON pointer, keys by frame, an interpolation)
// and camera orbits, checked against the document they animate.
#include <algorithm>
#include <climits>
#include <set>

#include "core/error.h"
#include "scene/animation.h"
#include "scene/json_fields.h"

namespace pv {
namespace {

// "\"text\"", built by appending (GCC 12 warns falsely on "\"" + string).
std::string quoted(const std::string& text) {
  std::string out(1, '"');
  out.append(text).push_back('"');
  return out;
}

// Values that decide what is loaded or how big the output is: a sequence must not change them
// from frame to frame (a sweep may; it reloads).
bool changes_what_is_loaded(const nlohmann::json::json_pointer& target) {
  std::vector<std::string> t;
  for (auto p = target; !p.empty(); p = p.parent_pointer()) t.insert(t.begin(), p.back());
  if (t.empty()) return true;
  if (t[0] == "animation" || t[0] == "$schema") return true;
  if (t[0] == "output") return t.size() == 1 || t[1] != "background";
  if (t[0] == "meshes")
    return t.size() <= 2 || t[2] == "file" || t[2] == "procedural" || t[2] == "subdivide" ||
           t[2] == "subdivide_adaptive";
  if (t[0] == "cameras")
    return t.size() == 1 || (t.size() >= 3 && t[2] == "painted" && (t.size() == 3 || t[3] != "intensity"));
  if (t[0] == "widgets" || t[0] == "panorama") return t.size() == 1;  // their count and relations
  return false;
}

nlohmann::json::json_pointer read_target(JsonFields& f, std::string_view key, const Json& document) {
  const std::string text = f.string(key, "");
  nlohmann::json::json_pointer pointer;
  try {
    pointer = nlohmann::json::json_pointer(text);
  } catch (const nlohmann::json::exception&) {
    f.fail(key, "is \"" + text + "\"; expected a JSON pointer such as \"/camera/fov_y\"");
  }
  if (pointer.empty()) f.fail(key, "is the whole scene; expected a pointer to one value");
  const auto parent = pointer.parent_pointer();
  if (!json_contains(document, parent) || !(document.at(parent).is_object() || document.at(parent).is_array()))
    f.fail(key, quoted(text) + " points to nothing: " + (parent.empty() ? "/" : parent.to_string()) +
                    " is not in the scene; expected a pointer to a value of the scene");
  if (document.at(parent).is_array() && !json_contains(document, pointer))
    f.fail(key,
           quoted(text) + " points past the end of the array " + parent.to_string() + "; expected an index it has");
  if (changes_what_is_loaded(pointer))
    f.fail(key, quoted(text) +
                    " cannot be animated: it changes what is loaded or the output's size and format; "
                    "expected another value (use --sweep, which reloads, for that)");
  return pointer;
}

// One key of a track; `previous` is the frame of the key before it (-1: none).
TrackKey read_key(JsonFields& kf, int previous) {
  TrackKey key;
  key.frame = kf.integer("frame", -1, 0, INT_MAX / 2);
  if (!kf.has("frame")) kf.fail("frame", "is missing; expected the key's frame number");
  const Json* value = kf.get("value");
  if (!value) kf.fail("value", "is missing; expected the value at that frame");
  key.value = *value;
  kf.finish();
  if (previous >= 0 && key.frame <= previous)
    kf.fail("frame", "is " + std::to_string(key.frame) + "; expected frames in increasing order (previous key: " +
                         std::to_string(previous) + ")");
  return key;
}

Track read_track(JsonFields& f, const Json& document) {
  Track track;
  track.where = f.pointer();
  if (!f.has("target")) f.fail("target", "is missing; expected the JSON pointer of the animated value");
  track.target = read_target(f, "target", document).to_string();
  track.interpolation = f.choice("interpolation", Interpolation::Linear);
  int previous = -1;
  track.keys = f.list<TrackKey>(
      "keys",
      [&](JsonFields& kf) {
        TrackKey key = read_key(kf, previous);
        previous = key.frame;
        return key;
      },
      {.min = 1, .what = "{\"frame\": N, \"value\": V}"});
  f.finish();
  return track;
}

Orbit read_orbit(JsonFields& f, const Json& document, const Animation& animation, bool range_known) {
  Orbit orbit;
  orbit.where = f.pointer();
  if (!f.has("camera")) f.fail("camera", "is missing; expected the JSON pointer of a camera, such as \"/camera\"");
  const auto camera = read_target(f, "camera", document);
  if (!json_contains(document, camera) || !document.at(camera).is_object() || !document.at(camera).contains("eye"))
    f.fail("camera", quoted(camera.to_string()) +
                         " is not a camera with an \"eye\"; expected the pointer of a camera, such as \"/camera\"");
  orbit.camera = camera.to_string();
  orbit.center = f.vec3("center", orbit.center);
  orbit.axis = f.vec3("axis", orbit.axis);
  if (glm::length(orbit.axis) < 1e-12f) f.fail("axis", "is the zero vector; expected a direction");
  orbit.axis = glm::normalize(orbit.axis);
  orbit.degrees = static_cast<float>(f.number("degrees", orbit.degrees));
  if (!range_known && !(f.has("start") && f.has("end")))
    f.fail(f.has("start") ? "end" : "start",
           "is missing; expected the orbit's frames (neither the animation nor a track gives a range)");
  orbit.start = f.integer("start", animation.start, 0, INT_MAX / 2);
  orbit.end = f.integer("end", animation.end, 0, INT_MAX / 2);
  if (orbit.end <= orbit.start)
    f.fail("end",
           "is " + std::to_string(orbit.end) + "; expected a frame after start (" + std::to_string(orbit.start) + ")");
  f.finish();
  return orbit;
}

// A track that a later one overwrites (the same target, or one containing it) changes no frame:
// it is marked, not evaluated, so 10,000 tracks on one value cost one per frame, not 10,000.
// Each target is looked up with its ancestors among the later ones: tracks x depth x log tracks.
void mark_overwritten(std::vector<Track>& tracks) {
  std::set<std::string> later;
  for (auto t = tracks.rbegin(); t != tracks.rend(); ++t) {
    for (size_t end = t->target.size(); end != std::string::npos && end > 0; end = t->target.rfind('/', end - 1))
      if (later.count(t->target.substr(0, end))) {
        t->overwritten = true;
        break;
      }
    later.insert(t->target);
  }
}

}  // namespace

Animation read_animation(const Json& document, const std::string& file) {
  Animation animation;
  if (!document.is_object()) return animation;
  const Json* section = JsonFields(document, "", file).get("animation");
  if (!section) return animation;
  animation.present = true;
  JsonFields f(*section, "/animation", file);
  const bool range_given = f.has("start") || f.has("end");
  if (range_given && !(f.has("start") && f.has("end")))
    f.fail(f.has("start") ? "end" : "start", "is missing; expected both start and end, or neither");
  animation.start = f.integer("start", 0, 0, INT_MAX / 2);
  animation.end = f.integer("end", 0, 0, INT_MAX / 2);
  if (range_given && animation.end < animation.start)
    f.fail("end", "is " + std::to_string(animation.end) + "; expected a frame >= start (" +
                      std::to_string(animation.start) + ")");
  f.array("orbits", {.what = "orbits"});  // its type before the tracks' contents, as the keys come in
  animation.tracks =
      f.list<Track>("tracks", [&](JsonFields& tf) { return read_track(tf, document); }, {.what = "tracks"});
  mark_overwritten(animation.tracks);
  if (!range_given && !animation.tracks.empty()) {  // the keys' extent
    animation.start = INT_MAX, animation.end = INT_MIN;
    for (const Track& t : animation.tracks)
      animation.start = std::min(animation.start, t.keys.front().frame),
      animation.end = std::max(animation.end, t.keys.back().frame);
  }
  const bool range_known = range_given || !animation.tracks.empty();
  bool first_orbit = true;
  animation.orbits = f.list<Orbit>(
      "orbits",
      [&](JsonFields& of) {
        const Orbit orbit = read_orbit(of, document, animation, range_known);
        if (!range_given) {  // extend the range to the orbits' frames
          const bool first = !range_known && first_orbit;
          animation.start = first ? orbit.start : std::min(animation.start, orbit.start);
          animation.end = first ? orbit.end : std::max(animation.end, orbit.end);
        }
        first_orbit = false;
        return orbit;
      },
      {.what = "orbits"});
  if (animation.tracks.empty() && animation.orbits.empty())
    f.fail("tracks", "is empty; expected at least one track or orbit");
  f.finish();
  return animation;
}

}  // namespace pv
