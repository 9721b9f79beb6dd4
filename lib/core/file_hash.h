// polyview core: the sha256 of a file's bytes, for records (batch frames, the
// t-DBVM cache) that say what a file was made from and what it is.
#pragma once

#include <string>

namespace pv {

// Hex sha256 of a file's bytes; "" when it cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace pv
