// PLY (ASCII, binary little- and big-endian) with our own strict reader rather than Assimp's.
// Why: Assimp 5.2's PLY loader hangs on a file cut inside the header and silently fills the
// missing rows of a file cut inside the body with stale values; here every value must be present.

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "mesh/mesh_build.h"
#include "mesh/mesh_loaders.h"
#include "mesh/ply_format.h"

namespace pv::mesh_detail {

namespace {

// Whitespace-separated numbers of an ASCII body; every value is read as a double (exact for
// the integer ranges PLY files use) and checked later where an integer is required.
class AsciiValues {
 public:
  AsciiValues(const unsigned char* begin, const unsigned char* end)
      : p_(reinterpret_cast<const char*>(begin)), end_(reinterpret_cast<const char*>(end)) {}
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
  // Returns false at the end of the data; throws std::invalid_argument on a token that is not a
  // number (read_rows turns it into an InputError naming the row).
  bool next(PlyType type, double& value) {
    while (p_ < end_ && is_space(*p_)) ++p_;
    if (p_ == end_) return false;
    const char* start = p_ + (*p_ == '+' ? 1 : 0);  // from_chars takes no leading '+'
    std::from_chars_result r = parse_fast(type, start, value);
    if (!whole_token(r)) r = std::from_chars(start, end_, value);
    if (!whole_token(r)) {
      const char* tok_end = p_;
      while (tok_end < end_ && !is_space(*tok_end) && tok_end - p_ < 20) ++tok_end;
      throw std::invalid_argument("not a number: '" + std::string(p_, tok_end) + "'");
    }
    p_ = r.ptr;
    return true;
  }

 private:
  // The parse for the declared type: integers (list lengths and vertex indices, most of a
  // mesh's tokens) parse several times faster as integers, and float32 values parse straight
  // to float, as the file's writer meant them (via double they could round twice). A token that
  // does not fit ("3.0" for an int) falls back to the double parse.
  std::from_chars_result parse_fast(PlyType type, const char* start, double& value) const {
    if (type == PlyType::float64) return {start, std::errc::invalid_argument};
    if (type == PlyType::float32) {
      float f = 0.0f;
      const auto result = std::from_chars(start, end_, f);
      value = f;
      return result;
    }
    int64_t i = 0;
    const auto result = std::from_chars(start, end_, i);
    value = static_cast<double>(i);
    return result;
  }
  bool whole_token(const std::from_chars_result& r) const {
    return r.ec == std::errc() && (r.ptr == end_ || is_space(*r.ptr));
  }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  const char* p_;
  const char* end_;
};

// Fixed-size values of a binary body in the file's byte order.
class BinaryValues {
 public:
  BinaryValues(const unsigned char* begin, const unsigned char* end, bool big_endian)
      : p_(begin), end_(end), swap_(big_endian != (std::endian::native == std::endian::big)) {}
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
  bool next(PlyType type, double& value) {
    const std::size_t n = ply_type_size(type);
    if (remaining() < n) return false;
    unsigned char b[8];
    std::memcpy(b, p_, n);
    p_ += n;
    if (swap_) std::reverse(b, b + n);
    value = to_double(type, b);
    return true;
  }

 private:
  template <class T>
  static double as(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  }
  static double to_double(PlyType type, const unsigned char* b) {
    switch (type) {
      case PlyType::int8:
        return as<int8_t>(b);
      case PlyType::uint8:
        return as<uint8_t>(b);
      case PlyType::int16:
        return as<int16_t>(b);
      case PlyType::uint16:
        return as<uint16_t>(b);
      case PlyType::int32:
        return as<int32_t>(b);
      case PlyType::uint32:
        return as<uint32_t>(b);
      case PlyType::float32:
        return as<float>(b);
      default:
        return as<double>(b);
    }
  }
  const unsigned char* p_;
  const unsigned char* end_;
  bool swap_;
};

// double to float without undefined behaviour: beyond float's range is infinity (caught later
// for positions; a scalar's user decides).
float to_float(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return v > kMax    ? std::numeric_limits<float>::infinity()
         : v < -kMax ? -std::numeric_limits<float>::infinity()
                     : static_cast<float>(v);
}

int find_property(const PlyElement& e, std::initializer_list<const char*> names, bool list) {
  for (std::size_t k = 0; k < e.properties.size(); ++k)
    for (const char* n : names)
      if (e.properties[k].name == n && e.properties[k].is_list == list) return static_cast<int>(k);
  return -1;
}

// Reads one element's rows. `on_scalar(row, k, v)` sees each scalar, `on_list(row, k, items)`
// each list; a missing or malformed value throws InputError naming the element and row.
template <class Values, class OnScalar, class OnList>
void read_rows(const PlyElement& e, Values& in, const std::string& file, OnScalar on_scalar, OnList on_list) {
  if (e.properties.empty()) return;
  const std::string where_base = "element " + e.name + " row ";
  std::vector<double> items;
  for (std::size_t row = 0; row < e.count; ++row) {
    auto fail = [&](const std::string& why) {
      throw InputError(file, where_base + std::to_string(row),
                       "cannot read mesh: " + why + "; expected the " + std::to_string(e.count) +
                           " rows of numbers the header declares");
    };
    try {
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& p = e.properties[k];
        double v = 0.0;
        if (!in.next(p.is_list ? p.count_type : p.type, v)) fail("PLY body truncated");
        if (!p.is_list) {
          on_scalar(row, k, v);
          continue;
        }
        if (!(v >= 0.0 && v == std::floor(v))) fail("bad PLY list length");
        if (v > static_cast<double>(in.remaining())) fail("PLY body truncated");  // a byte per item at least
        items.resize(static_cast<std::size_t>(v));
        for (double& item : items)
          if (!in.next(p.type, item)) fail("PLY body truncated");
        on_list(row, k, items);
      }
    } catch (const std::invalid_argument& bad_token) {
      fail(bad_token.what());
    }
  }
}

// Every scalar vertex property but the position and normal becomes a VertexScalar (as float,
// named as the file spells it); `slot[k]` is property k's scalar, or -1. Lists are skipped.
std::vector<int> add_vertex_scalars(const PlyElement& e, Mesh& mesh, const std::string& file) {
  static const std::string geometry[] = {"x", "y", "z", "nx", "ny", "nz"};
  std::vector<int> slot(e.properties.size(), -1);
  for (std::size_t k = 0; k < e.properties.size(); ++k) {
    const PlyProperty& p = e.properties[k];
    if (p.is_list || std::find(std::begin(geometry), std::end(geometry), p.name) != std::end(geometry)) continue;
    for (const VertexScalar& s : mesh.scalars)
      if (s.name == p.name)  // two values under one name: which would a painted weight mean?
        throw InputError(file, "element vertex",
                         "cannot read mesh: PLY vertex property '" + p.name + "' declared twice; expected each once");
    slot[k] = static_cast<int>(mesh.scalars.size());
    mesh.scalars.push_back({p.name, std::vector<float>(e.count, 0.0f)});
  }
  return slot;
}

template <class Values>
void read_vertices(const PlyElement& e, Values& in, Mesh& mesh, const std::string& file) {
  const int axis[3] = {find_property(e, {"x"}, false), find_property(e, {"y"}, false), find_property(e, {"z"}, false)};
  const int normal[3] = {find_property(e, {"nx"}, false), find_property(e, {"ny"}, false),
                         find_property(e, {"nz"}, false)};
  if (axis[0] < 0 || axis[1] < 0 || axis[2] < 0)
    throw InputError(file, "element vertex",
                     "cannot read mesh: PLY vertices without x, y and z; expected those properties");
  const bool has_normals = normal[0] >= 0 && normal[1] >= 0 && normal[2] >= 0;
  mesh.positions.resize(e.count);
  if (has_normals) mesh.normals.resize(e.count);
  mesh.scalars.clear();
  const std::vector<int> slot = add_vertex_scalars(e, mesh, file);
  read_rows(
      e, in, file,
      [&](std::size_t row, std::size_t k, double v) {
        if (slot[k] >= 0) {
          mesh.scalars[slot[k]].values[row] = to_float(v);
          return;
        }
        for (int c = 0; c < 3; ++c) {
          if (axis[c] == static_cast<int>(k)) mesh.positions[row][c] = to_float(v);
          if (has_normals && normal[c] == static_cast<int>(k)) mesh.normals[row][c] = to_float(v);
        }
      },
      [](std::size_t, std::size_t, const std::vector<double>&) {});
}

template <class Values>
void read_faces(const PlyElement& e, Values& in, std::size_t vertex_count, Mesh& mesh, const std::string& file) {
  const int list = find_property(e, {"vertex_indices", "vertex_index"}, true);
  mesh.indices.reserve(mesh.indices.size() + e.count * 3);
  read_rows(
      e, in, file, [](std::size_t, std::size_t, double) {},
      [&](std::size_t row, std::size_t k, const std::vector<double>& items) {
        if (static_cast<int>(k) != list) return;
        for (double v : items)
          if (!(v >= 0.0 && v < static_cast<double>(vertex_count) && v == std::floor(v)))
            throw InputError(file, "element face row " + std::to_string(row),
                             "cannot read mesh: vertex index " + std::to_string(v) + " out of range (" +
                                 std::to_string(vertex_count) + " vertices); expected an index below that");
        // Polygons as fans from their first corner (exact for the convex faces scanners write);
        // faces of one or two corners are points and lines, which we skip.
        for (std::size_t c = 1; c + 1 < items.size(); ++c)
          mesh.indices.insert(mesh.indices.end(), {static_cast<uint32_t>(items[0]), static_cast<uint32_t>(items[c]),
                                                   static_cast<uint32_t>(items[c + 1])});
      });
}

// Every value takes at least one byte, so a row count beyond the bytes left is a cut (or lying)
// file; checked before the readers allocate anything for that many rows.
template <class Values>
void check_row_count(const PlyElement& e, const Values& in, const std::string& file) {
  if (!e.properties.empty() && e.count > in.remaining() / e.properties.size())
    throw InputError(file, "element " + e.name,
                     "cannot read mesh: PLY body truncated (" + std::to_string(e.count) +
                         " rows declared); expected the rows the header declares");
}

template <class Values>
Mesh read_body(const PlyHeader& header, Values in, const std::string& file) {
  std::size_t vertex_count = 0;
  for (const PlyElement& e : header.elements)
    if (e.name == "vertex") vertex_count = e.count;
  Mesh mesh;
  for (const PlyElement& e : header.elements) {
    check_row_count(e, in, file);
    // Then the limits, before anything is allocated; each face row is at least one triangle.
    if (e.name == "vertex") check_mesh_size(e.count, 0, file, "element vertex");
    if (e.name == "face") check_mesh_size(0, e.count, file, "element face");
    if (e.name == "vertex") {
      read_vertices(e, in, mesh, file);
    } else if (e.name == "face") {
      read_faces(e, in, vertex_count, mesh, file);
    } else {  // edges, materials, ...: read past them
      read_rows(
          e, in, file, [](std::size_t, std::size_t, double) {},
          [](std::size_t, std::size_t, const std::vector<double>&) {});
    }
  }
  return mesh;
}

}  // namespace

Mesh load_ply_bytes(const std::vector<unsigned char>& bytes, const std::string& file) {
  const PlyHeader header = parse_ply_header(bytes.data(), bytes.size(), file);
  const unsigned char* body = bytes.data() + header.body_offset;
  const unsigned char* end = bytes.data() + bytes.size();
  Mesh mesh = header.encoding == PlyEncoding::ascii
                  ? read_body(header, AsciiValues(body, end), file)
                  : read_body(header, BinaryValues(body, end, header.encoding == PlyEncoding::binary_big_endian), file);
  finish_loaded_mesh(mesh, file);
  return mesh;
}

}  // namespace pv::mesh_detail
