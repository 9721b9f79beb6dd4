// polyview core: the one error type the library throws for bad input, and one for other failures.
// The library reports; only cli/ maps these to messages and exit codes (2 bad input, 1 other).
#pragma once

#include <stdexcept>
#include <string>

namespace pv {

// Bad input (scene, mesh, image, option): permanent, exit code 2.
// what() is the full one-line diagnostic "FILE: WHERE: message".
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string where, std::string message);
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }  // JSON pointer, line, byte offset or element
  const std::string& message() const { return message_; }

 private:
  std::string file_, where_, message_;
};

// A failure that is not the input's fault (no GL context, disk full): retryable, exit code 1.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "FILE: WHERE: message", leaving out empty parts.
std::string format_diagnostic(const std::string& file, const std::string& where, const std::string& message);

}  // namespace pv
