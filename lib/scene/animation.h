// polyview scene: animation tracks. Any scene value, addressed by JSON pointer, keyed by frame and
// interpolated; camera orbits. A frame's scene is the document with the tracks applied, validated
// like any scene, so a track can animate everything the loader reads (docs/BATCH.md).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace pv {

enum class Interpolation { Step, Linear, Smooth };
inline constexpr const char* kInterpolationNames[] = {"step", "linear", "smooth"};
constexpr const auto& enum_names(Interpolation) { return kInterpolationNames; }

struct TrackKey {
  int frame = 0;
  nlohmann::json value;
};

// One animated value. Numbers and arrays of numbers interpolate component-wise (as real numbers:
// whole-number values such as an index need "step"), rotations {axis, degrees} and cameras {eye, center, up, ...} by
// quaternion slerp on the short path, anything else steps.
struct Track {
  std::string target;  // JSON pointer into the scene
  Interpolation interpolation = Interpolation::Linear;
  std::vector<TrackKey> keys;  // frames strictly increasing; at least one
  std::string where;           // "/animation/tracks/N", for messages
  bool overwritten = false;    // a later track writes the same target or one containing it: never evaluated
};

// A camera circling a center: at frame f its eye, look-at point and up turn by
// degrees * (f - start) / (end - start) about `axis` through `center` (clamped to [start, end]).
struct Orbit {
  std::string camera;                // JSON pointer to a camera object (eye, center, up)
  glm::vec3 center{0.0f};            // world
  glm::vec3 axis{0.0f, 1.0f, 0.0f};  // world, unit
  float degrees = 360.0f;            // the turn from start to end (right-handed about axis)
  int start = 0, end = 0;            // frames
  std::string where;                 // "/animation/orbits/N"
};

struct Animation {
  bool present = false;    // the scene has an "animation" section
  int start = 0, end = 0;  // the frame range, inclusive: given, else the keys' extent
  std::vector<Track> tracks;
  std::vector<Orbit> orbits;
};

// Reads the document's "animation" (absent: present = false). Each target must exist in the
// document (its parent at least, for a key to be added) and must not change what is loaded.
// Throws InputError "FILE: /animation/...: what; expected".
Animation read_animation(const nlohmann::json& document, const std::string& file);

// The document at `frame`: tracks in order, then orbits. Throws InputError when the frame is
// outside the animation's range.
nlohmann::json animate_document(const nlohmann::json& document, const Animation& animation, int frame,
                                const std::string& file);

// The interpolation of two key values at t in [0, 1] (t already eased for Smooth); a and b of
// different shapes step. Exposed for tests.
nlohmann::json interpolate_values(const nlohmann::json& a, const nlohmann::json& b, double t, Interpolation mode);

// Which animated value (track or orbit) writes at `pointer` or inside it, or "" when none.
std::string animation_source_at(const Animation& animation, const std::string& pointer);

}  // namespace pv
