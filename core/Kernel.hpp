// SPH smoothing kernels W(r, h) in 2D and 3D: cubic spline (Monaghan 1992), quintic spline
// (Morris 1996), Wendland C2 and C4 (Wendland 1995). h = "Smoothing Length Factor" * dx.
// grad_a W_ab = dW/dr(r_ab) * r_ab / |r_ab| with r_ab = r_a - r_b.
#pragma once

#include "core/Types.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace plunge {

enum class KernelType { CubicSpline, QuinticSpline, WendlandC2, WendlandC4 };

KernelType kernelTypeFromName(const std::string& name);  // "Cubic Spline", ...
std::string kernelName(KernelType type);
std::vector<std::string> kernelNames();

template <int Dim>
class Kernel {
 public:
  Kernel(KernelType type, double h);

  KernelType type() const { return type_; }
  double h() const { return h_; }
  double supportRadius() const { return qMax_ * h_; }

  double W(double r) const { return sigma_ * shape(r * invH_); }
  double dWdr(double r) const { return sigmaOverH_ * shapeDerivative(r * invH_); }
  // grad_a W(r_a - r_b) for rab = r_a - r_b, r = |rab| > 0.
  Vec<Dim> gradW(const Vec<Dim>& rab, double r) const {
    Vec<Dim> g;
    const double f = r > 0.0 ? dWdr(r) / r : 0.0;
    for (int d = 0; d < Dim; ++d) g[d] = f * rab[d];
    return g;
  }

 private:
  double shape(double q) const;
  double shapeDerivative(double q) const;

  KernelType type_;
  double h_;
  double qMax_;
  double sigma_;  // normalisation including 1/h^Dim
  double invH_, sigmaOverH_;  // 1/h and sigma/h: the loops over pairs multiply instead of dividing
};

template <int Dim>
inline double Kernel<Dim>::shape(double q) const {
  switch (type_) {
    case KernelType::CubicSpline:
      if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
      if (q < 2.0) { const double t = 2.0 - q; return 0.25 * t * t * t; }
      return 0.0;
    case KernelType::QuinticSpline: {
      if (q >= 3.0) return 0.0;
      auto p5 = [](double t) { return t > 0.0 ? t * t * t * t * t : 0.0; };
      return p5(3.0 - q) - 6.0 * p5(2.0 - q) + 15.0 * p5(1.0 - q);
    }
    case KernelType::WendlandC2: {
      if (q >= 2.0) return 0.0;
      const double t = 1.0 - 0.5 * q;
      return t * t * t * t * (2.0 * q + 1.0);
    }
    case KernelType::WendlandC4: {
      if (q >= 2.0) return 0.0;
      const double t = 1.0 - 0.5 * q, t2 = t * t;
      return t2 * t2 * t2 * (35.0 / 12.0 * q * q + 3.0 * q + 1.0);
    }
  }
  return 0.0;
}

template <int Dim>
inline double Kernel<Dim>::shapeDerivative(double q) const {
  switch (type_) {
    case KernelType::CubicSpline:
      if (q < 1.0) return -3.0 * q + 2.25 * q * q;
      if (q < 2.0) { const double t = 2.0 - q; return -0.75 * t * t; }
      return 0.0;
    case KernelType::QuinticSpline: {
      if (q >= 3.0) return 0.0;
      auto p4 = [](double t) { return t > 0.0 ? t * t * t * t : 0.0; };
      return -5.0 * p4(3.0 - q) + 30.0 * p4(2.0 - q) - 75.0 * p4(1.0 - q);
    }
    case KernelType::WendlandC2: {
      if (q >= 2.0) return 0.0;
      const double t = 1.0 - 0.5 * q;
      return -5.0 * q * t * t * t;
    }
    case KernelType::WendlandC4: {
      if (q >= 2.0) return 0.0;
      const double t = 1.0 - 0.5 * q, t2 = t * t;
      return -14.0 / 3.0 * q * (1.0 + 2.5 * q) * t2 * t2 * t;
    }
  }
  return 0.0;
}

}  // namespace plunge
