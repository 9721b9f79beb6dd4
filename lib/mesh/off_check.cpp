// OFF files are checked whole before Assimp reads them. Assimp 5.2.5's OFF reader trusts what it
// reads: it allocated a header's vertex count before reading a vertex (invalid/OutOfMemory.off
// claims 353,535,235,358), crashed on NUL bytes in face lines, and read out of bounds on a face
// line with fewer indices than it declares (both found by fuzz_mesh, tests/fuzz/crashers/). So a
// file reaches it only when every line is what the format says, and a bad one is named by line.
#include <cstdlib>
#include <string>
#include <vector>

#include "core/error.h"
#include "mesh/mesh_build.h"
#include "mesh/mesh_loaders.h"

namespace pv::mesh_detail {
namespace {

struct Line {
  int number = 0;
  std::vector<std::string> tokens;
};

// The lines that hold tokens, comments (# to the end of the line) removed.
std::vector<Line> token_lines(const std::vector<unsigned char>& bytes) {
  std::vector<Line> lines;
  Line line{1, {}};
  std::string token;
  bool comment = false;
  auto end_token = [&] {
    if (!token.empty()) line.tokens.push_back(std::move(token));
    token.clear();
  };
  for (unsigned char c : bytes) {
    if (c == '\n') {
      end_token();
      if (!line.tokens.empty()) lines.push_back(std::move(line));
      line = Line{line.number + 1, {}};
      comment = false;
    } else if (comment) {
    } else if (c == '#') {
      end_token();
      comment = true;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      end_token();
    } else {
      token.push_back(static_cast<char>(c));
    }
  }
  end_token();
  if (!line.tokens.empty()) lines.push_back(std::move(line));
  return lines;
}

bool is_number(const std::string& t) {
  char* end = nullptr;
  std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

// A whole number in [0, bound), else -1.
long long whole_number(const std::string& t, long long bound) {
  if (t.empty() || t.size() > 18 || t.find_first_not_of("0123456789") != std::string::npos) return -1;
  const long long v = std::stoll(t);
  return v < bound ? v : -1;
}

// The keyword: [ST][C][N][4]OFF (Geomview's OFF spec), and the numbers each vertex line then
// holds: x y z (w with 4) [nx ny nz with N] [r g b a with C] [s t with ST]. nOFF, the
// n-dimensional form, is not something Assimp reads.
bool off_keyword(const std::string& t, int& numbers_per_vertex) {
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

}  // namespace

void check_off_text(const std::vector<unsigned char>& bytes, const std::string& file) {
  auto fail = [&](const std::string& where, const std::string& why) -> void {
    throw InputError(file, where, "cannot read mesh: " + why);
  };
  for (std::size_t i = 0; i < bytes.size(); ++i)
    if (bytes[i] == 0) fail("byte " + std::to_string(i), "a NUL byte in an OFF file; expected text");
  const std::vector<Line> lines = token_lines(bytes);
  if (lines.empty()) return;  // Assimp's own message ("file is empty") says it
  std::size_t next = 0;
  std::vector<std::string> counts = lines[0].tokens;
  int numbers_per_vertex = 3;
  // The spec lets the keyword be left out, but Assimp then reads the first vertex as the counts.
  if (!off_keyword(counts[0], numbers_per_vertex))
    fail("line " + std::to_string(lines[0].number),
         "\"" + counts[0] + "\" is not an OFF keyword Assimp reads; expected [ST][C][N][4]OFF first");
  counts.erase(counts.begin());  // the counts may follow the keyword on its line
  if (counts.empty()) ++next;
  if (counts.empty()) {
    if (next >= lines.size()) fail("line " + std::to_string(lines[0].number), "no vertex and face counts after the keyword");
    counts = lines[next].tokens;
  }
  const std::string counts_at = "line " + std::to_string(lines[next].number);
  ++next;
  const long long huge = 1LL << 60;
  // All three: Assimp reads past the line for a missing edge count.
  const bool three = counts.size() == 3;
  const long long vertices = three ? whole_number(counts[0], huge) : -1;
  const long long faces = three ? whole_number(counts[1], huge) : -1;
  if (vertices < 0 || faces < 0 || !three || whole_number(counts[2], huge) < 0)
    fail(counts_at, "expected the counts \"VERTICES FACES EDGES\" as whole numbers");
  // A vertex line takes at least 6 bytes ("0 0 0\n") and a face at least 4 ("1 0\n").
  if (static_cast<unsigned long long>(vertices) > bytes.size() / 6 || static_cast<unsigned long long>(faces) > bytes.size() / 4)
    fail("header", "OFF header declares " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
                       " faces, more than the file's " + std::to_string(bytes.size()) + " bytes can hold");
  check_mesh_size(static_cast<std::size_t>(vertices), static_cast<std::size_t>(faces), file, "header");
  const std::size_t first = next;
  auto next_line = [&]() -> const Line& {
    if (next >= lines.size())
      fail("line " + std::to_string(lines.back().number),
           "the file ends after " + std::to_string(next - first) + " of its " + std::to_string(vertices) +
               " vertex and " + std::to_string(faces) + " face lines");
    return lines[next++];
  };
  for (long long v = 0; v < vertices; ++v) {
    const Line& l = next_line();
    bool ok = l.tokens.size() >= static_cast<std::size_t>(numbers_per_vertex);
    for (const std::string& t : l.tokens) ok = ok && is_number(t);
    if (!ok)
      fail("line " + std::to_string(l.number),
           "vertex " + std::to_string(v) + ": expected " + std::to_string(numbers_per_vertex) + " or more numbers");
  }
  for (long long f = 0; f < faces; ++f) {
    const Line& l = next_line();
    const std::string where = "line " + std::to_string(l.number);
    // Assimp 5.2.5 drops faces of more than 9 corners (and mis-counts after them).
    const long long corners = whole_number(l.tokens[0], 10);
    if (corners < 1)
      fail(where, "face " + std::to_string(f) + ": \"" + l.tokens[0] + "\" corners; expected 1 to 9 (Assimp's limit)");
    if (l.tokens.size() < static_cast<std::size_t>(corners) + 1)
      fail(where, "face " + std::to_string(f) + ": " + std::to_string(corners) + " corners declared, " +
                      std::to_string(l.tokens.size() - 1) + " given");
    for (long long c = 1; c <= corners; ++c)
      if (whole_number(l.tokens[c], vertices) < 0)
        fail(where, "face " + std::to_string(f) + ": \"" + l.tokens[c] + "\" is not a vertex index from 0 to " +
                        std::to_string(vertices - 1));
    for (std::size_t c = corners + 1; c < l.tokens.size(); ++c)  // a colour may follow
      if (!is_number(l.tokens[c])) fail(where, "face " + std::to_string(f) + ": \"" + l.tokens[c] + "\" is not a number");
  }
}

}  // namespace pv::mesh_detail
