// Atomic text files: a temporary in the same folder (same file system), then
// rename.
#include "core/atomic_file.h"

#include <unistd.h>

#include <fstream>

#include "core/error.h"

namespace pv {

void write_text_atomically(const std::filesystem::path& path, const std::string& text, const std::string& what) {
  // ".NAME.tmpPID", as the image writer names its temporaries (appended: GCC 12
  // warns falsely on "." + string).
  std::string tmp_name(1, '.');
  tmp_name.append(path.filename().string()).append(".tmp").append(std::to_string(::getpid()));
  const std::filesystem::path tmp = path.parent_path() / tmp_name;
  std::error_code ec;
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path(), ec);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      throw RuntimeFailure("cannot write " + what + " " + path.string() + " (disk full or read-only?)");
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw RuntimeFailure("cannot write " + what + " " + path.string() + ": " + ec.message());
  }
}

}  // namespace pv
