// Input files: a regular file, or a message saying what the path names instead.
#include "core/input_file.h"

#include "core/error.h"

namespace pv {

std::string not_a_regular_file(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows links
  switch (status.type()) {
    case fs::file_type::regular:
      return "";
    case fs::file_type::directory:
      return "is a directory";
    case fs::file_type::fifo:
      return "is a FIFO";
    case fs::file_type::character:
      return "is a character device";
    case fs::file_type::block:
      return "is a block device";
    case fs::file_type::socket:
      return "is a socket";
    case fs::file_type::not_found:
      return fs::is_symlink(fs::symlink_status(path, ec)) ? "is a symbolic link to nothing" : "file not found";
    default:
      return "cannot be looked at (" + (ec ? ec.message() : std::string("unknown file type")) + ")";
  }
}

std::string regular_file_problem(const std::filesystem::path& path) {
  const std::string why = not_a_regular_file(path);
  if (why.empty()) return "";
  return why == "file not found" ? why + ": " + path.string() : path.string() + " " + why;
}

void require_regular_file(const std::filesystem::path& path, const std::string& what) {
  if (const std::string why = not_a_regular_file(path); !why.empty())
    throw InputError(path.string(), "", why + "; expected a regular file (" + what + ")");
}

}  // namespace pv
