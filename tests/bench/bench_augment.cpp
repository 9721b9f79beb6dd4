// polyview benchmarks (Google Benchmark): augmented-panorama frames at 1920x1080 on interior.exr
// (blender-data): the bunny and the dragon on the desk with their shadows, their object-movie views
// morphed by t-DBVM. Baseline in the same run: the background (GPU dewarp and readback) alone.
//   BM_Background        the dewarp alone
//   BM_AugmentedPan      a pan sequence: the object-observation directions do not change, so each
//                        object's views are morphed once and the frame is background + 4 warps
//   BM_AugmentedRotate   the objects turn (yaw) every frame: 4 novel views morphed per frame
// The object movies (320x240, 30-degree steps) are captured into a temporary folder first; the
// triangles the frames need are prepared before timing starts. Figures go to docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "augment/augmented_renderer.h"
#include "bench_setup.h"
#include "core/error.h"
#include "core/malloc_tuning.h"
#include "ibr/capture_object_movie.h"
#include "ibr/capture_plan.h"

namespace pv {
namespace {

const char* kInterior = "/usr/share/blender/datafiles/studiolights/world/interior.exr";

std::string capture(const std::string& mesh, const std::filesystem::path& folder) {
  if (std::filesystem::exists(folder / "manifest.json")) return folder.string();
  CaptureSettings s;
  s.source = mesh;
  s.pan = {0, 330, 30};
  s.tilt = {0, 60, 30};
  s.width = bench::quick() ? 80 : 320;
  s.height = bench::quick() ? 60 : 240;
  s.output = folder;
  capture_object_movie(s, Backend::Auto);
  return folder.string();
}

// The desk scene of scenes/augmented_desk_two.json at 1920x1080.
Scene desk_scene() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (bench::quick() ? "pv_bench_augment_quick" : "pv_bench_augment");
  Scene s;
  s.file = "bench";
  s.mode = ProjectionMode::Augmented;
  s.output.width = bench::frame_width(1920);
  s.output.height = bench::frame_height(1080);
  AugmentedScene& a = s.augmented;
  a.panorama = kInterior;
  a.exposure = 1.0;
  a.view = {-58.0, -30.0, 45.0, 0.0, s.output.width, s.output.height};
  SrfSpec desk;
  desk.id = "desk";
  desk.view = {-58.0, -32.0, 50.0, 0.0, 640, 480};
  desk.points = {glm::dvec2(536.5, 272.5), glm::dvec2(517, 240), glm::dvec2(300, 279), glm::dvec2(564, 162.5)};
  a.srfs = {desk};
  OmPlacement bunny;
  bunny.object_movie = capture(bench::data_dir() + "/bunny.ply", dir / "bunny");
  bunny.position = {55.0, 250.0};
  bunny.scale = 700.0;
  bunny.yaw = 200.0;
  bunny.shadow.enabled = true;
  bunny.shadow.light = glm::normalize(glm::dvec3(0.5, -0.6, 1.0));
  bunny.shadow.softness = 0.02;
  OmPlacement dragon = bunny;
  dragon.object_movie = capture(bench::data_dir() + "/dragon/dragon_vrip_res2.ply.gz", dir / "dragon");
  dragon.position = {45.0, 380.0};
  dragon.scale = 600.0;
  dragon.yaw = 240.0;
  a.placements = {bunny, dragon};
  return s;
}

struct Fixture {
  Scene scene;
  std::unique_ptr<AugmentedRenderer> renderer;
};

Fixture& fixture() {
  static Fixture* f = [] {
    auto* out = new Fixture;
    out->scene = desk_scene();
    out->renderer = std::make_unique<AugmentedRenderer>(out->scene, Backend::Auto);
    return out;
  }();
  return *f;
}

void BM_Background(benchmark::State& state) {
  Fixture& f = fixture();
  Scene scene = f.scene;
  scene.augmented.placements.clear();  // the same renderer (one GL context), nothing placed
  double pan = -62.0;
  for (auto _ : state) {
    scene.augmented.view.pan = pan += 0.1;
    f.renderer->set_scene(scene);
    benchmark::DoNotOptimize(f.renderer->render(0));
  }
}

void BM_AugmentedPan(benchmark::State& state) {
  Fixture& f = fixture();
  Scene scene = f.scene;
  f.renderer->set_scene(scene);
  f.renderer->render(0);  // the four views, morphed once
  const int morphs = f.renderer->morphs();
  double pan = -62.0;
  for (auto _ : state) {
    scene.augmented.view.pan = pan += 0.1;
    f.renderer->set_scene(scene);
    benchmark::DoNotOptimize(f.renderer->render(0));
  }
  state.counters["morphs_per_frame"] = static_cast<double>(f.renderer->morphs() - morphs) / state.iterations();
}

void BM_AugmentedRotate(benchmark::State& state) {
  Fixture& f = fixture();
  Scene scene = f.scene;
  // Warm-up: the triangles a 6-degree turn passes through, loaded once (NovelViews keeps 4).
  for (int k = 0; k < 6; ++k) {
    for (OmPlacement& p : scene.augmented.placements) p.yaw += 1.0;
    f.renderer->set_scene(scene);
    f.renderer->render(0);
  }
  const int morphs = f.renderer->morphs();
  const Scene start = f.scene;
  int k = 0;
  for (auto _ : state) {
    // A new yaw every frame (never repeated), swinging inside the warm-up's 6 degrees.
    const double turn = 3.0 + 2.9 * std::sin(0.05 * ++k);
    for (size_t i = 0; i < scene.augmented.placements.size(); ++i)
      scene.augmented.placements[i].yaw = start.augmented.placements[i].yaw + turn;
    f.renderer->set_scene(scene);
    benchmark::DoNotOptimize(f.renderer->render(0));
  }
  state.counters["morphs_per_frame"] = static_cast<double>(f.renderer->morphs() - morphs) / state.iterations();
}

BENCHMARK(BM_Background)->Unit(benchmark::kMillisecond)->MinTime(bench::min_time(2.0));
BENCHMARK(BM_AugmentedPan)->Unit(benchmark::kMillisecond)->MinTime(bench::min_time(2.0));
BENCHMARK(BM_AugmentedRotate)->Unit(benchmark::kMillisecond)->MinTime(bench::min_time(2.0));

}  // namespace
}  // namespace pv

int main(int argc, char** argv) {
  pv::keep_large_allocations();
  benchmark::Initialize(&argc, argv);
  pv::bench::require_file("bench_augment", pv::kInterior, "install Debian's blender-data (scripts/setup.sh)");
  pv::bench::require_file("bench_augment", pv::bench::data_dir() + "/bunny.ply", pv::bench::kFetchData);
  pv::bench::require_file("bench_augment", pv::bench::data_dir() + "/dragon/dragon_vrip_res2.ply.gz",
                          pv::bench::kFetchData);
  try {
    benchmark::RunSpecifiedBenchmarks();
  } catch (const pv::InputError& e) {
    std::fprintf(stderr, "bench_augment: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_augment: %s\n", e.what());
    return 1;
  }
  return 0;
}
