// The air cavity a body opens below the undisturbed free surface, measured on a grid of cells over
// an analysis window (a box, normally the tank's inside). A cell is
//   wet    if a fluid particle is within the wet radius of its centre,
//   solid  if a wall or body particle is (the body's cells are remembered),
//   air    otherwise.
// The air cells are split into connected components (cells sharing a face). The atmosphere is every
// component that reaches the window's top face; the other components are closed bubbles. Measured:
//   open volume      atmosphere cells below the surface level: the cavity while it is open;
//   connected        the body touches the atmosphere (its cavity is open to the air);
//   attached volume  closed bubbles that touch the body: after the seal, the air it carries down;
//   seal point       the highest cell of the largest attached bubble (where the cavity walls met);
//   bubbles          closed components of at least minBubbleCells cells (attached or not), and
//   closed volume    their volume: with the open volume, all the air below the surface;
//   width            the widest horizontal extent (axis 0) of the open cavity in one row of cells;
//   bottom           the depth of the open cavity's lowest cell below the surface;
//   splash           the highest fluid particle above the surface (in the window);
//   jet              the highest fluid particle above the surface within a body radius of the body's
//                    vertical axis (the central jet after the seal);
//   axis level       the height above the surface of the lowest atmosphere cell above the body on
//                    its vertical axis: the body's top while its cavity is open; after the seal
//                    the top of the water that closed it, which rises as the post-seal jet;
//   raised volume    the fluid particles' volume above the surface, and
//   body below       the body particles' volume below it: incompressibility makes the air below the
//                    surface plus the body below it equal the water raised above it.
// Volumes of air count whole cells plus, along each face between an air cell and a wet or solid one,
// (wet radius - inset) x the face: the particles nearest an air region sit half a spacing inside the
// water (half the layer spacing below a horizontal boundary), so the wet radius moves every air
// boundary that much less the inset into the air (exact for a flat boundary). The particles' volumes
// count the fraction of their cell above or below the surface: a fluid particle's cell is a layer
// spacing high (the lattice's rows or layers: 0.93 dx on the hexagonal lattice), a body particle's
// V^(1/Dim).
// Areas in 2D, volumes in 3D (per metre of depth in 2D). The vertical axis is the last one.
#pragma once

#include "core/Communicator.hpp"
#include "core/Particles.hpp"
#include "core/Types.hpp"

#include <vector>

namespace plunge {

template <int Dim>
struct CavitySettings {
  Vec<Dim> lo{}, hi{};        // the analysis window
  double surfaceLevel = 0.0;  // the undisturbed free surface (vertical coordinate)
  double cell = 0.0;          // cell size [m]
  double wetRadius = 0.0;     // [m]
  double spacing = 0.0;       // particle spacing [m] (the boundary correction; 0: none)
  double layerSpacing = 0.0;  // the lattice's vertical step: its rows or layers [m] (0: spacing)
  int body = 0;               // the body whose cavity is measured
  int minBubbleCells = 4;     // smaller closed components are holes between particles, not bubbles
};

template <int Dim>
struct CavityMeasure {
  double openVolume = 0.0;
  bool connected = false;
  double attachedVolume = 0.0;
  Vec<Dim> sealPoint{};  // valid when attachedVolume > 0
  int bubbles = 0;
  double closedVolume = 0.0;
  double width = 0.0;
  double bottom = 0.0;  // depth below the surface (>= 0), 0 when there is no open cavity
  double splash = 0.0;
  double jet = 0.0;
  double axisLevel = 0.0;
  double raisedVolume = 0.0;
  double bodyBelow = 0.0;
};

// bodyCentre/bodyRadius: the measured body's centre of mass and the radius of a ball around it
// that holds it (for the jet column). `ranks`: the particles are spread over them (null: one); every
// rank stamps the cells its owned particles reach, the cells and sums are combined over the ranks,
// and every rank returns the same measure (a collective call).
template <int Dim>
CavityMeasure<Dim> measureCavity(const ParticleSet<Dim>& ps, const CavitySettings<Dim>& s, const Vec<Dim>& bodyCentre,
                                 double bodyRadius, const Communicator* ranks = nullptr);

}  // namespace plunge
