// Per-vertex scalars from mesh files: PLY vertex properties (ASCII, binary in both byte orders,
// gzipped) and glTF custom attributes (float and normalized integers, sparse, merged primitives),
// with InputError naming the file and the place for what cannot be read.

#include <gtest/gtest.h>

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/error.h"
#include "mesh/mesh.h"

namespace fs = std::filesystem;

namespace {

// ---- scratch files and writers ----

class MeshScalars : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("polyview-scalars-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }

 private:
  fs::path dir_;
};

template <class T>
void put(std::string& out, T v, bool big_endian = false) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big_endian) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

// Real deflate through zlib, with a gzip header (windowBits 15 + 16).
std::string gzip(const std::string& data) {
  z_stream zs{};
  EXPECT_EQ(deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&zs, data.size()) + 64, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    for (std::size_t k = 0; k < 4; ++k) out += i + k <= bytes.size() ? digits[(n >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

const pv::VertexScalar* find(const pv::Mesh& m, const std::string& name) {
  for (const pv::VertexScalar& s : m.scalars)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> names(const pv::Mesh& m) {
  std::vector<std::string> out;
  for (const pv::VertexScalar& s : m.scalars) out.push_back(s.name);
  return out;
}

void expect_input_error(const fs::path& p, const std::string& where, const std::string& message_part) {
  try {
    const pv::Mesh m = pv::load_mesh_file(p);
    ADD_FAILURE() << p << ": loaded " << m.positions.size() << " vertices, expected InputError";
  } catch (const pv::InputError& e) {
    EXPECT_EQ(e.file(), p.string());
    EXPECT_EQ(e.where(), where) << e.what();
    EXPECT_NE(e.message().find(message_part), std::string::npos)
        << "'" << e.what() << "' lacks '" << message_part << "'";
  }
}

// ---- PLY: a unit square as one quad, with extra vertex properties of several types ----

const glm::vec3 kSquare[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
const uint8_t kRed[4] = {0, 128, 255, 7};
const double kConfidence[4] = {0.25, 0.5, 0.75, 1.0};
const int16_t kQuality[4] = {-300, 300, 0, 12345};  // bytes that differ when swapped
const float kCam1[4] = {0.1f, 0.2f, 0.3f, 0.4f};
const char* kCam1Text[4] = {"0.1", "0.2", "0.3", "0.4"};             // parsed straight to float, so exactly kCam1
const std::vector<int32_t> kTags[4] = {{0}, {2, 5, 6}, {1, 9}, {}};  // a vertex list property: skipped

std::string square_ply(const std::string& format) {
  std::string s = "ply\nformat " + format +
                  " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                  "property uchar red\nproperty float nx\nproperty float ny\nproperty float nz\n"
                  "property double confidence\nproperty list uchar int tags\nproperty short quality\n"
                  "property float cam1\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const bool ascii = format == "ascii", be = format == "binary_big_endian";
  for (int v = 0; v < 4; ++v) {
    const glm::vec3 p = kSquare[v];
    if (ascii) {
      std::ostringstream row;
      row << p.x << ' ' << p.y << ' ' << p.z << ' ' << int{kRed[v]} << " 0 0 1 " << kConfidence[v] << ' '
          << kTags[v].size();
      for (int32_t t : kTags[v]) row << ' ' << t;
      row << ' ' << kQuality[v] << ' ' << kCam1Text[v] << '\n';
      s += row.str();
      continue;
    }
    put(s, p.x, be), put(s, p.y, be), put(s, p.z, be), put(s, kRed[v], be);
    put(s, 0.0f, be), put(s, 0.0f, be), put(s, 1.0f, be), put(s, kConfidence[v], be);
    put(s, static_cast<uint8_t>(kTags[v].size()), be);
    for (int32_t t : kTags[v]) put(s, t, be);
    put(s, kQuality[v], be), put(s, kCam1[v], be);
  }
  if (ascii) return s + "4 0 1 2 3\n";
  put(s, uint8_t{4}, be);
  for (int32_t i : {0, 1, 2, 3}) put(s, i, be);
  return s;
}

void expect_square_scalars(const pv::Mesh& m) {
  ASSERT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.indices.size(), 6u);
  // Named as spelled, in the file's order; x y z nx ny nz and the list are not scalars.
  ASSERT_EQ(names(m), (std::vector<std::string>{"red", "confidence", "quality", "cam1"}));
  for (int v = 0; v < 4; ++v) {
    EXPECT_EQ(m.positions[v], kSquare[v]);
    EXPECT_EQ(m.normals[v], glm::vec3(0, 0, 1));
    EXPECT_EQ(m.scalars[0].values[v], static_cast<float>(kRed[v]));  // as stored, not normalised
    EXPECT_EQ(m.scalars[1].values[v], static_cast<float>(kConfidence[v]));
    EXPECT_EQ(m.scalars[2].values[v], static_cast<float>(kQuality[v]));
    EXPECT_EQ(m.scalars[3].values[v], kCam1[v]);
  }
}

}  // namespace

TEST_F(MeshScalars, PlyVertexPropertiesBecomeScalarsInEveryEncoding) {
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    expect_square_scalars(pv::load_mesh_file(write(std::string(format) + ".ply", square_ply(format))));
  }
}

TEST_F(MeshScalars, GzippedPlyKeepsItsScalars) {
  expect_square_scalars(pv::load_mesh_file(write("square.ply.gz", gzip(square_ply("binary_big_endian")))));
}

TEST_F(MeshScalars, PlyWithPositionsOnlyHasNoScalars) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_TRUE(pv::load_mesh_file(write("tri.ply", ply)).scalars.empty());
}

TEST_F(MeshScalars, PlyPropertyDeclaredTwiceThrows) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty float w\nproperty float w\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n"
      "0 0 0 1 2\n1 0 0 1 2\n0 1 0 1 2\n3 0 1 2\n";
  expect_input_error(write("twice.ply", ply), "element vertex", "'w' declared twice");
}

TEST_F(MeshScalars, AssimpFormatsHaveNoScalars) {
  const pv::Mesh m = pv::load_mesh_file(write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(m.positions.size(), 3u);
  EXPECT_TRUE(m.scalars.empty());
}

namespace {

// ---- glTF: two triangle primitives of one mesh, drawn by a plain and a mirrored node ----

// Buffer: positions of primitive 0 at 0 and of primitive 1 at 36; _PAINT_0 as float (72) and
// as normalized uint8 (84); _MASK as normalized uint16 (88) and as float (96); a sparse
// override (index uint8 at 108, float value at 112).
std::string scalar_buffer() {
  std::string b;
  for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(b, f);
  for (float f : {2.f, 0.f, 0.f, 3.f, 0.f, 0.f, 2.f, 1.f, 0.f}) put(b, f);
  for (float f : {0.1f, 0.2f, 0.3f}) put(b, f);
  for (uint8_t u : {0, 51, 255, 0}) put(b, u);  // and padding
  for (uint16_t u : {0, 65535, 13107, 0}) put(b, u);
  for (float f : {0.5f, 0.25f, 0.125f}) put(b, f);
  for (uint8_t u : {2, 0, 0, 0}) put(b, u);
  put(b, 0.75f);
  return b;
}

// Accessors: 0, 1 positions; 2 float paint; 3 uint8 normalized paint; 4 uint16 normalized mask;
// 5 float mask; 6 uint8 not normalized (an id, not a weight); 7 float paint of 2 values only;
// 8 sparse float (zeros, element 2 = 0.75); 9 float paint past its bufferView.
const char* kAccessors = R"(
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"bufferView": 2, "componentType": 5126, "count": 3, "type": "SCALAR"},
    {"bufferView": 3, "componentType": 5121, "normalized": true, "count": 3, "type": "SCALAR"},
    {"bufferView": 4, "componentType": 5123, "normalized": true, "count": 3, "type": "SCALAR"},
    {"bufferView": 5, "componentType": 5126, "count": 3, "type": "SCALAR"},
    {"bufferView": 3, "componentType": 5121, "count": 3, "type": "SCALAR"},
    {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR"},
    {"componentType": 5126, "count": 3, "type": "SCALAR",
     "sparse": {"count": 1, "indices": {"bufferView": 6, "componentType": 5121}, "values": {"bufferView": 7}}},
    {"bufferView": 8, "componentType": 5126, "count": 3, "type": "SCALAR"}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 36},
    {"buffer": 0, "byteOffset": 36, "byteLength": 36},
    {"buffer": 0, "byteOffset": 72, "byteLength": 12},
    {"buffer": 0, "byteOffset": 84, "byteLength": 3},
    {"buffer": 0, "byteOffset": 88, "byteLength": 6},
    {"buffer": 0, "byteOffset": 96, "byteLength": 12},
    {"buffer": 0, "byteOffset": 108, "byteLength": 1},
    {"buffer": 0, "byteOffset": 112, "byteLength": 4},
    {"buffer": 0, "byteOffset": 72, "byteLength": 8}],)";

// A glTF whose mesh 0 has the two primitives with the given extra attributes (JSON members
// after POSITION), drawn by node 0 and by node 1 mirrored in x.
std::string scalar_gltf(const std::string& attributes0, const std::string& attributes1) {
  const std::string buffer = scalar_buffer();
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
  "nodes": [{"mesh": 0}, {"mesh": 0, "scale": [-1, 1, 1]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0)" +
         attributes0 + R"(}}, {"attributes": {"POSITION": 1)" + attributes1 + "}}]}]," + kAccessors +
         R"(
  "buffers": [{"byteLength": )" +
         std::to_string(buffer.size()) + R"(, "uri": "data:application/octet-stream;base64,)" + base64(buffer) +
         R"("}]})";
}

// Both primitives with _PAINT_0 and _MASK in different component types, plus a VEC3 and a
// plain integer custom attribute that are not weights.
const char* kGoodAttributes0 = R"(, "_PAINT_0": 2, "_MASK": 4, "_COLOR": 0, "_ID": 6)";
const char* kGoodAttributes1 = R"(, "_PAINT_0": 3, "_MASK": 5, "_COLOR": 1, "_ID": 6)";

}  // namespace

TEST_F(MeshScalars, GltfCustomScalarAttributesFollowTheirVerticesThroughMerging) {
  const pv::Mesh m = pv::load_mesh_file(write("paint.gltf", scalar_gltf(kGoodAttributes0, kGoodAttributes1)));
  ASSERT_EQ(m.positions.size(), 12u);                                    // 2 primitives x 2 nodes
  ASSERT_EQ(names(m), (std::vector<std::string>{"_MASK", "_PAINT_0"}));  // glTF's attribute order: by name
  const float paint[6] = {0.1f, 0.2f, 0.3f, 0.0f, 51.0f / 255.0f, 1.0f};
  const float mask[6] = {0.0f, 1.0f, 13107.0f / 65535.0f, 0.5f, 0.25f, 0.125f};
  for (int v = 0; v < 12; ++v) {
    EXPECT_FLOAT_EQ(find(m, "_PAINT_0")->values[v], paint[v % 6]) << "vertex " << v;
    EXPECT_FLOAT_EQ(find(m, "_MASK")->values[v], mask[v % 6]) << "vertex " << v;
  }
  // The mirrored copy reverses its triangles' corners, not its vertices: values stay with positions.
  EXPECT_EQ(m.positions[7], glm::vec3(-1, 0, 0));
  EXPECT_FLOAT_EQ(find(m, "_PAINT_0")->values[7], 0.2f);
}

TEST_F(MeshScalars, GltfSparseScalarAttribute) {
  const pv::Mesh m = pv::load_mesh_file(write("sparse.gltf", scalar_gltf(R"(, "_W": 8)", R"(, "_W": 5)")));
  ASSERT_EQ(names(m), std::vector<std::string>{"_W"});
  const std::vector<float> expected = {0.0f, 0.0f, 0.75f, 0.5f, 0.25f, 0.125f};
  EXPECT_EQ(std::vector<float>(m.scalars[0].values.begin(), m.scalars[0].values.begin() + 6), expected);
}

TEST_F(MeshScalars, GzippedGltfKeepsItsScalars) {
  const pv::Mesh plain = pv::load_mesh_file(write("paint.gltf", scalar_gltf(kGoodAttributes0, kGoodAttributes1)));
  const pv::Mesh zipped =
      pv::load_mesh_file(write("paint.gltf.gz", gzip(scalar_gltf(kGoodAttributes0, kGoodAttributes1))));
  ASSERT_EQ(names(zipped), names(plain));
  for (std::size_t s = 0; s < plain.scalars.size(); ++s) EXPECT_EQ(zipped.scalars[s].values, plain.scalars[s].values);
}

TEST_F(MeshScalars, GltfPrimitiveLackingAnAttributeOthersHaveThrows) {
  // No values are invented for the primitive without _PAINT_0, whichever comes first.
  expect_input_error(write("later.gltf", scalar_gltf(R"(, "_PAINT_0": 2)", "")), "/meshes/0/primitives/1",
                     "no vertex attribute _PAINT_0 here, which earlier primitives have");
  expect_input_error(write("first.gltf", scalar_gltf("", R"(, "_PAINT_0": 3)")), "/meshes/0/primitives/1",
                     "vertex attribute _PAINT_0 here, which earlier primitives lack");
  // An attribute we do not read (a plain integer) counts as absent, so it cannot meet a weight.
  expect_input_error(write("id.gltf", scalar_gltf(R"(, "_PAINT_0": 2)", R"(, "_PAINT_0": 6)")),
                     "/meshes/0/primitives/1", "_PAINT_0");
}

TEST_F(MeshScalars, GltfAttributeWithTheWrongCountOrPastItsBufferThrows) {
  expect_input_error(write("count.gltf", scalar_gltf(R"(, "_PAINT_0": 7)", R"(, "_PAINT_0": 3)")),
                     "/meshes/0/primitives/0/attributes/_PAINT_0", "2 values for 3 vertices");
  expect_input_error(write("past.gltf", scalar_gltf(R"(, "_PAINT_0": 9)", R"(, "_PAINT_0": 3)")), "/accessors/9",
                     "elements extend past the end of bufferView 8");
}
