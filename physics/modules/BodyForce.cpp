// Body force predictor: u* += dt f_B on fluid particles (rigid bodies get the same f_B through
// ctx.bodyAcceleration), f_B = gravity, optionally ramped in
// over "Ramp Time" as (1 - cos(pi t / T)) / 2 to avoid the start-up pressure transient; t counts
// from the start of the run, which is -Settling Time when the scene settles first.
#include "physics/modules/Modules.hpp"

#include <cmath>

namespace plunge {

template <int Dim>
BodyForce<Dim>::BodyForce(const ModuleSetup& s)
    : rampTime_(s.scene.sublist("Physics").sublist("Body Force").get<double>("Ramp Time")),
      startTime_(s.startTime) {}

template <int Dim>
double BodyForce<Dim>::rampFactor(double t) const {
  const double since = t - startTime_;
  if (rampTime_ <= 0.0 || since >= rampTime_) return 1.0;
  return 0.5 * (1.0 - std::cos(M_PI * since / rampTime_));
}

template <int Dim>
void BodyForce<Dim>::apply(StepContext<Dim>& ctx) {
  const double ramp = rampFactor(ctx.time + ctx.dt), f = ramp * ctx.dt;
  for (int d = 0; d < Dim; ++d) ctx.bodyAcceleration[d] = ramp * ctx.gravity[d];  // the bodies feel it too
  auto& ps = ctx.ps;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < ps.nOwned; ++a)
    if (ps.kind(a) == static_cast<int>(ParticleKind::Fluid))
      for (int d = 0; d < Dim; ++d) ps.v(a, d) += f * ctx.gravity[d];
}

template class BodyForce<2>;
template class BodyForce<3>;

}  // namespace plunge
