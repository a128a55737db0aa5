# core: particle storage, kernels, neighbour search, geometry. No Trilinos headers beyond Kokkos.
add_library(plunge_core
  Particles.cpp Kernel.cpp NeighbourSearch.cpp Geometry.cpp Lattice.cpp Shape.cpp Cavity.cpp
  Communicator.cpp Partition.cpp Halo.cpp)
target_include_directories(plunge_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plunge_core PUBLIC plunge_trilinos OpenMP::OpenMP_CXX)
