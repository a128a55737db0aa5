// SPH operators on linear and quadratic fields (interior of a lattice, and a jittered lattice),
// and convergence with dx on a smooth field.
#include "core/Geometry.hpp"
#include "core/NeighbourSearch.hpp"
#include "physics/Operators.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace plunge;

namespace {
// Particles filling [0,1]^Dim on a lattice (optionally jittered), with their neighbour lists.
template <int Dim>
struct Patch {
  ParticleSet<Dim> ps;
  Domain<Dim> domain;
  Kernel<Dim> kernel;
  NeighbourList list;
  double dx;

  Patch(double dx_, double jitter = 0.0, KernelType type = KernelType::WendlandC2)
      : kernel(type, 1.5 * dx_), dx(dx_) {
    Vec<Dim> lo{}, hi;
    hi.fill(1.0);
    auto pts = fillBox<Dim>(lo, hi, dx);
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-jitter * dx, jitter * dx);
    for (auto& p : pts)
      for (auto& c : p) c += u(gen);
    ParticleBuilder<Dim> b;
    b.add(pts, ParticleKind::Fluid, 1000.0, dx);
    ps = b.build();
    domain.lo.fill(-0.1);
    domain.hi.fill(1.1);
    NeighbourSearch<Dim>(domain, kernel.supportRadius()).build(ps, list);
  }
  Neighbourhood<Dim> nb() const { return {ps, list, kernel, domain}; }
  // Interior: full kernel support inside the patch.
  bool interior(std::size_t a) const {
    for (int d = 0; d < Dim; ++d)
      if (ps.x(a, d) < kernel.supportRadius() + dx || ps.x(a, d) > 1.0 - kernel.supportRadius() - dx)
        return false;
    return true;
  }
};

template <int Dim, class F>
ScalarView scalarField(const ParticleSet<Dim>& ps, F f) {
  ScalarView s("s", ps.size());
  for (std::size_t a = 0; a < ps.size(); ++a) s(a) = f(&ps.x(a, 0));
  return s;
}

// Max relative error of the gradient of p = 2x - 3y (+ z) over the interior.
template <int Dim>
double linearGradientError(const Patch<Dim>& patch, GradientForm form) {
  auto p = scalarField<Dim>(patch.ps, [](const double* x) { return 2 * x[0] - 3 * x[1] + (Dim == 3 ? x[2] : 0.0); });
  TensorView<Dim> L("L", patch.ps.size());
  renormalisation<Dim>(patch.nb(), L);
  VectorView<Dim> g("g", patch.ps.size());
  gradient<Dim>(patch.nb(), p, form, form, {}, L, g);
  const double exact[3] = {2.0, -3.0, 1.0};
  double err = 0.0;
  for (std::size_t a = 0; a < patch.ps.size(); ++a)
    if (patch.interior(a))
      for (int d = 0; d < Dim; ++d) err = std::max(err, std::abs(g(a, d) - exact[d]) / 3.0);
  return err;
}

// Max relative error of the divergence of u = (2x + y, 3y - x, -z): div u = 5 (2D) or 4 (3D).
template <int Dim>
double linearDivergenceError(const Patch<Dim>& patch, DivergenceForm form) {
  VectorView<Dim> u("u", patch.ps.size());
  for (std::size_t a = 0; a < patch.ps.size(); ++a) {
    u(a, 0) = 2 * patch.ps.x(a, 0) + patch.ps.x(a, 1);
    u(a, 1) = 3 * patch.ps.x(a, 1) - patch.ps.x(a, 0);
    if (Dim == 3) u(a, Dim - 1) = -patch.ps.x(a, Dim - 1);
  }
  TensorView<Dim> L("L", patch.ps.size());
  renormalisation<Dim>(patch.nb(), L);
  ScalarView div("div", patch.ps.size());
  divergence<Dim>(patch.nb(), u, form, L, div);
  const double exact = Dim == 2 ? 5.0 : 4.0;
  double err = 0.0;
  for (std::size_t a = 0; a < patch.ps.size(); ++a)
    if (patch.interior(a)) err = std::max(err, std::abs(div(a) - exact) / exact);
  return err;
}

// Max relative error of the Cummins-Rudman Laplacian of a field over the interior.
template <int Dim, class F>
double laplacianError(const Patch<Dim>& patch, F field, double (*exact)(const double*)) {
  auto p = scalarField<Dim>(patch.ps, field);
  ScalarView lap("lap", patch.ps.size());
  laplacian<Dim>(patch.nb(), p, lap);  // div(grad p / rho): times rho for lap p
  double err = 0.0, scale = 0.0;
  for (std::size_t a = 0; a < patch.ps.size(); ++a)
    if (patch.interior(a)) {
      err = std::max(err, std::abs(patch.ps.rho(a) * lap(a) - exact(&patch.ps.x(a, 0))));
      scale = std::max(scale, std::abs(exact(&patch.ps.x(a, 0))));
    }
  return err / scale;
}

double quadratic2(const double* x) { return x[0] * x[0] + 2 * x[1] * x[1] + x[0] * x[1]; }
double lapQuadratic2(const double*) { return 6.0; }
double smooth2(const double* x) { return std::sin(M_PI * x[0]) * std::cos(M_PI * x[1]); }
double lapSmooth2(const double* x) { return -2 * M_PI * M_PI * smooth2(x); }
}  // namespace

TEST(Operators, GradientOfLinearField) {
  for (double dx : {0.05, 0.025}) {
    Patch<2> lattice(dx);
    // On a regular lattice every form is exact up to the lattice quadrature error of the kernel
    // (0.26 % for Wendland C2 at h = 1.5 dx, the same at every dx: the sums are scale-free).
    EXPECT_LT(linearGradientError(lattice, GradientForm::Symmetric), 5e-3) << dx;
    EXPECT_LT(linearGradientError(lattice, GradientForm::ZeroAmbient), 5e-3) << dx;
    EXPECT_LT(linearGradientError(lattice, GradientForm::Corrected), 1e-10) << dx;
    // On a disordered lattice only the corrected gradient stays exact.
    Patch<2> jittered(dx, 0.2);
    EXPECT_GT(linearGradientError(jittered, GradientForm::Symmetric), 1e-2) << dx;
    EXPECT_LT(linearGradientError(jittered, GradientForm::Corrected), 1e-10) << dx;
  }
  Patch<3> lattice3(0.1);
  EXPECT_LT(linearGradientError(lattice3, GradientForm::Symmetric), 5e-3);
  EXPECT_LT(linearGradientError(Patch<3>(0.1, 0.2), GradientForm::Corrected), 1e-10);
}

TEST(Operators, DivergenceOfLinearField) {
  Patch<2> lattice(0.025), jittered(0.025, 0.2);
  EXPECT_LT(linearDivergenceError(lattice, DivergenceForm::NonConservative), 5e-3);
  EXPECT_LT(linearDivergenceError(lattice, DivergenceForm::Corrected), 1e-10);
  EXPECT_GT(linearDivergenceError(jittered, DivergenceForm::NonConservative), 1e-2);
  EXPECT_LT(linearDivergenceError(jittered, DivergenceForm::Corrected), 1e-10);
  // The conservative form is not exact for linear u (it sees u_a + u_b), but converges on a lattice.
  EXPECT_LT(linearDivergenceError(Patch<2>(0.0125), DivergenceForm::Conservative),
            linearDivergenceError(Patch<2>(0.05), DivergenceForm::Conservative) + 1e-12);
  EXPECT_LT(linearDivergenceError(Patch<3>(0.1, 0.2), DivergenceForm::Corrected), 1e-10);
}

// The renormalised velocity gradient (used to carry velocities along a shift) is exact for
// linear u on a disordered lattice, in 2D and 3D, component by component.
template <int Dim>
double linearVelocityGradientError(const Patch<Dim>& patch) {
  const double G[3][3] = {{2, 1, 0.5}, {-1, 3, 0}, {0.25, -2, -1}};
  VectorView<Dim> u("u", patch.ps.size());
  for (std::size_t a = 0; a < patch.ps.size(); ++a)
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) u(a, i) += G[i][j] * patch.ps.x(a, j);
  TensorView<Dim> L("L", patch.ps.size()), gradU("gradU", patch.ps.size());
  renormalisation<Dim>(patch.nb(), L);
  velocityGradient<Dim>(patch.nb(), u, L, gradU);
  double err = 0.0;
  for (std::size_t a = 0; a < patch.ps.size(); ++a)
    if (patch.interior(a))
      for (int i = 0; i < Dim; ++i)
        for (int j = 0; j < Dim; ++j) err = std::max(err, std::abs(gradU(a, i, j) - G[i][j]));
  return err;
}

TEST(Operators, VelocityGradientOfLinearField) {
  EXPECT_LT(linearVelocityGradientError(Patch<2>(0.025, 0.2)), 1e-10);
  EXPECT_LT(linearVelocityGradientError(Patch<3>(0.1, 0.2)), 1e-10);
}

TEST(Operators, LaplacianOfQuadraticField) {
  for (double dx : {0.05, 0.025}) {
    Patch<2> lattice(dx);
    EXPECT_LT(laplacianError<2>(lattice, quadratic2, lapQuadratic2), 5e-3) << dx;
  }
  Patch<3> lattice3(0.1);
  EXPECT_LT(laplacianError<3>(lattice3, [](const double* x) { return x[0] * x[0] + x[1] * x[2]; },
                              [](const double*) { return 2.0; }),
            5e-3);
}

// On a smooth field the errors fall as dx falls (h = 1.5 dx), at least first order, until the
// lattice quadrature floor. (On linear and quadratic fields the relative error of a lattice is
// the same at every dx with h/dx fixed, so convergence is measured on sin(pi x) cos(pi y).)
TEST(Operators, ErrorsShrinkWithSpacing) {
  std::vector<double> lap, grad;
  for (double dx : {0.1, 0.05, 0.025, 0.0125}) {
    Patch<2> patch(dx);
    lap.push_back(laplacianError<2>(patch, smooth2, lapSmooth2));
    auto p = scalarField<2>(patch.ps, smooth2);
    TensorView<2> L("L", patch.ps.size());
    renormalisation<2>(patch.nb(), L);
    VectorView<2> g("g", patch.ps.size());
    gradient<2>(patch.nb(), p, GradientForm::Corrected, GradientForm::Corrected, {}, L, g);
    double e = 0.0;
    for (std::size_t a = 0; a < patch.ps.size(); ++a)
      if (patch.interior(a)) {
        const double x = patch.ps.x(a, 0), y = patch.ps.x(a, 1);
        e = std::max(e, std::abs(g(a, 0) - M_PI * std::cos(M_PI * x) * std::cos(M_PI * y)) / M_PI);
      }
    grad.push_back(e);
    std::cout << "dx " << dx << ": Laplacian error " << lap.back() << ", gradient error " << e << "\n";
  }
  // Laplacian: halves per halving of dx down to 0.025 (then the 0.3 % quadrature floor).
  EXPECT_LT(lap[1], 0.5 * lap[0]);
  EXPECT_LT(lap[2], 0.5 * lap[1]);
  EXPECT_LT(lap[3], 0.005);
  // Corrected gradient: at dx = 0.1 the interior is too small to judge; from 0.05 on it halves.
  EXPECT_LT(grad[2], 0.5 * grad[1]);
  EXPECT_LT(grad[3], 0.5 * grad[2]);
}

TEST(Operators, ShepardSumAndDivROfFullSupport) {
  Patch<2> patch(0.025);
  ScalarView shep("s", patch.ps.size()), divr("d", patch.ps.size());
  shepardSum<2>(patch.nb(), shep);
  positionDivergence<2>(patch.nb(), divr);
  for (std::size_t a = 0; a < patch.ps.size(); ++a)
    if (patch.interior(a)) {
      EXPECT_NEAR(shep(a), 1.0, 1e-2);
      EXPECT_NEAR(divr(a), 2.0, 1e-2);
    }
  EXPECT_LT(shep(0), 0.7);  // the corner particle has a quarter of its support (and all of W(0))
  EXPECT_LT(divr(0), 1.0);
}

TEST(Operators, OneAndTwoThreadsAgree) {
  Patch<2> patch(0.025, 0.2);
  auto p = scalarField<2>(patch.ps, smooth2);
  ScalarView one("1", patch.ps.size()), two("2", patch.ps.size());
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  laplacian<2>(patch.nb(), p, one);
  omp_set_num_threads(2);
  laplacian<2>(patch.nb(), p, two);
  omp_set_num_threads(saved);
  for (std::size_t a = 0; a < patch.ps.size(); ++a) EXPECT_EQ(one(a), two(a));
}

// The pressure force does no work on a velocity field the projection made divergence-free only if
// the divergence is the negative adjoint of the gradient: sum_a V_a u_a . G(p)_a = -sum_a V_a p_a
// D(u)_a. The non-conservative divergence (Eq. 11) and the symmetric gradient (Eq. 5) are such a
// pair on any particle set, truncated supports at the patch's edges included; the renormalised
// divergence (the default, for its accuracy) is not.
// The row selection computes exactly the selected rows, in the form asked for, and leaves the
// others as they were: one sweep gives each row its own form (fluid Corrected, solids plain).
TEST(Operators, DivergenceOnSelectedRowsComputesThoseRowsOnly) {
  const Patch<2> patch(0.05);
  const std::size_t n = patch.ps.size();
  VectorView<2> u("u", n);
  for (std::size_t a = 0; a < n; ++a) {
    u(a, 0) = std::sin(3.0 * patch.ps.x(a, 1));
    u(a, 1) = patch.ps.x(a, 0) * patch.ps.x(a, 0);
  }
  TensorView<2> L("L", n);
  renormalisation<2>(patch.nb(), L);
  ScalarView corrected("corrected", n), plain("plain", n), mixed("mixed", n);
  divergence<2>(patch.nb(), u, DivergenceForm::Corrected, L, corrected);
  divergence<2>(patch.nb(), u, DivergenceForm::NonConservative, L, plain);
  std::vector<unsigned char> rows(n);
  for (std::size_t a = 0; a < n; ++a) rows[a] = a % 3 == 0;
  Kokkos::deep_copy(mixed, -7.0);
  divergence<2>(patch.nb(), u, DivergenceForm::Corrected, L, mixed, &rows, 0);
  for (std::size_t a = 0; a < n; ++a) EXPECT_EQ(mixed(a), rows[a] ? -7.0 : corrected(a)) << a;
  divergence<2>(patch.nb(), u, DivergenceForm::NonConservative, L, mixed, &rows, 1);
  for (std::size_t a = 0; a < n; ++a) EXPECT_EQ(mixed(a), rows[a] ? plain(a) : corrected(a)) << a;
}

TEST(Operators, NonConservativeDivergenceIsTheAdjointOfTheSymmetricGradient) {
  const Patch<2> patch(0.05, 0.2);
  const auto& ps = patch.ps;
  const std::size_t n = ps.size();
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  ScalarView p("p", n);
  VectorView<2> u("u", n);
  for (std::size_t a = 0; a < n; ++a) {
    p(a) = r(gen);
    for (int d = 0; d < 2; ++d) u(a, d) = r(gen);
  }
  TensorView<2> L("L", n);
  renormalisation<2>(patch.nb(), L);
  VectorView<2> g("g", n);
  gradient<2>(patch.nb(), p, GradientForm::Symmetric, GradientForm::Symmetric, {}, L, g);
  auto mismatch = [&](DivergenceForm form) {
    ScalarView div("div", n);
    divergence<2>(patch.nb(), u, form, L, div);
    double work = 0.0, adjoint = 0.0, scale = 0.0;
    for (std::size_t a = 0; a < n; ++a) {
      const double V = ps.volume(a);
      work += V * (u(a, 0) * g(a, 0) + u(a, 1) * g(a, 1));
      adjoint -= V * p(a) * div(a);
      scale += V * std::abs(p(a) * div(a));
    }
    return std::abs(work - adjoint) / scale;
  };
  const double nc = mismatch(DivergenceForm::NonConservative), corrected = mismatch(DivergenceForm::Corrected);
  std::cout << "|<u, G p> + <p, D u>| / sum |V p D u|: non-conservative " << nc << ", corrected " << corrected << "\n";
  EXPECT_LT(nc, 1e-12);
  EXPECT_GT(corrected, 1e-2);
}
