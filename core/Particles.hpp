// Particle storage: structure of arrays in Kokkos HostSpace Views, templated on the dimension.
//
// Particles [0, nOwned) belong to this MPI rank; [nOwned, size()) are ghosts, copies of
// particles owned by other ranks (none yet: the MPI issue fills them). Physics loops write
// owned particles only and read owned + ghosts through the neighbour list.
#pragma once

#include "core/Types.hpp"

#include <string>
#include <utility>
#include <vector>

namespace plunge {

enum class ParticleKind : int { Fluid = 0, Wall = 1, Body = 2 };

// Walls and bodies are solids: they take part in the PPE with a prescribed (wall: zero, body:
// rigid) velocity, count as present support at the free surface and are never corrected.
inline bool isSolid(ParticleKind k) { return k != ParticleKind::Fluid; }
// A solid row of the pressure equation: walls, and bodies unless they take part as fluid of their
// own density (Rigid Bodies/Pressure Coupling = Passive Fluid, `passiveBodies`).
inline bool solidInPpe(ParticleKind k, bool passiveBodies) {
  return k == ParticleKind::Wall || (k == ParticleKind::Body && !passiveBodies);
}

const char* toString(ParticleKind kind);

template <int Dim>
struct ParticleSet {
  VectorView<Dim> x;     // position [m]
  VectorView<Dim> v;     // velocity [m/s]
  ScalarView mass;       // [kg] (per metre of depth in 2D)
  ScalarView rho;        // density [kg/m^3]
  ScalarView p;          // pressure [Pa]
  IntView kind;          // ParticleKind as int
  IntView body;          // rigid body index, -1 if none
  GlobalIdView gid;      // global id, unique over all ranks and stable over the run
  std::size_t nOwned = 0;

  std::size_t size() const { return x.extent(0); }
  double volume(std::size_t i) const { return mass(i) / rho(i); }
  ParticleKind kindOf(std::size_t i) const { return static_cast<ParticleKind>(kind(i)); }
  bool solid(std::size_t i) const { return kind(i) != static_cast<int>(ParticleKind::Fluid); }

  // Allocates n particles, all owned, zero-initialised.
  void allocate(std::size_t n);
  std::size_t count(ParticleKind k) const;
  // The owned particle with the largest speed, and that speed (index 0, speed 0 if none).
  std::pair<std::size_t, double> fastest() const;
};

// Collects particles from the geometry generators, then builds a ParticleSet in one allocation.
template <int Dim>
class ParticleBuilder {
 public:
  // Adds particles of one kind at the given positions, each of volume dx^Dim and density rho.
  void add(const std::vector<Vec<Dim>>& positions, ParticleKind kind, double rho, double dx,
           int body = -1);
  // The same with the volume of each particle given (a lattice cell, core/Lattice.hpp).
  void addWithVolume(const std::vector<Vec<Dim>>& positions, ParticleKind kind, double rho, double volume,
                     int body = -1);
  // Global ids are firstId, firstId+1, ... in insertion order.
  ParticleSet<Dim> build(GlobalId firstId = 0) const;
  std::size_t size() const { return x_.size(); }

 private:
  std::vector<Vec<Dim>> x_;
  std::vector<double> mass_, rho_;
  std::vector<int> kind_, body_;
};

}  // namespace plunge
