// polyview scene: the projection a scene draws with, one of five, chosen once by the loader from
// the section the scene has; the renderer, projector, validator and batch each switch on it once.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace pv {

// The sections exclude each other (the loader says so), so a scene has exactly one mode; the
// mode says which of Scene's section fields hold its data.
enum class ProjectionMode {
  Linear,     // Scene::camera alone ("camera", or the default camera)
  Singh,      // Singh's exploratory cameras, Scene::cameras ("cameras"), the master in Scene::camera
  Widgets,    // the widgets paper's widgets, Scene::widgets, over Scene::camera ("widgets")
  Panorama,   // the widgets paper's keyframe panorama, Scene::panorama ("panorama")
  Augmented,  // a panorama and object movies, Scene::augmented, no meshes ("augmented_panorama")
};

// One name per mode, in enum order (logs, scene_structure).
inline constexpr std::array<std::string_view, 5> projection_mode_names = {"linear", "singh", "widgets", "panorama",
                                                                          "augmented"};

inline std::string_view projection_mode_name(ProjectionMode mode) {
  return projection_mode_names[static_cast<std::size_t>(mode)];
}

}  // namespace pv
