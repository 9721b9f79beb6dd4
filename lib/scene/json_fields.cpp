#include "scene/json_fields.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"
#include "core/json_depth.h"
#include "core/json_text_scan.h"
#include "core/resource_limits.h"
#include "scene/scene_hash.h"

namespace pv {
namespace {

std::string type_name(const Json& v) {
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  return "null";
}

// The byte offset of the first number (outside strings) too large for a double, or npos.
// nlohmann reports it ("number overflow parsing '1e400'") without a position.
size_t overflowing_number_at(const std::string& text) {
  return scan_outside_strings(text, [&](char c, size_t& i) {
    if (c != '-' && !(c >= '0' && c <= '9')) return false;
    const size_t end = std::min(text.find_first_not_of("+-0123456789.eE", i), text.size());
    if (std::isinf(std::strtod(text.substr(i, end - i).c_str(), nullptr))) return true;
    i = end - 1;
    return false;
  });
}

}  // namespace

std::string json_pointer_append(const std::string& pointer, std::string_view key) {
  std::string out = pointer + "/";
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

bool json_contains(const Json& document, const Json::json_pointer& pointer) {
  try {
    return document.contains(pointer);
  } catch (const Json::exception&) {  // out_of_range.404 for an empty array token (nlohmann 3.11)
    return false;
  }
}

Json read_json_file(const std::filesystem::path& path, const std::string& what) {
  const std::string file = path.string();
  require_regular_file(path, "the " + what);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  const long long limit = resource_limits().json_bytes;
  if (!ec && size > static_cast<std::uintmax_t>(limit))
    throw InputError(
        file, "",
        "the " + what + " has " + std::to_string(size) + " bytes, more than " + limit_text("json_bytes", limit));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(file, "",
                     std::string("cannot be opened (") + std::strerror(errno) + "); expected a readable " + what);
  std::stringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw InputError(file, "", "cannot be read; expected a readable " + what);
  return parse_json_text(text.str(), file, what);
}

Json parse_json_text(const std::string& text, const std::string& file, const std::string& what) {
  const long long limit = resource_limits().json_bytes;
  if (text.size() > static_cast<std::size_t>(limit))
    throw InputError(
        file, "",
        "the " + what + " has " + std::to_string(text.size()) + " bytes, more than " + limit_text("json_bytes", limit));
  if (const std::size_t at = json_too_deep_at(text); at != std::string::npos)
    throw InputError(file, json_error_location(text, at + 1),
                     "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels; expected at most " +
                         std::to_string(kMaxJsonDepth));
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    const std::string why = e.what();  // nlohmann says what it expected for most syntax errors
    throw InputError(
        file, json_error_location(text, e.byte),
        "invalid JSON: " + why + (why.find("expected") == std::string::npos ? "; expected valid JSON" : ""));
  } catch (const Json::exception& e) {  // a number that overflows a double, the only other throw
    const size_t at = overflowing_number_at(text);
    throw InputError(
        file, at == std::string::npos ? "" : json_error_location(text, at + 1),
        std::string("invalid JSON: ") + e.what() + "; expected a number within a double's range (1.8e308)");
  }
}

void check_path_text(const std::string& text, const std::string& file, const std::string& pointer) {
  const size_t at = find_control_character(text);
  if (at == std::string::npos) return;
  throw InputError(file, pointer,
                   "\"" + text + "\" has the control character " + escape_control_characters(text.substr(at, 1)) +
                       " at byte " + std::to_string(at) +
                       "; expected a path without control characters (U+0000-U+001F, U+007F)");
}

void require_finite(double value, const std::string& file, const std::string& pointer) {
  if (!std::isfinite(value)) throw InputError(file, pointer, "is not finite; expected a finite number");
}

JsonFields::JsonFields(const Json& value, std::string pointer, std::string file)
    : value_(value), pointer_(std::move(pointer)), file_(std::move(file)) {
  if (!value_.is_object())
    throw InputError(file_, pointer_.empty() ? "/" : pointer_, "is " + type_name(value_) + "; expected an object");
}

bool JsonFields::has(std::string_view key) { return get(key) != nullptr; }

const Json* JsonFields::get(std::string_view key) {
  known_.emplace(key);
  auto it = value_.find(std::string(key));
  return it == value_.end() ? nullptr : &*it;
}

namespace {

// "an array of 1 to 16 cameras", "an array of at least one view", "an array of one [x, y] per keyframe (3)".
std::string array_text(const ListSize& size) {
  const std::string what = " " + size.what;
  if (size.min == size.max) return "an array of " + size.what;
  if (size.min > 0 && size.max < SIZE_MAX)
    return "an array of " + std::to_string(size.min) + " to " + std::to_string(size.max) + what;
  if (size.min > 0) return "an array of at least " + (size.min == 1 ? std::string("one") : std::to_string(size.min)) + what;
  if (size.max < SIZE_MAX) return "an array of at most " + std::to_string(size.max) + what;
  return "an array of" + what;
}

}  // namespace

const Json* JsonFields::array(std::string_view key, const ListSize& size) {
  const Json* items = get(key);
  if (!items && size.min == 0) return nullptr;
  if (!items) fail(key, "is missing; expected " + array_text(size));
  if (!items->is_array()) fail(key, "is " + type_name(*items) + "; expected " + array_text(size));
  if (items->size() > size.max && size.min != size.max)
    fail(key, "has " + std::to_string(items->size()) + " " + size.what + "; expected at most " + std::to_string(size.max));
  if (items->size() < size.min || items->size() > size.max)
    fail(key, "has " + std::to_string(items->size()) + " entries; expected " + array_text(size));
  return items;
}

void JsonFields::fail(std::string_view key, const std::string& message) const {
  throw InputError(file_, pointer(key), message);
}

double JsonFields::number(std::string_view key, double fallback) {
  const Json* v = get(key);
  if (!v) return fallback;
  if (!v->is_number()) fail(key, "is " + type_name(*v) + "; expected a number");
  const double d = v->get<double>();
  require_finite(d, file_, pointer(key));
  return d;
}

int JsonFields::integer(std::string_view key, int fallback, int min, int max) {
  const Json* v = get(key);
  if (!v) return fallback;
  const double d = v->is_number() ? v->get<double>() : std::numeric_limits<double>::quiet_NaN();
  if (!v->is_number() || d != std::floor(d))
    fail(key, "is " + (v->is_number() ? v->dump() : type_name(*v)) + "; expected an integer");
  if (d < min || d > max)
    fail(key,
         "is " + v->dump() + "; expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return static_cast<int>(d);
}

bool JsonFields::boolean(std::string_view key, bool fallback) {
  const Json* v = get(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "is " + type_name(*v) + "; expected true or false");
  return v->get<bool>();
}

std::string JsonFields::string(std::string_view key, const std::string& fallback) {
  const Json* v = get(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "is " + type_name(*v) + "; expected a string");
  return v->get<std::string>();
}

std::string JsonFields::path(std::string_view key, const std::string& fallback) {
  std::string text = string(key, fallback);
  check_path_text(text, file_, pointer(key));
  return text;
}

std::string JsonFields::choice(std::string_view key, const std::string& fallback,
                               const std::vector<std::string>& names) {
  const std::string s = string(key, fallback);
  if (std::find(names.begin(), names.end(), s) != names.end()) return s;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : " | ") + n;
  const std::string near = nearest_name(s, names);
  fail(key, "is \"" + s + "\"; expected one of " + list + (near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
}

std::vector<double> JsonFields::numbers(std::string_view key, size_t count) {
  const Json& v = *get(key);
  if (!v.is_array() || v.size() != count)
    fail(key, "is " + (v.is_array() ? "an array of " + std::to_string(v.size()) : type_name(v)) +
                  "; expected an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (size_t i = 0; i < count; ++i) {
    const std::string at = json_pointer_append(pointer(key), std::to_string(i));
    if (!v[i].is_number()) throw InputError(file_, at, "is " + type_name(v[i]) + "; expected a number");
    out.push_back(v[i].get<double>());
    require_finite(out.back(), file_, at);
  }
  return out;
}

glm::vec2 JsonFields::vec2(std::string_view key, glm::vec2 fallback) {
  if (!has(key)) return fallback;
  const auto n = numbers(key, 2);
  return {n[0], n[1]};
}

glm::vec3 JsonFields::vec3(std::string_view key, glm::vec3 fallback) {
  if (!has(key)) return fallback;
  const auto n = numbers(key, 3);
  return {n[0], n[1], n[2]};
}

glm::vec4 JsonFields::vec4(std::string_view key, glm::vec4 fallback) {
  if (!has(key)) return fallback;
  const auto n = numbers(key, 4);
  return {n[0], n[1], n[2], n[3]};
}

void JsonFields::finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (known_.count(it.key())) continue;
    const std::vector<std::string> valid(known_.begin(), known_.end());
    const std::string near = nearest_name(it.key(), valid);
    std::string list;
    for (const std::string& k : valid) list += (list.empty() ? "" : ", ") + k;
    throw InputError(file_, pointer(it.key()),
                     // A near name says what was expected; the whole list only when none is near.
                     "unknown key; " + (near.empty() ? "expected one of " + list : "did you mean \"" + near + "\"?"));
  }
}

}  // namespace pv
