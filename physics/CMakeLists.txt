# physics: SPH operators, free-surface condition, pressure-system assembly (no Tpetra here).
add_library(plunge_physics Operators.cpp FreeSurface.cpp PressureSystem.cpp)
target_link_libraries(plunge_physics PUBLIC plunge_core)
