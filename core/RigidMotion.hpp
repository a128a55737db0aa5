// Rigid-body kinematics in three dimensions, used by 2D bodies too (a 2D body rotates about z:
// its angular velocity, torque and inertia are the z components of the 3D ones), so a 3D body
// needs no other code path: orientation as a unit quaternion, inertia as a tensor.
#pragma once

#include "core/Types.hpp"

#include <cmath>

namespace plunge {

using Vec3 = Vec<3>;
using Mat3 = std::array<std::array<double, 3>, 3>;

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline Vec3 operator*(const Mat3& m, const Vec3& v) {
  Vec3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i] += m[i][j] * v[j];
  return r;
}

inline Mat3 transpose(const Mat3& m) {
  Mat3 t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = m[j][i];
  return t;
}

inline Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

// Inverse of a symmetric positive definite 3x3 matrix (an inertia tensor); a zero row/column (a
// 2D body's unused axes) is inverted to zero, so that only its z axis takes torque.
inline Mat3 inverseInertia(const Mat3& I) {
  const bool planar = I[0][0] == 0.0 && I[1][1] == 0.0;
  Mat3 r{};
  if (planar) {
    r[2][2] = I[2][2] > 0.0 ? 1.0 / I[2][2] : 0.0;
    return r;
  }
  const double det = I[0][0] * (I[1][1] * I[2][2] - I[1][2] * I[2][1]) -
                     I[0][1] * (I[1][0] * I[2][2] - I[1][2] * I[2][0]) +
                     I[0][2] * (I[1][0] * I[2][1] - I[1][1] * I[2][0]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      r[i][j] = (I[i1][j1] * I[i2][j2] - I[i1][j2] * I[i2][j1]) / det;
    }
  return r;
}

// A unit quaternion q = (w, x, y, z) rotating body-frame vectors into the world frame.
struct Quaternion {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;

  static Quaternion axisAngle(const Vec3& axis, double angle) {
    const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    const double s = n > 0.0 ? std::sin(0.5 * angle) / n : 0.0;
    return {std::cos(0.5 * angle), axis[0] * s, axis[1] * s, axis[2] * s};
  }
  // The rotation by |theta| about theta (a rotation vector, e.g. dt Omega).
  static Quaternion rotationVector(const Vec3& theta) {
    const double a = std::sqrt(theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2]);
    return a > 0.0 ? axisAngle(theta, a) : Quaternion{};
  }
  Quaternion operator*(const Quaternion& o) const {
    return {w * o.w - x * o.x - y * o.y - z * o.z, w * o.x + x * o.w + y * o.z - z * o.y,
            w * o.y - x * o.z + y * o.w + z * o.x, w * o.z + x * o.y - y * o.x + z * o.w};
  }
  Quaternion normalised() const {
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    return {w / n, x / n, y / n, z / n};
  }
  Mat3 matrix() const {
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
             {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
             {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  }
  // The angle about z of a rotation about z (2D orientation), in (-pi, pi].
  double angleZ() const { return 2.0 * std::atan2(z, w); }
};

// Embeds a Dim vector in 3D (z = 0 in 2D) and back.
template <int Dim>
Vec3 to3(const Vec<Dim>& v) {
  Vec3 r{};
  for (int d = 0; d < Dim; ++d) r[d] = v[d];
  return r;
}
template <int Dim>
Vec<Dim> from3(const Vec3& v) {
  Vec<Dim> r;
  for (int d = 0; d < Dim; ++d) r[d] = v[d];
  return r;
}

}  // namespace plunge
