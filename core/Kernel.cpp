#include "core/Kernel.hpp"

#include <stdexcept>

namespace plunge {

namespace {
struct KernelInfo {
  KernelType type;
  const char* name;
  double qMax;
  double sigma2;  // times 1/(pi h^2)
  double sigma3;  // times 1/(pi h^3)
};
// Normalisations: Monaghan (2005) Eq. 2.6 for the cubic, Morris et al. (1997) for the
// quintic, Dehnen & Aly (2012) Table 1 for Wendland C2 and C4 (rescaled to support 2h).
const KernelInfo kKernels[] = {
    {KernelType::CubicSpline, "Cubic Spline", 2.0, 10.0 / 7.0, 1.0},
    {KernelType::QuinticSpline, "Quintic Spline", 3.0, 7.0 / 478.0, 1.0 / 120.0},
    {KernelType::WendlandC2, "Wendland C2", 2.0, 7.0 / 4.0, 21.0 / 16.0},
    {KernelType::WendlandC4, "Wendland C4", 2.0, 9.0 / 4.0, 495.0 / 256.0},
};
const KernelInfo& info(KernelType type) {
  for (const auto& k : kKernels)
    if (k.type == type) return k;
  throw std::logic_error("unknown kernel type");
}
}  // namespace

KernelType kernelTypeFromName(const std::string& name) {
  for (const auto& k : kKernels)
    if (name == k.name) return k.type;
  std::string allowed;
  for (const auto& n : kernelNames()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown kernel '" + name + "'; allowed: " + allowed);
}

std::string kernelName(KernelType type) { return info(type).name; }

std::vector<std::string> kernelNames() {
  std::vector<std::string> names;
  for (const auto& k : kKernels) names.push_back(k.name);
  return names;
}

template <int Dim>
Kernel<Dim>::Kernel(KernelType type, double h) : type_(type), h_(h) {
  if (!(h > 0.0)) throw std::invalid_argument("kernel smoothing length must be positive");
  const KernelInfo& k = info(type);
  qMax_ = k.qMax;
  sigma_ = (Dim == 2 ? k.sigma2 / (M_PI * h * h) : k.sigma3 / (M_PI * h * h * h));
  invH_ = 1.0 / h;
  sigmaOverH_ = sigma_ / h;
}

template class Kernel<2>;
template class Kernel<3>;

}  // namespace plunge
