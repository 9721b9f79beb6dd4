// polyview core: writing a file (an image, a manifest, a record) so that
// readers see the old file or the whole new one, never a part: a new temporary
// ".NAME.tmpPID" beside it, synced, renamed.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace pv {

// Writes `bytes` to `path` atomically, creating the folder. `what` names the
// file in the RuntimeFailure thrown when it cannot be written (e.g. "the
// record", "the image"): every write is checked, so a full disk leaves the
// old file (or none) and no temporary. The temporary is always a new file
// (O_EXCL | O_NOFOLLOW: a file or link planted under its name is never opened,
// another name is tried), synced before the rename, and the folder after it.
void write_bytes_atomically(const std::filesystem::path& path, std::string_view bytes, const std::string& what);

// The same for a text file (a manifest, a record).
inline void write_text_atomically(const std::filesystem::path& path, const std::string& text, const std::string& what) {
  write_bytes_atomically(path, text, what);
}

// The process id in a temporary's name ".NAME.tmpPID" or ".NAME.tmpPID-N" when `file_name` is
// one for `target_name`, else -1 (for removing those a killed process left).
long temporary_owner(const std::string& file_name, const std::string& target_name);

}  // namespace pv
