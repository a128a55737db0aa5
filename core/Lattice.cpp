#include "core/Lattice.hpp"

#include <algorithm>
#include <stdexcept>

namespace plunge {

LatticeType latticeTypeFromName(const std::string& name) {
  if (name == "Square") return LatticeType::Square;
  if (name == "Hexagonal") return LatticeType::Hexagonal;
  if (name == "Face Centred Cubic") return LatticeType::FaceCentredCubic;
  throw std::invalid_argument("unknown lattice '" + name + "'; allowed: Square, Hexagonal, Face Centred Cubic");
}

std::vector<std::string> latticeNames() { return {"Square", "Hexagonal", "Face Centred Cubic"}; }

namespace {
void requirePositive(double dx) {
  if (!(dx > 0.0)) throw std::invalid_argument("particle spacing dx must be positive");
}
}  // namespace

Lattice Lattice::square(double dx) {
  requirePositive(dx);
  Lattice l;
  l.dx = dx;
  l.step = {dx, dx, dx};
  return l;
}

Lattice Lattice::hexagonal(double dx, double fitWidth, double fitHeight) {
  requirePositive(dx);
  Lattice l;
  l.type = LatticeType::Hexagonal;
  l.dx = dx;
  const double a0 = dx * std::pow(4.0 / 3.0, 0.25), c0 = dx * dx / a0;
  const double a = fitWidth > 0.0 ? fitWidth / (std::max(1.0, std::round(fitWidth / a0 - 0.5)) + 0.5) : a0;
  l.step = {0.5 * a, fitHeight > 0.0 ? fitHeight / std::max(1.0, std::round(fitHeight / c0)) : c0, 0.0};
  return l;
}

Lattice Lattice::faceCentredCubic(double dx, const std::array<double, 3>& fit, const std::array<bool, 3>& even) {
  requirePositive(dx);
  Lattice l;
  l.type = LatticeType::FaceCentredCubic;
  l.dx = dx;
  const double s = dx / std::cbrt(2.0);
  for (int d = 0; d < 3; ++d) {
    const double n = even[d] ? 2.0 * std::max(1.0, std::round(fit[d] / (2.0 * s))) : std::max(1.0, std::round(fit[d] / s));
    l.step[d] = fit[d] > 0.0 ? fit[d] / n : s;
  }
  return l;
}

}  // namespace plunge
