// polyview Python module: a scene as Python hands it over (a file path, JSON text or a dict
// turned into JSON text) read as the CLI reads a scene file: the same parser and limits, the
// overrides applied as -D applies them, every frame validated by the same loader.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_source.h"

namespace pv::python {

struct SceneInput {
  std::string file;        // the scene file, or the name an in-memory scene has in messages
  std::string text;        // JSON text of an in-memory scene
  bool in_memory = false;  // text holds the scene (relative paths in it resolve in the working directory)
};

// The scene with `overrides` ("/pointer=JSON", as -D takes them; named "-D ..." in messages)
// applied. Throws InputError.
SceneSource load_scene_input(const SceneInput& input, const std::vector<std::string>& overrides);

}  // namespace pv::python
