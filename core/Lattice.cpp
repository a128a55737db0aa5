#include "core/Lattice.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plunge {

LatticeType latticeTypeFromName(const std::string& name) {
  if (name == "Square") return LatticeType::Square;
  if (name == "Hexagonal") return LatticeType::Hexagonal;
  if (name == "Face Centred Cubic") return LatticeType::FaceCentredCubic;
  if (name == "Body Centred Tetragonal") return LatticeType::BodyCentredTetragonal;
  if (name == "Close Packed Layers") return LatticeType::ClosePackedLayers;
  throw std::invalid_argument("unknown lattice '" + name +
                              "'; allowed: Square, Hexagonal, Face Centred Cubic, Body Centred Tetragonal, "
                              "Close Packed Layers");
}

std::vector<std::string> latticeNames() {
  return {"Square", "Hexagonal", "Face Centred Cubic", "Body Centred Tetragonal", "Close Packed Layers"};
}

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

namespace {
// step_d = fit_d / n_d, n_d the multiple of multiple_d nearest fit_d / s_d (at least one multiple);
// an axis with fit_d <= 0 keeps s_d.
std::array<double, 3> fittedSteps(const std::array<double, 3>& s, const std::array<double, 3>& fit,
                                  const std::array<int, 3>& multiple) {
  std::array<double, 3> step = s;
  for (int d = 0; d < 3; ++d)
    if (fit[d] > 0.0) step[d] = fit[d] / (multiple[d] * std::max(1.0, std::round(fit[d] / (multiple[d] * s[d]))));
  return step;
}
}  // namespace

Lattice Lattice::faceCentredCubic(double dx, const std::array<double, 3>& fit, const std::array<bool, 3>& even) {
  Lattice l = bodyCentredTetragonal(dx, std::sqrt(2.0), fit, even);
  l.type = LatticeType::FaceCentredCubic;
  return l;
}

Lattice Lattice::bodyCentredTetragonal(double dx, double axialRatio, const std::array<double, 3>& fit,
                                       const std::array<bool, 3>& even) {
  requirePositive(dx);
  if (!(axialRatio > 0.0)) throw std::invalid_argument("the axial ratio c/a must be positive");
  Lattice l;
  l.type = LatticeType::BodyCentredTetragonal;
  l.dx = dx;
  const double q = axialRatio / std::sqrt(2.0), s = dx / std::cbrt(2.0 * q);
  l.step = fittedSteps({s, s, q * s}, fit, {even[0] ? 2 : 1, even[1] ? 2 : 1, even[2] ? 2 : 1});
  return l;
}

Lattice Lattice::closePackedLayers(double dx, const std::array<double, 3>& fit, const std::array<bool, 3>& periodic) {
  requirePositive(dx);
  Lattice l;
  l.type = LatticeType::ClosePackedLayers;
  l.dx = dx;
  const double a = dx * std::pow(2.0, 1.0 / 6.0), c = a * std::sqrt(3.0) / 2.0;
  const std::array<double, 3> s{a / 2.0, c / 3.0, a * std::sqrt(2.0 / 3.0)};
  const std::array<int, 3> multiple{2, periodic[1] ? 6 : 3, periodic[2] ? 3 : 1};
  l.step = fittedSteps(s, fit, multiple);
  // The layers must stay equilateral: stretched unequally in x and y, the hollows a layer sits in are
  // no longer symmetric, the pressure pushes each layer sideways and a periodic tank at rest slid as a
  // whole (2.3 mm/s after 5 s at +3 % against -3.5 %). So x and y take the step counts, each
  // stretching by under 8 %, whose stretches differ least (the difference weighted by 20 against the
  // larger stretch); an axis not fitted takes the other's stretch. A box of whole rows, Nx a by
  // Ny c, keeps them exactly equilateral.
  if (fit[0] > 0.0 && fit[1] > 0.0) {
    double best = 1e300;
    const double limit = std::log(1.08);
    const long nx0 = std::lround(fit[0] / s[0] / multiple[0]), ny0 = std::lround(fit[1] / s[1] / multiple[1]);
    for (long nx = std::max(1L, nx0 - 2); nx <= nx0 + 2; ++nx)
      for (long ny = std::max(1L, ny0 - 2); ny <= ny0 + 2; ++ny) {
        const double lx = fit[0] / (nx * multiple[0] * s[0]), ly = fit[1] / (ny * multiple[1] * s[1]);
        const double stretch = std::max(std::abs(std::log(lx)), std::abs(std::log(ly)));
        const double score = 20.0 * std::abs(std::log(lx / ly)) + stretch;
        if (stretch < limit && score < best) {
          best = score;
          l.step[0] = lx * s[0];
          l.step[1] = ly * s[1];
        }
      }
  } else if (fit[0] > 0.0 || fit[1] > 0.0) {
    const int d = fit[0] > 0.0 ? 0 : 1;
    l.step[1 - d] = s[1 - d] * l.step[d] / s[d];
  }
  return l;
}

}  // namespace plunge
