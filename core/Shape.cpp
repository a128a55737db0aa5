#include "core/Shape.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plunge {

BodyLayout bodyLayoutFromName(const std::string& name) {
  if (name == "Lattice") return BodyLayout::Lattice;
  if (name == "Conforming") return BodyLayout::Conforming;
  throw std::invalid_argument("unknown body layout '" + name + "'; allowed: Lattice, Conforming");
}

namespace {
template <int Dim>
double norm(const Vec<Dim>& v) {
  return std::sqrt(dot<Dim>(v, v));
}

template <int Dim>
bool allEqual(const Vec<Dim>& v) {
  for (int d = 1; d < Dim; ++d)
    if (std::abs(v[d] - v[0]) > 1e-12 * v[0]) return false;
  return true;
}

// The point of the ellipse (a, b) nearest to (px, py) >= 0 in the first quadrant: a fixed-point
// iteration on the evolute (each step moves the foot point to where the normal through the
// query meets the curve); 12 steps reach round-off for the aspect ratios a body has.
Vec<2> ellipseFoot(double a, double b, double px, double py) {
  double tx = M_SQRT1_2, ty = M_SQRT1_2;
  for (int it = 0; it < 12; ++it) {
    const double x = a * tx, y = b * ty;
    const double ex = (a * a - b * b) * tx * tx * tx / a, ey = (b * b - a * a) * ty * ty * ty / b;
    const double rx = x - ex, ry = y - ey, qx = px - ex, qy = py - ey;
    const double r = std::hypot(rx, ry), q = std::hypot(qx, qy);
    tx = std::clamp((qx * r / q + ex) / a, 0.0, 1.0);
    ty = std::clamp((qy * r / q + ey) / b, 0.0, 1.0);
    const double t = std::hypot(tx, ty);
    tx /= t;
    ty /= t;
  }
  return {a * tx, b * ty};
}

// Area of the inner parallel set at depth d of a convex shape with area A and perimeter P
// (Steiner: exact while d is at most the smallest radius of curvature).
double innerArea(double A, double P, double d) { return A - P * d + M_PI * d * d; }

// How far x lies beyond the box's face on its side of axis d (< 0 inside); an open face is at
// infinity.
template <int Dim>
double beyondFace(const Shape<Dim>& s, const Vec<Dim>& x, int d) {
  return s.open[d][x[d] > 0.0] ? -1e300 : std::abs(x[d]) - s.half[d];
}
}  // namespace

template <int Dim>
double Shape<Dim>::signedDistance(const Vec<Dim>& x) const {
  if (type == ShapeType::Box) {
    double outside2 = 0.0, inside = -1e300;
    for (int d = 0; d < Dim; ++d) {
      const double q = beyondFace<Dim>(*this, x, d);
      if (q > 0) outside2 += q * q;
      inside = std::max(inside, q);
    }
    return outside2 > 0 ? std::sqrt(outside2) : inside;
  }
  if (allEqual<Dim>(half)) return norm<Dim>(x) - half[0];
  double s = 0.0;
  for (int d = 0; d < Dim; ++d) s += std::pow(x[d] / half[d], 2);
  if constexpr (Dim == 2) {
    const Vec<2> f = ellipseFoot(half[0], half[1], std::abs(x[0]), std::abs(x[1]));
    const double dist = std::hypot(std::abs(x[0]) - f[0], std::abs(x[1]) - f[1]);
    return s < 1.0 ? -dist : dist;
  } else {
    // First order: k0 (k0 - 1) / k1 with k0 = |x / a|, k1 = |x / a^2| (exact on the surface).
    double k1 = 0.0;
    for (int d = 0; d < Dim; ++d) k1 += std::pow(x[d] / (half[d] * half[d]), 2);
    const double k0 = std::sqrt(s);
    return k1 > 0 ? k0 * (k0 - 1.0) / std::sqrt(k1) : -*std::min_element(half.begin(), half.end());
  }
}

template <int Dim>
Vec<Dim> Shape<Dim>::outwardNormal(const Vec<Dim>& x) const {
  Vec<Dim> n{};
  if (type == ShapeType::Box) {
    Vec<Dim> q;
    bool outside = false;
    for (int d = 0; d < Dim; ++d) {
      q[d] = beyondFace<Dim>(*this, x, d);
      outside = outside || q[d] > 0;
    }
    if (outside) {
      for (int d = 0; d < Dim; ++d) n[d] = q[d] > 0 ? std::copysign(q[d], x[d]) : 0.0;
    } else {
      const int k = static_cast<int>(std::max_element(q.begin(), q.end()) - q.begin());
      n[k] = x[k] < 0 ? -1.0 : 1.0;
    }
  } else if (Dim == 2 && !allEqual<Dim>(half)) {
    // The normal of the ellipse at the foot point, (fx / a^2, fy / b^2).
    const Vec<2> f = ellipseFoot(half[0], half[1], std::abs(x[0]), std::abs(x[1]));
    n[0] = std::copysign(f[0] / (half[0] * half[0]), x[0]);
    n[1] = std::copysign(f[1] / (half[1] * half[1]), x[1]);
  } else {
    for (int d = 0; d < Dim; ++d) n[d] = x[d] / (half[d] * half[d]);
  }
  const double len = norm<Dim>(n);
  if (len == 0.0) {
    n = Vec<Dim>{};
    n[Dim - 1] = 1.0;
    return n;
  }
  for (int d = 0; d < Dim; ++d) n[d] /= len;
  return n;
}

template <int Dim>
double Shape<Dim>::thickness() const {
  return 2.0 * *std::min_element(half.begin(), half.end());
}

template <int Dim>
double Shape<Dim>::boundingRadius() const {
  return type == ShapeType::Box ? norm<Dim>(half) : *std::max_element(half.begin(), half.end());
}

template <int Dim>
double Shape<Dim>::measure() const {
  double p = 1.0;
  for (int d = 0; d < Dim; ++d) p *= half[d];
  if (type == ShapeType::Box) return p * (Dim == 2 ? 4.0 : 8.0);
  return p * (Dim == 2 ? M_PI : 4.0 * M_PI / 3.0);
}

template <int Dim>
std::array<std::array<double, Dim>, Dim> Shape<Dim>::secondMoments() const {
  // Box: V h_i^2 / 3; ellipse: A a_i^2 / 4; ellipsoid: V a_i^2 / 5.
  const double f = type == ShapeType::Box ? 1.0 / 3.0 : (Dim == 2 ? 0.25 : 0.2);
  std::array<std::array<double, Dim>, Dim> J{};
  for (int d = 0; d < Dim; ++d) J[d][d] = measure() * f * half[d] * half[d];
  return J;
}

template <int Dim>
std::vector<LayoutPoint<Dim>> Shape<Dim>::layout(BodyLayout how, const Lattice& lattice, int layers) const {
  return how == BodyLayout::Lattice ? latticeLayout(lattice) : conformingLayout(lattice.dx, layers);
}

template <int Dim>
std::vector<LayoutPoint<Dim>> Shape<Dim>::latticeLayout(const Lattice& lattice) const {
  // A box starts its lattice at its corner (its faces dx/2 beyond the outer particles, as fillBox);
  // an ellipse is centred on it (as fillEllipsoid).
  Vec<Dim> origin{}, lo, hi;
  const double R = boundingRadius();
  for (int d = 0; d < Dim; ++d) {
    if (type == ShapeType::Box) origin[d] = -half[d];
    lo[d] = -R;
    hi[d] = R;
  }
  std::vector<LayoutPoint<Dim>> pts;
  const double volume = lattice.cellVolume<Dim>();
  lattice.forEachPointIn<Dim>(origin, lo, hi, [&](const Vec<Dim>& p) {
    if (signedDistance(p) < 0.0) pts.push_back({p, volume});
  });
  return pts;
}

template <int Dim>
std::vector<LayoutPoint<Dim>> Shape<Dim>::conformingLayout(double dx, int layers) const {
  std::vector<LayoutPoint<Dim>> pts;
  if (type == ShapeType::Box) {
    // The square lattice fitted to the edges: n_d = round(2 h_d / dx) points of spacing 2 h_d / n_d.
    Vec<Dim> s;
    std::array<long, Dim> n, i{};
    double volume = 1.0;
    for (int d = 0; d < Dim; ++d) {
      n[d] = std::max(1L, std::lround(2.0 * half[d] / dx));
      s[d] = 2.0 * half[d] / n[d];
      volume *= s[d];
    }
    while (true) {
      Vec<Dim> p;
      for (int d = 0; d < Dim; ++d) p[d] = -half[d] + (i[d] + 0.5) * s[d];
      pts.push_back({p, volume});
      int d = 0;
      while (d < Dim && i[d] == n[d] - 1) i[d++] = 0;
      if (d == Dim) return pts;
      ++i[d];
    }
  }
  int layersDone = 0;
  double inner = 0.0;  // the measure of what the layers leave inside
  if constexpr (Dim == 3) {
    if (!allEqual<Dim>(half))
      throw std::invalid_argument("Layout = Conforming is implemented for spheres, 2D ellipses and boxes; "
                                  "use Lattice for a 3D ellipsoid");
    // Shells at depths (k + 1/2) dx, each the golden-spiral points of a sphere (Swinbank & Purser
    // 2006: z_m = 1 - (2 m + 1) / n, azimuth m times the golden angle), count = its area / dx^2, each
    // point the volume of its shell's band / count, so the band volumes are exact.
    const double R = half[0];
    layersDone = std::max(0, std::min(layers, static_cast<int>(std::floor(R / dx + 1e-9))));
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    auto ball = [](double r) { return 4.0 * M_PI / 3.0 * r * r * r; };
    for (int k = 0; k < layersDone; ++k) {
      const double r = R - (k + 0.5) * dx;
      const int count = std::max(1, static_cast<int>(std::lround(4.0 * M_PI * r * r / (dx * dx))));
      const double volume = (ball(R - k * dx) - ball(R - (k + 1) * dx)) / count;
      const double phase = k * golden * 0.5;  // neighbouring shells turned against each other
      for (int m = 0; m < count; ++m) {
        const double z = 1.0 - (2.0 * m + 1.0) / count, rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double phi = m * golden + phase;
        pts.push_back({Vec<Dim>{r * rho * std::cos(phi), r * rho * std::sin(phi), r * z}, volume});
      }
    }
    inner = ball(R - layersDone * dx);
  } else {
    const double a = half[0], b = half[1];
    // The ellipse sampled finely: its perimeter, and per ring the offset curve's arc length.
    const int M = 8192;
    auto point = [&](double t, double depth) {
      const double c = std::cos(t), s = std::sin(t), g = std::hypot(b * c, a * s);
      return Vec<2>{a * c - depth * b * c / g, b * s - depth * a * s / g};
    };
    auto arcLengths = [&](double depth) {
      std::vector<double> L(M + 1, 0.0);
      Vec<2> prev = point(0.0, depth);
      for (int j = 1; j <= M; ++j) {
        const Vec<2> q = point(2.0 * M_PI * j / M, depth);
        L[j] = L[j - 1] + std::hypot(q[0] - prev[0], q[1] - prev[1]);
        prev = q;
      }
      return L;
    };
    const double A = measure(), P = arcLengths(0.0)[M];
    // Steiner's formula needs the depth within the smallest radius of curvature min(a,b)^2/max(a,b).
    const double rmin = std::pow(std::min(a, b), 2) / std::max(a, b);
    layersDone = std::max(0, std::min(layers, static_cast<int>(std::floor(rmin / dx + 1e-9))));
    for (int k = 0; k < layersDone; ++k) {
      const double depth = (k + 0.5) * dx;
      const std::vector<double> L = arcLengths(depth);
      const int count = std::max(1, static_cast<int>(std::lround(L[M] / dx)));
      const double volume = (innerArea(A, P, k * dx) - innerArea(A, P, (k + 1) * dx)) / count;
      const double phase = 0.5 * (k % 2);  // neighbouring rings staggered by half a spacing
      int j = 0;
      for (int m = 0; m < count; ++m) {
        const double target = (m + phase) * L[M] / count;
        while (j < M && L[j + 1] < target) ++j;
        const double f = L[j + 1] > L[j] ? (target - L[j]) / (L[j + 1] - L[j]) : 0.0;
        pts.push_back({point(2.0 * M_PI * (j + f) / M, depth), volume});
      }
    }
    inner = innerArea(A, P, layersDone * dx);
  }
  // The interior below the layers, from the square lattice, sharing the inner parallel set's measure.
  const std::size_t first = pts.size();
  Vec<Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = -half[d];
    hi[d] = half[d];
  }
  Lattice::square(dx).forEachPointIn<Dim>(Vec<Dim>{}, lo, hi, [&](const Vec<Dim>& p) {
    if (signedDistance(p) < -layersDone * dx - (layersDone > 0 ? 0.25 * dx : 0.0)) pts.push_back({p, 0.0});
  });
  if (pts.size() == first && inner > 1e-12 * measure()) pts.push_back({Vec<Dim>{}, 0.0});
  for (std::size_t k = first; k < pts.size(); ++k) pts[k].volume = inner / (pts.size() - first);
  return pts;
}

template struct Shape<2>;
template struct Shape<3>;

}  // namespace plunge
