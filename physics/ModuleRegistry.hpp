// Registry of physics modules by name (one line per module in ModuleRegistry.cpp). Unknown
// names are rejected with the list of valid ones; constructions are counted so tests can show
// that a module the scene does not name is never built.
#pragma once

#include "physics/Module.hpp"

#include <functional>
#include <map>

namespace plunge {

template <int Dim>
class ModuleRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Module<Dim>>(const ModuleSetup&)>;

  static ModuleRegistry& instance();

  void add(const std::string& name, Factory factory);
  std::vector<std::string> names() const;
  bool has(const std::string& name) const { return factories_.count(name) > 0; }
  std::unique_ptr<Module<Dim>> create(const std::string& name, const ModuleSetup& setup);
  int constructed(const std::string& name) const;

 private:
  ModuleRegistry();
  std::map<std::string, Factory> factories_;
  std::map<std::string, int> constructed_;
};

// Splits "Body Force, Viscosity, Pressure Projection" into names (comma separated).
std::vector<std::string> splitModuleList(const std::string& list);

// All module names, for the scene's documentation (the same in 2D and 3D).
std::vector<std::string> moduleNames();

}  // namespace plunge
