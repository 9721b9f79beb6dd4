// polyview core: writing a small text file (a manifest, a record) so that
// readers see the old file or the whole new one, never a part: a temporary
// ".NAME.tmpPID" beside it, renamed.
#pragma once

#include <filesystem>
#include <string>

namespace pv {

// Writes `text` to `path` atomically, creating the folder. `what` names the
// file in the RuntimeFailure thrown when it cannot be written (e.g. "the
// record"); no temporary is left.
void write_text_atomically(const std::filesystem::path& path, const std::string& text, const std::string& what);

}  // namespace pv
