#include "physics/ModuleRegistry.hpp"

#include "physics/modules/Modules.hpp"

#include <sstream>
#include <stdexcept>

namespace plunge {

template <int Dim>
ModuleRegistry<Dim>::ModuleRegistry() {
  // One line per module. "Pressure Projection" is created by the Simulation, which hands it
  // the pressure-condition modules it must consult.
  add("Body Force", [](const ModuleSetup& s) { return std::make_unique<BodyForce<Dim>>(s); });
  add("Viscosity", [](const ModuleSetup& s) { return std::make_unique<Viscosity<Dim>>(s); });
  add("Free Surface", [](const ModuleSetup& s) { return std::make_unique<FreeSurfaceModule<Dim>>(s); });
  add("Pressure Projection", nullptr);
  add("Walls", [](const ModuleSetup& s) { return std::make_unique<Walls<Dim>>(s); });
  add("Shifting", [](const ModuleSetup& s) { return std::make_unique<Shifting<Dim>>(s); });
}

template <int Dim>
ModuleRegistry<Dim>& ModuleRegistry<Dim>::instance() {
  static ModuleRegistry registry;
  return registry;
}

template <int Dim>
void ModuleRegistry<Dim>::add(const std::string& name, Factory factory) {
  factories_[name] = std::move(factory);
  constructed_[name] = 0;
}

template <int Dim>
std::vector<std::string> ModuleRegistry<Dim>::names() const {
  std::vector<std::string> n;
  for (const auto& [name, f] : factories_) n.push_back(name);
  return n;
}

template <int Dim>
std::unique_ptr<Module<Dim>> ModuleRegistry<Dim>::create(const std::string& name, const ModuleSetup& setup) {
  auto it = factories_.find(name);
  if (it == factories_.end() || !it->second) {
    std::string allowed;
    for (const auto& n : names()) allowed += (allowed.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown physics module '" + name + "'; allowed: " + allowed);
  }
  ++constructed_[name];
  return it->second(setup);
}

template <int Dim>
int ModuleRegistry<Dim>::constructed(const std::string& name) const {
  auto it = constructed_.find(name);
  return it == constructed_.end() ? 0 : it->second;
}

std::vector<std::string> splitModuleList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t\n"), e = item.find_last_not_of(" \t\n");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

std::vector<std::string> moduleNames() { return ModuleRegistry<2>::instance().names(); }

template class ModuleRegistry<2>;
template class ModuleRegistry<3>;

}  // namespace plunge
