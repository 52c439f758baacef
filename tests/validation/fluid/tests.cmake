# Fluid validation through the driver (prm/fluid). doc/validation/fluid.md.

# Hydrostatic column of Table 2 at rest for 1 s: the 'bottom' probe within 1 %
# of rho g (H - 0.02) = 1177.2 Pa, and the largest speed after 0.5 s below
# 1 % of sqrt(g H) = 1.172 m/s (both schemes).
foreach(scheme Riemann delta-SPH)
  fsi_add_case_test(NAME validation.fluid.hydrostatic_tank_${scheme}
    PRM prm/fluid/hydrostatic_tank.prm
    LABELS validation fluid
    SET "Fluid/Scheme=${scheme}" "Output/Write fields=false"
    CHECKS "value --column bottom_p --expected 1177.2 --rtol 0.01"
           "bound --column v_max --after 0.5 --stat max --below 0.01172"
           "ratio --numerator closure --denominator E_M --below 1e-6")
endforeach()

# n^2 = 2 dam break: surge front against Martin & Moyce (a = 2.25 in), the
# simulated time shifted by Delta T = +0.175 (in T = t sqrt(2 g / L)) before
# the comparison, as Lethe's dam-break example does (chaos-polymtl/lethe,
# examples/multiphysics/dam-break/dam-break-2d.py: the experiment's time origin
# is late by the time its diaphragm took to clear the column; the value is
# taken from that source, not fitted here). Ruling of issue 14: mean
# |Z_SPH / Z_exp - 1| over T in [0.4, 3] <= 8 % at 2 mm, both schemes; the
# unshifted errors against Koshizuka & Oka and Martin & Moyce are printed,
# not asserted (doc/validation/fluid.md). Long: minutes per scheme.
set(db_mm ${CMAKE_SOURCE_DIR}/tests/data/dambreak_2d/martin_moyce1952_surge_front_n2_2_a2.25in.csv)
set(db_ko ${CMAKE_SOURCE_DIR}/tests/data/dambreak_2d/koshizuka_oka1996_surge_front.csv)
set(db_front "front --reference ${db_mm} --L 0.146 --time-shift 0.175 --rtol 0.08 --report ${db_ko} --report ${db_mm}")
foreach(scheme Riemann delta-SPH)
  fsi_add_case_test(NAME long.fluid.dam_break_${scheme}
    PRM prm/fluid/dam_break.prm
    LABELS long fluid
    SET "Fluid/Scheme=${scheme}" "Output/Write fields=false"
    CHECKS "${db_front}"
           "ratio --numerator closure --denominator E_M --below 1e-6")
endforeach()
# CI: the same criterion at 4 mm. delta-SPH at this spacing needs the wall
# viscosity of the dry bed (as validation.fluid.dissipation_decreases below):
# with the paper's alpha a particle at the front crosses the floor at
# t = 0.256 s (doc/theory/sph.md, section 9).
set(db_wall_Riemann "Fluid/Wall viscosity alpha=-1")
set(db_wall_delta-SPH "Fluid/Wall viscosity alpha=0.2")
foreach(scheme Riemann delta-SPH)
  fsi_add_case_test(NAME validation.fluid.dam_break_dx4mm_${scheme}
    PRM prm/fluid/dam_break.prm
    LABELS validation fluid
    SET "Fluid/Scheme=${scheme}" "Output/Write fields=false" "Fluid/Particle spacing=0.004"
        "${db_wall_${scheme}}"
    CHECKS "${db_front}"
           "ratio --numerator closure --denominator E_M --below 1e-6")
endforeach()
set_tests_properties(long.fluid.dam_break_Riemann PROPERTIES FIXTURES_SETUP dam_break_dx2mm)
set_tests_properties(validation.fluid.dam_break_dx4mm_Riemann PROPERTIES
  FIXTURES_SETUP dam_break_dx4mm)

# Self-convergence of the front (Riemann-MUSCL, 4, 2 and 1 mm, no time shift):
# it changes less from 2 to 1 mm than from 4 to 2 mm (mean |dZ| over T in
# [0.4, 3]); the observed order is printed. The 1 mm run takes about 10 min.
# It fails today: 0.01926 against 0.01918 (order -0.01; doc/validation/fluid.md).
fsi_add_case_test(NAME long.fluid.dam_break_dx1mm_Riemann
  PRM prm/fluid/dam_break.prm
  LABELS long fluid
  SET "Fluid/Scheme=Riemann" "Output/Write fields=false" "Fluid/Particle spacing=0.001"
  CHECKS "${db_front}"
         "ratio --numerator closure --denominator E_M --below 1e-6")
set_tests_properties(long.fluid.dam_break_dx1mm_Riemann PROPERTIES FIXTURES_SETUP dam_break_dx1mm)
add_test(NAME long.fluid.dam_break_front_convergence
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_history.py front-convergence
          ${CMAKE_BINARY_DIR}/tests/output/validation.fluid.dam_break_dx4mm_Riemann/history.csv
          ${CMAKE_BINARY_DIR}/tests/output/long.fluid.dam_break_Riemann/history.csv
          ${CMAKE_BINARY_DIR}/tests/output/long.fluid.dam_break_dx1mm_Riemann/history.csv
          --L 0.146)
set_tests_properties(long.fluid.dam_break_front_convergence PROPERTIES LABELS "long;fluid"
  FIXTURES_REQUIRED "dam_break_dx4mm;dam_break_dx2mm;dam_break_dx1mm")

# Reductions in a fixed order: history.csv is bit-identical for 1 and 2 threads
# (0.1 s of the dam break, both schemes).
foreach(scheme Riemann delta-SPH)
  add_test(NAME validation.fluid.thread_determinism_${scheme}
    COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_thread_determinism.py
            $<TARGET_FILE:fsi> ${CMAKE_SOURCE_DIR}/prm/fluid/dam_break.prm
            ${CMAKE_BINARY_DIR}/tests/output/thread_determinism_${scheme}
            --set "Fluid/Scheme=${scheme}" --set "Simulation/End time=0.02"
            --set "Fluid/Particle spacing=0.004")
  set_tests_properties(validation.fluid.thread_determinism_${scheme} PROPERTIES
    LABELS "validation;fluid")
endforeach()

# The numerical dissipation E_V of the dam break (t = 0.2 s, T = 2.3) is
# positive and decreases under refinement (dx = 8, 5.66, 4 mm), for both schemes.
# delta-SPH on this dry bed needs 'Wall viscosity alpha' = 0.2 (beyond the
# paper; doc/theory/sph.md section 9): with the paper's 0.01 a particle at the
# front crosses the floor at t = 0.054 s.
set(wall_alpha_Riemann "-1")
set(wall_alpha_delta-SPH "0.2")
foreach(scheme Riemann delta-SPH)
  set(wa "Fluid/Wall viscosity alpha=${wall_alpha_${scheme}}")
  add_test(NAME validation.fluid.dissipation_decreases_${scheme}
    COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/convergence.py --fsi $<TARGET_FILE:fsi>
            --prm ${CMAKE_SOURCE_DIR}/prm/fluid/dam_break.prm
            --out ${CMAKE_BINARY_DIR}/tests/output/dissipation_${scheme}
            --column E_V --positive-decreasing
            --level "Fluid/Scheme=${scheme}<sc>${wa}<sc>Simulation/End time=0.2<sc>Fluid/Particle spacing=0.008"
            --level "Fluid/Scheme=${scheme}<sc>${wa}<sc>Simulation/End time=0.2<sc>Fluid/Particle spacing=0.005657"
            --level "Fluid/Scheme=${scheme}<sc>${wa}<sc>Simulation/End time=0.2<sc>Fluid/Particle spacing=0.004")
  set_tests_properties(validation.fluid.dissipation_decreases_${scheme} PROPERTIES
    LABELS "validation;fluid")
endforeach()
