#include "physics/Operators.hpp"

#include <cmath>
#include <stdexcept>

namespace plunge {

namespace {
template <class E>
struct NamedForm {
  E form;
  const char* name;
};
const NamedForm<DivergenceForm> kDivergenceForms[] = {
    {DivergenceForm::NonConservative, "Non-Conservative"},
    {DivergenceForm::Conservative, "Conservative"},
    {DivergenceForm::Corrected, "Corrected"}};
const NamedForm<GradientForm> kGradientForms[] = {{GradientForm::Symmetric, "Symmetric"},
                                                  {GradientForm::ZeroAmbient, "Zero Ambient"},
                                                  {GradientForm::Corrected, "Corrected"}};

template <class E, std::size_t N>
E fromName(const NamedForm<E> (&table)[N], const std::string& name, const char* what) {
  std::string allowed;
  for (const auto& f : table) {
    if (name == f.name) return f.form;
    allowed += (allowed.empty() ? "" : ", ") + std::string(f.name);
  }
  throw std::invalid_argument(std::string("unknown ") + what + " '" + name + "'; allowed: " + allowed);
}
template <class E, std::size_t N>
std::vector<std::string> names(const NamedForm<E> (&table)[N]) {
  std::vector<std::string> out;
  for (const auto& f : table) out.push_back(f.name);
  return out;
}

// Inverts a small matrix in place; returns the determinant of the original.
template <int Dim>
double invert(double (&m)[Dim][Dim]) {
  if constexpr (Dim == 2) {
    const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    const double a = m[0][0];
    m[0][0] = m[1][1] / det;
    m[1][1] = a / det;
    m[0][1] = -m[0][1] / det;
    m[1][0] = -m[1][0] / det;
    return det;
  } else {
    double c[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        c[j][i] = m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1];  // adjugate (transposed cofactor)
      }
    const double det = m[0][0] * c[0][0] + m[0][1] * c[1][0] + m[0][2] * c[2][0];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = c[i][j] / det;
    return det;
  }
}

// Below this determinant of the moment matrix (1 for a full support; ~0.5 half-cut, ~0.25 at a
// corner) the particle has too few neighbours for a stable inverse: (0.2)^Dim.
const double kMinRenormalisationDet[2] = {0.04, 0.008};

// L_a applied to a kernel gradient.
template <int Dim>
inline Vec<Dim> applyL(const TensorView<Dim>& L, std::size_t a, const Vec<Dim>& g) {
  Vec<Dim> out{};
  for (int i = 0; i < Dim; ++i)
    for (int j = 0; j < Dim; ++j) out[i] += L(a, i, j) * g[j];
  return out;
}
}  // namespace

DivergenceForm divergenceFormFromName(const std::string& n) {
  return fromName(kDivergenceForms, n, "divergence form");
}
GradientForm gradientFormFromName(const std::string& n) {
  return fromName(kGradientForms, n, "gradient form");
}
std::vector<std::string> divergenceFormNames() { return names(kDivergenceForms); }
std::vector<std::string> gradientFormNames() { return names(kGradientForms); }

template <int Dim>
void shepardSum(const Neighbourhood<Dim>& nb, ScalarView out) {
  const auto& ps = nb.particles;
  const double w0 = nb.kernel.W(0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < nb.rows(); ++a) {
    double s = ps.volume(a) * w0;
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>&, double r, const Vec<Dim>&) {
      s += ps.volume(b) * nb.kernel.W(r);
    });
    out(a) = s;
  }
}

template <int Dim>
void positionDivergence(const Neighbourhood<Dim>& nb, ScalarView out) {
  const auto& ps = nb.particles;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < nb.rows(); ++a) {
    double s = 0.0;
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double, const Vec<Dim>& g) {
      s -= ps.volume(b) * dot<Dim>(rab, g);
    });
    out(a) = s;
  }
}

template <int Dim>
void summationDensity(const Neighbourhood<Dim>& nb, ScalarView out) {
  const auto& ps = nb.particles;
  const double w0 = nb.kernel.W(0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < nb.rows(); ++a) {
    double s = ps.mass(a) * w0;
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>&, double r, const Vec<Dim>&) {
      s += ps.mass(b) * nb.kernel.W(r);
    });
    out(a) = s;
  }
}

template <int Dim>
void renormalisation(const Neighbourhood<Dim>& nb, TensorView<Dim> L) {
  const auto& ps = nb.particles;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < nb.rows(); ++a) {
    double m[Dim][Dim] = {};
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double, const Vec<Dim>& g) {
      const double vb = ps.volume(b);
      for (int i = 0; i < Dim; ++i)
        for (int j = 0; j < Dim; ++j) m[i][j] -= vb * g[i] * rab[j];  // r_b - r_a = -r_ab
    });
    double inv[Dim][Dim];
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) inv[i][j] = m[i][j];
    const double det = invert<Dim>(inv);
    const bool usable = det > kMinRenormalisationDet[Dim - 2];
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) L(a, i, j) = usable ? inv[i][j] : (i == j ? 1.0 : 0.0);
  }
}

template <int Dim>
void divergence(const Neighbourhood<Dim>& nb, const VectorView<Dim>& u, DivergenceForm form,
                const TensorView<Dim>& L, ScalarView out, const std::vector<unsigned char>* rows,
                unsigned char select) {
  const auto& ps = nb.particles;
  if (form == DivergenceForm::Corrected && L.extent(0) < nb.rows())
    throw std::logic_error("corrected divergence needs the renormalisation matrices");
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < nb.rows(); ++a) {
    if (rows && (*rows)[a] != select) continue;
    const double rhoA = ps.rho(a);
    double s = 0.0;
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>&, double, const Vec<Dim>& g) {
      switch (form) {
        case DivergenceForm::NonConservative: {
          double du = 0.0;
          for (int d = 0; d < Dim; ++d) du += (u(a, d) - u(b, d)) * g[d];
          s -= ps.mass(b) * du / rhoA;
          break;
        }
        case DivergenceForm::Conservative: {
          const double rhoB = ps.rho(b);
          double t = 0.0;
          for (int d = 0; d < Dim; ++d) t += (u(a, d) / (rhoA * rhoA) + u(b, d) / (rhoB * rhoB)) * g[d];
          s += rhoA * ps.mass(b) * t;
          break;
        }
        case DivergenceForm::Corrected: {
          const Vec<Dim> gc = applyL<Dim>(L, a, g);
          double du = 0.0;
          for (int d = 0; d < Dim; ++d) du += (u(b, d) - u(a, d)) * gc[d];
          s += ps.volume(b) * du;
          break;
        }
      }
    });
    out(a) = s;
  }
}

namespace {
// The term of neighbour b in particle a's pressure gradient (grad p_a = sum_b of it), with the
// form a uses; false when a skips b (a dry solid in a fluid particle's Symmetric gradient).
template <int Dim>
struct GradientPairs {
  const ParticleSet<Dim>& ps;
  const ScalarView& p;
  GradientForm bulk, surface;
  const std::vector<unsigned char>& mask;
  const TensorView<Dim>& L;
  bool dryWallsAreAir, passiveBodies;

  GradientForm formOf(std::size_t a) const { return (!mask.empty() && mask[a]) ? surface : bulk; }
  bool term(std::size_t a, int b, GradientForm form, const Vec<Dim>& g, Vec<Dim>& out) const {
    const double rhoA = ps.rho(a), pA = p(a);
    if (dryWallsAreAir && form == GradientForm::Symmetric && !ps.solid(a) && p(b) <= 0.0 &&
        solidInPpe(ps.kindOf(b), passiveBodies))
      return false;
    double w = 0.0;
    Vec<Dim> gb = g;
    switch (form) {
      case GradientForm::Symmetric:
        w = rhoA * ps.mass(b) * (pA / (rhoA * rhoA) + p(b) / (ps.rho(b) * ps.rho(b)));
        break;
      case GradientForm::ZeroAmbient: w = ps.volume(b) * p(b); break;
      case GradientForm::Corrected:
        w = ps.volume(b) * (p(b) - pA);
        gb = applyL<Dim>(L, a, g);
        break;
    }
    for (int d = 0; d < Dim; ++d) out[d] = w * gb[d];
    return true;
  }
};

template <int Dim>
void requireL(GradientForm bulk, GradientForm surface, const TensorView<Dim>& L, std::size_t rows) {
  if ((bulk == GradientForm::Corrected || surface == GradientForm::Corrected) && L.extent(0) < rows)
    throw std::logic_error("corrected gradient needs the renormalisation matrices");
}
}  // namespace

template <int Dim>
void gradient(const Neighbourhood<Dim>& nb, const ScalarView& p, GradientForm bulk,
              GradientForm surface, const std::vector<unsigned char>& surfaceMask,
              const TensorView<Dim>& L, VectorView<Dim> out, bool dryWallsAreAir, bool passiveBodies) {
  requireL<Dim>(bulk, surface, L, nb.rows());
  const GradientPairs<Dim> pairs{nb.particles, p, bulk, surface, surfaceMask, L, dryWallsAreAir, passiveBodies};
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < nb.rows(); ++a) {
    const GradientForm form = pairs.formOf(a);
    Vec<Dim> s{}, t;
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>&, double, const Vec<Dim>& g) {
      if (pairs.term(a, b, form, g, t))
        for (int d = 0; d < Dim; ++d) s[d] += t[d];
    });
    for (int d = 0; d < Dim; ++d) out(a, d) = s[d];
  }
}

template <int Dim>
void pressureForceOnBodies(const Neighbourhood<Dim>& nb, const ScalarView& p, GradientForm bulk,
                           GradientForm surface, const std::vector<unsigned char>& surfaceMask,
                           const TensorView<Dim>& L, VectorView<Dim> out, bool dryWallsAreAir,
                           bool passiveBodies) {
  requireL<Dim>(bulk, surface, L, nb.rows());
  const auto& ps = nb.particles;
  const GradientPairs<Dim> pairs{ps, p, bulk, surface, surfaceMask, L, dryWallsAreAir, passiveBodies};
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < nb.rows(); ++b) {
    if (ps.kindOf(b) != ParticleKind::Body) continue;
    Vec<Dim> s{}, t, gab;
    nb.forEachNeighbour(b, [&](int a, const Vec<Dim>&, double, const Vec<Dim>& gba) {
      if (ps.solid(a)) return;
      for (int d = 0; d < Dim; ++d) gab[d] = -gba[d];  // grad_a W_ab = -grad_b W_ba
      if (pairs.term(a, static_cast<int>(b), pairs.formOf(a), gab, t))
        for (int d = 0; d < Dim; ++d) s[d] += ps.mass(a) / ps.rho(a) * t[d];
    });
    for (int d = 0; d < Dim; ++d) out(b, d) += s[d];
  }
}

template <int Dim>
void velocityGradient(const Neighbourhood<Dim>& nb, const VectorView<Dim>& u, const TensorView<Dim>& L,
                      TensorView<Dim> out) {
  const auto& ps = nb.particles;
  if (L.extent(0) < nb.rows()) throw std::logic_error("velocity gradient needs the renormalisation matrices");
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < nb.rows(); ++a) {
    double G[Dim][Dim] = {};
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>&, double, const Vec<Dim>& g) {
      const Vec<Dim> gc = applyL<Dim>(L, a, g);
      for (int i = 0; i < Dim; ++i)
        for (int j = 0; j < Dim; ++j) G[i][j] += ps.volume(b) * (u(b, i) - u(a, i)) * gc[j];
    });
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) out(a, i, j) = G[i][j];
  }
}

template <int Dim>
void laplacian(const Neighbourhood<Dim>& nb, const ScalarView& p, ScalarView out, double etaOverH) {
  const auto& ps = nb.particles;
  const double eta2 = std::pow(etaOverH * nb.kernel.h(), 2);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < nb.rows(); ++a) {
    double s = 0.0;
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double r, const Vec<Dim>& g) {
      s += 0.5 * (ps.volume(a) + ps.volume(b)) * 4.0 / (ps.rho(a) + ps.rho(b)) * (p(a) - p(b)) *
           laplacianWeight<Dim>(rab, r, g, eta2);
    });
    out(a) = s;
  }
}

#define PLUNGE_INSTANTIATE_OPERATORS(D)                                                          \
  template void shepardSum<D>(const Neighbourhood<D>&, ScalarView);                              \
  template void positionDivergence<D>(const Neighbourhood<D>&, ScalarView);                      \
  template void summationDensity<D>(const Neighbourhood<D>&, ScalarView);                        \
  template void renormalisation<D>(const Neighbourhood<D>&, TensorView<D>);                      \
  template void divergence<D>(const Neighbourhood<D>&, const VectorView<D>&, DivergenceForm,     \
                              const TensorView<D>&, ScalarView, const std::vector<unsigned char>*, \
                              unsigned char);                                                    \
  template void gradient<D>(const Neighbourhood<D>&, const ScalarView&, GradientForm,            \
                            GradientForm, const std::vector<unsigned char>&,                     \
                            const TensorView<D>&, VectorView<D>, bool, bool);                    \
  template void pressureForceOnBodies<D>(const Neighbourhood<D>&, const ScalarView&, GradientForm,  \
                                         GradientForm, const std::vector<unsigned char>&,        \
                                         const TensorView<D>&, VectorView<D>, bool, bool);       \
  template void velocityGradient<D>(const Neighbourhood<D>&, const VectorView<D>&, const TensorView<D>&, \
                                    TensorView<D>);                                              \
  template void laplacian<D>(const Neighbourhood<D>&, const ScalarView&, ScalarView, double);
PLUNGE_INSTANTIATE_OPERATORS(2)
PLUNGE_INSTANTIATE_OPERATORS(3)

}  // namespace plunge
