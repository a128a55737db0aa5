// The free-surface condition as a module: the "Free Surface" sublist picks Nair-Tomar or a
// detection criterion (physics/FreeSurface.hpp). Without this module the PPE has no free surface.
#include "physics/modules/Modules.hpp"

namespace plunge {

namespace {
FreeSurfaceSettings settingsFrom(const Teuchos::ParameterList& scene) {
  const auto& fs = scene.sublist("Free Surface");
  FreeSurfaceSettings s;
  s.method = freeSurfaceMethodFromName(fs.get<std::string>("Method"));
  s.supportThreshold = fs.get<double>("Support Threshold");
  s.fullSupport = fullSupportValueFromName(fs.get<std::string>("Full Support Value"));
  s.detectionThreshold = fs.get<double>("Detection Threshold");
  s.etaOverH = scene.sublist("Pressure").get<double>("Laplacian Eta");
  return s;
}
}  // namespace

template <int Dim>
FreeSurfaceModule<Dim>::FreeSurfaceModule(const ModuleSetup& s)
    : condition_(settingsFrom(s.scene), Kernel<Dim>(kernelTypeFromName(s.scene.sublist("Kernel").get<std::string>("Type")), s.h),
                 s.dx) {}

template <int Dim>
void FreeSurfaceModule<Dim>::classifyRows(const StepContext<Dim>& ctx, std::vector<SurfaceRow>& rows) const {
  condition_.classify(ctx.nb(), ctx.rho0, rows);
}

template <int Dim>
void FreeSurfaceModule<Dim>::surfaceMask(const std::vector<SurfaceRow>& rows,
                                         std::vector<unsigned char>& mask) const {
  mask.resize(rows.size());
  for (std::size_t a = 0; a < rows.size(); ++a) mask[a] = rows[a] != SurfaceRow::Interior;
}

template class FreeSurfaceModule<2>;
template class FreeSurfaceModule<3>;

}  // namespace plunge
