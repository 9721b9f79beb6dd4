// OFF files are checked whole before Assimp reads them. Assimp 5.2.5's OFF reader trusts what it
// reads: it allocated a header's vertex count before reading a vertex (invalid/OutOfMemory.off
// claims 353,535,235,358), crashed on NUL bytes in face lines, and read out of bounds on a face
// line with fewer indices than it declares (both found by fuzz_mesh, tests/fuzz/crashers/). So a
// file reaches it only when every line is what the format says, and a bad one is named by line.
#include <charconv>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "mesh/mesh_build.h"
#include "mesh/mesh_loaders.h"

namespace pv::mesh_detail {
namespace {

// The lines that hold tokens, one at a time, comments (# to the end of the line) removed. Tokens
// are views into the bytes: the check runs over every line of files of millions of lines, so it
// allocates nothing per line.
class TokenLines {
 public:
  explicit TokenLines(const std::vector<unsigned char>& bytes)
      : at_(reinterpret_cast<const char*>(bytes.data())), end_(at_ + bytes.size()) {}

  // The next line with tokens; false at the end of the file.
  bool next() {
    tokens.clear();
    while (tokens.empty() && at_ < end_) {
      ++number;
      const char* line_end = static_cast<const char*>(std::memchr(at_, '\n', static_cast<std::size_t>(end_ - at_)));
      if (!line_end) line_end = end_;
      const char* comment = static_cast<const char*>(std::memchr(at_, '#', static_cast<std::size_t>(line_end - at_)));
      const char* stop = comment ? comment : line_end;
      for (const char* p = at_; p < stop;) {
        while (p < stop && is_space(*p)) ++p;
        const char* q = p;
        while (q < stop && !is_space(*q)) ++q;
        if (q > p) tokens.emplace_back(p, static_cast<std::size_t>(q - p));
        p = q;
      }
      at_ = line_end + (line_end < end_ ? 1 : 0);
    }
    return !tokens.empty();
  }

  int number = 0;  // of the line just read, from 1
  std::vector<std::string_view> tokens;

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
  const char* at_;
  const char* end_;
};

bool is_number(std::string_view t) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return !t.empty() && ec == std::errc() && end == t.data() + t.size();
}

// "token", built by appending (GCC 12 warns falsely on "x" + std::string(view) + ...).
std::string quoted(std::string_view t) {
  std::string q = "\"";
  q.append(t);
  q += '"';
  return q;
}

// A whole number in [0, bound), else -1.
long long whole_number(std::string_view t, long long bound) {
  long long v = -1;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size() || v < 0 || v >= bound) return -1;
  return v;
}

// The keyword: [ST][C][N][4]OFF (Geomview's OFF spec), and the numbers each vertex line then
// holds: x y z (w with 4) [nx ny nz with N] [r g b a with C] [s t with ST]. nOFF, the
// n-dimensional form, is not something Assimp reads.
bool off_keyword(std::string_view t, int& numbers_per_vertex) {
  std::size_t at = 0;
  int numbers = 3;
  if (t.compare(at, 2, "ST") == 0) at += 2, numbers += 2;
  if (t.compare(at, 1, "C") == 0) at += 1, numbers += 4;
  if (t.compare(at, 1, "N") == 0) at += 1, numbers += 3;
  if (t.compare(at, 1, "4") == 0) at += 1, numbers += 1;
  if (t.compare(at, std::string::npos, "OFF") != 0) return false;
  numbers_per_vertex = numbers;
  return true;
}

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& why) {
  throw InputError(file, where, "cannot read mesh: " + why);
}

std::string line_at(const TokenLines& lines) { return "line " + std::to_string(lines.number); }

// The keyword and the counts (on the keyword's line or the next), checked against the file's size
// and the limits.
struct OffHeader {
  int numbers_per_vertex = 3;
  long long vertices = 0, faces = 0;
};

OffHeader read_header(TokenLines& lines, std::size_t file_bytes, const std::string& file) {
  OffHeader h;
  // The spec lets the keyword be left out, but Assimp then reads the first vertex as the counts.
  if (!off_keyword(lines.tokens[0], h.numbers_per_vertex))
    fail(file, line_at(lines),
         quoted(lines.tokens[0]) + " is not an OFF keyword Assimp reads; expected [ST][C][N][4]OFF first");
  std::vector<std::string_view> counts(lines.tokens.begin() + 1, lines.tokens.end());  // may follow on its line
  if (counts.empty()) {
    if (!lines.next())
      fail(file, line_at(lines), "no vertex and face counts after the keyword; expected \"VERTICES FACES EDGES\"");
    counts = lines.tokens;
  }
  const long long huge = 1LL << 60;
  // All three: Assimp reads past the line for a missing edge count.
  const bool three = counts.size() == 3;
  h.vertices = three ? whole_number(counts[0], huge) : -1;
  h.faces = three ? whole_number(counts[1], huge) : -1;
  if (h.vertices < 0 || h.faces < 0 || !three || whole_number(counts[2], huge) < 0)
    fail(file, line_at(lines), "expected the counts \"VERTICES FACES EDGES\" as whole numbers");
  // A vertex line takes at least 6 bytes ("0 0 0\n") and a face at least 4 ("1 0\n").
  if (static_cast<unsigned long long>(h.vertices) > file_bytes / 6 ||
      static_cast<unsigned long long>(h.faces) > file_bytes / 4)
    fail(file, "header",
         "OFF header declares " + std::to_string(h.vertices) + " vertices and " + std::to_string(h.faces) +
             " faces, more than the file's " + std::to_string(file_bytes) +
             " bytes can hold; expected the counts of the lines that follow");
  check_mesh_size(static_cast<std::size_t>(h.vertices), static_cast<std::size_t>(h.faces), file, "header");
  return h;
}

// One face line: 1 to 9 corners, each a vertex index, then perhaps a colour.
void check_face(const std::vector<std::string_view>& t, long long f, long long vertices, const std::string& file,
                const std::string& at) {
  // Assimp 5.2.5 silently drops faces of more than 9 corners (a decagon and a triangle load as one triangle).
  const long long corners = whole_number(t[0], 10);
  if (corners < 1)
    fail(file, at, "face " + std::to_string(f) + ": " + quoted(t[0]) + " corners; expected 1 to 9 (Assimp's limit)");
  if (t.size() < static_cast<std::size_t>(corners) + 1)
    fail(file, at,
         "face " + std::to_string(f) + ": " + std::to_string(corners) + " corners declared, " +
             std::to_string(t.size() - 1) + " given; expected as many indices as corners");
  for (long long c = 1; c <= corners; ++c)
    if (whole_number(t[c], vertices) < 0)
      fail(file, at,
           "face " + std::to_string(f) + ": " + quoted(t[c]) + " is not a vertex index from 0 to " +
               std::to_string(vertices - 1) + "; expected one");
  for (std::size_t c = corners + 1; c < t.size(); ++c)  // a colour may follow
    if (!is_number(t[c]))
      fail(file, at, "face " + std::to_string(f) + ": " + quoted(t[c]) + " is not a number; expected a colour value");
}

}  // namespace

void check_off_text(const std::vector<unsigned char>& bytes, const std::string& file) {
  for (std::size_t i = 0; i < bytes.size(); ++i)
    if (bytes[i] == 0) fail(file, "byte " + std::to_string(i), "a NUL byte in an OFF file; expected text");
  TokenLines lines(bytes);
  if (!lines.next()) return;  // Assimp's own message ("file is empty") says it
  const OffHeader h = read_header(lines, bytes.size(), file);
  long long read = 0;
  auto next_line = [&] {
    if (!lines.next())
      fail(file, line_at(lines),
           "the file ends after " + std::to_string(read) + " of its " + std::to_string(h.vertices) + " vertex and " +
               std::to_string(h.faces) + " face lines; expected all of them");
    ++read;
  };
  for (long long v = 0; v < h.vertices; ++v) {
    next_line();
    bool ok = lines.tokens.size() >= static_cast<std::size_t>(h.numbers_per_vertex);
    for (std::string_view t : lines.tokens) ok = ok && is_number(t);
    if (!ok)
      fail(file, line_at(lines),
           "vertex " + std::to_string(v) + ": expected " + std::to_string(h.numbers_per_vertex) + " or more numbers");
  }
  for (long long f = 0; f < h.faces; ++f) {
    next_line();
    check_face(lines.tokens, f, h.vertices, file, line_at(lines));
  }
}

}  // namespace pv::mesh_detail
