// scenes/schema.json and the loader know the same keys, overall and in every object of a scene,
// and the shipped scenes load (tests/schema checks the schema with a real JSON Schema validator).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "scene/json_fields.h"
#include "scene/scene.h"
#include "scene/scene_source.h"

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

using nlohmann::json;

json read_schema() { return json::parse(read_text(std::string(POLYVIEW_SOURCE_DIR) + "/scenes/schema.json")); }

// Every key under any "properties" of the schema, recursively.
void collect_schema_keys(const nlohmann::json& node, std::set<std::string>& keys) {
  if (node.is_object()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it.key() == "properties" && it->is_object())
        for (auto p = it->begin(); p != it->end(); ++p) keys.insert(p.key());
      collect_schema_keys(*it, keys);
    }
  } else if (node.is_array()) {
    for (const auto& item : node) collect_schema_keys(item, keys);
  }
}

// Every key the loader asks JsonFields for: the string literal passed to a getter, array() or list<T>().
std::set<std::string> loader_keys() {
  std::string source;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(POLYVIEW_SOURCE_DIR) + "/lib/scene"))
    if (entry.path().filename().string().rfind("load_", 0) == 0) source += read_text(entry.path().string());
  const std::regex getter(
      R"re(\.(number|integer|boolean|string|choice|vec2|vec3|vec4|has|get|optional_object|array|list<[\w:]+>|list_values<[\w:]+>)\(\s*"([^"]+)")re");
  const std::regex list(
      R"re((?:read_points|read_view_at|find_id|read_input_file|read_rotation|read_cameras)\(\w+, "([^"]+)")re");
  std::set<std::string> keys;
  for (auto it = std::sregex_iterator(source.begin(), source.end(), getter); it != std::sregex_iterator(); ++it)
    keys.insert((*it)[2]);
  for (auto it = std::sregex_iterator(source.begin(), source.end(), list); it != std::sregex_iterator(); ++it)
    keys.insert((*it)[1]);
  return keys;
}

TEST(Schema, DocumentsExactlyTheKeysTheLoaderReads) {
  const auto schema = read_schema();
  std::set<std::string> documented;
  collect_schema_keys(schema, documented);
  const std::set<std::string> read = loader_keys();
  ASSERT_GT(read.size(), 20u) << "the getter pattern no longer matches load_scene.cpp";
  for (const std::string& key : read) EXPECT_TRUE(documented.count(key)) << "not in schema.json: " << key;
  for (const std::string& key : documented)
    EXPECT_TRUE(read.count(key)) << "schema.json key the loader ignores: " << key;
}

// Walks the schema as it applies to one instance: a node's keys are its "properties" merged with
// those of its "$ref" and of its allOf/anyOf/oneOf branches (not of if/then/else, which only forbid).
struct SchemaWalk {
  const json& schema;
  std::set<std::string> defs_seen;  // the $defs an instance object reached

  const json& def(const json& node) {
    const std::string ref = node.at("$ref").get<std::string>();
    const std::string prefix = "#/$defs/";
    EXPECT_EQ(ref.rfind(prefix, 0), 0u) << ref;
    defs_seen.insert(ref.substr(prefix.size()));
    return schema.at("$defs").at(ref.substr(prefix.size()));
  }
  // The subschema of key `key` of an object, or nullptr.
  const json* property(const json& node, const std::string& key) {
    if (node.contains("properties") && node["properties"].contains(key)) return &node["properties"][key];
    if (node.contains("$ref"))
      if (const json* p = property(def(node), key)) return p;
    for (const char* group : {"allOf", "anyOf", "oneOf"})
      if (node.contains(group))
        for (const json& branch : node[group])
          if (const json* p = property(branch, key)) return p;
    return nullptr;
  }
  void keys(const json& node, std::set<std::string>& out) {
    if (node.contains("properties"))
      for (auto it = node["properties"].begin(); it != node["properties"].end(); ++it) out.insert(it.key());
    if (node.contains("$ref")) keys(def(node), out);
    for (const char* group : {"allOf", "anyOf", "oneOf"})
      if (node.contains(group))
        for (const json& branch : node[group]) keys(branch, out);
  }
  const json* items(const json& node) {
    if (node.contains("items")) return &node["items"];
    return node.contains("$ref") ? items(def(node)) : nullptr;
  }
};

// True when the loader calls key `key` of the object at `pointer` unknown once it is set (to
// null, which every getter rejects for its own reason: a known key fails otherwise, or not at all).
bool loader_calls_unknown(const pv::SceneSource& base, const std::string& pointer, const std::string& key) {
  const std::string at = pv::json_pointer_append(pointer, key);
  try {
    const pv::SceneSource source = pv::with_overrides(base, {{at, nullptr, "the probe " + at}});
    pv::frame_scene(source, source.animation.start);
  } catch (const pv::InputError& e) {
    return e.where() == at && e.message().rfind("unknown key", 0) == 0;
  } catch (const std::exception&) {
  }
  return false;
}

// Probes every object of `document` (a valid scene) with every candidate key: the loader must
// accept exactly the keys its schema lists there.
void probe_objects(const pv::SceneSource& base, const json& node, const json& schema_node, const std::string& pointer,
                   SchemaWalk& walk, const std::set<std::string>& candidates) {
  if (node.is_object()) {
    std::set<std::string> documented;
    walk.keys(schema_node, documented);
    for (const std::string& key : candidates) {
      if (node.contains(key)) continue;
      const bool unknown = loader_calls_unknown(base, pointer, key);
      EXPECT_EQ(unknown, !documented.count(key))
          << base.file << ": " << pointer << "/" << key << ": the loader calls it " << (unknown ? "unknown" : "known")
          << " but the schema " << (documented.count(key) ? "lists" : "does not list") << " it there";
    }
    for (auto it = node.begin(); it != node.end(); ++it) {
      const json* child = walk.property(schema_node, it.key());
      ASSERT_NE(child, nullptr) << base.file << ": the schema has no " << pointer << "/" << it.key();
      if (it.key() != "value")  // a track key's value is any JSON
        probe_objects(base, *it, *child, pv::json_pointer_append(pointer, it.key()), walk, candidates);
    }
  } else if (node.is_array()) {
    const json* items = walk.items(schema_node);
    for (size_t i = 0; items && i < node.size(); ++i)
      probe_objects(base, node[i], *items, pointer + "/" + std::to_string(i), walk, candidates);
  }
}

// Valid scenes that between them hold every kind of object of the schema. Input paths name files
// of the source tree, which exist (the loader checks that; nothing is read). A clip widget's box,
// which has no falloff, is left to tests/schema, where an if/then on the type says so.
const char* const kProbeScenes[] = {
    R"({"$schema": "scenes/schema.json",
        "output": {"width": 32, "height": 24, "samples": 1, "background": [0, 0, 0, 1], "format": "exr",
                   "bit_depth": 16, "path": "out/probe.exr", "aovs": ["weights"]},
        "cameras": [{"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40, "near": 0.1, "far": 10,
                     "cop": [0, 0], "viewport": {"sx": 1}, "base": 0.1, "positional": {"radius": 2},
                     "directional": {"decay": 2}, "painted": {"attribute": "quality"}},
                    {"eye": [1, 0, 5], "painted": {"file": "tests/bad_inputs/scenes/good.json", "intensity": 1}}],
        "master": 0, "blend": "points", "lighting": "blended",
        "meshes": [{"procedural": "sphere", "color": [1, 1, 1], "subdivide": 0, "back_faces": "cull",
                    "transform": {"translate": [0, 0, 0], "rotate": {"axis": [0, 1, 0], "degrees": 10}, "scale": 1},
                    "subdivide_adaptive": {"tolerance": 1}},
                   {"file": "tests/bad_inputs/scenes/good.json",
                    "transform": {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}}],
        "lights": [{"type": "directional", "direction": [0, 1, 0], "color": [1, 1, 1], "intensity": 1}],
        "ambient": [0, 0, 0],
        "animation": {"start": 0, "end": 2,
                      "tracks": [{"target": "/ambient", "interpolation": "step", "keys": [{"frame": 0, "value": [0, 0, 0]}]}],
                      "orbits": [{"camera": "/cameras/0", "center": [0, 0, 0], "axis": [0, 1, 0], "degrees": 90}]}})",
    R"({"camera": {"eye": [0, 0, 5]},
        "widgets": [{"type": "unwrap", "id": "u", "sphere": {"center": [0, 0, 0], "r_in": 0.5, "r_out": 1},
                     "normal": [0, 0, 1], "destination": {"center": [0.5, 0], "scale": 1}, "parent": "", "chain": ""},
                    {"type": "unwrap", "id": "b", "box": {"center": [3, 0, 0], "size": [1, 1, 1],
                     "rotate": {"axis": [0, 1, 0], "degrees": 30}, "falloff": 0.1}, "destination": "auto"},
                    {"type": "fisheye", "id": "f", "sphere": {"center": [-3, 0, 0]}, "magnification": 2}],
        "meshes": [{"procedural": "box"}]})",
    R"({"panorama": {"keyframes": [{"eye": [0, 0, 5]}, {"eye": [1, 0, 5]}], "occlusion": true, "blend": "paper",
                     "r_out": 1, "r_in": 0.5, "destinations": [[0, 0], [0.5, 0]]},
        "meshes": [{"procedural": "box"}]})",
    R"({"panorama": {"path": {"cameras": [{"eye": [0, 0, 5]}, {"eye": [1, 0, 5]}], "samples": 3}},
        "meshes": [{"procedural": "box"}]})",
    R"({"output": {"width": 64, "height": 48},
        "augmented_panorama": {
          "panorama": "tests/bad_inputs/scenes/good.json", "projection": "cylindrical", "vfov": 60, "exposure": 0,
          "view": {"pan": 0, "tilt": 0, "fov_y": 50},
          "srfs": [{"id": "s", "view": {"pan": 0, "tilt": -30, "focal_px": 60, "width": 64, "height": 48},
                    "points": [[30, 30], [20, 20], [10, 30], [30, 10]], "solution": "left_handed"}],
          "placements": [{"object_movie": "scenes", "srf": "s", "position": [0, 0], "scale": 1, "yaw": 0,
                          "rotation": {"axis": [0, 0, 1]}, "base_z": 0, "views": "nearest",
                          "shadow": {"light": [0, 0, 1], "plane": "x-y", "opacity": 0.5, "softness": 0}}],
          "close_ups": [{"id": "c", "image": "tests/bad_inputs/scenes/good.json",
                         "image_points": [[0, 0], [10, 0], [10, 10], [0, 10]],
                         "view": {"pan": 0, "tilt": 0, "fov_y": 20, "width": 64, "height": 48},
                         "view_points": [[20, 20], [30, 20], [30, 30], [20, 30]]}],
          "hop": {"close_up": "c", "progress": 0.5}}})",
};

TEST(Schema, EveryObjectAcceptsExactlyItsSchemaKeys) {
  const json schema = read_schema();
  std::set<std::string> candidates = loader_keys();
  collect_schema_keys(schema, candidates);
  candidates.insert("not_a_key");
  SchemaWalk walk{schema, {}};
  for (size_t i = 0; i < std::size(kProbeScenes); ++i) {
    pv::SceneSource base{"probe scene " + std::to_string(i), POLYVIEW_SOURCE_DIR, json::parse(kProbeScenes[i]), {}, {}};
    try {
      base = pv::with_overrides(base, {});
      pv::frame_scene(base, base.animation.start);
    } catch (const std::exception& e) {
      FAIL() << base.file << " does not load: " << e.what();
    }
    probe_objects(base, base.document, schema, "", walk, candidates);
  }
  // Every object shape of the schema was probed (a new one needs a probe scene that has it).
  SchemaWalk shapes{schema, {}};
  for (auto it = schema["$defs"].begin(); it != schema["$defs"].end(); ++it) {
    std::set<std::string> keys;
    shapes.keys(*it, keys);
    EXPECT_TRUE(keys.empty() || walk.defs_seen.count(it.key())) << "no probe scene has a $defs/" << it.key();
  }
}

TEST(Schema, ShippedScenesLoad) {
  const pv::Scene demo = pv::load_scene(std::string(POLYVIEW_SOURCE_DIR) + "/scenes/demo.json");
  EXPECT_EQ(demo.meshes.size(), 4u);
  EXPECT_EQ(demo.output.path, "out/demo.png");
}

}  // namespace
