// polyview image: what a decoder prints on stderr by itself while the module reads a file
// (libpng's "libpng error: ..." beside the error it gives OpenImageIO), caught so that a bad
// image is one line: polyview's message, which already holds the library's reason.
#pragma once

#include <exception>
#include <string>

namespace pv::oiio_module {

// While alive, file descriptor 2 goes to a memory file (reads are serialised: the descriptor is
// the process's). At the end it is restored and what was caught is written to it after all,
// less libpng's own lines when the read failed (an exception is leaving the scope, or
// read_failed() was called).
class LibraryStderr {
 public:
  LibraryStderr();
  ~LibraryStderr();
  LibraryStderr(const LibraryStderr&) = delete;
  LibraryStderr& operator=(const LibraryStderr&) = delete;
  void read_failed() { failed_ = true; }

 private:
  int saved_ = -1, capture_ = -1;
  int exceptions_ = std::uncaught_exceptions();
  bool failed_ = false;
};

// `caught` without the lines libpng printed itself ("libpng error: ", "libpng warning: ").
std::string without_libpng_lines(const std::string& caught);

}  // namespace pv::oiio_module
