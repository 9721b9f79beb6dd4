// polyview benchmarks (Google Benchmark): the t-DBVM morph (eq. 4) of a 640x480 novel view from a
// prepared triangle in memory — the knotted mug captured at 30-degree steps, true inverse depths
// from the renderer — and its PSNR against the renderer's truth. Figures go to docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <memory>

#include "bench_setup.h"
#include "core/malloc_tuning.h"
#include "ibr/capture_plan.h"
#include "ibr/morph.h"
#include "eval/true_depth.h"
#include "eval/view_error.h"
#include "ibr/view_renderer.h"
#include "ibr/view_triangulation.h"

namespace pv {
namespace {

struct MorphCase {
  std::unique_ptr<ViewRenderer> renderer;
  PreparedTriangle prepared;
  std::array<double, 3> weights{};
  PanTilt direction{14.0, 11.0};
};

// Six views (pan 0, 30, 60 x tilt 0, 30) rendered once; the triangle holding pan 14, tilt 11.
const MorphCase& mug_case() {
  static const MorphCase* c = [] {
    auto* out = new MorphCase;
    CaptureSettings s;
    s.source = "knotted_mug";
    s.width = bench::quick() ? 160 : 640;
    s.height = bench::quick() ? 120 : 480;
    out->renderer = std::make_unique<ViewRenderer>(s, Backend::Auto);
    ObjectMovie om = out->renderer->object_movie(s);
    om.manifest = "bench/manifest.json";
    std::vector<Image> views;
    for (const PanTilt& d : plan_directions({0, 60, 30}, {0, 30, 30}, 0.0, 0)) {
      om.views.push_back({"", d.pan, d.tilt, out->renderer->intrinsics()});
      views.push_back(out->renderer->render(d));
    }
    const ViewTriangulation t = triangulate_views(om);
    const TriangleHit hit = locate_direction(t, out->direction.pan, out->direction.tilt);
    out->prepared = prepare_true_triangle(om, t, hit.triangle, views);
    out->weights = weights_in_rectification_order(t.triangles[hit.triangle], out->prepared.rectification, hit);
    return out;
  }();
  return *c;
}

// Arg: 0 = blended rotation (the paper's), 1 = exact.
void BM_Morph(benchmark::State& state) {
  const MorphCase& c = mug_case();
  MorphOptions options;
  options.rotation = state.range(0) ? MorphRotation::Exact : MorphRotation::Blended;
  const Intrinsics& out = c.renderer->intrinsics();
  Image image;
  for (auto _ : state) {
    image = morph_view(c.prepared, c.weights, out, options);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  const NovelCamera camera = novel_camera(c.prepared.rectification, c.weights, out, options);
  const Image truth = c.renderer->render(camera.center / camera.scale, camera.rotation);
  state.counters["psnr_db"] = compare_views(image, truth).psnr;
  state.counters["canvas_px"] = double(c.prepared.rectification.width) * c.prepared.rectification.height;
}

BENCHMARK(BM_Morph)
    ->ArgName("exact")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(bench::min_time(2.0));

}  // namespace
}  // namespace pv

int main(int argc, char** argv) {
  const bool tuned = pv::keep_large_allocations();
  benchmark::Initialize(&argc, argv);
  benchmark::AddCustomContext("malloc_tuning", tuned ? "on" : "off");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
