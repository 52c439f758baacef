# SPDX-License-Identifier: LGPL-2.1-or-later
# Test suite. Labels: a kind (unit: GoogleTest only; app: short runs of the driver and
# its input checks; input_error; prm; lint; regression; validation; long, not in CI)
# and a module (fluid, structure, coupled). E.g. ctest -L structure, ctest -L regression.
include(GoogleTest)
include(${CMAKE_SOURCE_DIR}/cmake/fsi_tests.cmake)

add_subdirectory(unit/fluid)

add_test(NAME lint.fluid_has_no_dealii
  COMMAND sh -c "! grep -rnE 'deal\\.II|dealii' ${CMAKE_SOURCE_DIR}/fluid")
set_tests_properties(lint.fluid_has_no_dealii PROPERTIES LABELS "lint;fluid")

add_test(NAME lint.header_guards
  COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_header_guards.py ${CMAKE_SOURCE_DIR})
set_tests_properties(lint.header_guards PROPERTIES LABELS "lint")

# The sources are formatted with .clang-format (scripts/format rewrites them). clang-format
# versions format differently: the test is only added with clang-format 14.
find_program(FSI_CLANG_FORMAT NAMES clang-format-14 clang-format)
set(clang_format_major "")
if(FSI_CLANG_FORMAT)
  execute_process(COMMAND ${FSI_CLANG_FORMAT} --version
    OUTPUT_VARIABLE clang_format_version ERROR_QUIET)
  if(clang_format_version MATCHES "version ([0-9]+)")
    set(clang_format_major ${CMAKE_MATCH_1})
  endif()
endif()
if(clang_format_major STREQUAL "14")
  add_test(NAME lint.format
    COMMAND ${CMAKE_COMMAND} -E env CLANG_FORMAT=${FSI_CLANG_FORMAT}
            ${CMAKE_SOURCE_DIR}/scripts/format --check)
  set_tests_properties(lint.format PROPERTIES LABELS "lint")
else()
  message(STATUS "lint.format not added: no clang-format 14 (${FSI_CLANG_FORMAT} ${clang_format_major})")
endif()

if(FSI_FLUID_ONLY)
  return()
endif()

add_subdirectory(unit/structure)
add_subdirectory(unit/coupling)
add_subdirectory(unit/app)
add_subdirectory(mpi)

include(${CMAKE_CURRENT_SOURCE_DIR}/validation/structure/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/validation/fluid/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/validation/coupled/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/input_errors/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/input_errors/fluid_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/input_errors/coupled_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/regression/tests.cmake)

# Every shipped case file passes --check-parameters.
file(GLOB_RECURSE shipped_prm RELATIVE ${CMAKE_SOURCE_DIR}/prm ${CMAKE_SOURCE_DIR}/prm/*.prm)
foreach(f IN LISTS shipped_prm)
  string(REPLACE "/" "." n ${f})
  string(REGEX REPLACE "\\.prm$" "" n ${n})
  add_test(NAME prm.check.${n} COMMAND fsi --check-parameters ${CMAKE_SOURCE_DIR}/prm/${f})
  set_tests_properties(prm.check.${n} PROPERTIES LABELS "prm;app")
endforeach()

# The parameter reference in the repository matches the binary
# (regenerate: build/bin/fsi --print-parameters prm > prm/templates/all_parameters.prm,
#  build/bin/fsi --print-parameters description > doc/parameters/all_parameters.txt).
add_test(NAME doc.parameters_up_to_date
  COMMAND sh -c "$<TARGET_FILE:fsi> --print-parameters prm | diff -u ${CMAKE_SOURCE_DIR}/prm/templates/all_parameters.prm - && $<TARGET_FILE:fsi> --print-parameters description | diff -u ${CMAKE_SOURCE_DIR}/doc/parameters/all_parameters.txt -")
set_tests_properties(doc.parameters_up_to_date PROPERTIES LABELS "lint;app")

# A solver failure during a run: one line 'step N, t = T s: what', the last
# consistent state written, exit status 3 (tests/tools/check_failure.py).
# Made to fail: a fixed time step at the CFL = 1 limit (a particle crosses a
# wall), and a cantilever 10^4 times too soft (an element inverts). The solid
# goes back to its last converged state; the fluid has no way back yet (its
# last row is the failed state: issue 17).
add_test(NAME app.failure_particle_crosses_wall
  COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/fluid/dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.failure_particle_crosses_wall
          --regex "particle [0-9]+ crossed panel" --series particles.pvd --last-row before --
          --set "Fluid/Particle spacing=0.01" --set "Fluid/CFL number=1"
          --set "Fluid/Fixed time step=0.0013")
add_test(NAME app.failure_inverted_element
  COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/structure/large_deflection_cantilever.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.failure_inverted_element
          --regex "inverted element .* in cell [0-9]+" --series solid.pvd --last-row before --
          --set "Structure/Material/Young's modulus=1e5")
add_test(NAME app.failure_newton_not_converging
  COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/structure/large_deflection_cantilever.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.failure_newton_not_converging
          --regex "Newton-Raphson did not converge in 1 iterations" --series solid.pvd --last-row before --
          --set "Structure/Nonlinear solver/Maximum iterations=1")
add_test(NAME app.failure_particle_escapes
  COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/fluid/dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.failure_particle_escapes
          --regex "a particle has probably left the domain .*; particle [0-9]+ is the farthest from the others \\(x = " --series particles.pvd --last-row before --
          --set "Fluid/Walls=-10,10; -10,-10; 10,-10; 10,10" --set "Fluid/Particle spacing=0.01"
          --set "Fluid/CFL number=1" --set "Fluid/Fixed time step=0.0013")
set_tests_properties(app.failure_particle_crosses_wall app.failure_inverted_element
  app.failure_newton_not_converging app.failure_particle_escapes
  PROPERTIES LABELS "app")

# Checkpoint and restart (tests/tools/check_restart.py): run A to the end; run B
# stopped after a checkpoint (SIGKILL, or SIGTERM: exit 143), restarted with
# --restart, perhaps with another thread count: history.csv byte-identical to
# A's; a restart that changes the physics refused (exit 2). The cantilever
# checkpoints on wall time (every 0.3 s), at steps that differ from run to run.
set(restart_tool ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_restart.py $<TARGET_FILE:fsi>)
set(restart_out ${CMAKE_BINARY_DIR}/tests/output)
add_test(NAME validation.restart.antoci_2mm_kill
  COMMAND ${restart_tool} ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          ${restart_out}/validation.restart.antoci_2mm_kill --restart-threads 1
          --set "Fluid/Particle spacing=0.002" --set "Simulation/End time=0.05"
          --set "Output/Checkpoint interval=0.01" --set "Output/History interval=0"
          --set "Output/Interface loads=true")
add_test(NAME validation.restart.antoci_2mm_term_truncated
  COMMAND ${restart_tool} ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          ${restart_out}/validation.restart.antoci_2mm_term_truncated --stop term --truncate-newest
          --set "Fluid/Particle spacing=0.002" --set "Simulation/End time=0.05"
          --set "Output/Checkpoint interval=0.01" --set "Output/History interval=0")
add_test(NAME validation.restart.dam_break_kill
  COMMAND ${restart_tool} ${CMAKE_SOURCE_DIR}/prm/fluid/dam_break.prm
          ${restart_out}/validation.restart.dam_break_kill --restart-threads 1 --fields
          --set "Simulation/End time=0.06" --set "Output/Checkpoint interval=0.02")
add_test(NAME validation.restart.scolan_zones_kill
  COMMAND ${restart_tool} ${CMAKE_SOURCE_DIR}/prm/coupled/scolan_wedge.prm
          ${restart_out}/validation.restart.scolan_zones_kill --restart-threads 1
          --set "Fluid/Particle spacing=0.064" --set "${scolan_zones_4mm}"
          --set "Simulation/End time=2e-3" --set "Output/Checkpoint interval=5e-4"
          --set "Output/History interval=0")
# A restart that changes History interval: the new interval applies from the
# checkpoint's time (rows every 1 ms to 0.005 s, then every 0.25 ms).
add_test(NAME app.restart_new_history_interval
  COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_restart_schedule.py
          $<TARGET_FILE:fsi> ${CMAKE_SOURCE_DIR}/prm/structure/cantilever_vibration.prm
          ${restart_out}/app.restart_new_history_interval
          --t1 0.005 --t2 0.008 --every1 0.001 --every2 0.00025)
# The same on the Antoci gate (2 mm), whose first run writes
# interface_loads.csv and whose restart turns it off: the file is cut to the
# checkpoint.
add_test(NAME app.restart_interface_loads_off
  COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_restart_schedule.py
          $<TARGET_FILE:fsi> ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          ${restart_out}/app.restart_interface_loads_off
          --t1 0.004 --t2 0.006 --every1 0.001 --every2 0.0005 --loads-off
          --set "Fluid/Particle spacing=0.002")
set_tests_properties(app.restart_new_history_interval app.restart_interface_loads_off
  PROPERTIES LABELS "app;restart")
add_test(NAME validation.restart.cantilever_hht_kill
  COMMAND ${restart_tool} ${CMAKE_SOURCE_DIR}/prm/structure/cantilever_vibration.prm
          ${restart_out}/validation.restart.cantilever_hht_kill
          --physics-change "Structure/Time integration/Alpha s=-0.2"
          --set "Simulation/End time=0.02" --set "Output/Checkpoint wall interval=0.005"
          --set "Output/History interval=0" --set "Structure/Time integration/Scheme=HHT"
          --set "Structure/Time integration/Alpha s=-0.1")
set_tests_properties(validation.restart.antoci_2mm_kill validation.restart.antoci_2mm_term_truncated
  validation.restart.dam_break_kill validation.restart.scolan_zones_kill
  validation.restart.cantilever_hht_kill PROPERTIES LABELS "validation;restart")
