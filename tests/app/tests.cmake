# SPDX-License-Identifier: LGPL-2.1-or-later
# The driver's own behaviour: parameter listings, interruption, solver
# failures, checkpoint and restart. (Its output formats are checked next to
# the cases that write them: validation/*/tests.cmake; its input errors in
# input_errors/; its runs under mpirun in mpi/.)

# Parameter listings.
fsi_add_test(NAME app.app.print_parameters_json COMMAND fsi --print-parameters json)
set_tests_properties(app.app.print_parameters_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"Alpha s\"")
fsi_add_test(NAME app.app.print_parameters_description COMMAND fsi --print-parameters description)
set_tests_properties(app.app.print_parameters_description PROPERTIES
  PASS_REGULAR_EXPRESSION "Spectral radius at infinity")

# SIGINT during a run keeps what was written (tests/tools/check_interrupt.py).
fsi_add_test(NAME app.structure.interrupt_keeps_output
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_interrupt.py $<TARGET_FILE:fsi>
          ${CMAKE_SOURCE_DIR}/prm/structure/cantilever_vibration.prm
          ${CMAKE_BINARY_DIR}/tests/output/interrupt)

# A solver failure during a run: one line 'step N, t = T s: what', the last
# consistent state written, exit status 3 (tests/tools/check_failure.py).
# Made to fail: a fixed time step at the CFL = 1 limit (a particle crosses a
# wall), and a cantilever 10^4 times too soft (an element inverts). The solid
# goes back to its last converged state; the fluid has no way back yet (its
# last row is the failed state: issue 17).
fsi_add_test(NAME app.fluid.failure_particle_crosses_wall
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/fluid/dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.fluid.failure_particle_crosses_wall
          --regex "particle [0-9]+ crossed panel" --series particles.pvd --last-row before --
          --set "Fluid/Particle spacing=0.01" --set "Fluid/CFL number=1"
          --set "Fluid/Fixed time step=0.0013")
fsi_add_test(NAME app.structure.failure_inverted_element
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/structure/large_deflection_cantilever.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.structure.failure_inverted_element
          --regex "inverted element .* in cell [0-9]+" --series solid.pvd --last-row before --
          --set "Structure/Material/Young's modulus=1e5")
fsi_add_test(NAME app.structure.failure_newton_not_converging
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/structure/large_deflection_cantilever.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.structure.failure_newton_not_converging
          --regex "Newton-Raphson did not converge in 1 iterations" --series solid.pvd --last-row before --
          --set "Structure/Nonlinear solver/Maximum iterations=1")
# A failure in the very first coupled step (the gate 10^3 times too soft
# inverts an element at once): no load was booked before it, and the state
# before the step (t = 0) is still what is written, with the solver's reason.
# With the paper's scheme (own-panel ghosts, first-stage loads: the solid
# beside the fluid) it fails in step 1 (J = -0.010); with the case's pair
# planes and step-mean loads (the solid after the fluid) the first step's
# slightly different load leaves it one more step (J = -0.45 in step 2),
# the same path out.
fsi_add_test(NAME app.coupled.failure_at_first_step
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.coupled.failure_at_first_step
          --regex "inverted element .* in cell [0-9]+" --series solid.pvd --last-row before --step 1 --
          --set "Fluid/Particle spacing=0.004" --set "Structure/Material/Young's modulus=12e3"
          --set "Fluid/Ghost mirror=own panel" --set "Coupling/Load time level=first stage")
fsi_add_test(NAME app.coupled.failure_step_mean_loads
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.coupled.failure_step_mean_loads
          --regex "inverted element .* in cell [0-9]+" --series solid.pvd --last-row before --step 2 --
          --set "Fluid/Particle spacing=0.004" --set "Structure/Material/Young's modulus=12e3")
fsi_add_test(NAME app.fluid.failure_particle_escapes
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/fluid/dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.fluid.failure_particle_escapes
          --regex "a particle has probably left the domain .*; particle [0-9]+ is the farthest from the others \\(x = " --series particles.pvd --last-row before --
          --set "Fluid/Walls=-10,10; -10,-10; 10,-10; 10,10" --set "Fluid/Particle spacing=0.01"
          --set "Fluid/CFL number=1" --set "Fluid/Fixed time step=0.0013")

# Checkpoint and restart (tests/tools/check_restart.py; label restart): run A
# to the end; run B stopped after a checkpoint (SIGKILL, or SIGTERM: exit 143),
# restarted with --restart, perhaps with another thread count: history.csv
# byte-identical to A's; a restart that changes the physics refused (exit 2).
# The cantilever checkpoints on wall time (every 0.3 s), at steps that differ
# from run to run.
set(restart_tool ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_restart.py $<TARGET_FILE:fsi>)
set(restart_out ${CMAKE_BINARY_DIR}/tests/output)
fsi_add_test(NAME validation.coupled.restart_antoci_2mm_kill LABELS restart
  COMMAND ${restart_tool} ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          ${restart_out}/validation.coupled.restart_antoci_2mm_kill --restart-threads 1
          --set "Fluid/Particle spacing=0.002" --set "Simulation/End time=0.05"
          --set "Output/Checkpoint interval=0.01" --set "Output/History interval=0"
          --set "Output/Interface loads=true")
fsi_add_test(NAME validation.coupled.restart_antoci_2mm_term_truncated LABELS restart
  COMMAND ${restart_tool} ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          ${restart_out}/validation.coupled.restart_antoci_2mm_term_truncated --stop term --truncate-newest
          --set "Fluid/Particle spacing=0.002" --set "Simulation/End time=0.05"
          --set "Output/Checkpoint interval=0.01" --set "Output/History interval=0")
fsi_add_test(NAME validation.fluid.restart_dam_break_kill LABELS restart
  COMMAND ${restart_tool} ${CMAKE_SOURCE_DIR}/prm/fluid/dam_break.prm
          ${restart_out}/validation.fluid.restart_dam_break_kill --restart-threads 1 --fields
          --set "Simulation/End time=0.06" --set "Output/Checkpoint interval=0.02")
fsi_add_test(NAME validation.coupled.restart_scolan_zones_kill LABELS restart
  COMMAND ${restart_tool} ${CMAKE_SOURCE_DIR}/prm/coupled/scolan_wedge.prm
          ${restart_out}/validation.coupled.restart_scolan_zones_kill --restart-threads 1
          --set "Fluid/Particle spacing=0.064" --set "${scolan_zones_4mm}"
          --set "Simulation/End time=2e-3" --set "Output/Checkpoint interval=5e-4"
          --set "Output/History interval=0")
# A restart that changes History interval: the new interval applies from the
# checkpoint's time (rows every 1 ms to 0.005 s, then every 0.25 ms).
fsi_add_test(NAME app.structure.restart_new_history_interval LABELS restart
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_restart_schedule.py
          $<TARGET_FILE:fsi> ${CMAKE_SOURCE_DIR}/prm/structure/cantilever_vibration.prm
          ${restart_out}/app.structure.restart_new_history_interval
          --t1 0.005 --t2 0.008 --every1 0.001 --every2 0.00025)
# The same on the Antoci gate (2 mm), whose first run writes
# interface_loads.csv and whose restart turns it off: the file is cut to the
# checkpoint.
fsi_add_test(NAME app.coupled.restart_interface_loads_off LABELS restart
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_restart_schedule.py
          $<TARGET_FILE:fsi> ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          ${restart_out}/app.coupled.restart_interface_loads_off
          --t1 0.004 --t2 0.006 --every1 0.001 --every2 0.0005 --loads-off
          --set "Fluid/Particle spacing=0.002")
fsi_add_test(NAME validation.structure.restart_cantilever_hht_kill LABELS restart
  COMMAND ${restart_tool} ${CMAKE_SOURCE_DIR}/prm/structure/cantilever_vibration.prm
          ${restart_out}/validation.structure.restart_cantilever_hht_kill
          --physics-change "Structure/Time integration/Alpha s=-0.2"
          --set "Simulation/End time=0.02" --set "Output/Checkpoint wall interval=0.005"
          --set "Output/History interval=0" --set "Structure/Time integration/Scheme=HHT"
          --set "Structure/Time integration/Alpha s=-0.1")
