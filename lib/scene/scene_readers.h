// polyview scene: the section readers shared between the loader's files (not a public API).
#pragma once

#include "scene/json_fields.h"
#include "scene/scene.h"

namespace pv {

// The fields of a linear camera in `f` (the caller calls f.finish()), validated.
LinearCamera read_camera(JsonFields& f);

// The input file named at `key` (${VAR} expanded, relative to base_dir), which must exist (a
// folder too when `folder_ok`).
std::string read_input_file(JsonFields& f, std::string_view key, const std::filesystem::path& base_dir,
                            bool folder_ok = false);

// Singh's "cameras", "master", "blend" and "lighting" of the root object, and the output's
// "aovs" that need them, validated (load_singh.cpp).
void read_singh_cameras(JsonFields& root, Scene& scene, const std::filesystem::path& base_dir);

// The "panorama" of the root object: keyframes (or a sampled camera path) and options (load_keyframe_panorama.cpp).
void read_panorama(JsonFields& root, Scene& scene);

// The "widgets" of the root object, validated with their relations (load_widgets.cpp).
void read_widgets(JsonFields& root, Scene& scene);

// The "augmented_panorama" of the root object (load_augmented.cpp); it excludes meshes and cameras.
void read_augmented(JsonFields& root, Scene& scene, const std::filesystem::path& base_dir);

// A rotation {"axis": [x, y, z], "degrees": a} at `key` of `f` as a matrix (identity when absent).
glm::mat3 read_rotation(JsonFields& f, std::string_view key);

}  // namespace pv
