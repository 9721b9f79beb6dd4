#include "core/error.h"

namespace pv {

std::string format_diagnostic(const std::string& file, const std::string& where, const std::string& message) {
  std::string out;
  if (!file.empty()) out += file + ": ";
  if (!where.empty()) out += where + ": ";
  return out + message;
}

InputError::InputError(std::string file, std::string where, std::string message)
    : std::runtime_error(format_diagnostic(file, where, message)),
      file_(std::move(file)),
      where_(std::move(where)),
      message_(std::move(message)) {}

}  // namespace pv
