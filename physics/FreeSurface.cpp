#include "physics/FreeSurface.hpp"

#include "physics/Operators.hpp"

#include <cmath>
#include <stdexcept>

namespace plunge {

namespace {
struct MethodName {
  FreeSurfaceMethod method;
  const char* name;
};
const MethodName kMethods[] = {{FreeSurfaceMethod::NairTomar, "Nair-Tomar"},
                               {FreeSurfaceMethod::Density, "Density"},
                               {FreeSurfaceMethod::Shepard, "Shepard"},
                               {FreeSurfaceMethod::DivR, "Div r"},
                               {FreeSurfaceMethod::NeighbourCount, "Neighbour Count"},
                               {FreeSurfaceMethod::None, "None"}};

}  // namespace

FreeSurfaceMethod freeSurfaceMethodFromName(const std::string& name) {
  for (const auto& m : kMethods)
    if (name == m.name) return m.method;
  throw std::invalid_argument("unknown free-surface method '" + name + "'");
}
std::vector<std::string> freeSurfaceMethodNames() {
  std::vector<std::string> n;
  for (const auto& m : kMethods) n.push_back(m.name);
  return n;
}
FullSupportValue fullSupportValueFromName(const std::string& name) {
  if (name == "Integral") return FullSupportValue::Integral;
  if (name == "Lattice") return FullSupportValue::Lattice;
  throw std::invalid_argument("unknown full-support value '" + name + "'; allowed: Integral, Lattice");
}
std::vector<std::string> fullSupportValueNames() { return {"Integral", "Lattice"}; }

double defaultDetectionThreshold(FreeSurfaceMethod method, int dim) {
  switch (method) {
    case FreeSurfaceMethod::Density: return 0.99;
    case FreeSurfaceMethod::Shepard: return 0.97;
    case FreeSurfaceMethod::DivR: return dim - 0.5;
    case FreeSurfaceMethod::NeighbourCount: return 0.8;
    default: return 0.0;
  }
}

template <int Dim>
double fullSupportSum(const Kernel<Dim>& kernel, const Lattice& lattice, FullSupportValue how, double etaOverH) {
  const double R = kernel.supportRadius(), eta2 = std::pow(etaOverH * kernel.h(), 2);
  auto F = [&](double r) { return r * kernel.dWdr(r) / (r * r + eta2); };
  if (how == FullSupportValue::Integral) {
    // integral of F over the ball: int_0^R F(r) S(r) dr, S = 2 pi r (2D) or 4 pi r^2 (3D).
    // Composite Simpson on 4000 panels: the integrand is C1 at the kernel's knots, error ~1e-12.
    const int n = 4000;
    const double dr = R / n;
    auto f = [&](double r) { return F(r) * (Dim == 2 ? 2.0 * M_PI * r : 4.0 * M_PI * r * r); };
    double s = f(0.0) + f(R);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(i * dr);
    return s * dr / 3.0;
  }
  // Lattice sum around a particle at a lattice point (0 excluded).
  const double vol = lattice.cellVolume<Dim>();
  double s = 0.0;
  lattice.forEachNeighbour<Dim>(R, [&](double r) { s += vol * F(r); });
  return s;
}

template <int Dim>
double latticeShepardSum(const Kernel<Dim>& kernel, const Lattice& lattice) {
  const double vol = lattice.cellVolume<Dim>();
  double s = vol * kernel.W(0.0);
  lattice.forEachNeighbour<Dim>(kernel.supportRadius(), [&](double r) { s += vol * kernel.W(r); });
  return s;
}

template <int Dim>
int fullSupportNeighbourCount(const Kernel<Dim>& kernel, const Lattice& lattice) {
  int count = 0;
  lattice.forEachNeighbour<Dim>(kernel.supportRadius(), [&](double) { ++count; });
  return count;
}

template <int Dim>
FreeSurfaceCondition<Dim>::FreeSurfaceCondition(const FreeSurfaceSettings& s, const Kernel<Dim>& kernel,
                                                const Lattice& lattice)
    : settings_(s),
      K_(fullSupportSum<Dim>(kernel, lattice, s.fullSupport, s.etaOverH)),
      threshold_(s.method == FreeSurfaceMethod::NairTomar ? s.supportThreshold
                 : s.detectionThreshold > 0.0            ? s.detectionThreshold
                                                         : defaultDetectionThreshold(s.method, Dim)),
      fullCount_(fullSupportNeighbourCount<Dim>(kernel, lattice)) {}

template <int Dim>
void FreeSurfaceCondition<Dim>::classify(const Neighbourhood<Dim>& nb, double rho0,
                                         std::vector<SurfaceRow>& rows, std::vector<double>* missing,
                                         bool bodiesAsFluid) const {
  const std::size_t n = nb.rows();
  rows.assign(n, SurfaceRow::Interior);
  const auto method = settings_.method;
  if (method == FreeSurfaceMethod::None) return;

  ScalarView indicator("free-surface indicator", n);
  switch (method) {
    case FreeSurfaceMethod::NairTomar:
    case FreeSurfaceMethod::Shepard: shepardSum<Dim>(nb, indicator); break;
    case FreeSurfaceMethod::Density:
      summationDensity<Dim>(nb, indicator);
      for (std::size_t a = 0; a < n; ++a) indicator(a) /= rho0;
      break;
    case FreeSurfaceMethod::DivR: positionDivergence<Dim>(nb, indicator); break;
    case FreeSurfaceMethod::NeighbourCount:
      for (std::size_t a = 0; a < n; ++a) indicator(a) = double(nb.list.count(a)) / fullCount_;
      break;
    case FreeSurfaceMethod::None: break;
  }
  const SurfaceRow mark =
      method == FreeSurfaceMethod::NairTomar ? SurfaceRow::Corrected : SurfaceRow::Dirichlet;
  for (std::size_t a = 0; a < n; ++a)
    if (!solidInPpe(nb.particles.kindOf(a), bodiesAsFluid) && indicator(a) < threshold_) rows[a] = mark;

  const double width = settings_.transitionWidth;
  if (method != FreeSurfaceMethod::NairTomar || width <= 0.0 || missing == nullptr) return;
  missing->resize(n, 0.0);
  const auto& ps = nb.particles;
  const double eta2 = std::pow(settings_.etaOverH * nb.kernel.h(), 2);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    if (rows[a] != SurfaceRow::Corrected || indicator(a) <= threshold_ - width) continue;
    double present = 0.0;
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double r, const Vec<Dim>& g) {
      present += ps.volume(b) * laplacianWeight<Dim>(rab, r, g, eta2);
    });
    rows[a] = SurfaceRow::Augmented;
    (*missing)[a] = (threshold_ - indicator(a)) / width * (K_ - present);
  }
}

template double fullSupportSum<2>(const Kernel<2>&, const Lattice&, FullSupportValue, double);
template double fullSupportSum<3>(const Kernel<3>&, const Lattice&, FullSupportValue, double);
template double latticeShepardSum<2>(const Kernel<2>&, const Lattice&);
template double latticeShepardSum<3>(const Kernel<3>&, const Lattice&);
template int fullSupportNeighbourCount<2>(const Kernel<2>&, const Lattice&);
template int fullSupportNeighbourCount<3>(const Kernel<3>&, const Lattice&);
template class FreeSurfaceCondition<2>;
template class FreeSurfaceCondition<3>;

}  // namespace plunge
