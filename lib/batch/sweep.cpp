#include "batch/sweep.h"

#include "batch/sweep_names.h"
#include "core/error.h"

namespace pv {
namespace {

// Splits at commas outside brackets, braces and strings.
std::vector<std::string> split_top_level(const std::string& text) {
  std::vector<std::string> parts(1);
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\' && i + 1 < text.size()) {  // an escape: the backslash and the character it escapes
        parts.back() += c;
        parts.back() += text[++i];
        continue;
      }
      if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      parts.emplace_back();
      continue;
    }
    parts.back() += c;
  }
  return parts;
}

}  // namespace

Sweep parse_sweep(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError("", "--sweep", "\"" + text + "\" has no '='; expected /json/pointer=v1,v2,...");
  Sweep sweep;
  sweep.pointer = text.substr(0, eq);
  const std::vector<std::string> values = split_top_level(text.substr(eq + 1));
  for (const std::string& v : values) {
    if (v.empty())
      throw InputError("", "--sweep", "\"" + text + "\" has an empty value; expected /json/pointer=v1,v2,...");
    sweep.values.push_back(parse_override(sweep.pointer + "=" + v, "--sweep"));
  }
  const nlohmann::json::json_pointer pointer(sweep.pointer);  // parse_override checked it
  sweep.name = pointer.back();
  std::vector<nlohmann::json> parsed;
  for (const ValueOverride& v : sweep.values) parsed.push_back(v.value);
  sweep.value_names = sweep_value_names(parsed);
  return sweep;
}

const std::string& sweep_value_name(const Sweep& sweep, const nlohmann::json& value) {
  for (size_t i = 0; i < sweep.values.size(); ++i)
    if (sweep.values[i].value == value) return sweep.value_names[i];
  throw RuntimeFailure("sweep_value_name: " + value.dump() + " is not a value of the sweep of " + sweep.pointer);
}

std::vector<std::vector<ValueOverride>> sweep_combinations(const std::vector<Sweep>& sweeps) {
  std::vector<std::vector<ValueOverride>> combos(1);
  for (const Sweep& sweep : sweeps) {
    std::vector<std::vector<ValueOverride>> next;
    for (const auto& combo : combos)
      for (const ValueOverride& value : sweep.values) {
        next.push_back(combo);
        next.back().push_back(value);
      }
    combos = std::move(next);
  }
  return combos;
}

}  // namespace pv
