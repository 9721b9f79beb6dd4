#include "scene/scene_source.h"

#include "core/error.h"
#include "core/json_depth.h"
#include "core/resource_limits.h"
#include "scene/json_fields.h"
#include "scene/scene_hash.h"

namespace pv {

using Json = nlohmann::json;

bool pointer_within(const std::string& inner, const std::string& outer) {
  if (outer.empty()) return inner.empty();
  return inner == outer ||
         (inner.size() > outer.size() && inner.compare(0, outer.size(), outer) == 0 && inner[outer.size()] == '/');
}

ValueOverride parse_override(const std::string& text, const std::string& option) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError("", option, "\"" + text + "\" has no '='; expected /json/pointer=VALUE");
  ValueOverride o;
  o.pointer = text.substr(0, eq);
  o.origin = option + " " + text;
  try {
    if (Json::json_pointer(o.pointer).empty())
      throw InputError("", option, "\"" + text + "\" sets the whole scene; expected a pointer to one value");
  } catch (const Json::exception&) {
    throw InputError("", option, "\"" + o.pointer + "\" is not a JSON pointer; expected one such as /camera/fov_y");
  }
  const std::string value = text.substr(eq + 1);
  if (json_too_deep_at(value) != std::string::npos)
    throw InputError("", option,
                     "\"" + o.pointer + "\": the value nests deeper than " + std::to_string(kMaxJsonDepth) +
                         " levels; expected a flatter value");
  o.value = Json::parse(value, nullptr, false);  // no exceptions: not JSON means a string
  if (o.value.is_discarded()) o.value = value;
  return o;
}

namespace {

// For a parent missing from the document: what to say, with the pointer meant when one key is
// mistyped and the fix reaches an existing parent ("/camrea/fov_y": did you mean /camera/fov_y?).
std::string missing_parent(const Json& document, const Json::json_pointer& at) {
  const Json::json_pointer parent = at.parent_pointer();
  const std::string missing = (parent.empty() ? std::string("/") : parent.to_string()) + " is not in the scene";
  std::vector<std::string> tokens;
  for (Json::json_pointer p = at; !p.empty(); p.pop_back()) tokens.insert(tokens.begin(), p.back());
  Json::json_pointer present;  // the longest part of the pointer in the document
  size_t i = 0;
  while (i + 1 < tokens.size() && json_contains(document, present / tokens[i])) present /= tokens[i++];
  const Json& there = document.at(present);
  if (!there.is_object()) return missing;
  std::vector<std::string> keys;
  for (auto it = there.begin(); it != there.end(); ++it) keys.push_back(it.key());
  const std::string near = nearest_name(tokens[i], keys);
  if (near.empty()) return missing;
  Json::json_pointer meant = present / near;
  for (size_t j = i + 1; j < tokens.size(); ++j) meant /= tokens[j];
  return json_contains(document, meant.parent_pointer()) ? missing + "; did you mean " + meant.to_string() + "?"
                                                         : missing;
}

}  // namespace

void apply_override(Json& document, const ValueOverride& o, const std::string& file) {
  const Json::json_pointer at(o.pointer);
  const Json::json_pointer parent = at.parent_pointer();
  const std::string why = !json_contains(document, parent) ? missing_parent(document, at)
                          : !(document.at(parent).is_object() || document.at(parent).is_array())
                              ? parent.to_string() + " is a value, not an object or array"
                          : document.at(parent).is_array() && !json_contains(document, at)
                              ? "the array " + parent.to_string() + " has no such index"
                              : "";
  // A suggestion ("did you mean /camera/fov_y?") says what was expected.
  if (!why.empty())
    throw InputError(file, o.pointer,
                     "points to nothing: " + why + " (set by " + o.origin + ")" +
                         (why.find("did you mean") == std::string::npos ? "; expected a pointer to a value of the scene"
                                                                        : ""));
  document[at] = o.value;
}

Json read_scene_document(const std::filesystem::path& path) { return read_json_file(path, "scene file"); }

namespace {

// Rethrows `e` with the override or track that wrote the value it is about, if any.
[[noreturn]] void attribute(const InputError& e, const SceneSource& source, int frame) {
  const std::string& where = e.where();
  for (auto o = source.overrides.rbegin(); o != source.overrides.rend(); ++o)
    if (pointer_within(where, o->pointer)) throw with_context(e, "set by " + o->origin);
  if (const std::string track = animation_source_at(source.animation, where);
      !track.empty() && where.rfind("/animation", 0) != 0)
    throw with_context(e, "animated by " + track + " at frame " + std::to_string(frame));
  throw e;
}

SceneSource build(const std::string& file, const std::filesystem::path& base_dir, Json document,
                  std::vector<ValueOverride> overrides) {
  SceneSource s{file, base_dir, std::move(document), std::move(overrides), {}};
  for (const ValueOverride& o : s.overrides) apply_override(s.document, o, file);
  try {
    s.animation = read_animation(s.document, file);
  } catch (const InputError& e) {
    attribute(e, s, 0);
  }
  for (const ValueOverride& o : s.overrides)
    if (o.pointer.rfind("/animation", 0) != 0)
      if (const std::string track = animation_source_at(s.animation, o.pointer); !track.empty())
        throw InputError(file, o.pointer,
                         "is animated by " + track + ", which would override " + o.origin +
                             "; expected the track's keys to be set instead");
  return s;
}

}  // namespace

SceneSource load_scene_source(const std::filesystem::path& path, const std::vector<ValueOverride>& overrides) {
  return reading_within_memory(path.string(), "the scene", [&] {
    return build(path.string(), path.parent_path(), read_scene_document(path), overrides);
  });
}

SceneSource scene_source_from_document(const std::string& file, const std::filesystem::path& base_dir, Json document,
                                       const std::vector<ValueOverride>& overrides) {
  return build(file, base_dir, std::move(document), overrides);
}

SceneSource with_overrides(const SceneSource& source, const std::vector<ValueOverride>& more) {
  Json original = source.document;  // re-applying the -D overrides on it is idempotent
  for (const ValueOverride& m : more)
    for (const ValueOverride& o : source.overrides)
      if (pointer_within(m.pointer, o.pointer) || pointer_within(o.pointer, m.pointer))
        throw InputError(source.file, m.pointer,
                         m.origin + " and " + o.origin + " set the same value; expected one of them");
  std::vector<ValueOverride> all = source.overrides;
  all.insert(all.end(), more.begin(), more.end());
  SceneSource result = build(source.file, source.base_dir, std::move(original), std::move(all));
  result.output_option = source.output_option;
  return result;
}

Json frame_document(const SceneSource& source, int frame) {
  return animate_document(source.document, source.animation, frame, source.file);
}

Scene frame_scene(const SceneSource& source, int frame) {
  const Json document = frame_document(source, frame);
  try {
    return parse_scene(document, source.file, source.base_dir, source.output_option);
  } catch (const InputError& e) {
    attribute(e, source, frame);
  }
}

}  // namespace pv
