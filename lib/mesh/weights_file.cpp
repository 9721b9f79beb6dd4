// Reading a weights file: a bounded read, then a tokenizer that counts lines for its diagnostics.

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/input_file.h"
#include "mesh/weights_file.h"

namespace pv {

namespace {

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The whole file, refused before reading when larger than the bound for `expected_count` values.
std::string read_bounded(const std::filesystem::path& path, std::size_t expected_count, const std::string& file) {
  require_regular_file(path, "a weights file");
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(file, "", "cannot read weights: " + ec.message() + "; expected a readable file");
  const std::size_t per_value_cap =
      (std::numeric_limits<std::size_t>::max() - kWeightsFileSlackBytes) / kWeightsFileBytesPerValue;
  const std::size_t limit = expected_count > per_value_cap
                                ? std::numeric_limits<std::size_t>::max()
                                : expected_count * kWeightsFileBytesPerValue + kWeightsFileSlackBytes;
  if (size > limit)
    throw InputError(file, "",
                     "weights file too large: " + std::to_string(size) + " bytes for " +
                         plural(expected_count, "value", "values") + " (at most " + std::to_string(limit) +
                         " bytes: " + std::to_string(kWeightsFileBytesPerValue) + " per value + 1 MiB)");
  // fopen rather than ifstream: errno gives the reason (permission denied, ...).
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f)
    throw InputError(file, "",
                     std::string("cannot read weights: ") + std::strerror(errno) + "; expected a readable file");
  std::string text(static_cast<std::size_t>(size), '\0');
  if (size > 0 && std::fread(text.data(), 1, text.size(), f.get()) != text.size())
    throw InputError(file, "", "cannot read weights: read error; expected a readable file");
  return text;
}

bool is_separator(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' || c == ',';
}

// One token as a float; parsed as double so that NaN, infinity and float overflow each get their
// own message rather than from_chars' bare "out of range".
float parse_value(std::string_view token, int line, const std::string& file) {
  const std::string where = "line " + std::to_string(line);
  std::string shown(1, '\'');  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "'" + std::string
  shown.append(token.substr(0, 40)).append(token.size() > 40 ? "...'" : "'");
  const std::string_view digits = token.substr(token[0] == '+' ? 1 : 0);  // from_chars takes no leading '+'
  double v = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc::result_out_of_range)
    throw InputError(file, where, "weight out of range: " + shown + "; expected a float");
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
    throw InputError(file, where, "not a number: " + shown + "; expected one weight per vertex");
  if (!std::isfinite(v))
    throw InputError(file, where, "weight is NaN or infinite: " + shown + "; expected a finite weight");
  if (std::fabs(v) > std::numeric_limits<float>::max())
    throw InputError(file, where, "weight out of float range: " + shown + "; expected a float");
  return static_cast<float>(v);
}

}  // namespace

std::vector<float> load_weights_file(const std::filesystem::path& path, std::size_t expected_count) {
  const std::string file = path.string();
  const std::string text = read_bounded(path, expected_count, file);
  std::string_view rest(text);
  if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);  // a UTF-8 byte order mark, as some editors write
  std::vector<float> values;
  values.reserve(std::min(expected_count, text.size() / 2 + 1));  // a value takes two bytes at least
  int line = 1;
  for (std::size_t i = 0; i < rest.size();) {
    const char c = rest[i];
    if (c == '#') {  // a comment runs to the end of its line
      while (i < rest.size() && rest[i] != '\n') ++i;
    } else if (is_separator(c)) {
      line += c == '\n';
      ++i;
    } else {
      std::size_t end = i;
      while (end < rest.size() && !is_separator(rest[end]) && rest[end] != '#') ++end;
      values.push_back(parse_value(rest.substr(i, end - i), line, file));
      i = end;
    }
  }
  if (values.size() != expected_count)
    throw InputError(file, "",
                     "has " + plural(values.size(), "value", "values") + "; the meshes have " +
                         plural(expected_count, "vertex", "vertices") + " (one value per vertex)");
  return values;
}

}  // namespace pv
