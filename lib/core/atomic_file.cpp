// Atomic files: a temporary in the same folder (same file system), every write checked, then
// rename.
#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace pv {
namespace {

// Writes all of `bytes` to a new file; "" or the reason it could not (ENOSPC, EROFS, ...).
std::string write_new_file(const std::filesystem::path& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return std::strerror(errno);
  std::string error;
  for (size_t done = 0; done < bytes.size() && error.empty();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno != EINTR) error = std::strerror(errno);
    if (n > 0) done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0 && error.empty()) error = std::strerror(errno);
  return error;
}

}  // namespace

void write_bytes_atomically(const std::filesystem::path& path, std::string_view bytes, const std::string& what) {
  // ".NAME.tmpPID", as before (appended: GCC 12 warns falsely on "." + string).
  std::string tmp_name(1, '.');
  tmp_name.append(path.filename().string()).append(".tmp").append(std::to_string(::getpid()));
  const std::filesystem::path tmp = path.parent_path() / tmp_name;
  std::error_code ec;
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path(), ec);
  if (const std::string error = write_new_file(tmp, bytes); !error.empty()) {
    std::filesystem::remove(tmp, ec);
    throw RuntimeFailure("cannot write " + what + " " + path.string() + ": " + error);
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw RuntimeFailure("cannot write " + what + " " + path.string() + ": " + ec.message());
  }
}

}  // namespace pv
