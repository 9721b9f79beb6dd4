// polyview scene: small helpers on the scene's text: a stable hash for metadata and records, and
// "line L, column C" for JSON syntax errors.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace pv {

// 16 hex digits (FNV-1a 64) of the document's canonical dump (keys sorted), so formatting and key
// order do not change it.
std::string scene_hash(const nlohmann::json& document);

// "line L, column C" of a 1-based byte offset in `text`.
std::string json_error_location(const std::string& text, size_t byte);

}  // namespace pv
