# io: scene XML (Teuchos ParameterList) reading, includes, overrides, validation; the CLI.
add_library(plunge_io ParameterTools.cpp)
target_include_directories(plunge_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plunge_io PUBLIC plunge_trilinos)

# The scene schema composes every module's valid parameters, so it sits above solvers/.
add_library(plunge_scene Scene.cpp)
target_link_libraries(plunge_scene PUBLIC plunge_simulation plunge_io)
target_compile_definitions(plunge_scene PRIVATE
  PLUNGE_PARAMETER_LISTS_DIR="${PROJECT_SOURCE_DIR}/parameter-lists")

# HDF5 particle snapshots and their XDMF index (HDF5 C API only; no Trilinos).
add_library(plunge_snapshot Snapshot.cpp)
target_include_directories(plunge_snapshot PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(plunge_snapshot SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(plunge_snapshot PUBLIC ${HDF5_C_LIBRARIES} MPI::MPI_C)

# The command-line program.
add_library(plunge_run Run.cpp CavityLog.cpp)
target_link_libraries(plunge_run PUBLIC plunge_scene plunge_snapshot)
add_executable(plunge main.cpp)
target_link_libraries(plunge PRIVATE plunge_run)
set_target_properties(plunge PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Restart checkpoints (HDF5 C API; the simulation's full particle state and clock).
add_library(plunge_checkpoint Checkpoint.cpp)
target_include_directories(plunge_checkpoint SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(plunge_checkpoint PUBLIC plunge_simulation ${HDF5_C_LIBRARIES} MPI::MPI_C)
target_link_libraries(plunge_run PUBLIC plunge_checkpoint)
