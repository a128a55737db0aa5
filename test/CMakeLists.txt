# Unit tests (GoogleTest, label "unit"/"params"/"verification") and end-to-end cases (ctest).
add_library(plunge_test_main STATIC TestMain.cpp)
target_link_libraries(plunge_test_main PUBLIC plunge_core GTest::gtest)

include(GoogleTest)
# plunge_unit_test(NAME LABEL source... LIBS lib...)
function(plunge_unit_test name label)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE plunge_test_main ${T_LIBS})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

plunge_unit_test(test_kernel unit SOURCES KernelTest.cpp)
plunge_unit_test(test_neighbours unit SOURCES NeighbourSearchTest.cpp GeometryTest.cpp)
plunge_unit_test(test_parameters params SOURCES ParameterToolsTest.cpp LIBS plunge_io)
plunge_unit_test(test_operators unit SOURCES OperatorsTest.cpp LIBS plunge_physics)
plunge_unit_test(test_poisson verification SOURCES PoissonTest.cpp LIBS plunge_solvers)
plunge_unit_test(test_solver unit SOURCES PressureSolverTest.cpp LIBS plunge_scene)
