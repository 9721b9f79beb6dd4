// The per-process temporary folder the harnesses write their input to.

#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "fuzz_entry.h"

namespace pv::fuzz {

const std::filesystem::path& input_dir() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("polyview-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(input_dir(), ec);
    });
    return d;
  }();
  return dir;
}

std::filesystem::path write_input_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = input_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();  // the harness itself failed: not a finding about the reader
  return path;
}

}  // namespace pv::fuzz
