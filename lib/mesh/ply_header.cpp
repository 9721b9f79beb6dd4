// Parsing a PLY header line by line, with every line bounded by the data so that a cut file ends in an error.

#include <algorithm>
#include <charconv>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "mesh/ply_format.h"

namespace pv::mesh_detail {

std::size_t ply_type_size(PlyType type) {
  switch (type) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::float64:
      return 8;
    default:
      return 4;
  }
}

namespace {

// Both the PLY 1.0 names and the sized ones (float32, uint8, ...) that many writers use.
bool parse_type(const std::string& name, PlyType& type) {
  std::optional<PlyType> t = enum_from_name<PlyType>(name);
  if (!t) t = enum_from_name<PlyType>(kPlySizedTypeNames, name);
  if (t) type = *t;
  return t.has_value();
}

struct HeaderLine {
  std::string text;
  int number = 0;
};

// The line starting at `pos`, without its "\n" or "\r\n"; false when the data ends before a line break.
bool next_line(const unsigned char* data, std::size_t size, std::size_t& pos, HeaderLine& line) {
  std::size_t end = pos;
  while (end < size && data[end] != '\n') ++end;
  if (end == size) return false;
  line.text.assign(reinterpret_cast<const char*>(data + pos), end - pos);
  if (!line.text.empty() && line.text.back() == '\r') line.text.pop_back();
  ++line.number;
  pos = end + 1;
  return true;
}

constexpr const char* kExpectedEnd = "; expected a header ending in end_header";

PlyProperty parse_property(std::istringstream& words, const std::string& file, const std::string& where) {
  PlyProperty p;
  std::string type;
  words >> type;
  if (type == "list") {
    std::string count_type, item_type;
    words >> count_type >> item_type;
    p.is_list = true;
    if (!parse_type(count_type, p.count_type) || !parse_type(item_type, p.type))
      throw InputError(
          file, where,
          "cannot read mesh: bad PLY list property types; expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
  } else if (!parse_type(type, p.type)) {
    throw InputError(file, where,
                     "cannot read mesh: unknown PLY property type '" + type +
                         "'; expected char, uchar, short, ushort, int, uint, float or double (or int8 .. float64)");
  }
  if (!(words >> p.name))
    throw InputError(file, where, "cannot read mesh: PLY property without a name; expected 'property TYPE NAME'");
  return p;
}

PlyEncoding parse_format(std::istringstream& words, const std::string& file, const std::string& where) {
  std::string encoding, version;
  words >> encoding >> version;
  if (version != "1.0")
    throw InputError(file, where, "cannot read mesh: unsupported PLY version '" + version + "'; expected 1.0");
  if (const std::optional<PlyEncoding> e = enum_from_name<PlyEncoding>(encoding)) return *e;
  throw InputError(file, where,
                   "cannot read mesh: unknown PLY format '" + encoding +
                       "'; expected ascii, binary_little_endian or binary_big_endian");
}

// Applies one header line (after "ply") to `header`; returns true at "end_header".
bool apply_line(const HeaderLine& line, PlyHeader& header, bool& have_format, const std::string& file) {
  const std::string where = "line " + std::to_string(line.number);
  std::istringstream words(line.text);
  std::string keyword;
  words >> keyword;
  if (keyword.empty() || keyword == "comment" || keyword == "obj_info") return false;
  if (keyword == "end_header") return true;
  if (keyword == "format") {
    header.encoding = parse_format(words, file, where);
    have_format = true;
  } else if (keyword == "element") {
    PlyElement e;
    std::string count;
    words >> e.name >> count;
    const auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), e.count);
    if (e.name.empty() || ec != std::errc() || end != count.data() + count.size())
      throw InputError(file, where, "cannot read mesh: bad PLY element line; expected 'element NAME COUNT'");
    header.elements.push_back(std::move(e));
  } else if (keyword == "property") {
    if (header.elements.empty())
      throw InputError(file, where,
                       "cannot read mesh: PLY property before any element; expected an element line first");
    header.elements.back().properties.push_back(parse_property(words, file, where));
  } else if (!header.elements.empty()) {
    throw InputError(file, where,
                     "cannot read mesh: unknown PLY header keyword '" + keyword +
                         "'; expected format, element, property, comment, obj_info or end_header");
  }  // else a stray line before the first element, taken as a comment (Blender 2.47 writes "Created by ...")
  return false;
}

}  // namespace

PlyHeader parse_ply_header(const unsigned char* data, std::size_t size, const std::string& file) {
  std::size_t pos = 0;
  HeaderLine line;
  if (!next_line(data, size, pos, line)) {
    // A cut inside the magic line itself: a prefix of "ply" is a truncated PLY file.
    const std::string start(reinterpret_cast<const char*>(data), std::min<std::size_t>(size, 3));
    if (std::string("ply").starts_with(start))
      throw InputError(file, "", "cannot read mesh: truncated PLY header" + std::string(kExpectedEnd));
  }
  if (line.text != "ply")
    throw InputError(file, "line 1", "cannot read mesh: not a PLY file (no 'ply' magic line); expected 'ply' first");
  PlyHeader header;
  bool have_format = false;
  while (true) {
    if (!next_line(data, size, pos, line))
      throw InputError(file, "", "cannot read mesh: truncated PLY header" + std::string(kExpectedEnd));
    if (apply_line(line, header, have_format, file)) break;
  }
  if (!have_format)
    throw InputError(file, "", "cannot read mesh: PLY header without a format line; expected e.g. 'format ascii 1.0'");
  header.body_offset = pos;
  return header;
}

}  // namespace pv::mesh_detail
