# physics: SPH operators, free-surface condition, pressure-system assembly (no Tpetra here).
add_library(plunge_physics Operators.cpp FreeSurface.cpp PressureSystem.cpp RigidBodies.cpp)
target_link_libraries(plunge_physics PUBLIC plunge_core)

# The time step and its modules; the projection drives the solver (through its pimpl header).
add_library(plunge_simulation Simulation.cpp ModuleRegistry.cpp Wall.cpp
  modules/BodyForce.cpp modules/Viscosity.cpp modules/FreeSurfaceModule.cpp
  modules/PressureProjection.cpp modules/Walls.cpp modules/Shifting.cpp)
target_link_libraries(plunge_simulation PUBLIC plunge_solvers)
