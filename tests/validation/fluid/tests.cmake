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

# n^2 = 2 dam break: surge front against Koshizuka & Oka and Martin & Moyce,
# mean relative error of Z over T in [0.4, 3] within 10 % (issue 3), and the
# energy closure of eq. (28). Long: minutes per scheme on two cores.
foreach(scheme Riemann delta-SPH)
  fsi_add_case_test(NAME long.fluid.dam_break_${scheme}
    PRM prm/fluid/dam_break.prm
    LABELS long fluid
    SET "Fluid/Scheme=${scheme}" "Output/Write fields=false"
    CHECKS "front --reference ${CMAKE_SOURCE_DIR}/tests/data/dambreak_2d/koshizuka_oka1996_surge_front.csv --L 0.146 --rtol 0.10"
           "front --reference ${CMAKE_SOURCE_DIR}/tests/data/dambreak_2d/martin_moyce1952_surge_front_n2_2_a2.25in.csv --L 0.146 --rtol 0.10"
           "ratio --numerator closure --denominator E_M --below 1e-6")
endforeach()
