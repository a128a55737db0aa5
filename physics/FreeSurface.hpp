// Free-surface condition of the pressure Poisson equation.
//
// Nair & Tomar (2014), semi-analytical: a fluid particle whose kernel support is cut by the
// free surface (Shepard sum below "Support Threshold") keeps its assembled off-diagonal entries,
// and its diagonal gets the contribution of the missing neighbours taken at ambient pressure 0:
// the diagonal becomes the full-support value (2/rho_a) K, K = sum or integral of F over a full
// support. p = 0 then holds where the missing neighbours would be, with no surface marking.
// Walls and bodies count as present support; wall and body particles are never corrected.
//
// The classic detection criteria (for comparison) instead mark surface particles and impose
// p = 0 on them as Dirichlet rows.
#pragma once

#include "core/Lattice.hpp"
#include "physics/Neighbourhood.hpp"
#include "physics/Operators.hpp"

#include <string>
#include <vector>

namespace plunge {

enum class FreeSurfaceMethod { NairTomar, Density, Shepard, DivR, NeighbourCount, None };
enum class FullSupportValue { Integral, Lattice };

FreeSurfaceMethod freeSurfaceMethodFromName(const std::string& name);
FullSupportValue fullSupportValueFromName(const std::string& name);
std::vector<std::string> freeSurfaceMethodNames();
std::vector<std::string> fullSupportValueNames();

// What the free-surface condition does to one PPE row.
// Augmented: a wall row whose fluid side is cut by the free surface (wall above the water): its
// diagonal gets the missing fluid neighbours' contribution at p = 0 on top of the assembled one.
// Extrapolated: a wall row p_w = sum_f W_wf (p_f + rho_f g.(x_w - x_f)) / sum_f W_wf over its fluid
// neighbours f (Adami et al. 2012): hydrostatically consistent wall pressure.
enum class SurfaceRow : unsigned char { Interior = 0, Corrected = 1, Dirichlet = 2, Augmented = 3, Extrapolated = 4 };

struct FreeSurfaceSettings {
  FreeSurfaceMethod method = FreeSurfaceMethod::NairTomar;
  double supportThreshold = 0.95;               // Nair-Tomar: correct where Shepard sum < this
  FullSupportValue fullSupport = FullSupportValue::Integral;
  double detectionThreshold = 0.0;              // detection criteria; <= 0: the criterion's default
  double etaOverH = kDefaultEtaOverH;           // regularisation of F (as in the PPE)
  double transitionWidth = 0.02;                // Nair-Tomar: width of the blend band below the threshold
};

// Default threshold of a detection criterion: rho/rho0 < 0.99 (Shao & Lo 2003), Shepard < 0.97
// (Khayyer et al. 2008), div r < Dim - 0.5 (1.5 in 2D, Lee et al. 2008), neighbours < 0.8 of a
// full lattice support (Rafiee & Thiagarajan 2009 style).
double defaultDetectionThreshold(FreeSurfaceMethod method, int dim);

// K = integral (Integral) or lattice sum with volume dx^Dim (Lattice) of F(r) = r W'(r)/(r^2 + eta^2)
// over a full kernel support. The PPE diagonal of a full-support particle is -(2/rho) K (> 0 in the
// negated system plunge assembles). Computed once per kernel and lattice (core/Lattice.hpp).
template <int Dim>
double fullSupportSum(const Kernel<Dim>& kernel, const Lattice& lattice, FullSupportValue how,
                      double etaOverH = kDefaultEtaOverH);

// Shepard sum V W(0) + sum_b V W_ab (V = dx^Dim) of a particle on the full lattice.
template <int Dim>
double latticeShepardSum(const Kernel<Dim>& kernel, const Lattice& lattice);

// Number of neighbours of a particle on the full lattice.
template <int Dim>
int fullSupportNeighbourCount(const Kernel<Dim>& kernel, const Lattice& lattice);

template <int Dim>
class FreeSurfaceCondition {
 public:
  FreeSurfaceCondition(const FreeSurfaceSettings& settings, const Kernel<Dim>& kernel, const Lattice& lattice);

  const FreeSurfaceSettings& settings() const { return settings_; }
  double fullSupportK() const { return K_; }

  // Classifies every owned particle's PPE row. Only fluid particles are ever corrected/marked.
  // `rho0` is the reference density of the density criterion. With a Nair-Tomar transition width
  // w > 0, a particle whose Shepard sum S lies in (threshold - w, threshold) gets an Augmented row
  // whose diagonal moves linearly from the interior value (S = threshold) to the full-support
  // value K (S = threshold - w): `missing` (resized to the rows) receives s (K - sum_b V_b F_ab),
  // s = (threshold - S) / w, so the PPE changes continuously as a particle drifts across the
  // threshold instead of jumping.
  // `bodiesAsFluid`: body particles are classified too (Rigid Bodies/Pressure Coupling = Passive Fluid).
  void classify(const Neighbourhood<Dim>& nb, double rho0, std::vector<SurfaceRow>& rows,
                std::vector<double>* missing = nullptr, bool bodiesAsFluid = false) const;

 private:
  FreeSurfaceSettings settings_;
  double K_;
  double threshold_;
  int fullCount_;
};

}  // namespace plunge
