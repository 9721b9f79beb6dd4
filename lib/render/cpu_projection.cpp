#include "render/cpu_projection.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"

// The same math as shaders/singh.glsl and projection.glsl, copied by hand and reorganised for many
// points (the one place outside shaders/ that rewrites their formulas; each copy below names its
// original): one block of points at a time,
// each quantity an array over the block (structure of arrays), cameras in the outer loop and points
// in the inner one, so that every per-camera branch and constant leaves the inner loop and the
// compiler can vectorise it. Every operation is the GLSL's, in the GLSL's order (GLM's dot sums
// x + y + z left to right), so results match the per-point twin to the last bit or nearly: the one
// deliberate change is pow(t, k) computed as products when the decay k is 1, 2, 3 or 4.
namespace pv {
namespace {

constexpr int kBlock = 64;                   // points per block (the inner loops' trip count)
constexpr std::size_t kChunk = 8192;         // points a thread takes at a time
constexpr std::size_t kMinThreaded = 16384;  // fewer points: the calling thread alone

// A block of points and the per-point quantities computed for it.
struct Block {
  alignas(64) float px[kBlock], py[kBlock], pz[kBlock];
  alignas(64) float w[kMaxCameras][kBlock];  // raw, then normalised weight of each camera
  alignas(64) float d[kBlock];               // drop-off argument (distance or directional u)
  alignas(64) float sum[kBlock];
  // Blended camera (`camera` mode): eye, lens (zoom, near, far), cop, viewport, depth range,
  // rotation moment M (its 10 distinct entries, kMoment), rotation q. The aspect is the master's.
  // `points` mode and the linear camera use sx, sy, sz.
  alignas(64) float ex[kBlock], ey[kBlock], ez[kBlock];
  alignas(64) float zoom[kBlock], near[kBlock], far[kBlock];
  alignas(64) float copx[kBlock], copy[kBlock];
  alignas(64) float vsx[kBlock], vsy[kBlock], vtx[kBlock], vty[kBlock], z0[kBlock], z1[kBlock];
  alignas(64) float m[10][kBlock];
  alignas(64) float qx[kBlock], qy[kBlock], qz[kBlock], qw[kBlock];
  alignas(64) float sx[kBlock], sy[kBlock], sz[kBlock];
};

// pow(t, k) for t in (0, 1]: products for the small integer decays (pow is the costliest step
// and does not vectorise). t * t is correctly rounded, as glibc's powf is; t^3 and t^4 are taken
// in double (t * t exact there) and rounded once to float, so that they too are powf's result
// but for the rare double rounding, instead of being up to 1.5 ulp off as float products are.
enum class Power { One, Two, Three, Four, Any };

Power power_of(float k) {
  if (k == 1.0f) return Power::One;
  if (k == 2.0f) return Power::Two;
  if (k == 3.0f) return Power::Three;
  if (k == 4.0f) return Power::Four;
  return Power::Any;
}

template <Power P>
inline float power(float t, float k) {
  if constexpr (P == Power::One) return t;
  if constexpr (P == Power::Two) return t * t;
  if constexpr (P == Power::Three) return static_cast<float>(static_cast<double>(t) * t * t);
  if constexpr (P == Power::Four) {
    const double t2 = static_cast<double>(t) * t;
    return static_cast<float>(t2 * t2);
  }
  if constexpr (P == Power::Any) return std::pow(t, k);
}

// w += I * pv_dropoff(d, R, k) over the block; falloff = (I, R, k, on).
// Copy of pv_dropoff (shaders/singh.glsl), pow as power<P>.
template <Power P>
void add_dropoff(float* w, const float* d, glm::vec4 falloff) {
  const float intensity = falloff.x, radius = falloff.y, decay = falloff.z;
  for (int j = 0; j < kBlock; ++j) {
    const float t = 1.0f - glm::clamp(d[j] / radius, 0.0f, 1.0f);
    const float p = power<P>(t, decay);  // unconditionally, so the loop has no branch
    w[j] += intensity * (t > 0.0f ? p : 0.0f);
  }
}

void add_dropoff(float* w, const float* d, glm::vec4 falloff) {
  switch (power_of(falloff.z)) {
    case Power::One:
      return add_dropoff<Power::One>(w, d, falloff);
    case Power::Two:
      return add_dropoff<Power::Two>(w, d, falloff);
    case Power::Three:
      return add_dropoff<Power::Three>(w, d, falloff);
    case Power::Four:
      return add_dropoff<Power::Four>(w, d, falloff);
    case Power::Any:
      return add_dropoff<Power::Any>(w, d, falloff);
  }
}

// Raw weight of camera i over the block; painted: the block's first point's painted values, or null.
// Copy of pv_raw_weight and pv_raw_weight_with (shaders/singh.glsl).
void raw_weights(Block& b, const PvCamera& c, const PvInfluence& f, int i, const PvWeights* painted, int m) {
  float* w = b.w[i];
  const float base = f.center.w;
  for (int j = 0; j < kBlock; ++j) w[j] = base;
  if (f.positional.w > 0.5f) {
    // length(p - center): pv_raw_weight_with's positional term (shaders/singh.glsl)
    const float cx = f.center.x, cy = f.center.y, cz = f.center.z;
    for (int j = 0; j < kBlock; ++j) {
      const float dx = b.px[j] - cx, dy = b.py[j] - cy, dz = b.pz[j] - cz;
      b.d[j] = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    add_dropoff(w, b.d, f.positional);
  }
  if (f.directional.w > 0.5f) {
    // pv_directional_u (shaders/singh.glsl) of pv_view_point (shaders/projection.glsl); behind the
    // camera (depth <= 0) no directional weight, as pv_raw_weight_with: an infinite u gives a drop-off of 0.
    const float ex = c.eye.x, ey = c.eye.y, ez = c.eye.z;
    const float rx = c.right.x, ry = c.right.y, rz = c.right.z;
    const float ux = c.up.x, uy = c.up.y, uz = c.up.z;
    const float fx = c.forward.x, fy = c.forward.y, fz = c.forward.z;
    const float zoom = c.lens.x, aspect = c.lens.y;
    const float behind = std::numeric_limits<float>::infinity();
    for (int j = 0; j < kBlock; ++j) {
      const float dx = b.px[j] - ex, dy = b.py[j] - ey, dz = b.pz[j] - ez;
      const float vx = dx * rx + dy * ry + dz * rz;
      const float vy = dx * ux + dy * uy + dz * uz;
      const float vz = dx * fx + dy * fy + dz * fz;
      const float u = glm::max(glm::abs(vx) * zoom / (aspect * vz), glm::abs(vy) * zoom / vz);
      b.d[j] = vz > 0.0f ? u : behind;
    }
    add_dropoff(w, b.d, f.directional);
  }
  if (f.painted.w > 0.5f && painted != nullptr) {
    const float intensity = f.painted.x;
    for (int j = 0; j < m; ++j) w[j] += intensity * glsl::pv_weight_at(painted[j], i);
  }
}

// w_i / sum over the block, or the master alone when the sum is below 1e-6.
// Copy of pv_normalize_weights (shaders/singh.glsl).
void normalize_weights(Block& b, int n, int master) {
  for (int j = 0; j < kBlock; ++j) b.sum[j] = 0.0f;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < kBlock; ++j) b.sum[j] += b.w[i][j];
  for (int i = 0; i < n; ++i) {
    const float fallback = i == master ? 1.0f : 0.0f;
    for (int j = 0; j < kBlock; ++j) {
      const float wi = b.w[i][j] / b.sum[j];
      b.w[i][j] = b.sum[j] < 1e-6f ? fallback : wi;
    }
  }
}

// Canonical screen position of the block's points under camera c, times the weight `weight`
// (null: 1) and added to s (set when add is false). Copy of pv_view_point, pv_clip_from_view and
// pv_screen_from_clip (shaders/projection.glsl).
void add_camera_screen(Block& b, const PvCamera& c, const float* weight, bool add) {
  const float ex = c.eye.x, ey = c.eye.y, ez = c.eye.z;
  const float rx = c.right.x, ry = c.right.y, rz = c.right.z;
  const float ux = c.up.x, uy = c.up.y, uz = c.up.z;
  const float fx = c.forward.x, fy = c.forward.y, fz = c.forward.z;
  const float zoom = c.lens.x, aspect = c.lens.y, n = c.lens.z, f = c.lens.w;
  const float copx = c.cop.x, copy = c.cop.y;
  const float vsx = c.viewport.x, vsy = c.viewport.y, vtx = c.viewport.z, vty = c.viewport.w;
  const float z0 = c.depth_range.x, z1 = c.depth_range.y;
  for (int j = 0; j < kBlock; ++j) {
    const float dx = b.px[j] - ex, dy = b.py[j] - ey, dz = b.pz[j] - ez;
    const float vx = dx * rx + dy * ry + dz * rz;
    const float vy = dx * ux + dy * uy + dz * uz;
    const float w = dx * fx + dy * fy + dz * fz;
    const float x = vx * zoom / aspect;
    const float y = vy * zoom;
    const float zw = (f / (f - n)) * (w - n);
    const float xs = vsx * (x + copx * w) + vtx * w;
    const float ys = vsy * (y + copy * w) + vty * w;
    const float zs = z0 * w + (z1 - z0) * zw;
    const float sx = xs / w, sy = ys / w, sz = 0.5f * ((2.0f * zs - w) / w) + 0.5f;
    if (!add) {
      b.sx[j] = sx, b.sy[j] = sy, b.sz[j] = sz;
    } else {
      const float wi = weight[j];
      b.sx[j] += wi * sx, b.sy[j] += wi * sy, b.sz[j] += wi * sz;
    }
  }
}

// Screen positions averaged with the weights, then through the point blend's clip position (w = 1)
// back to the screen, as the vertex program does. Copy of pv_blend_points and the points branch of
// pv_singh_clip_weighted (shaders/singh.glsl).
void blend_points(Block& b, const PvSingh& singh, glm::vec3* out, int m) {
  for (int j = 0; j < kBlock; ++j) b.sx[j] = b.sy[j] = b.sz[j] = 0.0f;
  for (int i = 0; i < singh.setup.x; ++i) add_camera_screen(b, singh.cameras[i], b.w[i], true);
  for (int j = 0; j < m; ++j)
    out[j] = glsl::pv_screen_from_clip(glm::vec4(b.sx[j], b.sy[j], 2.0f * b.sz[j] - 1.0f, 1.0f));
}

// The 10 distinct entries of a symmetric 4x4 matrix: entry (r, c) is kMoment[r][c] of them.
constexpr int kMoment[4][4] = {{0, 1, 2, 3}, {1, 4, 5, 6}, {2, 5, 7, 8}, {3, 6, 8, 9}};

// M <- M M / trace(M M) over the block, `squarings` times. Copy of pv_square_symmetric
// (shaders/singh.glsl): entry (r, c) is column r . column c, summed as GLM's dot,
// (x + y) + (z + w). One loop over the points per squaring, the 10 entries in locals, so that it
// vectorises.
void square_moments(Block& b, int squarings) {
  float(&m)[10][kBlock] = b.m;
  for (int k = 0; k < squarings; ++k) {
    for (int j = 0; j < kBlock; ++j) {
      const float m00 = m[0][j], m01 = m[1][j], m02 = m[2][j], m03 = m[3][j], m11 = m[4][j];
      const float m12 = m[5][j], m13 = m[6][j], m22 = m[7][j], m23 = m[8][j], m33 = m[9][j];
      const float a00 = (m00 * m00 + m01 * m01) + (m02 * m02 + m03 * m03);
      const float a01 = (m00 * m01 + m01 * m11) + (m02 * m12 + m03 * m13);
      const float a02 = (m00 * m02 + m01 * m12) + (m02 * m22 + m03 * m23);
      const float a03 = (m00 * m03 + m01 * m13) + (m02 * m23 + m03 * m33);
      const float a11 = (m01 * m01 + m11 * m11) + (m12 * m12 + m13 * m13);
      const float a12 = (m01 * m02 + m11 * m12) + (m12 * m22 + m13 * m23);
      const float a13 = (m01 * m03 + m11 * m13) + (m12 * m23 + m13 * m33);
      const float a22 = (m02 * m02 + m12 * m12) + (m22 * m22 + m23 * m23);
      const float a23 = (m02 * m03 + m12 * m13) + (m22 * m23 + m23 * m33);
      const float a33 = (m03 * m03 + m13 * m13) + (m23 * m23 + m33 * m33);
      const float s = 1.0f / (((a00 + a11) + a22) + a33);
      m[0][j] = s * a00, m[1][j] = s * a01, m[2][j] = s * a02, m[3][j] = s * a03, m[4][j] = s * a11;
      m[5][j] = s * a12, m[6][j] = s * a13, m[7][j] = s * a22, m[8][j] = s * a23, m[9][j] = s * a33;
    }
  }
}

// The principal eigenvector after the squarings, into qx..qw: the column of largest diagonal
// entry (the first of equals), normalised as GLM does (v * (1 / sqrt(dot(v, v)))). Copy of
// pv_principal_quaternion's end (shaders/singh.glsl), with selects instead of an index.
void principal_columns(Block& b) {
  const float(&m)[10][kBlock] = b.m;
  for (int j = 0; j < kBlock; ++j) {
    float x = m[0][j], y = m[1][j], z = m[2][j], w = m[3][j], best = m[0][j];
    const bool c1 = m[4][j] > best;
    x = c1 ? m[1][j] : x, y = c1 ? m[4][j] : y, z = c1 ? m[5][j] : z, w = c1 ? m[6][j] : w;
    best = c1 ? m[4][j] : best;
    const bool c2 = m[7][j] > best;
    x = c2 ? m[2][j] : x, y = c2 ? m[5][j] : y, z = c2 ? m[7][j] : z, w = c2 ? m[8][j] : w;
    best = c2 ? m[7][j] : best;
    const bool c3 = m[9][j] > best;
    x = c3 ? m[3][j] : x, y = c3 ? m[6][j] : y, z = c3 ? m[8][j] : z, w = c3 ? m[9][j] : w;
    const float inverse = 1.0f / std::sqrt((x * x + y * y) + (z * z + w * w));
    b.qx[j] = x * inverse, b.qy[j] = y * inverse, b.qz[j] = z * inverse, b.qw[j] = w * inverse;
  }
}

// The blended camera's sums over the block, then each point through its blended camera. Copy of
// pv_rotation_moment, pv_blend_rotation and pv_blend_cameras (shaders/singh.glsl); the
// projection after them calls the shared functions themselves.
void blend_cameras(Block& b, const PvSingh& singh, glm::vec3* out, int m) {
  float* sums[] = {b.ex, b.ey, b.ez, b.zoom, b.near, b.far, b.copx, b.copy, b.vsx, b.vsy, b.vtx, b.vty, b.z0, b.z1};
  for (float* s : sums) std::fill(s, s + kBlock, 0.0f);
  for (float* s : b.m) std::fill(s, s + kBlock, 0.0f);
  const int master = singh.setup.y;
  for (int i = 0; i < singh.setup.x; ++i) {
    const PvCamera& c = singh.cameras[i];
    const float ex = c.eye.x, ey = c.eye.y, ez = c.eye.z;
    const float zoom = c.lens.x, n = c.lens.z, f = c.lens.w, copx = c.cop.x, copy = c.cop.y;
    const float vsx = c.viewport.x, vsy = c.viewport.y, vtx = c.viewport.z, vty = c.viewport.w;
    const float z0 = c.depth_range.x, z1 = c.depth_range.y;
    const float* w = b.w[i];
    for (int j = 0; j < kBlock; ++j) {
      const float wi = w[j];
      b.ex[j] += wi * ex, b.ey[j] += wi * ey, b.ez[j] += wi * ez;
      b.zoom[j] += wi * zoom, b.near[j] += wi * n, b.far[j] += wi * f;
      b.copx[j] += wi * copx, b.copy[j] += wi * copy;
      b.vsx[j] += wi * vsx, b.vsy[j] += wi * vsy, b.vtx[j] += wi * vtx, b.vty[j] += wi * vty;
      b.z0[j] += wi * z0, b.z1[j] += wi * z1;
    }
    // pv_rotation_moment: M += w_i outerProduct(q_i, q_i), entry (r, c) w_i * (q_c * q_r).
    const glm::vec4 q = singh.rotations[i];
    for (int r = 0; r < 4; ++r)
      for (int col = r; col < 4; ++col) {
        const float qq = q[col] * q[r];
        float* e = b.m[kMoment[r][col]];
        for (int j = 0; j < kBlock; ++j) e[j] += w[j] * qq;
      }
  }
  square_moments(b, PV_ROTATION_SQUARINGS);
  principal_columns(b);
  // The rest of pv_blend_cameras and the projection, per point with the GLSL's own functions.
  const float aspect = singh.cameras[master].lens.y;
  for (int j = 0; j < m; ++j) {
    glsl::PvCamera c;
    c.eye = glm::vec4(b.ex[j], b.ey[j], b.ez[j], 0.0f);
    c.lens = glm::vec4(b.zoom[j], aspect, b.near[j], b.far[j]);
    c.cop = glm::vec4(b.copx[j], b.copy[j], 0.0f, 0.0f);
    c.viewport = glm::vec4(b.vsx[j], b.vsy[j], b.vtx[j], b.vty[j]);
    c.depth_range = glm::vec4(b.z0[j], b.z1[j], 0.0f, 0.0f);
    const glm::vec4 q(b.qx[j], b.qy[j], b.qz[j], b.qw[j]);
    c.right = glm::vec4(glsl::pv_rotate(q, glm::vec3(1.0f, 0.0f, 0.0f)), 0.0f);
    c.up = glm::vec4(glsl::pv_rotate(q, glm::vec3(0.0f, 1.0f, 0.0f)), 0.0f);
    c.forward = glm::vec4(glsl::pv_rotate(q, glm::vec3(0.0f, 0.0f, -1.0f)), 0.0f);
    const glm::vec3 p(b.px[j], b.py[j], b.pz[j]);
    out[j] = glsl::pv_screen_from_clip(glsl::pv_clip_from_world(c, p));
  }
}

struct Job {
  const PvCamera& linear;
  const PvSingh& singh;
  const PvWidgetBlock* widgets;  // null: Singh's influences weigh the cameras
  std::span<const glm::vec3> world;
  std::span<const PvWeights> painted;
  std::span<glm::vec3> screen;
  std::span<PvWeights> weights;
};

// The widgets' weights of the block's points (padding included): pv_widget_weights itself
// (shaders/widgets.glsl, through pv::glsl), per point, not copied.
void widget_weights(Block& b, const PvSingh& singh, const PvWidgetBlock& widgets) {
  for (int j = 0; j < kBlock; ++j) {
    const PvWeights w = glsl::pv_widget_weights(singh, widgets, glm::vec3(b.px[j], b.py[j], b.pz[j]));
    for (int i = 0; i < singh.setup.x; ++i) b.w[i][j] = glsl::pv_weight_at(w, i);
  }
}

// Points [begin, begin + m), m <= kBlock. The per-point original is pv_singh_clip (or, with
// widgets, pv_singh_clip_weighted of pv_widget_weights) and pv_screen_from_clip.
void project_block(const Job& job, Block& b, std::size_t begin, int m) {
  for (int j = 0; j < kBlock; ++j) {
    const glm::vec3 p = job.world[begin + static_cast<std::size_t>(std::min(j, m - 1))];  // pad: last point
    b.px[j] = p.x, b.py[j] = p.y, b.pz[j] = p.z;
  }
  glm::vec3* out = job.screen.data() + begin;
  const int n = job.singh.setup.x;
  const int master = job.singh.setup.y;
  if (n == 0) {
    add_camera_screen(b, job.linear, nullptr, false);
    for (int j = 0; j < m; ++j) out[j] = glm::vec3(b.sx[j], b.sy[j], b.sz[j]);
  } else {
    if (job.widgets != nullptr) {
      widget_weights(b, job.singh, *job.widgets);
    } else {  // pv_singh_weights (shaders/singh.glsl)
      const PvWeights* painted = job.painted.empty() ? nullptr : job.painted.data() + begin;
      for (int i = 0; i < n; ++i) raw_weights(b, job.singh.cameras[i], job.singh.influences[i], i, painted, m);
      normalize_weights(b, n, master);
    }
    if (job.singh.setup.z == 0)
      blend_cameras(b, job.singh, out, m);
    else
      blend_points(b, job.singh, out, m);
  }
  if (!job.weights.empty()) {
    for (int j = 0; j < m; ++j) {
      PvWeights& w = job.weights[begin + static_cast<std::size_t>(j)];
      w = glsl::pv_zero_weights();  // all zero with no Singh cameras, as pv_singh_weights gives
      for (int i = 0; i < n; ++i) w.w[i / 4][i % 4] = b.w[i][j];
    }
  }
}

void project_range(const Job& job, std::size_t begin, std::size_t end) {
  Block b;
  for (std::size_t s = begin; s < end; s += kBlock)
    project_block(job, b, s, static_cast<int>(std::min<std::size_t>(kBlock, end - s)));
}

void check_size(std::size_t size, std::size_t points, const char* what) {
  if (size != points)
    throw RuntimeFailure("project_points: " + std::string(what) + " has " + std::to_string(size) + " entries for " +
                         std::to_string(points) + " points");
}

void run(const Job& job, unsigned threads) {
  const std::size_t count = job.world.size();
  check_size(job.screen.size(), count, "screen_out");
  if (!job.painted.empty()) check_size(job.painted.size(), count, "painted");
  if (!job.weights.empty()) check_size(job.weights.size(), count, "weights_out");

  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t chunks = (count + kChunk - 1) / kChunk;
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, chunks));
  if (threads <= 1 || count < kMinThreaded) return project_range(job, 0, count);

  // Chunks handed out in turn, so a thread slowed by the machine takes fewer of them.
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t c; (c = next.fetch_add(1, std::memory_order_relaxed)) < chunks;)
      project_range(job, c * kChunk, std::min(count, (c + 1) * kChunk));
  };
  {
    std::vector<std::jthread> helpers;
    for (unsigned t = 1; t < threads; ++t) helpers.emplace_back(work);
    work();
  }
}

}  // namespace

void project_points(const PvCamera& linear, const PvSingh& singh, std::span<const glm::vec3> world,
                    std::span<const PvWeights> painted, std::span<glm::vec3> screen_out,
                    std::span<PvWeights> weights_out, unsigned threads) {
  run(Job{linear, singh, nullptr, world, painted, screen_out, weights_out}, threads);
}

void project_points(const PvSingh& singh, const PvWidgetBlock& widgets, std::span<const glm::vec3> world,
                    std::span<glm::vec3> screen_out, std::span<PvWeights> weights_out, unsigned threads) {
  run(Job{singh.cameras[0], singh, &widgets, world, {}, screen_out, weights_out}, threads);
}

}  // namespace pv
