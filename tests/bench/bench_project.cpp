// polyview benchmarks: the CPU twin projecting the full Stanford dragon (437,645 vertices) —
// the per-point twin (shaders/singh.glsl through pv::glsl, one thread) against the batch
// project_points (render/cpu_projection.h), for Singh's 8 cameras (issue 3: <= 100 ms) and for
// the linear camera. Linked into bench_render (its main()); figures go to docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "bench_setup.h"
#include "mesh/mesh.h"
#include "render/cpu_projection.h"
#include "render/scene_renderer.h"
#include "render/singh_setup.h"
#include "scene/scene.h"

namespace pv {
namespace {

const Mesh& project_dragon() {
  static const Mesh mesh = load_mesh_file(bench::dragon_path());
  return mesh;
}

// 8 cameras round the dragon (the first GPU benchmark's ring, kept for these figures), base 0.1, positional
// (I 1, R 0.08, k 2) and directional (I 1, R 1, k 1) influence on each; blend `camera` or `points`.
Scene dragon_singh8_scene(BlendMode blend) {
  Scene scene = parse_scene(nlohmann::json::parse(R"({
    "output": {"width": 1920, "height": 1080, "samples": 1},
    "camera": {"eye": [-0.05, 0.2, 0.3], "center": [-0.01, 0.12, 0.0], "fov_y": 40, "near": 0.01, "far": 10},
    "meshes": [{"procedural": "sphere"}]})"),
                            "bench", ".");
  for (int i = 0; i < 8; ++i) {
    const float a = 2.0f * 3.14159265f * static_cast<float>(i) / 8.0f;
    ExploratoryCamera e;
    e.camera = scene.camera;
    e.camera.eye = glm::vec3(-0.01f + 0.3f * std::sin(a), 0.15f, 0.3f * std::cos(a));
    e.base = 0.1f;
    e.positional = {true, 1.0f, 0.08f, 2.0f};
    e.directional = {true, 1.0f, 1.0f, 1.0f};
    scene.cameras.push_back(e);
  }
  scene.mode = ProjectionMode::Singh;
  scene.blend = blend;
  return scene;
}

// The per-point twin, as project_scene called it before the batch function.
void BM_ProjectDragonSingh8_Scalar(benchmark::State& state, BlendMode blend) {
  const std::vector<glm::vec3>& points = project_dragon().positions;
  const PvSingh singh = singh_uniforms(dragon_singh8_scene(blend));
  std::vector<glm::vec3> screen(points.size());
  for (auto _ : state) {
    for (size_t i = 0; i < points.size(); ++i)
      screen[i] = glsl::pv_screen_from_clip(glsl::pv_singh_clip(singh, points[i], glsl::pv_zero_weights()));
    benchmark::DoNotOptimize(screen.data());
  }
  state.counters["vertices"] = static_cast<double>(points.size());
}

// Arg: threads.
void BM_ProjectDragonSingh8(benchmark::State& state, BlendMode blend) {
  const std::vector<glm::vec3>& points = project_dragon().positions;
  const Scene scene = dragon_singh8_scene(blend);
  const PvSingh singh = singh_uniforms(scene);
  std::vector<glm::vec3> screen(points.size());
  for (auto _ : state) {
    project_points(scene_gpu_camera(scene), singh, points, {}, screen, {}, static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(screen.data());
  }
  state.counters["vertices"] = static_cast<double>(points.size());
}

void BM_ProjectDragonLinear_Scalar(benchmark::State& state) {
  const std::vector<glm::vec3>& points = project_dragon().positions;
  const PvCamera camera = scene_gpu_camera(dragon_singh8_scene(BlendMode::Camera));
  std::vector<glm::vec3> screen(points.size());
  for (auto _ : state) {
    for (size_t i = 0; i < points.size(); ++i) screen[i] = project_point(camera, points[i]);
    benchmark::DoNotOptimize(screen.data());
  }
}

// Arg: threads.
void BM_ProjectDragonLinear(benchmark::State& state) {
  const std::vector<glm::vec3>& points = project_dragon().positions;
  const PvCamera camera = scene_gpu_camera(dragon_singh8_scene(BlendMode::Camera));
  const PvSingh linear{};  // setup.x = 0: the linear camera alone
  std::vector<glm::vec3> screen(points.size());
  for (auto _ : state) {
    project_points(camera, linear, points, {}, screen, {}, static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(screen.data());
  }
}

const int kAllThreads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

BENCHMARK_CAPTURE(BM_ProjectDragonSingh8_Scalar, camera, BlendMode::Camera)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(1.0));
BENCHMARK_CAPTURE(BM_ProjectDragonSingh8, camera, BlendMode::Camera)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(kAllThreads)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(1.0));
BENCHMARK_CAPTURE(BM_ProjectDragonSingh8_Scalar, points, BlendMode::Points)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(1.0));
BENCHMARK_CAPTURE(BM_ProjectDragonSingh8, points, BlendMode::Points)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(kAllThreads)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(1.0));
BENCHMARK(BM_ProjectDragonLinear_Scalar)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(bench::min_time(1.0));
BENCHMARK(BM_ProjectDragonLinear)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(kAllThreads)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(1.0));

}  // namespace
}  // namespace pv
