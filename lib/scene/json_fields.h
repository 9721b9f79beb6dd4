// polyview scene: typed, located access to the fields of one JSON object. Every getter records
// its key; finish() rejects keys nobody asked for and suggests the nearest valid one.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/enum_names.h"    // the name tables choice<Enum>() reads
#include "core/nearest_name.h"  // nearest_name, for the unknown-key suggestions

namespace pv {

using Json = nlohmann::json;

// "/a/b" + key, escaping '~' and '/' as RFC 6901 asks.
std::string json_pointer_append(const std::string& pointer, std::string_view key);
// True when `pointer` names a value in `document`. A token that is no array index ("", "01",
// "x" under an array) names nothing, where nlohmann's contains() throws for some of them.
bool json_contains(const Json& document, const Json::json_pointer& pointer);

// How many entries an array may hold, and what they are called in messages.
struct ListSize {
  size_t min = 0;
  size_t max = SIZE_MAX;
  std::string what = "entries";  // plural ("exploratory cameras"); with min == max, the whole
                                 // description ("one [x, y] per keyframe (3)")
};

class JsonFields {
 public:
  // Throws InputError unless `value` is an object.
  JsonFields(const Json& value, std::string pointer, std::string file);

  bool has(std::string_view key);
  const Json* get(std::string_view key);  // nullptr when absent
  std::string pointer(std::string_view key) const { return json_pointer_append(pointer_, key); }
  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }

  // Typed getters: absent -> fallback; present with a wrong type or value -> InputError.
  double number(std::string_view key, double fallback);
  int integer(std::string_view key, int fallback, int min, int max);
  bool boolean(std::string_view key, bool fallback);
  std::string string(std::string_view key, const std::string& fallback);
  // A file or folder path: a string without control characters (check_path_text).
  std::string path(std::string_view key, const std::string& fallback);
  // One of `names`; the error lists them.
  std::string choice(std::string_view key, const std::string& fallback, const std::vector<std::string>& names);
  // One of an enum's names (its table, core/enum_names.h), as the enum; absent -> fallback.
  template <typename Enum, typename = std::enable_if_t<std::is_enum_v<Enum>>>
  Enum choice(std::string_view key, Enum fallback) {
    return choice_of<Enum>(key, enum_name(fallback));
  }
  // The same for a required key: absent is refused as "", listing the names.
  template <typename Enum, typename = std::enable_if_t<std::is_enum_v<Enum>>>
  Enum choice(std::string_view key) {
    return choice_of<Enum>(key, "");
  }
  glm::vec2 vec2(std::string_view key, glm::vec2 fallback);
  glm::vec3 vec3(std::string_view key, glm::vec3 fallback);
  glm::vec4 vec4(std::string_view key, glm::vec4 fallback);

  // The array at `key` read item by item: read(JsonFields&) with each item's fields (pointer
  // KEY/I). Absent -> empty when size.min is 0; absent, not an array, or a size outside
  // [size.min, size.max] -> InputError (array()).
  template <typename T, typename Read>
  std::vector<T> list(std::string_view key, Read read, const ListSize& size = {}) {
    return list_values<T>(
        key, [&](const Json& item, const std::string& at) {
          JsonFields fields(item, at, file_);
          return read(fields);
        },
        size);
  }
  // The same for arrays of other values: read(const Json& item, const std::string& pointer).
  template <typename T, typename Read>
  std::vector<T> list_values(std::string_view key, Read read, const ListSize& size = {}) {
    std::vector<T> out;
    const Json* items = array(key, size);
    if (!items) return out;
    for (size_t i = 0; i < items->size(); ++i)
      out.push_back(read((*items)[i], json_pointer_append(pointer(key), std::to_string(i))));
    return out;
  }
  // The array at `key` with its size checked (nullptr when absent and size.min is 0).
  const Json* array(std::string_view key, const ListSize& size);

  // Calls read(JsonFields&) with the fields of the object at `key`, when present (else nothing).
  template <typename Read>
  void optional_object(std::string_view key, Read read) {
    if (const Json* v = get(key)) {
      JsonFields fields(*v, pointer(key), file_);
      read(fields);
    }
  }

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // Rejects the first key no getter asked for.
  void finish() const;

 private:
  std::vector<double> numbers(std::string_view key, size_t count);
  template <typename Enum>
  Enum choice_of(std::string_view key, const std::string& fallback) {
    const std::vector<std::string> names = enum_name_list<Enum>();
    const std::string name = choice(key, fallback, names);
    return static_cast<Enum>(std::find(names.begin(), names.end(), name) - names.begin());
  }
  const Json& value_;
  std::string pointer_, file_;
  std::set<std::string, std::less<>> known_;
};

// Reads and parses a JSON file. Throws InputError naming the file: "`what` not found", or
// "invalid JSON" with the line and column of a syntax error. `what` says what the file is ("scene file").
Json read_json_file(const std::filesystem::path& path, const std::string& what);
// The same for JSON text held in memory (a scene handed to the Python module as a string or a
// dict): the json_bytes limit, the depth limit and syntax errors located in `file`'s terms.
Json parse_json_text(const std::string& text, const std::string& file, const std::string& what);

// Throws InputError(file, pointer) when `text`, a path, holds a control character (U+0000-U+001F,
// U+007F): a NUL cuts the path short where the file is opened, past every check of its text
// ("victim.txt\u0000.png" passed the .png check and wrote victim.txt); a newline splits messages
// and the list of files written. Every path a scene, an override, a sweep or a manifest gives is
// read through JsonFields::path, which calls this.
void check_path_text(const std::string& text, const std::string& file, const std::string& pointer);

// Checks a number read from JSON is finite (JSON cannot say NaN, but overrides and big exponents can).
void require_finite(double value, const std::string& file, const std::string& pointer);

}  // namespace pv
