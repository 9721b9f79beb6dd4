// polyview core: a walk over a JSON text's bytes outside its strings, for the checks made on the
// text itself before or after parsing (nesting depth, the number that overflowed a double).
#pragma once

#include <cstddef>
#include <string_view>

namespace pv {

// Calls visit(c, i) for each byte c = text[i] that is outside a string (string contents, escapes
// and quotes are skipped). visit may move i forward to skip a token, and returns true to stop:
// scan_outside_strings then returns that i; std::string_view::npos when visit never stops it.
template <typename Visit>
std::size_t scan_outside_strings(std::string_view text, Visit visit) {
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (visit(c, i)) {
      return i;
    }
  }
  return std::string_view::npos;
}

}  // namespace pv
