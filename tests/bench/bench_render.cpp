// polyview benchmarks (Google Benchmark): the full Stanford dragon at 1920x1080 — mesh load,
// first frame (context + upload + draw + readback), warm frames per backend. Run by
// scripts/benchmark.sh, which also times the one-shot process; figures go to docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "bench_setup.h"
#include "core/error.h"
#include "core/malloc_tuning.h"
#include "gpu/context.h"
#include "gpu/mesh_renderer.h"
#include "mesh/mesh.h"
#include "render/scene_renderer.h"
#include "scene/scene.h"

namespace pv {
namespace {

const Mesh& dragon() {
  static const Mesh mesh = load_mesh_file(bench::dragon_path());
  return mesh;
}

// The frame size of every frame benchmark (bench_setup.h: small in quick mode).
Scene sized(Scene scene) {
  scene.output.width = bench::frame_width(scene.output.width);
  scene.output.height = bench::frame_height(scene.output.height);
  return scene;
}

Scene dragon_scene() {
  Scene scene = parse_scene(nlohmann::json::parse(R"({
    "output": {"width": 1920, "height": 1080, "samples": 4, "background": [1, 1, 1, 1]},
    "camera": {"eye": [-0.05, 0.2, 0.3], "center": [-0.01, 0.12, 0.0], "fov_y": 40, "near": 0.01, "far": 10},
    "meshes": [{"procedural": "sphere"}]})"),
                            "bench", ".");
  return sized(scene);
}

void BM_LoadDragon(benchmark::State& state) {
  for (auto _ : state) {
    Mesh mesh = load_mesh_file(bench::dragon_path());
    benchmark::DoNotOptimize(mesh.positions.data());
    state.counters["vertices"] = static_cast<double>(mesh.positions.size());
  }
}

// Context creation, upload and one frame with readback: what a one-shot render pays on the GPU side.
void BM_FirstFrame(benchmark::State& state, Backend backend) {
  const Mesh& mesh = dragon();
  const Scene scene = dragon_scene();
  for (auto _ : state) {
    SceneRenderer renderer(scene, {mesh}, backend);
    Image image = renderer.render(0);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}

void BM_WarmFrame(benchmark::State& state, Backend backend) {
  const Mesh& mesh = dragon();
  Scene scene = dragon_scene();
  scene.output.samples = static_cast<int>(state.range(0));
  scene.meshes[0].cull_back_faces = state.range(1) != 0;
  SceneRenderer renderer(scene, {mesh}, backend);
  renderer.render(0);
  for (auto _ : state) {
    Image image = renderer.render(0);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["triangles"] = static_cast<double>(mesh.indices.size() / 3);
}

// Warm frames of `scene` over `mesh` (EGL), with the counter covered: the fraction of pixels
// drawn (alpha > 0.5 over a transparent background), since frames' fragment work differs with it.
void time_warm_frames(benchmark::State& state, const Scene& scene, const Mesh& mesh) {
  SceneRenderer renderer(scene, {mesh}, Backend::Egl);
  Image image = renderer.render(0);
  for (auto _ : state) {
    image = renderer.render(0);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  double covered = 0.0;
  for (size_t i = 3; i < image.rgba.size(); i += 4) covered += image.rgba[i] > 0.5f;
  state.counters["covered"] = covered / static_cast<double>(image.rgba.size() / 4);
}

// Issue 3's benchmark: Singh's blend of 8 cameras on an arc in front of the dragon (70 degrees
// wide), each with a positional influence on its own stretch of the body and a directional one,
// against the plain linear frame of the arc's middle camera, same mesh, same run. No MSAA,
// two-sided. Args: cameras (0 = that linear camera alone), blend (0 camera, 1 points).
// Counter covered = fraction of pixels drawn: the frames' fragment work differs with it.
void BM_WarmFrameSingh(benchmark::State& state) {
  const Mesh& mesh = dragon();
  Scene scene = dragon_scene();
  scene.output.samples = 1;
  scene.output.background = glm::vec4(0.0f);  // alpha = coverage
  const glm::vec3 center(-0.01f, 0.12f, 0.0f);
  auto arc_camera = [&](float degrees) {
    const float a = glm::radians(degrees);
    LinearCamera c = scene.camera;
    c.eye = center + glm::vec3(0.3f * std::sin(a), 0.08f, 0.3f * std::cos(a));
    c.center = center;
    return c;
  };
  scene.camera = arc_camera(0.0f);
  for (int i = 0; i < state.range(0); ++i) {
    ExploratoryCamera e;
    e.camera = arc_camera(-35.0f + 10.0f * static_cast<float>(i));
    e.camera.center = center + glm::vec3(-0.08f + 0.023f * static_cast<float>(i), 0.0f, 0.0f);
    e.base = 0.05f;
    e.positional = {true, 1.0f, 0.06f, 2.0f};
    e.directional = {true, 0.5f, 1.0f, 1.0f};
    scene.cameras.push_back(e);
  }
  if (!scene.cameras.empty()) {
    scene.mode = ProjectionMode::Singh;
    scene.camera = scene.cameras[0].camera;
  }
  scene.blend = state.range(1) ? BlendMode::Points : BlendMode::Camera;
  time_warm_frames(state, scene, mesh);
}

// Issue 4's benchmark: the full dragon with 4 widgets (an unwrap of the far side, two fish-eyes,
// a clipping section) against the plain linear frame of the default camera, same run. No MSAA,
// two-sided, EGL. Arg: widgets (0 = the linear frame). Counter covered as above.
void BM_WarmFrameWidgets(benchmark::State& state) {
  const Mesh& mesh = dragon();
  Scene scene = dragon_scene();
  scene.output.samples = 1;
  scene.output.background = glm::vec4(0.0f);
  scene.camera.eye = glm::vec3(-0.01f, 0.16f, 0.42f);
  if (state.range(0) > 0) {
    scene = parse_scene(nlohmann::json::parse(R"({
      "output": {"width": 1920, "height": 1080, "samples": 1},
      "camera": {"eye": [-0.01, 0.16, 0.42], "center": [-0.01, 0.12, 0.0], "fov_y": 40, "near": 0.01, "far": 10},
      "meshes": [{"procedural": "sphere"}],
      "widgets": [
        {"type": "unwrap", "id": "back", "sphere": {"center": [0.0, 0.12, -0.03], "r_in": 0.02, "r_out": 0.035}, "normal": [0, 0, -1]},
        {"type": "fisheye", "id": "head", "sphere": {"center": [-0.08, 0.15, 0.0], "r_in": 0.01, "r_out": 0.025}, "magnification": 2},
        {"type": "fisheye", "id": "tail", "sphere": {"center": [0.06, 0.1, 0.0], "r_in": 0.01, "r_out": 0.02}, "magnification": 1.5},
        {"type": "clip", "id": "belly", "box": {"center": [0.0, 0.08, 0.0], "size": [0.04, 0.03, 0.06]}}]})"),
                        "bench", ".");
    scene = sized(scene);
  }
  time_warm_frames(state, scene, mesh);
}

// Issue 5's benchmark: the full dragon as a keyframe panorama of 11 keyframes on an arc in front
// of it (weights by eq. 5 as painted values, a points blend) against the linear frame of the
// middle keyframe, same run. No MSAA, two-sided, EGL. Arg: keyframes (0 = the linear frame).
void BM_WarmFramePanorama(benchmark::State& state) {
  const Mesh& mesh = dragon();
  Scene scene = dragon_scene();
  scene.output.samples = 1;
  scene.output.background = glm::vec4(0.0f);
  const glm::vec3 center(-0.01f, 0.12f, 0.0f);
  auto arc = [&](float degrees) {
    LinearCamera c = scene.camera;
    c.eye = center + glm::vec3(0.3f * std::sin(glm::radians(degrees)), 0.05f, 0.3f * std::cos(glm::radians(degrees)));
    c.center = center;
    return c;
  };
  scene.camera = arc(0.0f);
  if (state.range(0) > 0) {
    scene.mode = ProjectionMode::Panorama;
    for (int i = 0; i < state.range(0); ++i)
      scene.panorama.keyframes.push_back(arc(-75.0f + 15.0f * static_cast<float>(i)));
  }
  time_warm_frames(state, scene, mesh);
}

BENCHMARK(BM_LoadDragon)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(bench::iterations(3));
BENCHMARK_CAPTURE(BM_FirstFrame, egl, Backend::Egl)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(bench::iterations(3));
BENCHMARK_CAPTURE(BM_FirstFrame, osmesa, Backend::OSMesa)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(bench::iterations(3));
// Args: samples per pixel, back-face culling (0 = two-sided, the default; 1 = "back_faces": "cull").
BENCHMARK_CAPTURE(BM_WarmFrame, egl, Backend::Egl)
    ->ArgNames({"samples", "cull"})
    ->ArgsProduct({{1, 4}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(2.0));
BENCHMARK(BM_WarmFramePanorama)
    ->ArgName("keyframes")
    ->Arg(0)
    ->Arg(11)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(2.0));
BENCHMARK(BM_WarmFrameWidgets)
    ->ArgName("widgets")
    ->Arg(0)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(2.0));
BENCHMARK(BM_WarmFrameSingh)
    ->ArgNames({"cameras", "blend"})
    ->Args({0, 0})
    ->Args({8, 0})
    ->Args({8, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(2.0));
BENCHMARK_CAPTURE(BM_WarmFrame, osmesa, Backend::OSMesa)
    ->ArgNames({"samples", "cull"})
    ->ArgsProduct({{1, 4}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(2.0));

}  // namespace
}  // namespace pv

int main(int argc, char** argv) {
  const bool tuned = pv::keep_large_allocations();
  benchmark::Initialize(&argc, argv);
  pv::bench::require_file("bench_render", pv::bench::dragon_path(), pv::bench::kFetchData);
  benchmark::AddCustomContext("malloc_tuning", tuned ? "on" : "off");
  benchmark::AddCustomContext("quick",
                              pv::bench::quick() ? "yes (POLYVIEW_BENCH_QUICK: the numbers mean nothing)" : "no");
  try {
    benchmark::RunSpecifiedBenchmarks();
  } catch (const pv::InputError& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 1;
  }
  benchmark::Shutdown();
  return 0;
}
