// Triangle soups welded on load (mesh/weld.cpp): a real STL and STL files written here come back
// with shared vertices, smooth normals where the surface is smooth and hard edges past the crease
// angle; meshes that already share vertices are not touched; scalars follow the weld.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include "mesh/mesh.h"

namespace fs = std::filesystem;

namespace {

fs::path data_file(const std::string& relative) {
  const char* env = std::getenv("POLYVIEW_DATA");
  const char* home = std::getenv("HOME");
  const fs::path root =
      env && *env ? fs::path(env) : fs::path(home ? home : "/root") / ".cache" / "polyview-data";
  const fs::path p = root / relative;
  if (!fs::is_regular_file(p))
    throw std::runtime_error("missing test data " + p.string() + ": run scripts/fetch-data.sh");
  return p;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A binary STL of the mesh's triangles: every facet with its own three corners, as STL stores them.
void write_stl(const fs::path& path, const pv::Mesh& m) {
  std::string bytes(80, ' ');
  const auto put = [&](const void* p, size_t n) { bytes.append(static_cast<const char*>(p), n); };
  const uint32_t count = static_cast<uint32_t>(m.indices.size() / 3);
  put(&count, 4);
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (const glm::vec3& v : {n, a, b, c}) put(&v, 12);
    const uint16_t attribute = 0;
    put(&attribute, 2);
  }
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The distinct corner positions of a binary STL, read from its bytes (not through the loader).
size_t distinct_stl_positions(const std::string& bytes) {
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  std::set<std::tuple<float, float, float>> seen;
  for (uint32_t t = 0; t < count; ++t)
    for (int k = 1; k <= 3; ++k) {
      float v[3];
      std::memcpy(v, bytes.data() + 84 + 50 * static_cast<size_t>(t) + 12 * k, 12);
      seen.insert({v[0] + 0.0f, v[1] + 0.0f, v[2] + 0.0f});
    }
  return seen.size();
}

// The distinct "vertex x y z" positions of an ASCII STL, read from its text.
size_t distinct_ascii_stl_positions(const std::string& text) {
  std::set<std::tuple<float, float, float>> seen;
  for (size_t at = text.find("vertex"); at != std::string::npos; at = text.find("vertex", at + 6)) {
    const char* p = text.c_str() + at + 6;
    char* end = nullptr;
    float v[3];
    for (float& c : v) {
      c = std::strtof(p, &end);
      p = end;
    }
    seen.insert({v[0] + 0.0f, v[1] + 0.0f, v[2] + 0.0f});
  }
  return seen.size();
}

double angle_degrees(glm::vec3 a, glm::vec3 b) {
  return std::acos(std::clamp(static_cast<double>(glm::dot(glm::normalize(a), glm::normalize(b))), -1.0, 1.0)) * 180.0 /
         std::numbers::pi;
}

// A prism round the y axis (`sides` flat sides, 360/sides degrees apart) with flat caps fanned
// from their centers: smooth sides under a 60-degree crease, hard rims at 90 degrees.
pv::Mesh make_prism(int sides) {
  pv::Mesh m;
  for (int s = 0; s < sides; ++s) {
    const double a = 2.0 * std::numbers::pi * s / sides;
    m.positions.push_back(glm::vec3(std::cos(a), -1.0, std::sin(a)));
    m.positions.push_back(glm::vec3(std::cos(a), 1.0, std::sin(a)));
  }
  const auto bottom = static_cast<uint32_t>(m.positions.size()), top = bottom + 1;
  m.positions.push_back({0.0f, -1.0f, 0.0f});
  m.positions.push_back({0.0f, 1.0f, 0.0f});
  for (int s = 0; s < sides; ++s) {
    const auto b0 = static_cast<uint32_t>(2 * s), t0 = b0 + 1, b1 = static_cast<uint32_t>(2 * ((s + 1) % sides)), t1 = b1 + 1;
    m.indices.insert(m.indices.end(), {b0, t0, t1, b0, t1, b1, bottom, b0, b1, top, t1, t0});
  }
  return m;
}

class MeshWeld : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("pv_weld_") + info->name() + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path stl(const std::string& name, const pv::Mesh& m) {
    write_stl(dir_ / name, m);
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(MeshWeld, RealStlLoadsWithSharedVertices) {
  // assimp-testmodels' spider: 1,368 facets. As a soup (Assimp's per-facet normals stopped its
  // joining) it loaded with 3,806 vertices; welded, smooth everywhere, one vertex per position.
  const fs::path file = data_file("assimp/STL/Spider_binary.stl");
  const size_t distinct = distinct_stl_positions(read_bytes(file));
  const pv::Mesh smooth = pv::load_mesh_file(file, {180.0f});
  EXPECT_EQ(smooth.indices.size() / 3, 1368u);
  EXPECT_EQ(smooth.positions.size(), distinct);
  EXPECT_LT(distinct, 3806u / 2) << "the file's corners really repeat";
  // The default crease keeps the spider's sharp edges: more vertices, still far fewer than corners.
  const pv::Mesh creased = pv::load_mesh_file(file);
  EXPECT_GE(creased.positions.size(), distinct);
  EXPECT_LT(creased.positions.size(), 3806u);
  // The ASCII file of the same model welds the same way (its positions read from the text here).
  const fs::path text = data_file("assimp/STL/Spider_ascii.stl");
  const pv::Mesh ascii = pv::load_mesh_file(text, {180.0f});
  EXPECT_EQ(ascii.indices.size() / 3, 1368u);
  EXPECT_EQ(ascii.positions.size(), distinct_ascii_stl_positions(read_bytes(text)));
}

TEST_F(MeshWeld, StlSphereIsWeldedWithSmoothNormals) {
  const pv::Mesh sphere = pv::make_sphere(16, 8);  // 16 * 7 + 2 = 114 shared vertices, 256 facets
  ASSERT_EQ(sphere.positions.size(), 114u);
  const pv::Mesh m = pv::load_mesh_file(stl("sphere.stl", sphere));
  EXPECT_EQ(m.positions.size(), 114u);
  EXPECT_EQ(m.indices.size(), sphere.indices.size());
  double worst = 0.0;
  for (size_t v = 0; v < m.positions.size(); ++v) worst = std::max(worst, angle_degrees(m.normals[v], m.positions[v]));
  // Facet normals are up to about 15 degrees off the analytic normal on this sphere.
  RecordProperty("worst_normal_degrees", std::to_string(worst));
  EXPECT_LT(worst, 3.0) << "smooth normals against the sphere's analytic normal";
  const pv::Mesh flat = pv::load_mesh_file(stl("sphere.stl", sphere), {0.0f});
  double flat_worst = 0.0;
  for (size_t v = 0; v < flat.positions.size(); ++v)
    flat_worst = std::max(flat_worst, angle_degrees(flat.normals[v], flat.positions[v]));
  RecordProperty("worst_facet_normal_degrees", std::to_string(flat_worst));
  EXPECT_GT(flat_worst, 10.0) << "crease 0: facet normals, as the soup had";
  EXPECT_LT(flat_worst, 20.0) << "crease 0: every corner has its own face's normal";
}

TEST_F(MeshWeld, CubeKeepsItsCreases) {
  pv::Mesh box = pv::make_box();  // 24 vertices of 8 positions; the STL repeats them per facet
  const pv::Mesh creased = pv::load_mesh_file(stl("box.stl", box));
  ASSERT_EQ(creased.positions.size(), 24u) << "each corner once per face: 90-degree edges stay hard";
  for (size_t t = 0; t < creased.indices.size(); t += 3) {
    const glm::vec3 a = creased.positions[creased.indices[t]];
    const glm::vec3 face = glm::cross(creased.positions[creased.indices[t + 1]] - a, creased.positions[creased.indices[t + 2]] - a);
    for (int k = 0; k < 3; ++k) EXPECT_LT(angle_degrees(creased.normals[creased.indices[t + k]], face), 1e-3);
  }
  // Past 90 degrees the cube's edges are smooth: one vertex per corner, normals off every face.
  const pv::Mesh smooth = pv::load_mesh_file(stl("box.stl", box), {100.0f});
  ASSERT_EQ(smooth.positions.size(), 8u);
  for (const glm::vec3& n : smooth.normals) EXPECT_GT(std::abs(n.x) * std::abs(n.y) * std::abs(n.z), 0.05f);
}

TEST_F(MeshWeld, PrismSidesSmoothRimsHard) {
  const pv::Mesh prism = make_prism(12);  // sides 30 degrees apart, rims at 90
  const pv::Mesh m = pv::load_mesh_file(stl("prism.stl", prism));
  // Sides: one vertex per rim position; caps: their own copy of the rim, and the two centers.
  EXPECT_EQ(m.positions.size(), 12u * 2 * 2 + 2);
  for (size_t v = 0; v < m.positions.size(); ++v) {
    const glm::vec3 p = m.positions[v], n = m.normals[v];
    if (std::abs(n.y) > 0.5f) {
      EXPECT_EQ(n, glm::vec3(0.0f, p.y > 0.0f ? 1.0f : -1.0f, 0.0f)) << v << ": a cap keeps its face normal";
    } else {
      EXPECT_LT(angle_degrees(n, glm::vec3(p.x, 0.0f, p.z)), 1e-3) << v << ": a side's normal is radial";
    }
  }
  // Crease 0: every face flat, no side vertex shared between two sides.
  EXPECT_EQ(pv::load_mesh_file(stl("prism.stl", prism), {0.0f}).positions.size(), 12u * 4 + 12u * 2 + 2);
}

TEST(MeshWeldFunctions, TrianglesThatOnlyTouchAreNoSoup) {
  // Two triangles meeting at one position (a scatter, instances): not a surface cut into facets.
  pv::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {-1, 0, 0}, {0, -1, 0}};
  m.indices = {0, 1, 2, 3, 4, 5};
  EXPECT_FALSE(pv::is_triangle_soup(m));
  // Two triangles of one quad: four positions for six corners (more than half) is not one either;
  // a strip of two quads, six positions for twelve corners, is.
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0},
                 {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 0, 0}, {2, 1, 0}, {1, 1, 0}};
  m.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  EXPECT_TRUE(pv::is_triangle_soup(m));
  m.positions.resize(6);
  m.indices.resize(6);
  EXPECT_FALSE(pv::is_triangle_soup(m));
}

TEST(MeshWeldFunctions, SharedMeshesAreLeftAlone) {
  const pv::Mesh box = pv::make_box();  // shares vertices within each face, carries its own normals
  EXPECT_FALSE(pv::is_triangle_soup(box));
  const pv::Mesh same = pv::share_soup_vertices(box, 60.0f);
  EXPECT_EQ(same.positions, box.positions);
  EXPECT_EQ(same.normals, box.normals);
  EXPECT_EQ(same.indices, box.indices);
  const pv::Mesh bunny = pv::load_mesh_file(data_file("bunny.ply"), {0.0f});  // a real shared mesh
  EXPECT_EQ(bunny.positions.size(), 1889u);
}

// A soup of the sphere's triangles: every corner its own vertex, with a scalar per vertex.
pv::Mesh sphere_soup(bool smooth_normals) {
  const pv::Mesh s = pv::make_sphere(16, 8);
  pv::Mesh soup;
  soup.scalars.push_back({"paint", {}});
  for (uint32_t i : s.indices) {
    soup.indices.push_back(static_cast<uint32_t>(soup.positions.size()));
    soup.positions.push_back(s.positions[i]);
    soup.normals.push_back(s.normals[i]);
    soup.scalars[0].values.push_back(s.positions[i].y);  // equal wherever the position is
  }
  if (!smooth_normals) pv::compute_normals(soup);  // facet normals
  return soup;
}

TEST(MeshWeldFunctions, ScalarsFollowTheWeldAndSubdivisionSharesEdges) {
  const pv::Mesh soup = sphere_soup(false);
  ASSERT_TRUE(pv::is_triangle_soup(soup));
  ASSERT_TRUE(pv::has_facet_normals(soup));
  const pv::Mesh m = pv::share_soup_vertices(soup, 60.0f);
  ASSERT_EQ(m.positions.size(), 114u);
  ASSERT_EQ(m.scalars.size(), 1u);
  ASSERT_EQ(m.scalars[0].values.size(), 114u);
  for (size_t v = 0; v < m.positions.size(); ++v) EXPECT_EQ(m.scalars[0].values[v], m.positions[v].y);
  // A connected mesh: one subdivision adds a vertex per edge (3F/2 of a closed mesh), not three
  // per triangle as the soup would.
  const pv::Mesh fine = pv::subdivide_uniform(m, 1);
  EXPECT_EQ(fine.positions.size(), 114u + 3u * (m.indices.size() / 3) / 2);
  // Different scalars at one position stay apart (a seam of the painted data).
  pv::Mesh seam = soup;
  seam.scalars[0].values[0] = 42.0f;
  EXPECT_EQ(pv::share_soup_vertices(seam, 60.0f).positions.size(), 115u);
}

TEST(MeshWeldFunctions, SoupWithItsOwnNormalsKeepsThem) {
  const pv::Mesh soup = sphere_soup(true);  // the analytic normals written per corner
  ASSERT_FALSE(pv::has_facet_normals(soup));
  const pv::Mesh m = pv::share_soup_vertices(soup, 0.0f);  // the crease does not apply to file normals
  ASSERT_EQ(m.positions.size(), 114u);
  for (size_t v = 0; v < m.positions.size(); ++v) EXPECT_EQ(m.normals[v], m.positions[v]);
}

}  // namespace
