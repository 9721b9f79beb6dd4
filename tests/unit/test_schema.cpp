// scenes/schema.json documents the scene format: every key the loader reads is in the schema,
// every key of the schema is one the loader reads, and the shipped scenes load.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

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

// Every key the loader asks JsonFields for: the string literal passed to a getter or read_list.
std::set<std::string> loader_keys() {
  std::string source;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(POLYVIEW_SOURCE_DIR) + "/lib/scene"))
    if (entry.path().filename().string().rfind("load_", 0) == 0) source += read_text(entry.path().string());
  const std::regex getter(
      R"re(\.(number|integer|boolean|string|choice|vec2|vec3|vec4|has|get|optional_object)\("([^"]+)")re");
  const std::regex list(
      R"re((?:read_list<\w+>|read_points|read_view_at|find_id|read_input_file|read_rotation)\(\w+, "([^"]+)")re");
  std::set<std::string> keys;
  for (auto it = std::sregex_iterator(source.begin(), source.end(), getter); it != std::sregex_iterator(); ++it)
    keys.insert((*it)[2]);
  for (auto it = std::sregex_iterator(source.begin(), source.end(), list); it != std::sregex_iterator(); ++it)
    keys.insert((*it)[1]);
  return keys;
}

TEST(Schema, DocumentsExactlyTheKeysTheLoaderReads) {
  const auto schema = nlohmann::json::parse(read_text(std::string(POLYVIEW_SOURCE_DIR) + "/scenes/schema.json"));
  std::set<std::string> documented;
  collect_schema_keys(schema, documented);
  const std::set<std::string> read = loader_keys();
  ASSERT_GT(read.size(), 20u) << "the getter pattern no longer matches load_scene.cpp";
  for (const std::string& key : read) EXPECT_TRUE(documented.count(key)) << "not in schema.json: " << key;
  for (const std::string& key : documented)
    EXPECT_TRUE(read.count(key)) << "schema.json key the loader ignores: " << key;
}

TEST(Schema, ShippedScenesLoad) {
  const pv::Scene demo = pv::load_scene(std::string(POLYVIEW_SOURCE_DIR) + "/scenes/demo.json");
  EXPECT_EQ(demo.meshes.size(), 4u);
  EXPECT_EQ(demo.output.path, "out/demo.png");
}

}  // namespace
