#include "core/error.h"

#include <algorithm>
#include <cstdio>

namespace pv {

std::size_t find_control_character(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i)
    if (is_control_character(text[i])) return i;
  return std::string_view::npos;
}

std::string escape_control_characters(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (!is_control_character(c)) {
      out += c;
      continue;
    }
    switch (c) {
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default: {
        char code[8];
        std::snprintf(code, sizeof(code), "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        out += code;
      }
    }
  }
  return out;
}

std::string one_line(std::string_view text) {
  std::string out;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find_first_of("\r\n"), text.size());
    std::string_view line = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) continue;
    line = line.substr(first, line.find_last_not_of(" \t") - first + 1);
    if (!out.empty()) out += "; ";
    out += line;
  }
  return escape_control_characters(out);
}

std::string format_diagnostic(const std::string& file, const std::string& where, const std::string& message) {
  std::string out;
  if (!file.empty()) out += escape_control_characters(file) + ": ";
  if (!where.empty()) out += escape_control_characters(where) + ": ";
  return out + escape_control_characters(message);
}

InputError::InputError(std::string file, std::string where, std::string message)
    : std::runtime_error(format_diagnostic(file, where, message)),
      file_(std::move(file)),
      where_(std::move(where)),
      message_(std::move(message)) {}

InputError with_context(const InputError& e, const std::string& context) {
  return InputError(e.file(), e.where(), e.message() + " (" + context + ")");
}

InputError with_context(const InputError& e, const std::string& file, const std::string& where) {
  if (!e.file().empty() && e.file() != file) return InputError(file, where, e.what());
  if (!e.where().empty() && e.where().front() == '/') return InputError(file, where + e.where(), e.message());
  return InputError(file, where, e.message() + (e.where().empty() ? "" : " (" + e.where() + ")"));
}

RuntimeFailure::RuntimeFailure(const std::string& message) : std::runtime_error(one_line(message)) {}

}  // namespace pv
