# solvers: the only place that includes Tpetra/Belos/Ifpack2/MueLu headers.
add_library(plunge_solvers PressureSolver.cpp)
target_link_libraries(plunge_solvers PUBLIC plunge_physics plunge_io plunge_trilinos)
