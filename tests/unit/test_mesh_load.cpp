// Tests of load_mesh_file on real files from the data cache (scripts/fetch-data.sh) and on small
// files written here: counts, bounds, transforms, and InputError (never a crash) for bad input.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/error.h"
#include "mesh/mesh.h"
#include "mesh_measures.h"

namespace fs = std::filesystem;

namespace {

// ---- test data and scratch files ----

fs::path data_root() {
  if (const char* env = std::getenv("POLYVIEW_DATA"); env && *env) return env;
  const char* home = std::getenv("HOME");
  return fs::path(home ? home : "/root") / ".cache" / "polyview-data";
}

// A file of the data cache; missing data is a failure, not a skip, so that a run without the
// data cannot pass silently.
fs::path data_file(const std::string& relative) {
  const fs::path p = data_root() / relative;
  if (!fs::is_regular_file(p))
    throw std::runtime_error("missing test data " + p.string() +
                             ": run scripts/fetch-data.sh (or set POLYVIEW_DATA to the cache)");
  return p;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A scratch directory per test, removed afterwards.
class MeshLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("polyview-mesh-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path scratch(const std::string& name) const { return dir_ / name; }

 private:
  fs::path dir_;
};

// ---- checks ----

void expect_throws_input_error(const fs::path& p, const std::string& message_part) {
  try {
    const pv::Mesh m = pv::load_mesh_file(p);
    ADD_FAILURE() << p << ": loaded " << m.positions.size() << " vertices, expected InputError";
  } catch (const pv::InputError& e) {
    EXPECT_EQ(e.file(), p.string());
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos)
        << p << ": message '" << e.what() << "' lacks '" << message_part << "'";
  }
}

void expect_valid(const pv::Mesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
  for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

void expect_vec_near(const glm::vec3& a, const glm::vec3& b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

void expect_bounds(const pv::Mesh& m, const glm::vec3& lo, const glm::vec3& hi, float tol) {
  const pv::Bounds b = pv::mesh_bounds(m);
  expect_vec_near(b.min, lo, tol);
  expect_vec_near(b.max, hi, tol);
}

using pv::test::signed_volume;

void expect_same_mesh(const pv::Mesh& a, const pv::Mesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.indices, b.indices);
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    ASSERT_EQ(a.positions[i], b.positions[i]) << "vertex " << i;
    ASSERT_EQ(a.normals[i], b.normals[i]) << "vertex " << i;
  }
}

// ---- writers for the files made here ----

// gzip (RFC 1952) with stored deflate blocks: no zlib needed in the test, and exact control.
uint32_t crc32(const std::string& s) {
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char byte : s) {
    c ^= byte;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

void put_le32(std::string& out, uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>(v >> (8 * k)));
}

std::string gzip_stored(const std::string& data) {
  std::string out("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\xff", 10);
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min<std::size_t>(65535, data.size() - pos);
    const bool last = pos + n == data.size();
    out.push_back(last ? '\x01' : '\x00');
    out.push_back(static_cast<char>(n & 0xFF));
    out.push_back(static_cast<char>(n >> 8));
    out.push_back(static_cast<char>(~n & 0xFF));
    out.push_back(static_cast<char>((~n >> 8) & 0xFF));
    out.append(data, pos, n);
    pos += n;
  } while (pos < data.size());
  put_le32(out, crc32(data));
  put_le32(out, static_cast<uint32_t>(data.size()));
  return out;
}

// A tetrahedron with outward faces, in PLY: ASCII, or binary in either byte order. The vertex
// element carries an extra int16 property and the file an extra "edge" element, both of which
// the reader must step over.
const glm::vec3 kTetra[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const uint32_t kTetraFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

template <class T>
void put(std::string& out, T v, bool big_endian) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big_endian) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

std::string tetra_ply(const std::string& format) {
  std::string s = "ply\nformat " + format +
                  " 1.0\ncomment tetrahedron\nelement vertex 4\nproperty float x\nproperty float y\n"
                  "property float z\nproperty short quality\nelement face 4\n"
                  "property list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\n"
                  "property int vertex2\nend_header\n";
  if (format == "ascii") {
    for (const glm::vec3& p : kTetra)
      s += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + " 7\n";
    for (const auto& f : kTetraFaces)
      s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
    return s + "0 1\n";
  }
  const bool be = format == "binary_big_endian";
  for (const glm::vec3& p : kTetra) {
    put(s, p.x, be), put(s, p.y, be), put(s, p.z, be);
    put(s, int16_t{7}, be);
  }
  for (const auto& f : kTetraFaces) {
    put(s, uint8_t{3}, be);
    for (uint32_t i : f) put(s, static_cast<int32_t>(i), be);
  }
  put(s, int32_t{0}, be), put(s, int32_t{1}, be);
  return s;
}

}  // namespace

// ---------------------------------------------------------------- PLY

TEST_F(MeshLoad, BunnyAsciiPlyKeepsTheFilesVertices) {
  const fs::path path = data_file("bunny.ply");
  const pv::Mesh m = pv::load_mesh_file(path);
  expect_valid(m);
  EXPECT_EQ(m.positions.size(), 1889u);  // the file's vertex element, unchanged
  EXPECT_EQ(m.indices.size() / 3, 3851u);
  expect_bounds(m, {-0.0943643f, 0.0334143f, -0.0616721f}, {0.0609346f, 0.184813f, 0.0584651f}, 1e-6f);
  // The first and last vertex rows of the file, in the file's order.
  std::istringstream text(read_bytes(path));
  std::string line;
  while (std::getline(text, line) && line != "end_header") {
  }
  std::vector<glm::vec3> rows;
  for (int i = 0; i < 1889 && std::getline(text, line); ++i) {
    std::istringstream words(line);
    glm::vec3 p;
    words >> p.x >> p.y >> p.z;
    rows.push_back(p);
  }
  ASSERT_EQ(rows.size(), 1889u);
  EXPECT_EQ(m.positions.front(), rows.front());
  EXPECT_EQ(m.positions.back(), rows.back());
}

TEST_F(MeshLoad, CubePlyAsciiAndBinaryAgree) {
  const pv::Mesh ascii = pv::load_mesh_file(data_file("assimp/PLY/cube.ply"));          // 6 quads
  const pv::Mesh binary = pv::load_mesh_file(data_file("assimp/PLY/cube_binary.ply"));  // 12 triangles
  for (const pv::Mesh* m : {&ascii, &binary}) {
    expect_valid(*m);
    EXPECT_EQ(m->positions.size(), 8u);
    EXPECT_EQ(m->indices.size() / 3, 12u);
    expect_bounds(*m, {0, 0, 0}, {1, 1, 1}, 0.0f);
    EXPECT_NEAR(std::abs(signed_volume(*m)), 1.0, 1e-6);
  }
}

TEST_F(MeshLoad, PlyAllThreeEncodingsOfATetrahedron) {
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    const fs::path p = scratch("tetra_" + format + ".ply");
    write_bytes(p, tetra_ply(format));
    const pv::Mesh m = pv::load_mesh_file(p);
    expect_valid(m);
    ASSERT_EQ(m.positions.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(m.positions[i], kTetra[i]);
    ASSERT_EQ(m.indices.size(), 12u);
    for (int f = 0; f < 4; ++f)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(m.indices[3 * f + k], kTetraFaces[f][k]);
    EXPECT_NEAR(signed_volume(m), 1.0 / 6.0, 1e-7);  // outward faces
    // Computed normals point away from the centroid.
    for (int i = 0; i < 4; ++i) EXPECT_GT(glm::dot(m.normals[i], m.positions[i] - glm::vec3(0.25f)), 0.0f);
  }
}

TEST_F(MeshLoad, PlyWithNormalsKeepsThem) {
  const pv::Mesh m = pv::load_mesh_file(data_file("assimp/PLY/cube_uv.ply"));  // nx ny nz per vertex
  expect_valid(m);
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(m.indices.size() / 3, 12u);
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f, 1e-5f);
}

TEST_F(MeshLoad, StrayPreambleLineInPlyHeaderIsTolerated) {
  // Blender 2.47 wrote "Created by ..." without "comment"; the rest of the file is sound.
  const pv::Mesh m = pv::load_mesh_file(data_file("assimp/PLY/Wuson.ply"));
  EXPECT_EQ(m.positions.size(), 11184u);
  EXPECT_EQ(m.indices.size() / 3, 3732u);
}

TEST_F(MeshLoad, BadPlySamplesThrow) {
  expect_throws_input_error(data_file("assimp/PLY/points.ply"), "no triangles");  // a point cloud
  expect_throws_input_error(data_file("assimp/PLY/issue623.ply"),
                            "bad PLY list length");  // header lacks the face element
  // pond.0.ply declares 70,051 vertices of 31 bytes but ends 69 bytes short (Assimp accepts it).
  expect_throws_input_error(data_file("assimp/PLY/pond.0.ply"), "truncated");
}

TEST_F(MeshLoad, TruncatedBunnyThrows) {
  const std::string bytes = read_bytes(data_file("bunny.ply"));
  const std::size_t header_end = bytes.find("end_header\n") + 11;
  const std::size_t faces_start = bytes.find("\n3 ", header_end);
  // Header cuts (Assimp 5.2 loops forever on some), vertex and face cuts. The last cut drops
  // the final row's last two values; a cut inside the very last number cannot be detected.
  for (const std::size_t n :
       {std::size_t{1}, std::size_t{10}, std::size_t{100}, header_end - 1, header_end, header_end + 1000,
        faces_start - 3, faces_start + 1, bytes.size() / 2 + 7, bytes.size() - 12}) {
    SCOPED_TRACE(n);
    const fs::path p = scratch("bunny_" + std::to_string(n) + ".ply");
    write_bytes(p, bytes.substr(0, n));
    expect_throws_input_error(p, "truncated");
  }
}

TEST_F(MeshLoad, CorruptPlyValuesThrow) {
  std::string good = tetra_ply("ascii");
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::pair<std::string, std::string> cases[] = {
      {variant("3 1 2 3\n", "3 1 2 9\n"), "out of range"},    // index past the 4 vertices
      {variant("3 1 2 3\n", "3 1 2 -1\n"), "out of range"},   // negative index
      {variant("3 1 2 3\n", "3 1 2 x\n"), "not a number"},    // garbage
      {variant("3 1 2 3\n", "3 1 2 1.5\n"), "out of range"},  // fractional index
      {variant("3 1 2 3\n", "-3 1 2 3\n"), "bad PLY list length"},
      {variant("3 1 2 3\n", "4000000000 1 2 3\n"), "truncated"},  // refused before allocating
      {variant("format ascii", "format ebcdic"), "unknown PLY format"},
      {variant("property short quality", "property quad quality"), "unknown PLY property type"},
      {variant("element face 4", "element face 99999999999"), "truncated"},
      {variant("property float x\n", ""), "without x, y and z"},
      {"plyx\n", "not a PLY file"}};
  int k = 0;
  for (const auto& [content, message] : cases) {
    SCOPED_TRACE(message);
    const fs::path p = scratch("bad_" + std::to_string(k++) + ".ply");
    write_bytes(p, content);
    expect_throws_input_error(p, message);
  }
}

// ---------------------------------------------------------------- gzip

TEST_F(MeshLoad, GzippedDragonsHaveTheirVertexCounts) {
  const std::pair<const char*, std::size_t> dragons[] = {{"dragon/dragon_vrip_res4.ply.gz", 5205},
                                                         {"dragon/dragon_vrip_res3.ply.gz", 22998},
                                                         {"dragon/dragon_vrip_res2.ply.gz", 100250}};
  for (const auto& [name, vertices] : dragons) {
    SCOPED_TRACE(name);
    const pv::Mesh m = pv::load_mesh_file(data_file(name));
    expect_valid(m);
    EXPECT_EQ(m.positions.size(), vertices);
    // Every dragon resolution spans nearly the same box.
    expect_bounds(m, {-0.108f, 0.0528f, -0.0502f}, {0.0960f, 0.1968f, 0.0410f}, 1.5e-3f);
  }
  EXPECT_EQ(pv::load_mesh_file(data_file("dragon/dragon_vrip_res4.ply.gz")).indices.size() / 3, 11102u);
}

TEST_F(MeshLoad, FullDragonLoads) {
  const pv::Mesh m = pv::load_mesh_file(data_file("dragon/dragon_vrip.ply.gz"));
  EXPECT_EQ(m.positions.size(), 437645u);
  EXPECT_EQ(m.indices.size() / 3, 871414u);
  expect_bounds(m, {-0.108324f, 0.0527295f, -0.0504143f}, {0.0965662f, 0.197173f, 0.0412075f}, 1e-6f);
}

TEST_F(MeshLoad, GzipOfAFileLoadsLikeTheFile) {
  const std::string bunny = read_bytes(data_file("bunny.ply"));
  const pv::Mesh plain = pv::load_mesh_file(data_file("bunny.ply"));
  write_bytes(scratch("bunny.ply.gz"), gzip_stored(bunny));
  expect_same_mesh(pv::load_mesh_file(scratch("bunny.ply.gz")), plain);
  // Two gzip members (as `cat a.gz b.gz` makes) decompress to their concatenation.
  const std::size_t half = bunny.size() / 2;
  write_bytes(scratch("two.PLY.GZ"), gzip_stored(bunny.substr(0, half)) + gzip_stored(bunny.substr(half)));
  expect_same_mesh(pv::load_mesh_file(scratch("two.PLY.GZ")), plain);
}

TEST_F(MeshLoad, TruncatedOrCorruptGzipThrows) {
  const std::string gz = read_bytes(data_file("dragon/dragon_vrip_res4.ply.gz"));
  for (const std::size_t n : {std::size_t{0}, std::size_t{5}, std::size_t{11}, std::size_t{1000}, gz.size() / 2,
                              gz.size() - 9, gz.size() - 1}) {
    SCOPED_TRACE(n);
    write_bytes(scratch("cut.ply.gz"), gz.substr(0, n));
    expect_throws_input_error(scratch("cut.ply.gz"), "truncated gzip data");
  }
  std::string corrupt = gz;
  for (std::size_t i = 1000; i < 1100; ++i) corrupt[i] = static_cast<char>(corrupt[i] ^ 0x5A);
  write_bytes(scratch("corrupt.ply.gz"), corrupt);
  expect_throws_input_error(scratch("corrupt.ply.gz"), "corrupt gzip data");
  write_bytes(scratch("plain.ply.gz"), tetra_ply("ascii"));  // not compressed at all
  expect_throws_input_error(scratch("plain.ply.gz"), "corrupt gzip data");
}

// ---------------------------------------------------------------- glTF

TEST_F(MeshLoad, GltfNodeMatrixIsApplied) {
  const fs::path path = data_file("assimp/glTF2/BoxTextured-glTF/BoxTextured.gltf");
  const pv::Mesh m = pv::load_mesh_file(path);
  expect_valid(m);
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(m.indices.size() / 3, 12u);
  expect_bounds(m, glm::vec3(-0.5f), glm::vec3(0.5f), 1e-6f);
  EXPECT_NEAR(signed_volume(m), 1.0, 1e-5);
  // The root node's matrix maps (x, y, z) to (x, z, -y). Positions start at byte 288 of the
  // buffer and normals at byte 0 (accessors 2 and 1).
  const std::string bin = read_bytes(path.parent_path() / "BoxTextured0.bin");
  ASSERT_EQ(bin.size(), 840u);
  for (std::size_t v = 0; v < 24; ++v) {
    float p[3], n[3];
    std::memcpy(p, bin.data() + 288 + 12 * v, 12);
    std::memcpy(n, bin.data() + 12 * v, 12);
    expect_vec_near(m.positions[v], {p[0], p[2], -p[1]}, 1e-6f);
    expect_vec_near(m.normals[v], {n[0], n[2], -n[1]}, 1e-6f);
  }
}

TEST_F(MeshLoad, GlbLoadsLikeGltf) {
  const pv::Mesh glb = pv::load_mesh_file(data_file("assimp/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"));
  const pv::Mesh gltf = pv::load_mesh_file(data_file("assimp/glTF2/BoxTextured-glTF/BoxTextured.gltf"));
  expect_same_mesh(glb, gltf);
  fs::copy_file(data_file("assimp/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"), scratch("BOX.GLB"));
  expect_same_mesh(pv::load_mesh_file(scratch("BOX.GLB")), gltf);  // extensions are case-insensitive
  write_bytes(scratch("box.glb.gz"), gzip_stored(read_bytes(scratch("BOX.GLB"))));
  expect_same_mesh(pv::load_mesh_file(scratch("box.glb.gz")), gltf);
}

TEST_F(MeshLoad, GlbWithManyNodes) {
  // 82 nodes with matrices, 34 primitives; counts and bounds computed independently in Python.
  const pv::Mesh m = pv::load_mesh_file(data_file("assimp/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));
  expect_valid(m);
  EXPECT_EQ(m.positions.size(), 84657u);
  EXPECT_EQ(m.indices.size() / 3, 121496u);
  expect_bounds(m, {-371.69226f, -180.97156f, -139.99999f}, {371.69217f, 92.041562f, 127.99999f}, 1e-3f);
}

namespace {

// A glTF of our own exercising TRS, a hierarchy, a mirroring node, inverse-transpose normals,
// a sparse accessor, and a node outside the scene. Buffer: positions of the triangle
// (0,0,0) (1,0,0) (0,1,0) at 0, uint16 indices at 36, normals at 44, sparse indices at 80 and
// sparse values at 84.
std::string small_gltf_buffer() {
  std::string b;
  for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(b, f, false);
  for (uint16_t i : {0, 1, 2, 0}) put(b, i, false);  // three indices and padding
  const float s = std::sqrt(0.5f);
  for (int v = 0; v < 3; ++v) put(b, s, false), put(b, s, false), put(b, 0.f, false);
  for (uint16_t i : {1, 2}) put(b, i, false);
  for (float f : {3.f, 0.f, 0.f, 0.f, 3.f, 0.f}) put(b, f, false);
  return b;
}

const char* kSmallGltf = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0, 2, 4, 5]}],
  "nodes": [
    {"translation": [1, 2, 3], "scale": [2, 2, 2], "children": [1]},
    {"rotation": [0, 0, 0.70710678, 0.70710678], "mesh": 0},
    {"scale": [-1, 1, 1], "mesh": 0},
    {"mesh": 0},
    {"scale": [2, 1, 1], "mesh": 1},
    {"translation": [0, 0, -1], "mesh": 2}],
  "meshes": [
    {"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]},
    {"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 2}, "indices": 1}]},
    {"primitives": [{"attributes": {"POSITION": 3}}, {"attributes": {"POSITION": 0}, "mode": 1}]}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
    {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"componentType": 5126, "count": 3, "type": "VEC3",
     "sparse": {"count": 2, "indices": {"bufferView": 3, "componentType": 5123}, "values": {"bufferView": 4}}}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 36},
    {"buffer": 0, "byteOffset": 36, "byteLength": 6},
    {"buffer": 0, "byteOffset": 44, "byteLength": 36},
    {"buffer": 0, "byteOffset": 80, "byteLength": 4},
    {"buffer": 0, "byteOffset": 84, "byteLength": 24}],
  "buffers": [{"uri": "small.bin", "byteLength": 108}]
})";

}  // namespace

TEST_F(MeshLoad, GltfTransformsHierarchyMirrorAndSparse) {
  write_bytes(scratch("small.bin"), small_gltf_buffer());
  write_bytes(scratch("small.gltf"), kSmallGltf);
  const pv::Mesh m = pv::load_mesh_file(scratch("small.gltf"));
  expect_valid(m);
  const glm::vec3 expected[12] = {{1, 2, 3},  {1, 4, 3},  {-1, 2, 3},   // T(1,2,3) S(2) Rz(90 degrees)
                                  {0, 0, 0},  {-1, 0, 0}, {0, 1, 0},    // mirrored in x
                                  {0, 0, 0},  {2, 0, 0},  {0, 1, 0},    // S(2,1,1), with file normals
                                  {0, 0, -1}, {3, 0, -1}, {0, 3, -1}};  // sparse positions (zeros, then two overrides)
  ASSERT_EQ(m.positions.size(), 12u);  // node 3 is in no scene; the line primitive is skipped
  for (int v = 0; v < 12; ++v) expect_vec_near(m.positions[v], expected[v], 1e-6f);
  ASSERT_EQ(m.indices.size(), 12u);
  // Every triangle still faces +z: the mirrored one had its winding reversed.
  for (std::size_t t = 0; t < 12; t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f) << "triangle " << t / 3;
  }
  // Normals (1,1,0)/sqrt 2 under S(2,1,1) become (1/2, 1, 0), normalised: the inverse transpose.
  for (int v = 6; v < 9; ++v) expect_vec_near(m.normals[v], glm::normalize(glm::vec3(0.5f, 1.0f, 0.0f)), 1e-6f);
  for (int v : {0, 3, 9}) expect_vec_near(m.normals[v], {0, 0, 1}, 1e-6f);  // computed
  // The same JSON gzipped finds its buffer next to it.
  write_bytes(scratch("small.gltf.gz"), gzip_stored(kSmallGltf));
  expect_same_mesh(pv::load_mesh_file(scratch("small.gltf.gz")), m);
}

TEST_F(MeshLoad, GltfPrimitiveModes) {
  // glTF-Asset-Generator's Mesh_PrimitiveMode: 00-03 and 07-10 are points and lines, 04/11
  // strips, 05/12 fans, the rest triangle lists; each draws the same unit square.
  for (int i = 0; i <= 15; ++i) {
    SCOPED_TRACE(i);
    char name[96];
    std::snprintf(name, sizeof name,
                  "assimp/glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_%02d.gltf", i);
    const bool lines_or_points = i <= 3 || (i >= 7 && i <= 10);
    if (lines_or_points) {
      expect_throws_input_error(data_file(name), "no triangles");
      continue;
    }
    const pv::Mesh m = pv::load_mesh_file(data_file(name));
    expect_valid(m);
    EXPECT_EQ(m.indices.size() / 3, 2u);
    expect_bounds(m, {-0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 0.0f}, 1e-6f);
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {  // all face the viewer (+z)
      const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                      c = m.positions[m.indices[t + 2]];
      EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
    }
  }
}

TEST_F(MeshLoad, GltfZeroNormalsAreRecomputed) {
  // BoxBadNormals has all-zero normals; they are replaced by computed ones, pointing outward.
  const pv::Mesh m = pv::load_mesh_file(data_file("assimp/glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb"));
  expect_valid(m);
  EXPECT_EQ(m.positions.size(), 24u);
  for (std::size_t v = 0; v < m.positions.size(); ++v) EXPECT_GT(glm::dot(m.normals[v], m.positions[v]), 0.0f);
}

TEST_F(MeshLoad, BadGltfSamplesThrow) {
  const std::pair<const char*, const char*> cases[] = {
      {"IncorrectVertexArrays/Cube.gltf", "35 triangle corners; expected a multiple of 3"},
      {"IndexOutOfRange/IndexOutOfRange.gltf", "out of range"},
      {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "out of range"},
      {"MissingBin/BoxTextured.gltf", "File not found"},
      {"RecursiveNodes/RecursiveNodes.gltf", "not a tree"},
      {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "not finite"},
      {"SchemaFailures/sceneWrongType.gltf", "File not found"},  // its .bin is not shipped
      {"TestNoRootNode/NoScene.gltf", "no triangles"},
      {"TestNoRootNode/SceneWithoutNodes.gltf", "no triangles"},
      {"wrongTypes/badArray.gltf", "no triangles"},  // "primitives" is an object: tinygltf drops it
      {"draco/2CylinderEngine.gltf", "bufferView"},  // Draco-only data
      {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", "unsupported required extension KHR_technique_webgl"}};
  for (const auto& [name, message] : cases) {
    SCOPED_TRACE(name);
    expect_throws_input_error(data_file(std::string("assimp/glTF2/") + name), message);
  }
}

TEST_F(MeshLoad, GltfWithWrongTypesOutsideGeometryLoads) {
  // These break the schema in material, texture or name fields, which tinygltf skips and we never use.
  for (const char* name : {"badExtension", "badNumber", "badObject", "badString", "badUint"}) {
    SCOPED_TRACE(name);
    const pv::Mesh m = pv::load_mesh_file(data_file(std::string("assimp/glTF2/wrongTypes/") + name + ".gltf"));
    EXPECT_EQ(m.positions.size(), 24u);
    EXPECT_EQ(m.indices.size() / 3, 12u);
  }
}

TEST_F(MeshLoad, TruncatedGlbAndBufferThrow) {
  for (const char* name :
       {"BoxTextured-glTF-Binary/BoxTextured.glb", "2CylinderEngine-glTF-Binary/2CylinderEngine.glb"}) {
    const std::string bytes = read_bytes(data_file(std::string("assimp/glTF2/") + name));
    for (const std::size_t n : {std::size_t{4}, std::size_t{19}, std::size_t{20}, std::size_t{100}, bytes.size() / 3,
                                bytes.size() - 100, bytes.size() - 1}) {
      SCOPED_TRACE(std::string(name) + " cut at " + std::to_string(n));
      write_bytes(scratch("cut.glb"), bytes.substr(0, n));
      expect_throws_input_error(scratch("cut.glb"), "cannot read mesh");
    }
  }
  // A .gltf whose external buffer is cut short.
  const fs::path dir = data_file("assimp/glTF2/BoxTextured-glTF/BoxTextured.gltf").parent_path();
  fs::copy_file(dir / "BoxTextured.gltf", scratch("BoxTextured.gltf"));
  write_bytes(scratch("BoxTextured0.bin"), read_bytes(dir / "BoxTextured0.bin").substr(0, 600));
  expect_throws_input_error(scratch("BoxTextured.gltf"), "cannot read mesh");
}

TEST_F(MeshLoad, GltfAccessorsPastTheirBufferThrow) {
  write_bytes(scratch("small.bin"), small_gltf_buffer());
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string s = kSmallGltf;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::pair<std::string, std::string> cases[] = {
      {variant(R"("byteOffset": 44, "byteLength": 36})", R"("byteOffset": 44, "byteLength": 3600})"), "past the end"},
      {variant(R"("componentType": 5126, "count": 3, "type": "VEC3"},)",
               R"("componentType": 5126, "count": 4, "type": "VEC3"},)"),
       "past the end"},
      {variant(R"("byteOffset": 0, "byteLength": 36})", R"("byteOffset": 0, "byteLength": 36, "byteStride": 4})"),
       "byteStride"},
      {variant(R"("componentType": 5123, "count": 3, "type": "SCALAR")",
               R"("componentType": 5126, "count": 3, "type": "SCALAR")"),
       "indices must be"},
      {variant(R"("type": "VEC3"},
    {"bufferView": 1)",
               R"("type": "VEC2"},
    {"bufferView": 1)"),
       "float VEC3"},
      {variant(R"("children": [1])", R"("children": [1, 0])"), "not a tree"},
      {variant(R"("children": [1])", R"("children": [7])"), "node out of range"},
      {variant(R"("mesh": 2})", R"("mesh": 9})"), "mesh out of range"},
      {variant(R"("mode": 1)", R"("mode": 9)"), "invalid primitive mode"},
      {variant(R"("scene": 0,)", R"("scene": 3,)"), "scene 3 out of range"}};
  int k = 0;
  for (const auto& [json, message] : cases) {
    SCOPED_TRACE(message);
    const fs::path p = scratch("bad_" + std::to_string(k++) + ".gltf");
    write_bytes(p, json);
    expect_throws_input_error(p, message);
  }
}

// ---------------------------------------------------------------- OBJ, OFF, STL (Assimp)

TEST_F(MeshLoad, ObjOffStlSamples) {
  struct Case {
    const char* name;
    std::size_t vertices, triangles;
    glm::vec3 lo, hi;
    float tol = 1e-4f;
  };
  // OBJ corners are joined where they are identical (Assimp un-indexes them); OFF keeps its indexing;
  // STL facets are welded with the default 60-degree crease (test_mesh_weld.cpp: 722 positions).
  const Case cases[] = {
      {"OBJ/box.obj", 8, 12, glm::vec3(-0.5f), glm::vec3(0.5f)},
      {"OBJ/spider.obj", 946, 1368, {-92.6552f, -42.2338f, -106.691f}, {57.9362f, 37.504f, 86.6912f}, 1e-3f},
      {"OFF/Cube.off", 8, 12, glm::vec3(-0.5f), glm::vec3(0.5f)},
      {"OFF/Wuson.off", 3205, 3732, {-0.459976f, -0.000566f, -1.62224f}, {0.459976f, 1.51525f, 1.62224f}},
      {"STL/Spider_ascii.stl", 1642, 1368, {-3.1149f, -4, -1.64933f}, {3.1149f, 4, 1.64933f}},
      {"STL/Spider_binary.stl", 1642, 1368, {-3.1149f, -4, -1.64933f}, {3.1149f, 4, 1.64933f}},
      {"STL/triangle_with_empty_solid.stl", 3, 1, {-1, -1, 0}, {1, 1, 0}}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const pv::Mesh m = pv::load_mesh_file(data_file(std::string("assimp/") + c.name));
    expect_valid(m);
    EXPECT_EQ(m.positions.size(), c.vertices);
    EXPECT_EQ(m.indices.size() / 3, c.triangles);
    expect_bounds(m, c.lo, c.hi, c.tol);
  }
  write_bytes(scratch("cube.OFF.gz"), gzip_stored(read_bytes(data_file("assimp/OFF/Cube.off"))));
  EXPECT_EQ(pv::load_mesh_file(scratch("cube.OFF.gz")).indices.size() / 3, 12u);
}

TEST_F(MeshLoad, AssimpInvalidSamplesThrow) {
  const std::pair<const char*, const char*> cases[] = {
      {"invalid/empty.obj", "empty"},
      {"invalid/empty.off", "empty"},
      {"invalid/empty.ply", "empty"},
      {"invalid/malformed.obj", "Invalid face index"},
      // 353,535,235,358 vertices in 309 bytes: refused before Assimp allocates (16 GB) for them.
      {"invalid/OutOfMemory.off", "more than the file"},
      // "3 4" without an edge count, then face lines "0", "220", "4": Assimp kept two triangles.
      {"OFF/invalid.off", "line 2: cannot read mesh: expected the counts"},
      {"invalid/empty.3ds", "unknown extension"},
      {"OBJ/testpoints.obj", "no triangles"},
      {"OBJ/testline.obj", "no triangles"},
      {"OBJ/point_cloud.obj", "no triangles"}};
  for (const auto& [name, message] : cases) {
    SCOPED_TRACE(name);
    expect_throws_input_error(data_file(std::string("assimp/") + name), message);
  }
}

TEST_F(MeshLoad, AssimpSamplesThatLoadByDesign) {
  // malformed2.obj names a material that does not exist: geometry is fine.
  const pv::Mesh obj = pv::load_mesh_file(data_file("assimp/invalid/malformed2.obj"));
  EXPECT_EQ(obj.positions.size(), 8u);  // 10 triangles over 8 shared corners
  EXPECT_EQ(obj.indices.size() / 3, 10u);
}

// A one-triangle glTF whose buffer is the external file `uri`.
std::string gltf_with_buffer(const std::string& uri) {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "buffers": [{"byteLength": 36, "uri": ")" + uri + R"("}]})";
}

std::string triangle_buffer() {
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  return std::string(reinterpret_cast<const char*>(xyz), sizeof xyz);
}

TEST_F(MeshLoad, GltfExternalBuffersComeOnlyFromItsFolderAndAreNamed) {
  fs::create_directories(scratch("sub"));
  write_bytes(scratch("sub/m.gltf"), gltf_with_buffer("tri.bin"));
  write_bytes(scratch("sub/tri.bin"), triangle_buffer());
  EXPECT_EQ(pv::load_mesh_file(scratch("sub/m.gltf")).indices.size(), 3u);
  // Missing: the message names the buffer. tinygltf also looked in the working directory.
  write_bytes(scratch("sub/gone.gltf"), gltf_with_buffer("here.bin"));
  write_bytes(scratch("here.bin"), triangle_buffer());
  const fs::path before = fs::current_path();
  fs::current_path(scratch(""));
  try {
    pv::load_mesh_file(scratch("sub/gone.gltf"));
    ADD_FAILURE() << "a buffer from the working directory was read";
  } catch (const pv::InputError& e) {
    EXPECT_EQ(e.where(), "/buffers/0/uri");
    EXPECT_NE(e.message().find("File not found : here.bin"), std::string::npos) << e.what();
  }
  fs::current_path(before);
  // A FIFO made the load block for ever; now it is refused as not a regular file.
  ASSERT_EQ(::mkfifo(scratch("sub/fifo.bin").c_str(), 0600), 0);
  write_bytes(scratch("sub/fifo.gltf"), gltf_with_buffer("fifo.bin"));
  expect_throws_input_error(scratch("sub/fifo.gltf"), "not a regular file");
}

TEST_F(MeshLoad, OffFilesAreCheckedLineByLineBeforeAssimp) {
  // Variants the format allows load: a keyword with the counts on its line, colours, comments.
  const std::string square = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  for (const std::string& text : {"OFF 4 1 0\n" + square + "4 0 1 2 3\n",
                                  std::string("COFF\n# a comment\n4 1 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n1 1 0 1 0 0 1\n0 1 0 1 0 0 1\n4 0 1 2 3 0.5 0.5 0.5\n"),
                                  "OFF\n4 1 0\n" + square + "4 0 1 2 3 # trailing comment\n"}) {
    SCOPED_TRACE(text);
    write_bytes(scratch("ok.off"), text);
    EXPECT_EQ(pv::load_mesh_file(scratch("ok.off")).indices.size(), 6u);
  }
  const std::pair<std::string, std::string> bad[] = {
      // fuzz_mesh: a face line with fewer indices than it declares made Assimp read out of bounds
      {"OFF\n4 2 0\n" + square + "4 0 1 2 3\n4 10\n", "line 8: cannot read mesh: face 1: 4 corners declared, 1 given"},
      {"OFF\n4 1 0\n" + square + "4 0 1 2 4\n", "line 7: cannot read mesh: face 0: \"4\" is not a vertex index from 0 to 3"},
      {"OFF\n4 1 0\n" + square + "4 0 1 2 3*\n", "line 7: cannot read mesh: face 0: \"3*\" is not a vertex index"},
      {"OFF\n4 1 0\n0 0 0\n1 x 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", "line 4: cannot read mesh: vertex 1: expected 3 or more numbers"},
      {"OFF\n4 1 0\n" + square + "12 0 1 2 3 0 1 2 3 0 1 2 3\n", "line 7: cannot read mesh: face 0: \"12\" corners; expected 1 to 9"},
      {"OFF\n4 2 0\n" + square + "4 0 1 2 3\n", "line 7: cannot read mesh: the file ends after 5 of its 4 vertex and 2 face lines"},
      {"OFF\n4 one 0\n" + square, "line 2: cannot read mesh: expected the counts"},
      {"OFF\n4 1\n" + square + "4 0 1 2 3\n", "line 2: cannot read mesh: expected the counts \"VERTICES FACES EDGES\""},
      {"COFF\n4 1 0\n" + square + "4 0 1 2 3\n", "line 3: cannot read mesh: vertex 0: expected 7 or more numbers"},
      {"4 1 0\n" + square + "4 0 1 2 3\n", "line 1: cannot read mesh: \"4\" is not an OFF keyword Assimp reads"},
      {"nOFF\n3\n4 1 0\n" + square + "4 0 1 2 3\n", "line 1: cannot read mesh: \"nOFF\" is not an OFF keyword"}};
  for (const auto& [text, message] : bad) {
    SCOPED_TRACE(text);
    write_bytes(scratch("bad.off"), text);
    expect_throws_input_error(scratch("bad.off"), message);
  }
}

TEST_F(MeshLoad, ObjMaterialLibrariesAreNeverOpened) {
  // polyview uses no materials. Through ReadFileFromMemory, an mtllib that could not be found made
  // Assimp reparse the OBJ itself as the material file, and a `disp` line at its end then
  // crashed Assimp's MTL parser (fuzz_mesh); one that could be found was opened from anywhere.
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  write_bytes(scratch("reread.obj"), "mtllib none.mtl\n" + triangle + "disp");
  EXPECT_EQ(pv::load_mesh_file(scratch("reread.obj")).indices.size(), 3u);
  write_bytes(scratch("bad.mtl"), "newmtl a\ndisp");
  write_bytes(scratch("named.obj"), "mtllib " + scratch("bad.mtl").string() + "\n" + triangle);
  EXPECT_EQ(pv::load_mesh_file(scratch("named.obj")).indices.size(), 3u);
}

// ---------------------------------------------------------------- paths

TEST_F(MeshLoad, PathProblems) {
  expect_throws_input_error(scratch("missing.ply"), "file not found");
  fs::create_directories(scratch("dir.ply"));
  expect_throws_input_error(scratch("dir.ply"), "is a directory; expected a regular file (a mesh file)");
  write_bytes(scratch("mesh.fbx"), "x");
  expect_throws_input_error(scratch("mesh.fbx"), "unknown extension");
  write_bytes(scratch("mesh.gz"), gzip_stored("x"));
  expect_throws_input_error(scratch("mesh.gz"), "unknown extension");
}

// ---------------------------------------------------------------- normals and bounds

TEST(MeshNormals, AreaWeightedAndDegenerateDefaults) {
  // A unit square in z = 0 as two triangles of different sizes sharing an edge, one isolated
  // vertex and one degenerate triangle.
  pv::Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {5, 5, 5}, {7, 7, 7}};
  m.indices = {0, 1, 2, 0, 2, 3, 5, 5, 5};
  pv::compute_normals(m);
  ASSERT_EQ(m.normals.size(), 6u);
  for (int v = 0; v < 4; ++v) expect_vec_near(m.normals[v], {0, 0, 1}, 1e-6f);
  expect_vec_near(m.normals[4], {0, 0, 1}, 0.0f);  // on no triangle
  expect_vec_near(m.normals[5], {0, 0, 1}, 0.0f);  // only on a degenerate one
  // Area weighting: a vertex shared by a big face along +z and a small one along +x leans to +z.
  pv::Mesh w;
  w.positions = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, -1}, {0, 1, 0}};
  w.indices = {0, 1, 2, 0, 3, 4};  // areas 8 (+z) and 0.5 (+x)
  pv::compute_normals(w);
  expect_vec_near(w.normals[0], glm::normalize(glm::vec3(0.5f, 0.0f, 8.0f)), 1e-6f);
}

TEST(MeshBounds, EmptyAndNonEmpty) {
  const pv::Bounds empty = pv::mesh_bounds(pv::Mesh{});
  EXPECT_EQ(empty.min, glm::vec3(0.0f));
  EXPECT_EQ(empty.max, glm::vec3(0.0f));
  pv::Mesh m;
  m.positions = {{1, -2, 3}, {-1, 5, 0}};
  const pv::Bounds b = pv::mesh_bounds(m);
  EXPECT_EQ(b.min, glm::vec3(-1, -2, 0));
  EXPECT_EQ(b.max, glm::vec3(1, 5, 3));
}
