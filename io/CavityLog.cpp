#include "io/CavityLog.hpp"

#include <Teuchos_Array.hpp>

#include <stdexcept>

namespace plunge {

template <int Dim>
CavityLog<Dim>::CavityLog(const Teuchos::ParameterList& scene, const Simulation<Dim>& sim) {
  const auto& c = scene.sublist("Output").sublist("Cavity");
  every_ = c.get<int>("Every Steps");
  if (every_ == 0) return;
  const double dx = scene.sublist("Geometry").get<double>("Particle Spacing");
  settings_.surfaceLevel = c.get<double>("Surface Level");
  settings_.cell = c.get<double>("Cell Size") * dx;
  settings_.wetRadius = c.get<double>("Wet Radius") * dx;
  settings_.spacing = dx;
  settings_.layerSpacing = sim.lattice().step[Dim - 1];
  settings_.body = c.get<int>("Body");
  settings_.lo = sim.domain().lo;
  settings_.hi = sim.domain().hi;
  for (const char* corner : {"Lower Corner", "Upper Corner"}) {
    const auto& v = c.get<Teuchos::Array<double>>(corner);
    if (v.empty()) continue;
    if (static_cast<int>(v.size()) != Dim)
      throw std::invalid_argument(std::string("Output/Cavity/") + corner + " needs " + std::to_string(Dim) +
                                  " entries (or none: the Domain)");
    auto& x = std::string(corner) == "Lower Corner" ? settings_.lo : settings_.hi;
    for (int d = 0; d < Dim; ++d) x[d] = v[d];
  }
  for (int d = 0; d < Dim; ++d)
    if (!(settings_.hi[d] > settings_.lo[d]))
      throw std::invalid_argument("Output/Cavity: Upper Corner must exceed Lower Corner on every axis");
  if (settings_.body >= static_cast<int>(sim.bodies().size()))
    throw std::invalid_argument("Output/Cavity/Body = " + std::to_string(settings_.body) + ": the scene has " +
                                std::to_string(sim.bodies().size()) + " bodies");
}

template <int Dim>
const char* CavityLog<Dim>::header() {
  return "step,time,open_volume,connected,attached_volume,seal_x,seal_y,seal_z,bubbles,width,bottom,splash,jet,"
         "closed_volume,raised_volume,body_below,axis_level";
}

template <int Dim>
void CavityLog<Dim>::writeRow(std::ostream& csv, const Simulation<Dim>& sim) const {
  const auto& body = sim.bodies()[settings_.body];
  Vec<Dim> centre;
  for (int d = 0; d < Dim; ++d) centre[d] = body.X[d];
  const auto m = measureCavity<Dim>(sim.particles(), settings_, centre, body.reach(), &sim.ranks());
  csv << sim.stepCount() << ',' << sim.time() << ',' << m.openVolume << ',' << (m.connected ? 1 : 0) << ','
      << m.attachedVolume;
  for (int d = 0; d < 3; ++d) csv << ',' << (d < Dim && m.attachedVolume > 0 ? m.sealPoint[d] : 0.0);
  csv << ',' << m.bubbles << ',' << m.width << ',' << m.bottom << ',' << m.splash << ',' << m.jet << ','
      << m.closedVolume << ',' << m.raisedVolume << ',' << m.bodyBelow << ',' << m.axisLevel << '\n';
}

template class CavityLog<2>;
template class CavityLog<3>;

}  // namespace plunge
