#include "core/json_depth.h"

#include "core/json_text_scan.h"

namespace pv {

std::size_t json_too_deep_at(std::string_view text, int max_depth) {
  int depth = 0;
  return scan_outside_strings(text, [&](char c, std::size_t&) {
    if (c == '[' || c == '{') return ++depth > max_depth;
    if (c == ']' || c == '}') --depth;  // unbalanced text is the parser's to report
    return false;
  });
}

}  // namespace pv
