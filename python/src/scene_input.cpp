#include "scene_input.h"

#include "scene/json_fields.h"

namespace pv::python {

SceneSource load_scene_input(const SceneInput& input, const std::vector<std::string>& overrides) {
  std::vector<ValueOverride> parsed;
  for (const std::string& text : overrides) parsed.push_back(parse_override(text, "-D"));
  if (!input.in_memory) return load_scene_source(input.file, parsed);
  return scene_source_from_document(input.file, "", parse_json_text(input.text, input.file, "scene"), parsed);
}

}  // namespace pv::python
