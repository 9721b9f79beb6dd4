// polyview core: writing a file (an image, a manifest, a record) so that
// readers see the old file or the whole new one, never a part: a temporary
// ".NAME.tmpPID" beside it, renamed.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace pv {

// Writes `bytes` to `path` atomically, creating the folder. `what` names the
// file in the RuntimeFailure thrown when it cannot be written (e.g. "the
// record", "the image"): every write is checked, so a full disk leaves the
// old file (or none) and no temporary.
void write_bytes_atomically(const std::filesystem::path& path, std::string_view bytes, const std::string& what);

// The same for a text file (a manifest, a record).
inline void write_text_atomically(const std::filesystem::path& path, const std::string& text, const std::string& what) {
  write_bytes_atomically(path, text, what);
}

}  // namespace pv
