# plunge: incompressible SPH (ISPH) for free-surface flows and water entry of solids.
cmake_minimum_required(VERSION 3.18)
# C is enabled because FindHDF5 needs it.
project(plunge VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Tpetra REQUIRED)
find_package(Belos REQUIRED)
find_package(Ifpack2 REQUIRED)
find_package(MueLu REQUIRED)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GTest REQUIRED)

# Trilinos 13.2 exports variables rather than targets: wrap them in one interface target.
add_library(plunge_trilinos INTERFACE)
target_include_directories(plunge_trilinos SYSTEM INTERFACE
  ${Tpetra_INCLUDE_DIRS} ${Tpetra_TPL_INCLUDE_DIRS} ${Belos_INCLUDE_DIRS}
  ${Ifpack2_INCLUDE_DIRS} ${MueLu_INCLUDE_DIRS})
target_link_directories(plunge_trilinos INTERFACE ${Tpetra_LIBRARY_DIRS} ${MueLu_LIBRARY_DIRS})
target_link_libraries(plunge_trilinos INTERFACE
  ${MueLu_LIBRARIES} ${Ifpack2_LIBRARIES} ${Belos_LIBRARIES} ${Tpetra_LIBRARIES}
  ${MueLu_TPL_LIBRARIES} ${Tpetra_TPL_LIBRARIES} MPI::MPI_CXX)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(core)
add_subdirectory(physics)
add_subdirectory(solvers)
add_subdirectory(io)

enable_testing()
add_subdirectory(test)
