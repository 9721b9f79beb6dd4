// Atomic files: a new temporary in the same folder (same file system), every write checked,
// synced, then renamed, and the folder synced.
#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace pv {
namespace {

// How many names a temporary tries before giving up: each clash is a file someone else made.
constexpr int kTemporaryNames = 100;

std::string temporary_name(const std::filesystem::path& path, int attempt) {
  // ".NAME.tmpPID", then ".NAME.tmpPID-1", ... (appended: GCC 12 warns falsely on "." + string).
  std::string name(1, '.');
  name.append(path.filename().string()).append(".tmp").append(std::to_string(::getpid()));
  if (attempt > 0) name.append("-").append(std::to_string(attempt));
  return name;
}

// Creates a temporary that did not exist: O_EXCL refuses an existing file and, with O_CREAT, a
// symbolic link (dangling or not), so a link planted under the name cannot redirect the write.
int create_temporary(const std::filesystem::path& path, std::filesystem::path& tmp, std::string& error) {
  for (int attempt = 0; attempt < kTemporaryNames; ++attempt) {
    tmp = path.parent_path() / temporary_name(path, attempt);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0) return fd;
    if (errno != EEXIST) {
      error = std::strerror(errno);
      return -1;
    }
  }
  error = std::to_string(kTemporaryNames) + " temporary names beside it are taken";
  return -1;
}

// Writes all of `bytes` to `fd` and syncs it; "" or the reason it could not (ENOSPC, EIO, ...).
std::string write_and_sync(int fd, std::string_view bytes) {
  std::string error;
  for (size_t done = 0; done < bytes.size() && error.empty();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno != EINTR) error = std::strerror(errno);
    if (n > 0) done += static_cast<size_t>(n);
  }
  if (error.empty() && ::fsync(fd) != 0) error = std::strerror(errno);
  if (::close(fd) != 0 && error.empty()) error = std::strerror(errno);
  return error;
}

// The rename is durable once the folder's entry is on disk; "" or why not.
std::string sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  std::string error;
  if (::fsync(fd) != 0 && errno != EINVAL) error = std::strerror(errno);  // EINVAL: no sync for this folder
  ::close(fd);
  return error;
}

}  // namespace

void write_bytes_atomically(const std::filesystem::path& path, std::string_view bytes, const std::string& what) {
  const auto failure = [&](const std::string& why) {
    return RuntimeFailure("cannot write " + what + " " + path.string() + ": " + why);
  };
  std::error_code ec;
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path(), ec);
  std::filesystem::path tmp;
  std::string error;
  const int fd = create_temporary(path, tmp, error);
  if (fd < 0) throw failure(error);
  if (error = write_and_sync(fd, bytes); !error.empty()) {
    std::filesystem::remove(tmp, ec);
    throw failure(error);
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    error = ec.message();
    std::filesystem::remove(tmp, ec);
    throw failure(error);
  }
  if (error = sync_folder(path.parent_path()); !error.empty()) throw failure("the folder cannot be synced: " + error);
}

long temporary_owner(const std::string& file_name, const std::string& target_name) {
  std::string prefix(1, '.');
  prefix.append(target_name).append(".tmp");
  if (file_name.compare(0, prefix.size(), prefix) != 0) return -1;
  std::string pid = file_name.substr(prefix.size());
  if (const size_t dash = pid.find('-'); dash != std::string::npos) {
    const std::string attempt = pid.substr(dash + 1);
    if (attempt.empty() || attempt.size() > 3 || attempt.find_first_not_of("0123456789") != std::string::npos)
      return -1;
    pid.resize(dash);
  }
  if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(pid);
}

}  // namespace pv
