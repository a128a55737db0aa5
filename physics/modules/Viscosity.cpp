// Viscous predictor, Morris et al. (1997) Laplacian of velocity:
//   (du/dt)_a = sum_b m_b (mu_a + mu_b) r_ab . grad_a W_ab / (rho_a rho_b (r_ab^2 + eta^2)) u_ab
// evaluated with u^n (ctx.v0) at the predicted positions. Against a wall particle b,
// u_ab = beta u_a with beta = min(beta_max, 1 + d_b / d_a) (Morris' mirror extrapolation, d = the
// distances to the wall face), which puts u = 0 on the wall face itself rather than on the first
// wall layer ("Wall Velocity = Mirror"); "Zero" takes the wall particles' u = 0 as it is.
// Against a body particle b (its rigid velocity u_b): u_ab = u_a - u_b ("Body Velocity = Rigid",
// with the body's Viscosity Factor: the paper's high-viscosity no-slip) or beta (u_a - u_b) with
// the distances to the body's surface ("Mirror"). The body gets the reaction of every pair term.
#include "physics/modules/Modules.hpp"

#include "physics/Operators.hpp"

#include <algorithm>
#include <cmath>

namespace plunge {

template <int Dim>
Viscosity<Dim>::Viscosity(const ModuleSetup& s)
    : mirror_(s.scene.sublist("Physics").sublist("Viscosity").get<std::string>("Wall Velocity") == "Mirror"),
      bodyMirror_(s.scene.sublist("Physics").sublist("Viscosity").get<std::string>("Body Velocity") == "Mirror"),
      betaMax_(s.scene.sublist("Physics").sublist("Viscosity").get<double>("Mirror Limit")) {}

template <int Dim>
void Viscosity<Dim>::apply(StepContext<Dim>& ctx) {
  auto& ps = ctx.ps;
  const auto nb = ctx.nb();
  const double mu = ctx.mu, dt = ctx.dt;
  const double eta2 = std::pow(kDefaultEtaOverH * ctx.kernel.h(), 2);
  const auto& u = ctx.v0;
  const RigidBodies<Dim>* bodies = ctx.bodies && !ctx.bodies->empty() ? ctx.bodies : nullptr;
  const auto& walls = *ctx.walls;
  const bool mirror = mirror_ && !walls.empty(), bodyMirror = bodyMirror_ && bodies;
  if (mirror) {
    // Distance of every particle to the nearest wall surface.
    wallDistance_.assign(ps.size(), 1e300);
    for (std::size_t a = 0; a < ps.size(); ++a)
      for (const auto& w : walls) wallDistance_[a] = std::min(wallDistance_[a], std::abs(w.fluidDistance(&ps.x(a, 0))));
  }
  if (bodyMirror) {
    // Distance of every particle to the surface of the nearest body; only read for the pairs of a
    // body particle, so only within a kernel support of a body's reach.
    bodyDistance_.assign(ps.size(), 1e300);
    const double R = ctx.kernel.supportRadius();
    for (std::size_t a = 0; a < ps.size(); ++a) {
      if (ps.kindOf(a) == ParticleKind::Body) {
        bodyDistance_[a] = std::abs((*bodies)[ps.body(a)].signedDistance(&ps.x(a, 0)));
        continue;
      }
      for (std::size_t i = 0; i < bodies->size(); ++i) {
        const auto& body = (*bodies)[i];
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) r2 += std::pow(ps.x(a, d) - body.X[d], 2);
        if (r2 > std::pow(body.reach() + R, 2)) continue;
        bodyDistance_[a] = std::min(bodyDistance_[a], std::abs(body.signedDistance(&ps.x(a, 0))));
      }
    }
  }
  const double dmin = 0.25 * ctx.dx;
  // The acceleration of fluid particle a due to neighbour b: the one pair term of both the
  // fluid's update and the reaction on a body particle, so the two are exactly opposite.
  // Pair viscosity mu_a + mu_b: a body particle carries its Viscosity Factor times mu.
  auto pair = [&](std::size_t a, int b, const Vec<Dim>& rab, double r, const Vec<Dim>& g, Vec<Dim>& acc) {
    const double muB = bodies ? mu * bodies->viscosityFactor(ps, b) : mu;
    const double w = ps.mass(b) * (mu + muB) * laplacianWeight<Dim>(rab, r, g, eta2) / (ps.rho(a) * ps.rho(b));
    double beta = 1.0;
    if (mirror && ps.kindOf(b) == ParticleKind::Wall)
      beta = std::min(betaMax_, 1.0 + wallDistance_[b] / std::max(wallDistance_[a], dmin));
    else if (bodyMirror && ps.kindOf(b) == ParticleKind::Body)
      beta = std::min(betaMax_, 1.0 + bodyDistance_[b] / std::max(bodyDistance_[a], dmin));
    for (int d = 0; d < Dim; ++d) acc[d] += w * beta * (u(a, d) - u(b, d));
  };
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    if (ps.kind(a) != static_cast<int>(ParticleKind::Fluid)) continue;
    Vec<Dim> acc{};
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double r, const Vec<Dim>& g) { pair(a, b, rab, r, g, acc); });
    for (int d = 0; d < Dim; ++d) ps.v(a, d) += dt * acc[d];
  }
  if (!bodies || ctx.solidForce.extent(0) < ps.nOwned) return;
  // The reaction on body particles: -m_a times the acceleration each fluid neighbour a got from it.
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < ps.nOwned; ++b) {
    if (ps.kindOf(b) != ParticleKind::Body) continue;
    Vec<Dim> f{};
    nb.forEachNeighbour(b, [&](int a, const Vec<Dim>& rba, double r, const Vec<Dim>& gba) {
      if (ps.solid(a)) return;
      Vec<Dim> acc{}, rab, gab;
      for (int d = 0; d < Dim; ++d) {
        rab[d] = -rba[d];
        gab[d] = -gba[d];
      }
      pair(a, static_cast<int>(b), rab, r, gab, acc);
      for (int d = 0; d < Dim; ++d) f[d] -= ps.mass(a) * acc[d];
    });
    for (int d = 0; d < Dim; ++d) ctx.solidForce(b, d) += f[d];
  }
}

template class Viscosity<2>;
template class Viscosity<3>;

}  // namespace plunge
