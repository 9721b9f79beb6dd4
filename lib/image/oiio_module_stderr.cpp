// Catching a decoder's own stderr lines while the image module reads (oiio_module_stderr.h).
#include "image/oiio_module_stderr.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <mutex>

namespace pv::oiio_module {
namespace {

std::mutex& redirect_mutex() {
  static std::mutex m;
  return m;
}

void write_all(int fd, const std::string& text) {
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

std::string read_from_start(int fd) {
  std::string text;
  if (::lseek(fd, 0, SEEK_SET) != 0) return text;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof(buffer))) > 0;) text.append(buffer, static_cast<size_t>(n));
  return text;
}

}  // namespace

std::string without_libpng_lines(const std::string& caught) {
  std::string out;
  for (size_t start = 0; start < caught.size();) {
    const size_t end = std::min(caught.find('\n', start), caught.size() - 1) + 1;
    const std::string line = caught.substr(start, end - start);
    if (line.rfind("libpng error: ", 0) != 0 && line.rfind("libpng warning: ", 0) != 0) out += line;
    start = end;
  }
  return out;
}

LibraryStderr::LibraryStderr() {
  redirect_mutex().lock();
  std::fflush(stderr);
  capture_ = ::memfd_create("polyview-library-stderr", MFD_CLOEXEC);
  saved_ = capture_ < 0 ? -1 : ::dup(2);
  if (saved_ < 0 || ::dup2(capture_, 2) < 0) {  // no capture: the library prints as it would
    if (saved_ >= 0) ::close(saved_);
    if (capture_ >= 0) ::close(capture_);
    saved_ = capture_ = -1;
  }
}

LibraryStderr::~LibraryStderr() {
  if (saved_ >= 0) {
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    std::string caught = read_from_start(capture_);
    ::close(capture_);
    if (failed_ || std::uncaught_exceptions() > exceptions_) caught = without_libpng_lines(caught);
    write_all(2, caught);
  }
  redirect_mutex().unlock();
}

}  // namespace pv::oiio_module
