// The t-DBVM morph (eq. 4): against the renderer's truth at a novel direction (with true inverse
// depths, so what is measured is the warp, blend and de-rectification, not the disparity), a
// captured direction returned as it is, bad weights rejected, and a textured plane at one depth
// moving by exactly the predicted shift.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "ibr/capture_plan.h"
#include "ibr/morph.h"
#include "ibr/novel_view_warp.h"
#include "eval/true_depth.h"
#include "eval/view_error.h"
#include "ibr/view_renderer.h"
#include "ibr/view_triangulation.h"
#include "image/image_io.h"
#include "input_error.h"

namespace {

// The knotted mug at 160x120 from pan 0..60, tilt 0..60 at 30-degree steps (9 views), rendered
// once for the suite, with depth.
struct Capture {
  pv::CaptureSettings settings;
  std::unique_ptr<pv::ViewRenderer> renderer;
  pv::ObjectMovie om;
  pv::ViewTriangulation triangulation;
  std::vector<pv::Image> views;
};

Capture& mug() {
  static Capture* c = [] {
    auto* out = new Capture;
    out->settings.source = "knotted_mug";
    out->settings.width = 160;
    out->settings.height = 120;
    out->renderer = std::make_unique<pv::ViewRenderer>(out->settings, pv::Backend::Auto);
    out->om = out->renderer->object_movie(out->settings);
    out->om.manifest = "mug/manifest.json";
    for (const pv::PanTilt& d : pv::plan_directions({0, 60, 30}, {0, 60, 30}, 0.0, 0)) {
      out->om.views.push_back({"", d.pan, d.tilt, out->renderer->intrinsics()});
      out->views.push_back(out->renderer->render(d));
    }
    out->triangulation = pv::triangulate_views(out->om);
    return out;
  }();
  return *c;
}

struct Novel {
  pv::PreparedTriangle prepared;
  std::array<double, 3> weights{};  // rectification order
  pv::Image truth;
};

Novel prepare_novel(const pv::PanTilt& d) {
  Capture& c = mug();
  const pv::TriangleHit hit = pv::locate_direction(c.triangulation, d.pan, d.tilt);
  Novel n;
  n.prepared = pv::prepare_true_triangle(c.om, c.triangulation, hit.triangle, c.views);
  n.weights =
      pv::weights_in_rectification_order(c.triangulation.triangles[hit.triangle], n.prepared.rectification, hit);
  n.truth = c.renderer->render(d);
  return n;
}

// The baseline without geometry: the three views as captured (each centred on the object)
// blended by the same weights.
pv::Image cross_dissolve(const pv::PreparedTriangle& p, const std::array<double, 3>& w) {
  pv::Image blend = p.originals[0];
  for (size_t i = 0; i < blend.rgba.size(); ++i)
    blend.rgba[i] = static_cast<float>(w[0] * p.originals[0].rgba[i] + w[1] * p.originals[1].rgba[i] +
                                       w[2] * p.originals[2].rgba[i]);
  return blend;
}

// POLYVIEW_MORPH_DUMP=DIR writes the images compared (EXR) there.
void dump(const pv::Image& image, const std::string& name) {
  if (const char* dir = std::getenv("POLYVIEW_MORPH_DUMP"))
    pv::write_image(image, std::string(dir) + "/" + name + ".exr", pv::ImageFormat::Exr, 32, {});
}

TEST(IbrMorph, BeatsTheNearestViewAndACrossDissolveAgainstTheTruth) {
  const pv::Intrinsics& out = mug().renderer->intrinsics();
  struct Case {
    pv::PanTilt direction;
    double min_psnr;  // dB, for both rotations against their truths; measured ~2 dB above
  };
  for (const Case& c : {Case{{14.0, 11.0}, 18.0}, Case{{41.0, 47.0}, 19.0}}) {
    SCOPED_TRACE(testing::Message() << "pan " << c.direction.pan << ", tilt " << c.direction.tilt);
    const Novel n = prepare_novel(c.direction);
    int nearest = 0;
    for (int k = 1; k < 3; ++k)
      if (n.weights[k] > n.weights[nearest]) nearest = k;
    // The paper's blended rotation does not look exactly at the object's center (1.4 and 2.9
    // degrees off the exact camera here), so its truth is rendered with that camera.
    const pv::MorphOptions blended;
    const pv::NovelCamera camera = pv::novel_camera(n.prepared.rectification, n.weights, out, blended);
    const pv::Image truth_blended = mug().renderer->render(camera.center / camera.scale, camera.rotation);
    pv::MorphOptions exact;
    exact.rotation = pv::MorphRotation::Exact;
    const pv::Image morph = pv::morph_view(n.prepared, n.weights, out, blended);
    const pv::Image morph_exact = pv::morph_view(n.prepared, n.weights, out, exact);
    const pv::Image dissolve = cross_dissolve(n.prepared, n.weights);
    const std::string tag = std::to_string(static_cast<int>(c.direction.pan)) + "_";
    dump(morph, tag + "morph");
    dump(truth_blended, tag + "truth_blended");
    dump(morph_exact, tag + "morph_exact");
    dump(n.truth, tag + "truth");
    const double psnr = pv::compare_views(morph, truth_blended).psnr;
    const double psnr_exact = pv::compare_views(morph_exact, n.truth).psnr;
    const double psnr_blended_vs_exact_truth = pv::compare_views(morph, n.truth).psnr;
    const double view = pv::compare_views(n.prepared.originals[nearest], n.truth).psnr;
    const double blend = pv::compare_views(dissolve, n.truth).psnr;
    std::printf(
        "weights %.3f %.3f %.3f: PSNR morph %.2f dB (blended rotation, its truth; %.2f against the exact "
        "truth), morph %.2f dB (exact rotation); nearest view %.2f dB, cross-dissolve %.2f dB\n",
        n.weights[0], n.weights[1], n.weights[2], psnr, psnr_blended_vs_exact_truth, psnr_exact, view, blend);
    EXPECT_GT(psnr, c.min_psnr);
    EXPECT_GT(psnr_exact, c.min_psnr);
    EXPECT_GT(psnr_exact, view + 6.0);
    EXPECT_GT(psnr_exact, blend + 4.0);
  }
}

TEST(IbrMorph, CapturedDirectionReturnsTheViewBitExactly) {
  const Novel n = prepare_novel({30.0, 30.0});
  for (int k = 0; k < 3; ++k) {
    std::array<double, 3> w{0.0, 0.0, 0.0};
    w[k] = 1.0;
    const pv::Image image = pv::morph_view(n.prepared, w, mug().renderer->intrinsics());
    EXPECT_EQ(image.width, n.prepared.originals[k].width);
    EXPECT_TRUE(image.rgba == n.prepared.originals[k].rgba) << "slot " << k;
  }
  // At the captured direction the locator gives weight 1 to that view, and the morph its image.
  Capture& c = mug();
  const pv::TriangleHit hit = pv::locate_direction(c.triangulation, 30.0, 30.0);
  const pv::PreparedTriangle p = pv::prepare_true_triangle(c.om, c.triangulation, hit.triangle, c.views);
  const pv::Image image = pv::morph_view(
      p, pv::weights_in_rectification_order(c.triangulation.triangles[hit.triangle], p.rectification, hit),
      c.renderer->intrinsics());
  EXPECT_TRUE(image.rgba == c.views[4].rgba);  // view 4 = pan 30, tilt 30 (tilt-major)
}

TEST(IbrMorph, BadWeightsAndMapsAreRejectedWithAMessage) {
  const Novel n = prepare_novel({14.0, 11.0});
  const pv::Intrinsics& out = mug().renderer->intrinsics();
  const std::string sum = pv_test::input_error([&] { pv::morph_view(n.prepared, {0.5, 0.3, 0.3}, out); });
  EXPECT_EQ(sum, "weights: (0.5, 0.3, 0.3) sum to 1.1; expected barycentric weights summing to 1 (within 1e-6)");
  const std::string negative = pv_test::input_error([&] { pv::morph_view(n.prepared, {1.2, -0.1, -0.1}, out); });
  EXPECT_EQ(negative, "weights: (1.2, -0.1, -0.1): weight 1 is -0.1; expected barycentric weights, each at least 0");
  pv::PreparedTriangle broken = n.prepared;
  broken.inverse_depth[2].pop_back();
  const std::string map = pv_test::input_error([&] { pv::morph_view(broken, {0.4, 0.3, 0.3}, out); });
  EXPECT_NE(map.find("inverse_depth/2: has "), std::string::npos) << map;
}

TEST(IbrMorph, WeightsFollowTheRectificationsOrder) {
  Capture& c = mug();
  const pv::TriangleHit hit = pv::locate_direction(c.triangulation, 14.0, 11.0);
  const pv::ViewTriangle& tri = c.triangulation.triangles[hit.triangle];
  const pv::Rectification r = pv::rectify_triangle(c.om, tri);
  const std::array<double, 3> w = pv::weights_in_rectification_order(tri, r, hit);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      if (tri.views[j] == r.views[k]) {
        EXPECT_EQ(w[k], hit.weights[j]);
      }
  // The novel center is the hit point of the direction's ray on the centers' plane.
  const glm::dvec3 center = pv::novel_camera(r, w, c.renderer->intrinsics()).center;
  EXPECT_LT(glm::length(glm::normalize(center) - pv::pan_tilt_direction(14.0, 11.0)), 1e-12);
}

TEST(IbrMorph, DerectificationAtACapturedViewUndoesItsHomography) {
  Capture& c = mug();
  const pv::Rectification r = pv::rectify_triangle(c.om, c.triangulation.triangles[0]);
  for (const pv::MorphRotation rotation : {pv::MorphRotation::Blended, pv::MorphRotation::Exact})
    for (int k = 0; k < 3; ++k) {
      std::array<double, 3> w{0.0, 0.0, 0.0};
      w[k] = 1.0;
      pv::MorphOptions options;
      options.rotation = rotation;
      const pv::NovelCamera camera = pv::novel_camera(r, w, c.renderer->intrinsics(), options);
      EXPECT_NEAR(camera.scale, 1.0, 1e-12);
      const glm::dmat3 product = camera.derectification * r.homographies[k];  // view k -> view k
      for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) EXPECT_NEAR(product[col][row] / product[2][2], col == row ? 1.0 : 0.0, 1e-9);
    }
}

// A textured plane at one inverse depth s: each view shows the texture shifted so that the
// warp (p -> p + shift_k s) brings all three onto it. Rectified views are their own originals
// (H_k = I) and the output is the rectified novel view (D = I). Integer displacements: exact.
TEST(IbrMorph, PlaneAtOneDepthMovesByThePredictedShift) {
  const int w = 48, h = 40;
  const float s = 0.25f;
  auto texture = [](int x, int y, int c) {
    return 0.5f + 0.4f * std::sin(0.37f * x + 1.3f * c) * std::cos(0.23f * y - c);
  };
  pv::PreparedTriangle p;
  p.rectification.width = w;
  p.rectification.height = h;
  pv::NovelWarp warp;
  warp.shifts = {glm::dvec2(8, 4), glm::dvec2(-4, 12), glm::dvec2(0, -8)};
  warp.width = w;
  warp.height = h;
  for (int k = 0; k < 3; ++k) {
    p.rectification.homographies[k] = glm::dmat3(1.0);
    const int dx = static_cast<int>(warp.shifts[k].x * s), dy = static_cast<int>(warp.shifts[k].y * s);
    pv::Image& view = p.rectified[k];
    view.width = w;
    view.height = h;
    view.rgba.assign(size_t(w) * h * 4, 0.0f);
    p.inverse_depth[k].assign(size_t(w) * h, s);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 4; ++c) view.rgba[(size_t(y) * w + x) * 4 + c] = c == 3 ? 1.0f : texture(x + dx, y + dy, c);
    p.originals[k] = view;
  }
  const pv::Image novel = pv::warp_to_novel_view(p, warp, {0.2, 0.5, 0.3}, {});
  int compared = 0;
  for (int y = 3; y < h - 4; ++y)  // where all three views reach
    for (int x = 3; x < w - 4; ++x) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(novel.rgba[(size_t(y) * w + x) * 4 + c], texture(x, y, c), 1e-6f);
      ++compared;
    }
  EXPECT_EQ(compared, 41 * 33);

  // A fractional displacement (0.75, -0.5) of one view alone: the novel pixel is the view
  // sampled bilinearly at q - shift s, for every pixel the view reaches.
  warp.shifts = {glm::dvec2(3.0, -2.0), glm::dvec2(0, 0), glm::dvec2(0, 0)};
  for (int k = 1; k < 3; ++k) std::fill(p.rectified[k].rgba.begin(), p.rectified[k].rgba.end(), 0.0f);
  const pv::Image one = pv::warp_to_novel_view(p, warp, {1.0, 0.0, 0.0}, {});
  const pv::Image& view = p.rectified[0];
  auto at = [&](int px, int py, int c) {
    return view.rgba[(size_t(std::min(py, h - 1)) * w + std::min(px, w - 1)) * 4 + c];
  };
  compared = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float qx = static_cast<float>(x) - 0.75f, qy = static_cast<float>(y) + 0.5f;
      if (qx < 0 || qy > h - 1) continue;
      const int ix = static_cast<int>(qx), iy = static_cast<int>(qy);
      const float ax = qx - ix, ay = qy - iy;
      for (int c = 0; c < 4; ++c) {
        const float expected = (1 - ay) * ((1 - ax) * at(ix, iy, c) + ax * at(ix + 1, iy, c)) +
                               ay * ((1 - ax) * at(ix, iy + 1, c) + ax * at(ix + 1, iy + 1, c));
        EXPECT_NEAR(one.rgba[(size_t(y) * w + x) * 4 + c], expected, 1e-5f) << x << ", " << y;
      }
      ++compared;
    }
  EXPECT_EQ(compared, 47 * 39);
}

}  // namespace
