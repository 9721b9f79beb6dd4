// polyview Python module: a Python scene argument (a path, JSON text or a dict) and an overrides
// dict ({"/camera/fov_y": 40}) as scene_input.h takes them.
#pragma once

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "scene_input.h"

namespace pv::python {

// str starting with '{' (after blanks): JSON text, named "<string>" in messages; other str or
// os.PathLike: a file path; dict: its JSON, named "<dict>". TypeError for anything else.
SceneInput scene_argument(const pybind11::handle& scene);

// {pointer: value} as -D texts "pointer=JSON" in the dict's order; None: none.
std::vector<std::string> override_arguments(const pybind11::handle& overrides);

}  // namespace pv::python
