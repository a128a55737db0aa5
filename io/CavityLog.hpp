// cavity.csv (Output/Cavity): the cavity measurements of core/Cavity.hpp every N steps, one row
// per measurement: step,time,open_volume,connected,attached_volume,seal_x,seal_y,seal_z,bubbles,
// width,bottom,splash,jet,closed_volume,raised_volume,body_below,axis_level (volumes are areas per metre of
// depth in 2D; seal_z is 0 in 2D).
#pragma once

#include "core/Cavity.hpp"
#include "physics/Simulation.hpp"

#include <Teuchos_ParameterList.hpp>

#include <ostream>

namespace plunge {

template <int Dim>
class CavityLog {
 public:
  // Reads Output/Cavity; inactive when Every Steps is 0. Throws std::invalid_argument naming the
  // parameter on a bad window or a body index the scene does not have.
  CavityLog(const Teuchos::ParameterList& scene, const Simulation<Dim>& sim);
  bool due(long long step) const { return every_ > 0 && step % every_ == 0; }
  static const char* header();
  // Measures the cavity of the simulation's current state and writes its row (collective: every
  // rank calls it; rank 0's `csv` is the open one).
  void writeRow(std::ostream& csv, const Simulation<Dim>& sim) const;

 private:
  CavitySettings<Dim> settings_;
  int every_ = 0;
};

}  // namespace plunge
