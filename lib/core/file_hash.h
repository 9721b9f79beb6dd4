// polyview core: the sha256 of a file's bytes, for records (batch frames, the
// t-DBVM cache) that say what a file was made from and what it is.
#pragma once

#include <string>
#include <string_view>

namespace pv {

// Hex sha256 of a file's bytes; "" when it cannot be read.
std::string sha256_file(const std::string& path);

// Hex sha256 of `bytes` (a key made of several things, such as a cache folder's name).
std::string sha256_text(std::string_view bytes);

}  // namespace pv
