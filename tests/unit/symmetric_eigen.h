// Test helper: an exact (double) eigen-solve of a symmetric 4x4 matrix by cyclic Jacobi
// rotations, the reference the blended rotation's principal eigenvector is measured against.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/glm.hpp>

namespace pv::test {

struct Eigen4 {
  std::array<double, 4> values{};                  // largest first
  std::array<std::array<double, 4>, 4> vectors{};  // vectors[k] belongs to values[k], unit length
};

inline Eigen4 symmetric_eigen(const glm::mat4& m) {
  double a[4][4], v[4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a[i][j] = 0.5 * (double(m[i][j]) + double(m[j][i])), v[i][j] = i == j ? 1.0 : 0.0;
  for (int sweep = 0; sweep < 64; ++sweep) {
    double off = 0.0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) off += a[i][j] * a[i][j];
    if (off < 1e-300) break;
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 4; ++k) {  // A <- A J, then A <- J^T A, V <- V J
          const double kp = a[k][p], kq = a[k][q];
          a[k][p] = c * kp - s * kq, a[k][q] = s * kp + c * kq;
        }
        for (int k = 0; k < 4; ++k) {
          const double pk = a[p][k], qk = a[q][k];
          a[p][k] = c * pk - s * qk, a[q][k] = s * pk + c * qk;
        }
        for (int k = 0; k < 4; ++k) {
          const double kp = v[k][p], kq = v[k][q];
          v[k][p] = c * kp - s * kq, v[k][q] = s * kp + c * kq;
        }
      }
  }
  std::array<int, 4> order{0, 1, 2, 3};
  std::sort(order.begin(), order.end(), [&](int x, int y) { return a[x][x] > a[y][y]; });
  Eigen4 e;
  for (int k = 0; k < 4; ++k) {
    e.values[k] = a[order[k]][order[k]];
    for (int i = 0; i < 4; ++i) e.vectors[k][i] = v[i][order[k]];
  }
  return e;
}

// The angle in degrees between the rotations of unit quaternion q and unit 4-vector r (q and -q
// are one rotation): 2 atan2(|q - (q.r) r|, |q.r|), exact also near 0 where acos is not.
inline double rotation_angle_degrees(glm::vec4 q, const std::array<double, 4>& r) {
  double d = 0.0, n = 0.0, o = 0.0;
  for (int i = 0; i < 4; ++i) d += double(q[i]) * r[i], n += double(q[i]) * q[i];
  for (int i = 0; i < 4; ++i) {
    const double t = double(q[i]) / std::sqrt(n) - d / std::sqrt(n) * r[i];
    o += t * t;
  }
  return 2.0 * std::atan2(std::sqrt(o), std::abs(d) / std::sqrt(n)) * 180.0 / 3.14159265358979323846;
}

}  // namespace pv::test
