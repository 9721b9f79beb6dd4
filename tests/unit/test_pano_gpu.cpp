// The GPU dewarp against its CPU reference (the same mapping, bilinear from the base level):
// where the view magnifies the panorama (mip level 0) on a smooth synthetic panorama and on
// blender-data's interior.exr; across the seam at pan 180 where it minifies (no mip-level line);
// and HDR radiance survives the float texture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "image/image_io.h"
#include "pano/dewarp.h"
#include "pano_fixtures.h"

namespace pv {
namespace {

struct Difference {
  double max = 0.0;   // largest |gpu - cpu| over pixels and channels
  double p999 = 0.0;  // its 99.9th percentile
  double mean = 0.0;
  int worst_x = 0, worst_y = 0;
};

// Per pixel, the largest channel difference relative to max(1, the CPU value): radiance errors
// scale with radiance in an HDR image.
Difference compare(const Image& gpu, const Image& cpu) {
  Difference d;
  std::vector<double> e;
  for (int y = 0; y < cpu.height; ++y)
    for (int x = 0; x < cpu.width; ++x) {
      double worst = 0.0;
      for (int c = 0; c < 4; ++c) {
        const size_t i = (static_cast<size_t>(y) * cpu.width + x) * 4 + c;
        worst = std::max(worst, std::abs(gpu.rgba[i] - cpu.rgba[i]) / std::max(1.0, std::abs(double(cpu.rgba[i]))));
      }
      if (worst > d.max) {
        d.max = worst;
        d.worst_x = x;
        d.worst_y = y;
      }
      d.mean += worst;
      e.push_back(worst);
    }
  d.mean /= e.size();
  std::sort(e.begin(), e.end());
  d.p999 = e[static_cast<size_t>(0.999 * (e.size() - 1))];
  return d;
}

class DewarpGpu : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = create_gl_context(Backend::Auto).release(); }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  static GlContext* context_;
};
GlContext* DewarpGpu::context_ = nullptr;

using pv_test::make_view;

TEST_F(DewarpGpu, MatchesTheCpuReferenceWhereItMagnifies) {
  // 512x256: a texel is 0.70 degrees; these views have 0.16-0.21 degree pixels (mip level 0).
  const Panorama pano = pv_test::smooth_panorama(512, 256);
  PanoramaDewarper dewarper(*context_, pano);
  for (const DewarpedView& v : {make_view(0, 0, 40, 256, 192), make_view(180, 10, 40, 256, 192),
                                make_view(-135, 45, 30, 240, 180), make_view(70, -50, 35, 200, 200)}) {
    const Difference d = compare(dewarper.render(v), dewarp_cpu(pano, v));
    std::printf("smooth pan %g tilt %g: max %.3g p99.9 %.3g mean %.3g at (%d, %d)\n", v.pan, v.tilt, d.max, d.p999,
                d.mean, d.worst_x, d.worst_y);
    // Measured 5e-6 on llvmpipe (float filter weights); hardware with 8-bit weights is within 1e-4 here.
    EXPECT_LT(d.max, 1e-4) << "pan " << v.pan << " tilt " << v.tilt;
  }
}

TEST_F(DewarpGpu, NoLineAtTheSeamWhereItMinifies) {
  // 0.70-degree texels, ~2.8-degree pixels: mip level ~2. On a smooth panorama the mip levels
  // equal the base level's bilinear lookup closely, except where derivatives on the wrapped u
  // would pick the coarsest level (the whole panorama's average) along the seam.
  const Panorama pano = pv_test::smooth_panorama(512, 256);
  PanoramaDewarper dewarper(*context_, pano);
  // Odd widths put the seam inside a 2x2 quad of pixels (with an even width centered on the
  // seam it falls between quads, and the broken derivatives would go unseen).
  for (const DewarpedView& v :
       {make_view(179, 0, 90, 33, 33), make_view(180, 30, 90, 33, 31), make_view(-180, -40, 80, 45, 31)}) {
    const Difference d = compare(dewarper.render(v), dewarp_cpu(pano, v));
    std::printf("seam pan %g tilt %g: max %.3g p99.9 %.3g mean %.3g at (%d, %d)\n", v.pan, v.tilt, d.max, d.p999,
                d.mean, d.worst_x, d.worst_y);
    // Without the unwrapping the seam column is off by 0.3-0.4 (the panorama's average).
    EXPECT_LT(d.max, 5e-3) << "pan " << v.pan << " tilt " << v.tilt << " at (" << d.worst_x << ", " << d.worst_y << ")";
  }
}

// The box-filtered truth of a view: the mean of n x n bilinear lookups spread over each pixel.
Image supersampled(const Panorama& pano, const DewarpedView& v, int n) {
  DewarpedView fine = v;
  fine.width *= n;
  fine.height *= n;
  fine.focal_px = focal_length_px(v) * n;  // the same rays: pixel centers map (x + 0.5) n - 0.5
  const Image big = dewarp_cpu(pano, fine);
  Image out;
  out.width = v.width;
  out.height = v.height;
  out.rgba.assign(static_cast<size_t>(v.width) * v.height * 4, 0.0f);
  for (int y = 0; y < fine.height; ++y)
    for (int x = 0; x < fine.width; ++x)
      for (int c = 0; c < 4; ++c)
        out.rgba[(static_cast<size_t>(y / n) * v.width + x / n) * 4 + c] +=
            big.rgba[(static_cast<size_t>(y) * fine.width + x) * 4 + c] / float(n * n);
  return out;
}

TEST_F(DewarpGpu, AnisotropicNearThePole) {
  // Bands of constant tilt, 7.5 degrees apart, seen at tilt 40-84: near the top a pixel covers
  // under a texel in v but up to ~8 in u. Filtering by the footprint's width (anisotropic) keeps
  // the bands; by its length (isotropic trilinear) it washes them out. Measured on llvmpipe:
  // mean 0.0031, p99.9 0.069 against the 8x8 supersampled truth; with one probe (isotropic)
  // mean 0.023, p99.9 0.31. (Within a pixel or two of the pole itself no derivative-based filter
  // is right: u turns all the way round there.)
  Panorama pano = pv_test::smooth_panorama(512, 256);
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 512; ++i) {
      float* p = &pano.image.rgba[(static_cast<size_t>(j) * 512 + i) * 4];
      p[0] = p[1] = p[2] = 0.5f + 0.4f * static_cast<float>(std::sin(2.0 * M_PI * 24.0 * (j + 0.5) / 256.0));
    }
  PanoramaDewarper dewarper(*context_, pano);
  const DewarpedView v = make_view(0, 62, 44, 96, 72);
  const Image truth = supersampled(pano, v, 8);
  const Difference d = compare(dewarper.render(v), truth);
  std::printf("pole bands: max %.3g p99.9 %.3g mean %.3g at (%d, %d)\n", d.max, d.p999, d.mean, d.worst_x, d.worst_y);
  EXPECT_LT(d.mean, 0.008);
  EXPECT_LT(d.p999, 0.15);
}

TEST_F(DewarpGpu, MatchesTheCpuReferenceOnInteriorExr) {
  PV_REQUIRE_INTERIOR_EXR();
  const Panorama pano = load_panorama(pv_test::kInteriorExr, PanoProjection::Equirectangular);
  PanoramaDewarper dewarper(*context_, pano);
  // 1024x512: 0.35-degree texels; 50 degrees over 240 rows is 0.21 degrees a pixel (mip level 0
  // up to tilt ~50, where a texel's width shrinks to 0.23 degrees).
  for (const DewarpedView& v : {make_view(-70, -30, 50, 320, 240), make_view(180, 0, 50, 320, 240)}) {
    const Image gpu = dewarper.render(v);
    const Difference d = compare(gpu, dewarp_cpu(pano, v));
    std::printf("interior pan %g tilt %g: max %.3g p99.9 %.3g mean %.3g at (%d, %d)\n", v.pan, v.tilt, d.max, d.p999,
                d.mean, d.worst_x, d.worst_y);
    // Measured p99.9 2.9e-4, max 2.3e-3 (relative to max(1, radiance)): a float's rounding of the
    // lookup position, times the panorama's steepest edges (lamps of radiance ~3e4).
    EXPECT_LT(d.p999, 1e-3);
    EXPECT_LT(d.max, 1e-2);
  }
}

TEST_F(DewarpGpu, HdrRadianceSurvives) {
  Panorama pano = pv_test::smooth_panorama(64, 32);
  for (size_t i = 0; i < pano.image.rgba.size(); i += 4) pano.image.rgba[i] = 70000.0f;  // beyond half's range
  PanoramaDewarper dewarper(*context_, pano);
  const Image image = dewarper.render(make_view(10, 5, 20, 16, 16));
  EXPECT_FLOAT_EQ(image.rgba[0], 70000.0f);
  EXPECT_GE(dewarper.filtering().mip_levels, 7);
}

}  // namespace
}  // namespace pv
