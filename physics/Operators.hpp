// SPH operators of the projection method (Nair & Tomar 2016, section 2; Cummins & Rudman 1999).
// V_b = m_b / rho_b is the particle volume. All loops are gathers over the owned particles.
#pragma once

#include "physics/Neighbourhood.hpp"

#include <string>
#include <vector>

namespace plunge {

// Velocity divergence on the PPE right-hand side.
enum class DivergenceForm {
  NonConservative,  // Eq. 11: -(1/rho_a) sum_b m_b (u_a - u_b) . grad_a W_ab  (free-surface default)
  Conservative,     // Eq. 10: rho_a sum_b m_b (u_a/rho_a^2 + u_b/rho_b^2) . grad_a W_ab
  Corrected,        // sum_b V_b (u_b - u_a) . L_a grad_a W_ab, exact for linear u (Bonet & Lok 1999)
};
// Pressure gradient of the correction step.
enum class GradientForm {
  Symmetric,    // Eq. 5: rho_a sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab
  ZeroAmbient,  // sum_b V_b p_b grad_a W_ab: consistent with missing neighbours at p = 0
  Corrected,    // sum_b V_b (p_b - p_a) L_a grad_a W_ab, exact for linear p
};

DivergenceForm divergenceFormFromName(const std::string& name);
GradientForm gradientFormFromName(const std::string& name);
std::vector<std::string> divergenceFormNames();
std::vector<std::string> gradientFormNames();

// Default regularisation eta / h of F_ab. Cummins & Rudman (1999) use 0.1, which biases the
// Laplacian of a quadratic by -1.5 % at h = 1.5 dx (measured in OperatorsTest); particles never
// come that close, so 0.01 only guards r -> 0.
constexpr double kDefaultEtaOverH = 0.01;

// F_ab = r_ab . grad_a W_ab / (|r_ab|^2 + eta^2) of the Cummins-Rudman Laplacian (Eq. 9).
template <int Dim>
inline double laplacianWeight(const Vec<Dim>& rab, double r, const Vec<Dim>& gradW, double eta2) {
  return dot<Dim>(rab, gradW) / (r * r + eta2);
}

// Shepard sum V_a W(0) + sum_b V_b W_ab: 1 inside the fluid (walls and bodies count as
// present), below 1 where the kernel support is cut by a free surface.
template <int Dim>
void shepardSum(const Neighbourhood<Dim>& nb, ScalarView out);

// Position divergence div r = -sum_b V_b r_ab . grad_a W_ab (Dim in the bulk).
template <int Dim>
void positionDivergence(const Neighbourhood<Dim>& nb, ScalarView out);

// Summation density rho_a = m_a W(0) + sum_b m_b W_ab.
template <int Dim>
void summationDensity(const Neighbourhood<Dim>& nb, ScalarView out);

// Kernel-gradient renormalisation L_a = (sum_b V_b grad_a W_ab (x) (r_b - r_a))^-1, so that
// sum_b V_b (f_b - f_a) L_a grad_a W_ab is exact for linear f. Falls back to the identity
// where the moment matrix is near-singular (det < 0.2^Dim: a particle with too few neighbours,
// e.g. a splash droplet), where its inverse would amplify noise.
template <int Dim>
void renormalisation(const Neighbourhood<Dim>& nb, TensorView<Dim> L);

// Divergence of u. `L` is needed for DivergenceForm::Corrected only. With `rows`, only the rows
// a where rows[a] == select are computed (the others of `out` are left as they are).
template <int Dim>
void divergence(const Neighbourhood<Dim>& nb, const VectorView<Dim>& u, DivergenceForm form,
                const TensorView<Dim>& L, ScalarView out, const std::vector<unsigned char>* rows = nullptr,
                unsigned char select = 1);

// Gradient of p: `bulk` everywhere, `surface` where surfaceMask[a] != 0 (the particles the
// free-surface condition corrects); mask may be empty. `L` for GradientForm::Corrected only.
// dryWallsAreAir: in the Symmetric form of a fluid particle, solid (wall and body) neighbours at
// ambient pressure (p <= 0: above the water, or left by it) are skipped like the missing neighbours
// of the free surface, instead of pushing with the particle's own pressure p_a. passiveBodies: body
// particles are fluid in the PPE (Rigid Bodies/Pressure Coupling = Passive Fluid), never skipped.
template <int Dim>
void gradient(const Neighbourhood<Dim>& nb, const ScalarView& p, GradientForm bulk,
              GradientForm surface, const std::vector<unsigned char>& surfaceMask,
              const TensorView<Dim>& L, VectorView<Dim> out, bool dryWallsAreAir = false,
              bool passiveBodies = false);

// The reaction of the fluid's pressure gradient on solid particles: for every body particle b,
// out(b) += sum over its fluid neighbours a of m_a/rho_a x (the term of b in a's gradient, with a's
// form and skips), so the pressure force the fluid receives from b is exactly -out(b) (Nair &
// Tomar 2016, Eq. 16 summed from the fluid side). Same arguments as gradient().
template <int Dim>
void pressureForceOnBodies(const Neighbourhood<Dim>& nb, const ScalarView& p, GradientForm bulk,
                           GradientForm surface, const std::vector<unsigned char>& surfaceMask,
                           const TensorView<Dim>& L, VectorView<Dim> out, bool dryWallsAreAir = false,
                           bool passiveBodies = false);

// Velocity gradient out(a, i, j) = du_i/dx_j = sum_b V_b (u_b,i - u_a,i) (L_a grad_a W_ab)_j,
// exact for linear u (renormalised, Bonet & Lok 1999).
template <int Dim>
void velocityGradient(const Neighbourhood<Dim>& nb, const VectorView<Dim>& u, const TensorView<Dim>& L,
                      TensorView<Dim> out);

// Cummins-Rudman Laplacian div(grad p / rho)_a = sum_b V_ab 4/(rho_a + rho_b) (p_a - p_b) F_ab
// (Eq. 9 with V_ab = (V_a + V_b)/2, V_b where volumes are equal), the operator the pressure
// matrix assembles.
template <int Dim>
void laplacian(const Neighbourhood<Dim>& nb, const ScalarView& p, ScalarView out,
               double etaOverH = kDefaultEtaOverH);

}  // namespace plunge
