// polyview core: a bound on how deeply a JSON text nests, checked before it is parsed. The parser
// copes, but copying, dumping or destroying a value recurses once per level: 200,000 nested
// arrays in a scene file overflowed the stack in the copy (exit 139). No file polyview reads nests past a
// dozen levels.
#pragma once

#include <cstddef>
#include <string_view>

namespace pv {

inline constexpr int kMaxJsonDepth = 100;

// The byte offset of the first '[' or '{' (outside strings) that opens level max_depth + 1, or
// std::string_view::npos when the text nests no deeper than max_depth.
std::size_t json_too_deep_at(std::string_view text, int max_depth = kMaxJsonDepth);

}  // namespace pv
