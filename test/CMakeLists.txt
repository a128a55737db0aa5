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
plunge_unit_test(test_snapshot unit SOURCES SnapshotTest.cpp LIBS plunge_snapshot)

# Every XML file a user is given must validate: `plunge check` on examples/ and parameter-lists/.
file(GLOB_RECURSE PLUNGE_XML_FILES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/examples/*.xml ${PROJECT_SOURCE_DIR}/parameter-lists/*.xml)
foreach(xml ${PLUNGE_XML_FILES})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${xml})
  add_test(NAME "check:${rel}" COMMAND plunge check ${xml})
  set_tests_properties("check:${rel}" PROPERTIES LABELS params)
endforeach()
# A deliberately wrong input must fail (proves the harness can fail), with the path in the message.
add_test(NAME check:misspelt-parameter-fails
  COMMAND plunge check ${CMAKE_CURRENT_SOURCE_DIR}/data/misspelt.xml)
set_tests_properties(check:misspelt-parameter-fails PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "unknown parameter 'Fluid/Densty'.*Did you mean 'Density'")
add_test(NAME check:bad-override-fails
  COMMAND plunge check ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/scene.xml
          --set "Kernel/Smoothing Length Factor=9")
set_tests_properties(check:bad-override-fails PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "Kernel/Smoothing Length Factor")
add_test(NAME plunge:help COMMAND plunge --help)
set_tests_properties(plunge:help PROPERTIES LABELS params PASS_REGULAR_EXPRESSION "Full Support Value")
plunge_unit_test(test_simulation unit SOURCES SimulationTest.cpp LIBS plunge_scene)
target_compile_definitions(test_simulation PRIVATE PLUNGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# End-to-end: every example runs a few steps through `plunge run` (--set shortens it).
foreach(case hydrostatic_tank dam_break)
  add_test(NAME "run:${case}" COMMAND plunge run ${PROJECT_SOURCE_DIR}/examples/${case}/scene.xml
           --output ${CMAKE_CURRENT_BINARY_DIR}/run-${case} --set "Time Stepping/Maximum Steps=15")
  set_tests_properties("run:${case}" PROPERTIES LABELS regression PASS_REGULAR_EXPRESSION "run finished: 15 steps")
endforeach()
add_test(NAME check:include-override
  COMMAND plunge check ${PROJECT_SOURCE_DIR}/examples/dam_break/scene.xml --set "Linear Solver/Include=cg-muelu.xml")
set_tests_properties(check:include-override PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "Preconditioner Package = MueLu")
