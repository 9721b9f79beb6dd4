// polyview mesh (internal): the PLY header as data, parsed by our own reader (see load_ply.cpp for why).
// Paul Bourke's PLY description: a text header of elements and typed properties, then an ASCII or binary body.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/enum_names.h"

namespace pv::mesh_detail {

// Each type has two names: PLY 1.0's (char, uchar, ...) and the sized ones many writers use.
enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };
inline constexpr const char* kPlyTypeNames[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double"};
inline constexpr const char* kPlySizedTypeNames[] = {"int8",  "uint8",  "int16",   "uint16",
                                                     "int32", "uint32", "float32", "float64"};
constexpr const auto& enum_names(PlyType) { return kPlyTypeNames; }

enum class PlyEncoding { ascii, binary_little_endian, binary_big_endian };
inline constexpr const char* kPlyEncodingNames[] = {"ascii", "binary_little_endian", "binary_big_endian"};
constexpr const auto& enum_names(PlyEncoding) { return kPlyEncodingNames; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;  // the value type; for a list, the item type
  bool is_list = false;
  PlyType count_type = PlyType::uint8;  // lists only
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // first byte after "end_header" and its line break
};

// Parses the header of `size` bytes at `data`; throws InputError naming the line that is wrong,
// or "truncated header" when "end_header" never comes.
PlyHeader parse_ply_header(const unsigned char* data, std::size_t size, const std::string& file);

std::size_t ply_type_size(PlyType type);

}  // namespace pv::mesh_detail
