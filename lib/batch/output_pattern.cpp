#include "batch/output_pattern.h"

#include <charconv>
#include <filesystem>

#include "core/error.h"

namespace pv {
namespace {

std::string padded(int value, int width) {
  std::string number = std::to_string(value);
  if (static_cast<int>(number.size()) < width) number.insert(0, static_cast<size_t>(width) - number.size(), '0');
  return number;
}

size_t first_placeholder(const std::string& pattern) { return std::min(pattern.find('{'), pattern.find('#')); }

// The value of "{NAME}" or "{frame:0Nd}".
std::string placeholder_value(const std::string& name, const OutputNameValues& v, const std::string& pattern,
                              const std::string& option) {
  if (name == "frame") return std::to_string(v.frame);
  if (name.rfind("frame:", 0) == 0) {
    const std::string spec = name.substr(6);  // "04d"
    int width = 0;
    const bool ok =
        spec.size() >= 2 && spec.back() == 'd' &&
        std::from_chars(spec.data(), spec.data() + spec.size() - 1, width).ptr == spec.data() + spec.size() - 1 &&
        width >= 0 && width <= 12;
    if (!ok)
      throw InputError("", option,
                       "\"{" + name + "}\" in \"" + pattern + "\" is not a frame format; expected {frame:04d}");
    return padded(v.frame, width);
  }
  if (name == "name") return v.scene_name;
  if (name == "sweep") {
    std::string out;
    for (const auto& [key, value] : v.sweep) out += (out.empty() ? "" : "_") + key + "-" + value;
    return out.empty() ? "default" : out;
  }
  for (const auto& [key, value] : v.sweep)
    if (key == name) return value;
  std::string known = "{frame}, {frame:04d}, ####, {name}, {sweep}";
  for (const auto& entry : v.sweep) known += ", {" + entry.first + "}";
  throw InputError("", option,
                   "\"{" + name + "}\" in \"" + pattern + "\" is not a placeholder; expected one of " + known);
}

}  // namespace

std::string output_folder(const std::string& pattern) {
  const std::string prefix = pattern.substr(0, std::min(first_placeholder(pattern), pattern.size()));
  std::filesystem::path folder = std::filesystem::path(prefix).parent_path().lexically_normal();
  return folder.empty() ? "." : folder.string();
}

bool pattern_has_frame(const std::string& pattern) {
  return pattern.find('#') != std::string::npos || pattern.find("{frame") != std::string::npos;
}

std::string expand_output_pattern(const std::string& pattern, const OutputNameValues& v, const std::string& option) {
  std::string out;
  bool hashes_done = false;
  for (size_t i = 0; i < pattern.size();) {
    if (pattern[i] == '{') {
      const size_t close = pattern.find('}', i);
      if (close == std::string::npos)
        throw InputError("", option, "\"" + pattern + "\" has an unclosed '{'; expected {NAME}");
      out += placeholder_value(pattern.substr(i + 1, close - i - 1), v, pattern, option);
      i = close + 1;
    } else if (pattern[i] == '#' && !hashes_done) {  // the first run of '#': the zero-padded frame
      const size_t end = std::min(pattern.find_first_not_of('#', i), pattern.size());
      out += padded(v.frame, static_cast<int>(end - i));
      hashes_done = true;
      i = end;
    } else {
      out += pattern[i++];
    }
  }
  // A sweep value (any string a scene holds) becomes part of the name: a NUL would cut it short
  // where the file is opened, a newline split the list of files written.
  if (const size_t at = find_control_character(out); at != std::string::npos)
    throw InputError("", option,
                     "\"" + out + "\" (from \"" + pattern + "\") has the control character " +
                         escape_control_characters(out.substr(at, 1)) +
                         "; expected a name without control characters (U+0000-U+001F, U+007F)");
  // Step by step: ".." or an absolute value must not lead out of the folder the pattern names.
  const std::filesystem::path folder = std::filesystem::path(output_folder(pattern));
  const std::filesystem::path path = std::filesystem::path(out).lexically_normal();
  const std::filesystem::path relative = path.lexically_relative(folder);
  if (relative.empty() || *relative.begin() == ".." || relative.is_absolute() || relative == ".")
    throw InputError("", option,
                     "\"" + out + "\" (from \"" + pattern + "\") would be written outside the output folder \"" +
                         folder.string() + "\"; expected names inside it");
  return path.string();
}

}  // namespace pv
