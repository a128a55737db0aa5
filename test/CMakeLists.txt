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
# Study files (*.study.xml, scripts/study.py) list scenes: each must read and name scenes that exist.
set(PLUNGE_STUDY_FILES ${PLUNGE_XML_FILES})
list(FILTER PLUNGE_STUDY_FILES INCLUDE REGEX "\\.study\\.xml$")
list(FILTER PLUNGE_XML_FILES EXCLUDE REGEX "\\.study\\.xml$")
foreach(xml ${PLUNGE_STUDY_FILES})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${xml})
  add_test(NAME "study:${rel}" COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/study.py ${xml} --list)
  set_tests_properties("study:${rel}" PROPERTIES LABELS params)
endforeach()
foreach(xml ${PLUNGE_XML_FILES})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${xml})
  add_test(NAME "check:${rel}" COMMAND plunge check ${xml})
  set_tests_properties("check:${rel}" PROPERTIES LABELS params)
endforeach()
# A deliberately wrong input must fail (proves the harness can fail), with the path in the message.
add_test(NAME check:misspelt-parameter-fails
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> check ${CMAKE_CURRENT_SOURCE_DIR}/data/misspelt.xml)
set_tests_properties(check:misspelt-parameter-fails PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "unknown parameter 'Fluid/Densty'.*Did you mean 'Density'.*exit status [1-9]")
add_test(NAME check:bad-override-fails
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> check ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/scene.xml
          --set "Kernel/Smoothing Length Factor=9")
set_tests_properties(check:bad-override-fails PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "Kernel/Smoothing Length Factor.*exit status [1-9]")
add_test(NAME check:extrapolated-walls-with-cg-fails
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> check ${PROJECT_SOURCE_DIR}/examples/dam_break/scene.xml --set "Pressure/Wall Pressure=Extrapolated")
set_tests_properties(check:extrapolated-walls-with-cg-fails PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "non-symmetric pressure matrix.*CG cannot solve.*exit status [1-9]")
add_test(NAME run:threads-option
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/taylor_green/scene.xml --threads 1
          --output ${CMAKE_CURRENT_BINARY_DIR}/run-threads --set "Time Stepping/Maximum Steps=2")
set_tests_properties(run:threads-option PROPERTIES LABELS regression PASS_REGULAR_EXPRESSION "1 threads.*exit status 0")
add_test(NAME plunge:help COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> --help)
set_tests_properties(plunge:help PROPERTIES LABELS params PASS_REGULAR_EXPRESSION "Full Support Value.*exit status 0")
plunge_unit_test(test_simulation unit SOURCES SimulationTest.cpp LIBS plunge_scene plunge_snapshot)
target_compile_definitions(test_simulation PRIVATE PLUNGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# End-to-end: every example runs a few steps through `plunge run` (--set shortens it).
foreach(case hydrostatic_tank dam_break)
  add_test(NAME "run:${case}" COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/${case}/scene.xml
           --output ${CMAKE_CURRENT_BINARY_DIR}/run-${case} --set "Time Stepping/Maximum Steps=15")
  set_tests_properties("run:${case}" PROPERTIES LABELS regression PASS_REGULAR_EXPRESSION "run finished: 15 steps.*exit status 0")
endforeach()
# The tank's row-sliding diagnostic reads the short run's output (a lattice still in rows).
add_test(NAME diagnose:sliding-modes
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/sliding_modes.py
          ${CMAKE_CURRENT_BINARY_DIR}/run-hydrostatic_tank)
set_tests_properties(diagnose:sliding-modes PROPERTIES LABELS regression DEPENDS run:hydrostatic_tank
  PASS_REGULAR_EXPRESSION "ideal lattice: lowest eigenvalues \\+0.235[^\n]*stable.*exit status 0")
add_test(NAME check:include-override
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> check ${PROJECT_SOURCE_DIR}/examples/dam_break/scene.xml --set "Linear Solver/Include=cg-muelu.xml")
set_tests_properties(check:include-override PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "Preconditioner Package = MueLu.*exit status 0")

# Verification cases run in full with their comparison script (targets in each compare.py).
foreach(case elliptical_drop taylor_green poiseuille greenhow_lin)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/verify-${case})
  add_test(NAME verify:${case}
    COMMAND sh -c "$<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/${case}/scene.xml --output ${dir} > ${dir}.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/${case}/compare.py ${dir} --plot ${dir}.png")
  set_tests_properties(verify:${case} PROPERTIES LABELS verification TIMEOUT 900 FIXTURES_SETUP ${case}_run)
endforeach()

# The drop at the issue's finest spacing (dx = 0.0125, 20 108 particles, ~80 s): it needs the
# scene's h = 1.75 dx and Clamp Fluid Suction (at h = 1.5 dx with tension a tip particle is thrown
# off at t = 0.0063), and must meet the same targets.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/verify-elliptical_drop-fine)
add_test(NAME verify:elliptical_drop-fine
  COMMAND sh -c "$<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/elliptical_drop/scene.xml --output ${dir} --set 'Geometry/Particle Spacing=0.0125' > ${dir}.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/elliptical_drop/compare.py ${dir} --plot ${dir}.png")
set_tests_properties(verify:elliptical_drop-fine PROPERTIES LABELS verification TIMEOUT 900)

# A 0.4 m tank (dx = 0.02; 2 s settling + 2 s from rest, ~15 s): on this scene's hexagonal lattice
# with Wendland C4 the water stays below 1e-3 sqrt(g H) = 2.0 mm/s (0.30 mm/s); on the square
# lattice with Wendland C2 (the previous scene) the surface rows slide and the speed target fails
# (5.9 mm/s).
set(PLUNGE_SMALL_TANK --set "Domain/Upper Corner={0.5, 0.6}" --set "Geometry/Blocks/Water/Upper Corner={0.4, 0.4}"
    --set "Geometry/Blocks/Tank/Upper Corner={0.4, 0.4}" --set "Time Stepping/Settling Time=2"
    --set "Time Stepping/End Time=2" --set "Output/Snapshot Interval=1")
foreach(variant hexagonal square)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/verify-small-tank-${variant})
  set(extra "")
  set(wrap "")
  if(variant STREQUAL square)  # must miss its speed target: its output is matched, with the exit status
    set(extra --set "Geometry/Lattice=Square" --set "Kernel/Type=Wendland C2")
    set(wrap sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh)
  endif()
  add_test(NAME verify:small-tank-${variant}
    COMMAND ${wrap} sh -c "\"$0\" \"$@\" > ${dir}.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/compare.py ${dir} --plot ${dir}.png"
            $<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/scene.xml --output ${dir}
            ${PLUNGE_SMALL_TANK} ${extra})
  set_tests_properties(verify:small-tank-${variant} PROPERTIES LABELS verification TIMEOUT 600)
endforeach()
set_tests_properties(verify:small-tank-square PROPERTIES
  PASS_REGULAR_EXPRESSION "FAIL  max speed over the run.*exit status 1")
# The 3D hydrostatic tank without side walls (tank3d_periodic.xml: body-centred tetragonal, C4, h = 2 dx,
# 0.6 m deep), 1 s of settling and 0.5 s from rest: compare.py's three targets (p within 1 %, speed below
# 1e-3 sqrt(g H), a flat surface) decide. Measured: 0.61 %, 0.61 mm/s against 2.4 mm/s, 4e-12 dx.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/verify-tank3d-periodic)
add_test(NAME verify:tank3d-periodic
  COMMAND sh -c "$<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/tank3d_periodic.xml --output ${dir} --threads 1 --set 'Time Stepping/Settling Time=1.0' --set 'Time Stepping/End Time=0.5' > ${dir}.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/compare.py ${dir} --plot ${dir}.png")
set_tests_properties(verify:tank3d-periodic PROPERTIES LABELS verification TIMEOUT 900)
# The 3D tank walled on four sides (tank3d.xml: body-centred tetragonal c/a 1.2, C4, h = 1.5 dx), its
# 4 s of settling and 1 s (500 steps) from rest: compare.py's three targets decide (measured 0.068 mm/s
# against 1.7, p 0.79 %, 0.0043 dx; the full 5 000 steps by hand: 0.123 mm/s).
set(dir ${CMAKE_CURRENT_BINARY_DIR}/verify-tank3d-walled)
add_test(NAME verify:tank3d-walled
  COMMAND sh -c "$<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/tank3d.xml --output ${dir} --threads 2 --set 'Time Stepping/End Time=1.0' > ${dir}.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/compare.py ${dir} --plot ${dir}.png")
set_tests_properties(verify:tank3d-walled PROPERTIES LABELS verification TIMEOUT 900 PROCESSORS 2)
# examples/hydrostatic_tank/layer_response.py (the layers' checkerboard stiffness from one-step
# responses of plunge) against a run: the coupled mode it seeds in the settled 2D tank oscillates at its
# predicted sqrt(k) within 15 % (measured 8 %), and its frozen-pressure part agrees with the direct sum.
# (By hand, --tank3d: the soft mode of the 3D periodic tank grows at its predicted sqrt(-k), 15 min.)
add_test(NAME verify:layer-response
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layer_response_check.py $<TARGET_FILE:plunge>
          ${CMAKE_CURRENT_BINARY_DIR}/layer-response)
set_tests_properties(verify:layer-response PROPERTIES LABELS verification TIMEOUT 300)
# examples/hydrostatic_tank/lattice_modes.py (the frozen-pressure stiffness of every motion the pressure
# equation cannot see): its Jacobian against a finite difference of the gradient, a periodic box against
# the plane waves, and its verdicts on the lattices the tanks measured (2D square slides, hexagonal keeps
# still; the 3D body-centred tetragonal c/a 1.8 at h = 1.5 dx moves).
add_test(NAME unit:lattice-modes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lattice_modes_check.py)
set_tests_properties(unit:lattice-modes PROPERTIES LABELS unit TIMEOUT 120)
# compare.py's flatness on a staggered 3D lattice: the initial body-centred tetragonal layers of the
# periodic tank (tank3d_periodic.xml in a 0.3 m box, 0.3 m deep) are flat, but the part column of 2 dx at the far side (0.28-0.30 m) holds no particle of
# the top layer, and counted its top (the layer below) as the surface: std 0.116 dx, a false FAIL. One
# step (gravity still ramping, so the pressure check fails: exit status 1), then the flatness must pass.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/verify-tank3d-flatness)
add_test(NAME verify:tank3d-staggered-flatness
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh sh -c "\"$0\" \"$@\" > ${dir}.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/compare.py ${dir}"
          $<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/tank3d_periodic.xml --output ${dir} --threads 1
          --set "Domain/Upper Corner={0.3, 0.3, 0.4}" --set "Geometry/Blocks/Water/Upper Corner={0.3, 0.3, 0.3}"
          --set "Geometry/Blocks/Tank/Upper Corner={0.3, 0.3, 0.3}"
          --set "Time Stepping/Settling Time=0" --set "Time Stepping/Maximum Steps=1")
set_tests_properties(verify:tank3d-staggered-flatness PROPERTIES LABELS verification
  PASS_REGULAR_EXPRESSION "PASS  free-surface std / dx: [0-9.e+-]+ \\(target < 0.1\\).*exit status 1")
add_test(NAME check:hexagonal-lattice-3d-fails
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> check ${CMAKE_CURRENT_SOURCE_DIR}/data/tank3d.xml --set "Geometry/Lattice=Hexagonal")
set_tests_properties(check:hexagonal-lattice-3d-fails PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "Hexagonal is implemented in 2D only.*exit status [1-9]")
add_test(NAME check:fcc-lattice-2d-fails
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> check ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/scene.xml --set "Geometry/Lattice=Face Centred Cubic")
set_tests_properties(check:fcc-lattice-2d-fails PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "Face Centred Cubic is implemented in 3D only.*exit status [1-9]")
add_test(NAME check:close-packed-layers-2d-fails
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> check ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/scene.xml --set "Geometry/Lattice=Close Packed Layers")
set_tests_properties(check:close-packed-layers-2d-fails PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "Close Packed Layers is implemented in 3D only.*exit status [1-9]")
add_test(NAME check:staggered-lattice-periodic-box-must-span
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> check ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/tank3d.xml --set "Domain/Periodic=x")
set_tests_properties(check:staggered-lattice-periodic-box-must-span PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "Periodic' axis x: the first fluid box must span the domain.*exit status [1-9]")
add_test(NAME check:hexagonal-lattice-periodic-fails
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> check ${PROJECT_SOURCE_DIR}/examples/taylor_green/scene.xml --set "Geometry/Lattice=Hexagonal")
set_tests_properties(check:hexagonal-lattice-periodic-fails PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "Hexagonal with 'Domain/Periodic' axes is not supported.*exit status [1-9]")

# Checkpoint/restart: exact round trip, restart equality, refused checkpoints (GoogleTest) ...
plunge_unit_test(test_checkpoint unit SOURCES CheckpointTest.cpp LIBS plunge_run)
target_compile_definitions(test_checkpoint PRIVATE PLUNGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ... a periodic checkpoint, then `plunge run --restart` from it to a later step ...
set(PLUNGE_RESTART_SCENE ${PROJECT_SOURCE_DIR}/examples/dam_break/scene.xml)
# The drop at twice the example's strain rate: CG + MueLu broke down on it at step 336 ("non-positive
# p^T A p") while the smoother was Chebyshev; with the preset's symmetric Gauss-Seidel V-cycle every
# one of the 380 steps converges with CG (no fallback is configured: a breakdown fails the run).
add_test(NAME run:elliptical_drop-double-strain
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/elliptical_drop/scene.xml
          --output ${CMAKE_CURRENT_BINARY_DIR}/run-elliptical_drop-double-strain
          --set "Geometry/Blocks/Drop/Initial Strain Rate={-200.0, 200.0}")
set_tests_properties(run:elliptical_drop-double-strain PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "run finished: 380 steps to t = 0.0076 s.*exit status 0")
set(PLUNGE_RESTART_DIR ${CMAKE_CURRENT_BINARY_DIR}/run-dam_break-restart)
add_test(NAME run:dam_break-checkpoint
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> run ${PLUNGE_RESTART_SCENE} --output ${PLUNGE_RESTART_DIR} --set "Geometry/Particle Spacing=0.0073"
          --set "Output/Checkpoint Every Steps=10" --set "Time Stepping/Maximum Steps=20")
set_tests_properties(run:dam_break-checkpoint PROPERTIES LABELS regression FIXTURES_SETUP dam_break_checkpoint
  PASS_REGULAR_EXPRESSION "run finished: 20 steps.*exit status 0")
add_test(NAME run:dam_break-restart
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> run ${PLUNGE_RESTART_SCENE} --output ${PLUNGE_RESTART_DIR}
          --restart ${PLUNGE_RESTART_DIR}/checkpoint.h5 --set "Geometry/Particle Spacing=0.0073"
          --set "Time Stepping/Maximum Steps=30")
set_tests_properties(run:dam_break-restart PROPERTIES LABELS regression FIXTURES_REQUIRED dam_break_checkpoint
  PASS_REGULAR_EXPRESSION "restart: [^\n]*checkpoint.h5 at step 20.*run finished: 10 steps.*exit status 0")
# ... and SIGINT/SIGTERM: a clean stop with a checkpoint and status 130/143, then a restart from it.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/signal-restart.sh [=[
# usage: signal-restart.sh PLUNGE SCENE OUTDIR SIGNAL STATUS
set -u
plunge=$1 scene=$2 out=$3 signal=$4 status=$5
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out" "$out.log"
mkdir -p "$out"
"$plunge" run "$scene" --output "$out" >"$out.log" 2>&1 &
pid=$!
# Signal once the simulation is built (its header printed), a few seconds into the run.
for i in $(seq 600); do grep -q '^output:' "$out.log" && break; sleep 0.1; done
sleep 3
kill -s "$signal" $pid
wait $pid
rc=$?
cat "$out.log"
[ $rc -eq "$status" ] || fail "exit status $rc, expected $status"
grep -q "plunge: SIG$signal: stopped after step" "$out.log" || fail "no stop message"
grep -q "resume with: plunge run .* --restart" "$out.log" || fail "no resume command"
[ -f "$out/checkpoint.h5" ] || fail "no checkpoint $out/checkpoint.h5"
step=$(sed -n 's/.*stopped after step \([0-9]*\).*/\1/p' "$out.log")
[ -n "$step" ] || fail "no step in the message"
"$plunge" run "$scene" --output "$out" --restart "$out/checkpoint.h5" \
  --set "Time Stepping/Maximum Steps=$((step + 5))" || fail "restart failed"
rows=$(grep -c '^[0-9]' "$out/diagnostics.csv")
[ "$rows" -eq $((step + 5)) ] || fail "diagnostics.csv has $rows rows, expected $((step + 5))"
]=])
foreach(signal INT TERM)
  if(signal STREQUAL INT)
    set(status 130)
  else()
    set(status 143)
  endif()
  add_test(NAME run:dam_break-SIG${signal}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh sh ${CMAKE_CURRENT_BINARY_DIR}/signal-restart.sh
            $<TARGET_FILE:plunge> ${PLUNGE_RESTART_SCENE}
            ${CMAKE_CURRENT_BINARY_DIR}/run-dam_break-sig${signal} ${signal} ${status})
  set_tests_properties(run:dam_break-SIG${signal} PROPERTIES LABELS regression TIMEOUT 300
    PASS_REGULAR_EXPRESSION "run finished: 5 steps.*exit status 0" FAIL_REGULAR_EXPRESSION "FAIL:")
endforeach()

# ParaView opens the XDMF series and reads the arrays (only where Debian's pvpython is installed).
find_program(PLUNGE_PVPYTHON pvpython)
if(PLUNGE_PVPYTHON)
  add_test(NAME paraview:xdmf COMMAND ${PLUNGE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview_read.py
           ${CMAKE_CURRENT_BINARY_DIR}/run-hydrostatic_tank/particles.xmf)
  set_tests_properties(paraview:xdmf PROPERTIES LABELS regression DEPENDS run:hydrostatic_tank)
  add_test(NAME paraview:xdmf-3d COMMAND ${PLUNGE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview_read.py
           ${CMAKE_CURRENT_BINARY_DIR}/run-tank3d/particles.xmf 3)
  set_tests_properties(paraview:xdmf-3d PROPERTIES LABELS regression DEPENDS run:tank3d)
else()
  message(STATUS "pvpython not found: the ParaView XDMF test is skipped (apt-get install paraview to run it)")
endif()
plunge_unit_test(test_pressure_system unit SOURCES PressureSystemTest.cpp LIBS plunge_physics)
add_test(NAME check:geometry-error-fails
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> check ${PROJECT_SOURCE_DIR}/examples/dam_break/scene.xml --set "Geometry/Particle Spacing=0.0025")
set_tests_properties(check:geometry-error-fails PROPERTIES LABELS params
  PASS_REGULAR_EXPRESSION "Geometry/Blocks/Column: box edge along x is 0.146 long.*exit status [1-9]")
# The 3D step end to end: a small tank under gravity for 0.1 s (100 steps).
add_test(NAME run:tank3d
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh $<TARGET_FILE:plunge> run ${CMAKE_CURRENT_SOURCE_DIR}/data/tank3d.xml --output ${CMAKE_CURRENT_BINARY_DIR}/run-tank3d)
set_tests_properties(run:tank3d PROPERTIES LABELS regression PASS_REGULAR_EXPRESSION "\\(3D\\), 4108 particles.*run finished: 100 steps.*exit status 0")

# Rigid bodies: shapes and layouts, free flight, momentum exchange, set-up checks (GoogleTest).
plunge_unit_test(test_bodies unit SOURCES BodyTest.cpp LIBS plunge_scene)
target_compile_definitions(test_bodies PRIVATE PLUNGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Rigid bodies end to end: Greenhow & Lin is in the verification loop above (D/dx = 22, ~35 s,
# every point within 5 % of D). The slamming of a cylinder at constant speed at D/dx = 20 (~15 s):
# Cs at h/D = 0.1 within the sanity bound of examples/slamming/compare.py; and the plot script
# reads a body run's bodies.csv and diagnostics.csv.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/verify-slamming-coarse)
add_test(NAME verify:slamming-coarse
  COMMAND sh -c "$<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/slamming/scene.xml --output ${dir} --set 'Geometry/Particle Spacing=0.005' > ${dir}.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/slamming/compare.py ${dir} --plot ${dir}.png")
set_tests_properties(verify:slamming-coarse PROPERTIES LABELS verification TIMEOUT 600)
add_test(NAME plot:bodies
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/plot_bodies.py ${CMAKE_CURRENT_BINARY_DIR}/verify-greenhow_lin
          --output ${CMAKE_CURRENT_BINARY_DIR}/plot-bodies.png)
# It plots verify:greenhow_lin's run (the fixture runs that case first when this one is chosen alone).
set_tests_properties(plot:bodies PROPERTIES LABELS regression FIXTURES_REQUIRED greenhow_lin_run)
# The floating cylinder at D/dx = 10 (1 s settling + 1 s free, ~40 s): draft within 2 % of D of
# Archimedes' and the body slower than 1e-3 sqrt(g D) after its release.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/verify-floating-coarse)
add_test(NAME verify:floating_cylinder-coarse
  COMMAND sh -c "$<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/floating_cylinder/scene.xml --output ${dir} --set 'Geometry/Particle Spacing=0.01' --set 'Time Stepping/Settling Time=1' --set 'Time Stepping/End Time=1' > ${dir}.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/floating_cylinder/compare.py ${dir} --plot ${dir}.png")
set_tests_properties(verify:floating_cylinder-coarse PROPERTIES LABELS verification TIMEOUT 600)
plunge_unit_test(test_walls unit SOURCES WallTest.cpp LIBS plunge_scene)
target_compile_definitions(test_walls PRIVATE PLUNGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
plunge_unit_test(test_cavity unit SOURCES CavityTest.cpp)
# The study driver end to end (scripts/study.py): a coarse circle entry and a case that must fail;
# the second invocation must skip both; the cavity analysis must obey incompressibility.
set(PLUNGE_ENTRY_STUDY ${CMAKE_CURRENT_BINARY_DIR}/entry_study)
add_test(NAME verify:cylinder_entry-study
  COMMAND sh -c "rm -rf $0 $0.kept && /usr/bin/python3 $1/scripts/study.py $1/test/data/entry.study.xml --output $0 --plunge $2 --keep $0.kept > $0.first.log 2>&1; /usr/bin/python3 $1/scripts/study.py $1/test/data/entry.study.xml --output $0 --plunge $2 > $0.second.log 2>&1; /usr/bin/python3 $1/test/entry_study_check.py $0 $0.second.log"
          ${PLUNGE_ENTRY_STUDY} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:plunge>)
set_tests_properties(verify:cylinder_entry-study PROPERTIES LABELS verification TIMEOUT 600 FIXTURES_SETUP entry_study)
# A study case parked (scripts/park_cases.py), its run folder deleted as on a new machine, put back
# and resumed: the same histories as resumed from plunge's own checkpoint, and within the solver's
# tolerance of the case run without a break, on one process and on 2 MPI ranks.
add_test(NAME verify:study-park-case
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/park_cases_check.py $<TARGET_FILE:plunge>)
set_tests_properties(verify:study-park-case PROPERTIES LABELS verification TIMEOUT 600 PROCESSORS 2)
# The entry scene's lattice, kernel and h keep the water's rows from sliding under pressure (the row
# model, examples/hydrostatic_tank/sliding_modes.py --ideal): the square lattice with Wendland C2 at
# h = 1.5 dx, which slid along the tank's walls at D/40 and blew spin157 up, is caught. A guard that
# costs seconds where a D/10 run would not show the sliding within CI's time (examples/cylinder_entry/README.md).
foreach(variant stiff slides)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/entry-rows-${variant})
  set(sets --set "Geometry/Particle Spacing=0.00254" --set "Time Stepping/End Time=1e-6")
  if(variant STREQUAL slides)
    list(APPEND sets --set "Geometry/Lattice=Square" --set "Kernel/Type=Wendland C2" --set "Kernel/Smoothing Length Factor=1.5")
    set(pattern "Square lattice, Wendland C2, h = 1.5 dx: .*SLIDES.*exit status 1")
  else()
    set(pattern "Hexagonal lattice, Wendland C4, h = 2 dx: lowest sliding eigenvalue of the ideal rows [+][0-9.]+ 1/s.2 .stable.*exit status 0")
  endif()
  add_test(NAME check:cylinder_entry-rows-${variant}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh sh -c "rm -rf $0 && p=$1 && shift && \"$p\" run ${PROJECT_SOURCE_DIR}/examples/cylinder_entry/circle.xml --output $0 \"$@\" > $0.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/hydrostatic_tank/sliding_modes.py $0 --ideal"
            ${dir} $<TARGET_FILE:plunge> ${sets})
  set_tests_properties(check:cylinder_entry-rows-${variant} PROPERTIES LABELS verification PASS_REGULAR_EXPRESSION "${pattern}")
endforeach()
# Its circle kept by scripts/keep_histories.py (gzipped histories, its summary row) gives the same
# measurements as the run folder; a failed case is refused; study.py --keep kept it as it finished.
add_test(NAME unit:keep-histories
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/keep_histories_check.py ${PLUNGE_ENTRY_STUDY} ${CMAKE_CURRENT_BINARY_DIR}/keep-histories)
set_tests_properties(unit:keep-histories PROPERTIES LABELS unit FIXTURES_REQUIRED entry_study)
# Every relative link and image of the tracked Markdown files points to a tracked file (a clean clone
# shows every figure the READMEs cite); the check first finds a planted broken link.
add_test(NAME unit:doc-links
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_links_check.py ${PROJECT_SOURCE_DIR})
set_tests_properties(unit:doc-links PROPERTIES LABELS unit)
# scripts/reanalyse_kept.py measures a kept case again (ar0.5 of the 12 D x 10 D study, whose pinch broke
# open) and keeps what came from its run; a case that is not ok is refused with nothing written.
add_test(NAME unit:reanalyse-kept
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reanalyse_kept_check.py ${CMAKE_CURRENT_BINARY_DIR}/reanalyse-kept)
set_tests_properties(unit:reanalyse-kept PROPERTIES LABELS unit)
# examples/cylinder_entry/compare.py decides the statements that read only the summary rows for a case
# kept without its histories, and skips, naming it, those that read them; orders cases only beyond the
# resolution's spread (equal penetrations UNRESOLVED, 2 % apart DISAGREE; the density statement's
# three outcomes on made-up seals); the widest cavity's statement by the 1 % bands of the open
# cavity's largest: UNRESOLVED, AGREE and DISAGREE.
add_test(NAME unit:entry-compare-rows
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/entry_compare_check.py ${PLUNGE_ENTRY_STUDY}.kept ${CMAKE_CURRENT_BINARY_DIR}/entry-compare-rows)
set_tests_properties(unit:entry-compare-rows PROPERTIES LABELS unit FIXTURES_REQUIRED entry_study)
# The same with each case on 2 MPI ranks (study.py --ranks 2): the body, its cavity log and the
# failure message of the too-thin case come through mpirun, and --keep archives what they wrote.
add_test(NAME verify:cylinder_entry-study-ranks
  COMMAND sh -c "rm -rf $0 $0.kept && /usr/bin/python3 $1/scripts/study.py $1/test/data/entry.study.xml --output $0 --plunge $2 --ranks 2 --keep $0.kept > $0.first.log 2>&1; /usr/bin/python3 $1/scripts/study.py $1/test/data/entry.study.xml --output $0 --plunge $2 --ranks 2 > $0.second.log 2>&1; grep -q 'circle: running (2 ranks' $0.first.log && /usr/bin/python3 $1/test/entry_study_check.py $0 $0.second.log"
          ${PLUNGE_ENTRY_STUDY}-ranks ${PROJECT_SOURCE_DIR} $<TARGET_FILE:plunge>)
set_tests_properties(verify:cylinder_entry-study-ranks PROPERTIES LABELS verification TIMEOUT 600 PROCESSORS 2)
# Study files' Set Groups (scripts/study.py read_study): Uses expands them in order before a case's
# own Sets; unknown groups and entries that are not PATH=VALUE are refused.
add_test(NAME unit:study-set-groups COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_set_groups_check.py)
set_tests_properties(unit:study-set-groups PROPERTIES LABELS unit)
# scripts/cavity_wall.py (the cavity wall's undulation and the water broken off it) on made-up
# snapshots: straight walls, walls waving by 0.1 D, a drop inside the cavity.
add_test(NAME unit:cavity-wall COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cavity_wall_check.py)
set_tests_properties(unit:cavity-wall PROPERTIES LABELS unit)
# What the study's summary says of a failed case (scripts/study.py failure_message), on one process and on ranks.
add_test(NAME unit:study-failure-message COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_failure_message_check.py)
set_tests_properties(unit:study-failure-message PROPERTIES LABELS unit)
# A case that hangs (a deadlock between MPI ranks printed nothing for hours) is stopped after
# --stall-minutes of silence and reported as stalled, and the next case starts.
add_test(NAME unit:study-stalled-case COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_stall_check.py)
set_tests_properties(unit:study-stalled-case PROPERTIES LABELS unit TIMEOUT 240)
# scripts/study.py interrupted (SIGINT) hands the SIGINT to the running case itself, under mpirun to
# its ranks (mpirun would take them down before their checkpoint): on 1 and on 2 ranks a stand-in
# for plunge (test/data/plunge_checkpoints.sh) writes one file per rank and the driver exits 130.
# scripts/water_entry.py's bubble collapse (the first measurement after the seal from which the body's
# bubble stays gone) and the entry's peak (before the seal), on made-up histories.
add_test(NAME unit:water-entry-phases COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/water_entry_phases_check.py)
set_tests_properties(unit:water-entry-phases PROPERTIES LABELS unit)
# examples/sphere_entry/approach.py (the fluid's push before contact) on made-up falls.
add_test(NAME unit:sphere-approach COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sphere_approach_check.py)
set_tests_properties(unit:sphere-approach PROPERTIES LABELS unit)
# examples/cylinder_entry/tank_check.py on the kept tank-size runs (gzipped archives): the 12 D x 10 D
# tank's penetration within 0.4 % of the 16 D x 12 D tank's at 20-100 ms (README, "The tank").
set(kept ${PROJECT_SOURCE_DIR}/examples/cylinder_entry/results/convergence_hexagonal/cases)
add_test(NAME regression:tank-check
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/cylinder_entry/tank_check.py
          ${kept}/circle_D20:base ${kept}/wide_tank_D20:wide ${kept}/wider_tank_D20:wider)
set_tests_properties(regression:tank-check PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "\\| wide, difference \\| -0\\.2 % \\| -0\\.2 % \\| -0\\.3 % \\| -0\\.4 % \\| -0\\.4 % \\| -0\\.3 % \\| -0\\.2 % \\|.*exit status 0")
# The dense cases' tank check (README, "The dense cases' tank"): rho4000 at D/20 in 12 D x 18 D within
# 0.8 % of 16 D x 20 D in penetration up to 150 ms, both sealing at 108.0 ms, and the body in the
# largest tank off its axis by 0.42 D at 0.25 s.
set(dense_kept ${PROJECT_SOURCE_DIR}/examples/cylinder_entry/results/dense_tank/cases)
add_test(NAME regression:dense-tank-check
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/cylinder_entry/tank_check.py
          ${dense_kept}/rho4000_D20:own ${dense_kept}/rho4000_wide_D20:wide ${dense_kept}/rho4000_wider_D20:wider)
set_tests_properties(regression:dense-tank-check PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "\\| wide, difference \\| -0\\.0 % \\| -0\\.0 % \\| -0\\.1 % \\| -0\\.3 % \\| -0\\.6 % \\| -0\\.8 % \\| -0\\.8 % \\| -0\\.5 % \\|.*\\| off the axis, wider \\[D\\] \\| 0\\.00 \\| 0\\.00 \\| 0\\.00 \\| 0\\.00 \\| 0\\.00 \\| 0\\.00 \\| 0\\.00 \\| 0\\.01 \\| 0\\.16 \\| 0\\.42 \\|.*\\| wide \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| 108\\.0 \\|.*\\| wider \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| 108\\.0 \\|.*exit status 0")
add_test(NAME unit:study-interrupt COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_interrupt_check.py)
set_tests_properties(unit:study-interrupt PROPERTIES LABELS unit TIMEOUT 180)
# The paper's von Karman model of the sphere's entry (scripts/von_karman.py, Eqs. 17-24): closed
# form against integration, momentum shared with the added mass, the added mass past the equator.
add_test(NAME model:von_karman COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/von_karman_check.py)
set_tests_properties(model:von_karman PROPERTIES LABELS unit)
# The paper's sphere (examples/sphere_entry, the conforming layout, starting D/4 above the water)
# at D/dx = 14 through its deceleration peak (2.6 ms after contact): the peak within the issue's
# 15 % of the von Karman model (scripts/von_karman.py).
set(dir ${CMAKE_CURRENT_BINARY_DIR}/verify-sphere_entry)
add_test(NAME verify:sphere_entry
  COMMAND sh -c "$<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/sphere_entry/scene.xml --output ${dir} --set 'Geometry/Particle Spacing=0.0018142857' --set 'Time Stepping/End Time=0.0065' > ${dir}.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/von_karman.py ${dir} --tolerance 0.15 --plot ${dir}.png")
set_tests_properties(verify:sphere_entry PROPERTIES LABELS verification TIMEOUT 900)
# The dam break computed by the 3D code (examples/dam_break/slab3d.xml, a periodic slab at L/20):
# its front within the 2D front's own change from L/20 to L/40 of the 2D code's at L/20.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/verify-dam_break-slab3d)
add_test(NAME verify:dam_break-slab3d
  COMMAND sh -c "$<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/dam_break/slab3d.xml --output ${dir}/3d > ${dir}-3d.log && $<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/dam_break/scene.xml --output ${dir}/2d --set 'Geometry/Particle Spacing=0.0073' > ${dir}-2d.log && $<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/dam_break/scene.xml --output ${dir}/2d-half --set 'Geometry/Particle Spacing=0.00365' > ${dir}-2d-half.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/dam_break/compare_slab3d.py ${dir}/3d ${dir}/2d ${dir}/2d-half --plot ${dir}.png")
set_tests_properties(verify:dam_break-slab3d PROPERTIES LABELS verification TIMEOUT 900)

# Distributed runs (core/Partition, core/Halo): the same test programs on 1, 2 and 3 ranks
# (oversubscribed on a 2-core machine). mpirun's exit status is the worst rank's.
find_program(PLUNGE_MPIRUN NAMES mpirun REQUIRED)
set(PLUNGE_MPIRUN_FLAGS --oversubscribe --allow-run-as-root --mca mpi_yield_when_idle 1)
function(plunge_mpi_test name label)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE plunge_test_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE PLUNGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(np 1 2 3)
    add_test(NAME "mpi:${name}:${np}" COMMAND ${PLUNGE_MPIRUN} ${PLUNGE_MPIRUN_FLAGS} -np ${np} $<TARGET_FILE:${name}>)
    set_tests_properties("mpi:${name}:${np}" PROPERTIES LABELS ${label} PROCESSORS ${np} TIMEOUT 300
      ENVIRONMENT OMP_NUM_THREADS=1)
  endforeach()
endfunction()
plunge_mpi_test(test_decomposition unit SOURCES DecompositionTest.cpp)
plunge_mpi_test(test_distributed_poisson verification SOURCES DistributedPoissonTest.cpp LIBS plunge_solvers plunge_io)
plunge_mpi_test(test_distributed_bodies unit SOURCES DistributedBodyTest.cpp LIBS plunge_scene)
# The same scene on 1, 2 and 3 ranks agrees to the pressure solver's tolerance (scripts/rank_agreement.py):
# the dam break and the elliptical drop over 100 steps, the periodic Taylor-Green vortex over 20 (it
# amplifies any perturbation of 1e-9 to 1e-5 within ten steps from step 30, on one rank too: a
# changed solver tolerance does the same), the 3D dam break over 10 steps at a coarse spacing; and
# a checkpoint written on 2 (3) ranks continued on 3 (1).
function(plunge_rank_agreement name scene steps)
  add_test(NAME "mpi:agreement:${name}"
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/rank_agreement.py ${PROJECT_SOURCE_DIR}/${scene}
            ${CMAKE_CURRENT_BINARY_DIR}/agreement-${name} --steps ${steps} --plunge $<TARGET_FILE:plunge> ${ARGN})
  set_tests_properties("mpi:agreement:${name}" PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 600)
endfunction()
plunge_rank_agreement(dam_break examples/dam_break/scene.xml 100 --restart 60:2:3)
plunge_rank_agreement(elliptical_drop examples/elliptical_drop/scene.xml 100 --restart 50:3:1)
plunge_rank_agreement(taylor_green-periodic examples/taylor_green/scene.xml 20)
plunge_rank_agreement(dam_break-box3d examples/dam_break/box3d.xml 10 --set "Geometry/Particle Spacing=0.0146")
# Rigid bodies over the ranks: the paper's spinning circle entering the water at D/12 (its body
# spans 2 of 3 ranks: the cut passes through it above the water; at D/10 on the hexagonal lattice
# no cut does), and the floating cylinder through
# its last settling steps and release, whose body spans the cut at the free surface on 2 and 3 ranks,
# with the corrected gradient and the zero-ambient surface form: the loads on its particles read their
# ghost fluid neighbours' renormalisation and surface rows.
plunge_rank_agreement(cylinder_entry-spin examples/cylinder_entry/spin200.xml 100 --restart 60:2:3
  --set "Geometry/Particle Spacing=0.00212")
plunge_rank_agreement(floating_cylinder examples/floating_cylinder/scene.xml 100 --set "Time Stepping/Settling Time=0.05"
  --set "Pressure/Gradient Form=Corrected" --set "Pressure/Surface Gradient Form=Zero Ambient")
# MueLu's set-up on a kept hierarchy that repartitions deadlocked on 2 ranks, every time at step 96 of
# ar1.5 at D/40 (solvers/PressureSolver.cpp makes such a hierarchy anew at each set-up): the run must
# finish its 110 steps (a hang ends at the timeout, 66 s of work on 2 idle cores).
add_test(NAME mpi:muelu-repartitioned-setups
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.sh ${PLUNGE_MPIRUN} ${PLUNGE_MPIRUN_FLAGS} -np 2 $<TARGET_FILE:plunge>
          run ${PROJECT_SOURCE_DIR}/examples/cylinder_entry/ar15.xml --threads 1 --output ${CMAKE_CURRENT_BINARY_DIR}/muelu-setups
          --set "Time Stepping/Maximum Steps=110")
set_tests_properties(mpi:muelu-repartitioned-setups PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 400
  PASS_REGULAR_EXPRESSION "run finished: 110 steps.*exit status 0")
# On several ranks a run reports once (rank 0): a scene error, and the progress lines (one per step
# with Progress Interval 0, and one at the start).
add_test(NAME mpi:errors-reported-once
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/count_lines.sh "must be a whole number" ${PLUNGE_MPIRUN} ${PLUNGE_MPIRUN_FLAGS}
          -np 2 $<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/dam_break/scene.xml
          --output ${CMAKE_CURRENT_BINARY_DIR}/errors-once --set "Geometry/Particle Spacing=0.0013")
set_tests_properties(mpi:errors-reported-once PROPERTIES LABELS params PASS_REGULAR_EXPRESSION "^1\nexit status [1-9]\n$")
# A failure every rank meets together (the time step collapsing) is said once, by rank 0, with the
# fastest particle over all ranks.
add_test(NAME mpi:collapse-reported-once
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/count_lines.sh "time step collapsed" ${PLUNGE_MPIRUN} ${PLUNGE_MPIRUN_FLAGS}
          -np 2 $<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/dam_break/scene.xml
          --output ${CMAKE_CURRENT_BINARY_DIR}/collapse-once --threads 1 --set "Time Stepping/Minimum Time Step=0.5")
set_tests_properties(mpi:collapse-reported-once PROPERTIES LABELS params PROCESSORS 2
  PASS_REGULAR_EXPRESSION "^1\nexit status [1-9]\n$")
add_test(NAME mpi:progress-reported-once
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/count_lines.sh "^t = " ${PLUNGE_MPIRUN} ${PLUNGE_MPIRUN_FLAGS}
          -np 2 $<TARGET_FILE:plunge> run ${PROJECT_SOURCE_DIR}/examples/dam_break/scene.xml
          --output ${CMAKE_CURRENT_BINARY_DIR}/progress-once --threads 1 --set "Time Stepping/Maximum Steps=5"
          --set "Output/Progress Interval=0")
set_tests_properties(mpi:progress-reported-once PROPERTIES LABELS params PROCESSORS 2
  PASS_REGULAR_EXPRESSION "^6\nexit status 0\n$")
# And a spinning sphere dropped into a small 3D tank over 30 steps (its body spans 2 and 3 ranks).
plunge_rank_agreement(sphere_drop3d test/data/sphere_drop3d.xml 30)
