// polyview core: the one error type the library throws for bad input, and one for other failures.
// The library reports; only cli/ maps these to messages and exit codes (2 bad input, 1 other).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pv {

// Bad input (scene, mesh, image, option): permanent, exit code 2.
// what() is the full one-line diagnostic "FILE: WHERE: message" (format_diagnostic).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string where, std::string message);
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }  // JSON pointer, line, byte offset or element
  const std::string& message() const { return message_; }

 private:
  std::string file_, where_, message_;
};

// An error found deeper down, told with where it was reached from (pbrt-v4's Error(loc, ...)),
// the one way every reader adds context. Two forms:
// with_context(e, "mesh /meshes/0 of scene.json"): the error keeps its own file and place (they
// say what is wrong) and gains what pulled that file in, in parentheses after the message.
InputError with_context(const InputError& e, const std::string& context);
// with_context(e, FILE, WHERE): the error is told at FILE's WHERE (the field that holds the data
// it is about), its own place kept: a JSON pointer continues WHERE ("/view_points/2" ->
// WHERE/view_points/2); another place (a click "OX") follows the message in parentheses; an
// error of another file keeps its whole diagnostic ("view.png: header: ...") as the message.
InputError with_context(const InputError& e, const std::string& file, const std::string& where);

// A failure that is not the input's fault, exit code 1: the system's (no GL context, disk full:
// retryable) or the program's, a broken invariant (a caller's sizes that disagree: pbrt-v4's
// CHECK, where InputError is its Error(loc, ...)).
// what() is `message` on one line (one_line): libraries' reasons come with line breaks.
class RuntimeFailure : public std::runtime_error {
 public:
  explicit RuntimeFailure(const std::string& message);
};

// "FILE: WHERE: message", leaving out empty parts, on one line: control characters in any part
// (a path may hold a newline or, from JSON, a NUL) are escaped (escape_control_characters).
std::string format_diagnostic(const std::string& file, const std::string& where, const std::string& message);

// True for U+0000-U+001F and U+007F, the characters no path or message should carry.
constexpr bool is_control_character(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }
// The index of the first control character in `text`, or std::string_view::npos.
std::size_t find_control_character(std::string_view text);
// `text` with each control character written as JSON writes it ("\n", "\t", "\u0000"), so that
// it prints on one line and says which character it was. Idempotent: nothing else changes.
std::string escape_control_characters(std::string_view text);
// A library's message (libpng, OpenImageIO, Assimp: often several lines, with a trailing break)
// as one line: each line trimmed, empty ones dropped, the rest joined by "; "; other control
// characters escaped.
std::string one_line(std::string_view text);

}  // namespace pv
