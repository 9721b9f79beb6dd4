// Locating the line of a bad text mesh (OBJ, ASCII STL) after Assimp has refused it, or left
// an index out of range: Assimp's messages do not say where.
#include <cstdlib>
#include <sstream>
#include <string>

#include "mesh/mesh_loaders.h"

namespace pv::mesh_detail {
namespace {

bool is_number(const std::string& token) {
  char* end = nullptr;
  std::strtod(token.c_str(), &end);
  return !token.empty() && *end == '\0';
}

// The first n tokens after the keyword are numbers.
bool numbers_follow(std::istringstream& words, int n) {
  std::string token;
  for (int i = 0; i < n; ++i)
    if (!(words >> token) || !is_number(token)) return false;
  return true;
}

// An OBJ face corner "v", "v/t", "v//n", "v/t/n": v is 1..count or -1..-count.
bool good_obj_corner(const std::string& corner, long count) {
  char* end = nullptr;
  const long v = std::strtol(corner.c_str(), &end, 10);
  return end != corner.c_str() && (*end == '\0' || *end == '/') && v != 0 && v >= -count && v <= count;
}

}  // namespace

std::string locate_text_mesh_problem(const std::vector<unsigned char>& bytes, const std::string& extension) {
  const std::string text(bytes.begin(), bytes.end());
  if (extension == "stl" && text.rfind("solid", 0) != 0) return "";  // binary STL has no lines
  long vertices = 0;  // OBJ: every "v" line of the file (Assimp checks indices against them all)
  if (extension == "obj") {
    std::istringstream all(text);
    for (std::string line; std::getline(all, line);) vertices += line.rfind("v ", 0) == 0;
  }
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    bool ok = true;
    if (extension == "obj" && keyword == "v") ok = numbers_follow(words, 3);
    if (extension == "obj" && keyword == "f")
      for (std::string corner; ok && words >> corner;) ok = good_obj_corner(corner, vertices);
    if (extension == "stl" && keyword == "vertex") ok = numbers_follow(words, 3);
    if (!ok) return "line " + std::to_string(number);
  }
  return "";
}

}  // namespace pv::mesh_detail
