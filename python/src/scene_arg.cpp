#include "scene_arg.h"

namespace py = pybind11;

namespace pv::python {
namespace {

std::string json_text(const py::handle& value) {
  return py::module_::import("json").attr("dumps")(value).cast<std::string>();
}

}  // namespace

SceneInput scene_argument(const py::handle& scene) {
  if (py::isinstance<py::dict>(scene)) return {"<dict>", json_text(scene), true};
  const py::module_ os = py::module_::import("os");
  if (!py::isinstance<py::str>(scene) && !py::isinstance(scene, os.attr("PathLike")))
    throw py::type_error("scene: expected a path (str or os.PathLike), JSON text or a dict, not " +
                         py::str(scene.get_type().attr("__name__")).cast<std::string>());
  const std::string s = os.attr("fsdecode")(scene).cast<std::string>();
  const size_t first = s.find_first_not_of(" \t\r\n");
  if (py::isinstance<py::str>(scene) && first != std::string::npos && s[first] == '{') return {"<string>", s, true};
  return {s, "", false};
}

std::vector<std::string> override_arguments(const py::handle& overrides) {
  std::vector<std::string> texts;
  if (overrides.is_none()) return texts;
  if (!py::isinstance<py::dict>(overrides)) throw py::type_error("overrides: expected a dict {JSON pointer: value}");
  for (const auto& [pointer, value] : overrides.cast<py::dict>()) {
    if (!py::isinstance<py::str>(pointer)) throw py::type_error("overrides: expected JSON pointers (str) as keys");
    texts.push_back(pointer.cast<std::string>() + "=" + json_text(value));
  }
  return texts;
}

}  // namespace pv::python
