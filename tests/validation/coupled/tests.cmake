# Coupled SPH-FE validation: the Antoci elastic gate (prm/coupled/antoci_dam_break.prm,
# doc/validation/antoci.md). Experimental tip displacements in tests/data/antoci2007/.
set(antoci_exp_x ${CMAKE_SOURCE_DIR}/tests/data/antoci2007/gate_tip_horizontal_displacement_exp.csv)
set(antoci_exp_y ${CMAKE_SOURCE_DIR}/tests/data/antoci2007/gate_tip_vertical_displacement_exp.csv)

# CI resolution dx = 2 mm (R = 8 mm, wider than the 5 mm gate), to t = 0.4 s,
# Newmark alpha_s = -0.3, force-conservative loads.
#  - The story of the experiment: the gate opens (tip_ux above 25 mm), peaks
#    between 0.08 and 0.25 s and partly closes again (by at least 10 % of the
#    peak; the experiment: 46 mm at 0.16 s, back by 20 % at 0.36 s).
#  - RMS / peak against the experiment no worse than that of the other SPH-FE
#    coupling in tests/data/antoci2007 (Yang, Jones & McCue 2012: 27.4 % for ux,
#    41.1 % for uy on the same measure). We measure 20.6 % and 32.8 %; the
#    project's goal (5 % / 8 %) is asserted by the long tests below.
#  - The fluid budget (eq. 28) closes to round-off inside the coupled run.
set(antoci_yang_x ${CMAKE_SOURCE_DIR}/tests/data/antoci2007/gate_tip_horizontal_displacement_yang2012_sphfem.csv)
set(antoci_yang_y ${CMAKE_SOURCE_DIR}/tests/data/antoci2007/gate_tip_vertical_displacement_yang2012_sphfem.csv)
# The envelope of the published 12 MPa-class codes (issue 14; see the long tests below).
set(antoci_data ${CMAKE_SOURCE_DIR}/tests/data/antoci2007)
foreach(c "x;horizontal;0.003" "y;vertical;0.002")
  list(GET c 0 xy)
  list(GET c 1 dir)
  list(GET c 2 widen)
  set(antoci_envelope_${xy} "envelope --column tip_u${xy} --times ${antoci_data}/gate_tip_${dir}_displacement_exp.csv --codes ${antoci_data}/gate_tip_${dir}_displacement_yang2012_sphfem.csv ${antoci_data}/gate_tip_${dir}_displacement_khayyer2018_isph_sph.csv ${antoci_data}/gate_tip_${dir}_displacement_ng2020_sph_vcpm.csv --widen ${widen}")
endforeach()
fsi_add_case_test(NAME validation.coupled.antoci_dx2mm
  PRM prm/coupled/antoci_dam_break.prm
  SET "Fluid/Particle spacing=0.002" "Output/Field output interval=0.05"
      "Output/Interface loads=true"
  CHECKS "peak --column tip_ux --min-value 0.025 --t-min 0.08 --t-max 0.25 --returns-by 0.1"
         "experiment --column tip_ux --reference ${antoci_exp_x} --no-worse-than ${antoci_yang_x}"
         "experiment --column tip_uy --reference ${antoci_exp_y} --no-worse-than ${antoci_yang_y}"
         "${antoci_envelope_x}"
         "${antoci_envelope_y}"
         "ratio --numerator closure --denominator E_M --below 1e-6"
         "bound --column E_interface_over_E_TOT --stat maxabs --below 0.01")
# (issue 35: max |E_interface / E_TOT| to 0.4 s measured 0.36 % with
# pair-plane ghosts and step-mean loads; 3.06 % with own panels and
# first-stage loads (the paper's scheme), the free end wet and open wall
# ends; before, with the dry free end and closed ends, 6.96 %. Every case
# test also fails if a particle is inside the solid in any row:
# tests/tools/run_case.py.)

# interface_loads.csv (Output/Interface loads): at every history row the panel
# loads add up to the history's Fx, Fy and their moments to Mz (the CI case's
# output, a row per 1 ms); on a short run with a row per step the impulse
# columns grow by F dt, so that impulse differences give mean loads.
fsi_add_test(NAME app.coupled.interface_loads_sum
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_interface_loads.py
          ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_dx2mm)
set_tests_properties(app.coupled.interface_loads_sum PROPERTIES
  FIXTURES_REQUIRED antoci_output)
fsi_add_case_test(NAME app.coupled.interface_loads_impulse
  PRM prm/coupled/antoci_dam_break.prm
  SET "Fluid/Particle spacing=0.002" "Simulation/End time=0.02" "Output/History interval=0"
      "Output/Write fields=false" "Output/Interface loads=true"
  CHECKS "ratio --numerator closure --denominator E_M --below 1e-6")
fsi_add_test(NAME app.coupled.interface_loads_impulse_check
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_interface_loads.py
          ${CMAKE_BINARY_DIR}/tests/output/app.coupled.interface_loads_impulse --every-step)
set_tests_properties(app.coupled.interface_loads_impulse_check PROPERTIES
  FIXTURES_REQUIRED antoci_interface_loads_impulse)
set_tests_properties(app.coupled.interface_loads_impulse PROPERTIES
  FIXTURES_SETUP antoci_interface_loads_impulse)

# The paper's section 5.1.2: the energy-conservative loads (B) leave less
# interface energy than the force-conservative ones (A). Measured at 2 mm:
# max |E_interface / E_TOT| 6.85 % (A) against 5.15 % (B); required: both
# finish and A > B.
fsi_add_test(NAME validation.coupled.antoci_energy_conservative_interface
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/compare_interface.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_energy_conservative_interface
          --set "Fluid/Particle spacing=0.002" --factor 1.0 --both-finish
          --a-set "Coupling/Load method=force conservative"
          --b-set "Coupling/Load method=energy conservative")

# The solid's own budget inside the coupled run: with average-acceleration
# Newmark (alpha_s = 0) a linear solid neither creates nor dissipates energy,
# so E_S_dissipated = W_ext + W_imposed - (E_S - E_S(0)) stays at round-off
# while the fluid loads change every step. Round-off here is that of K u with
# kappa/mu = 5000 (nu = 0.4999): measured 7.1e-7 of E_S; bound 1e-5. (The
# neo-Hookean gate gives 5.7e-5: the trapezoidal rule is not exact for a
# nonlinear internal force. Without dissipation the coupled gate becomes
# unstable after about 0.035 s, as the paper says of low alpha_s; hence 0.03 s.)
fsi_add_case_test(NAME validation.coupled.antoci_solid_budget_aa
  PRM prm/coupled/antoci_dam_break.prm
  SET "Fluid/Particle spacing=0.002" "Simulation/End time=0.03"
      "Structure/Time integration/Alpha s=0" "Structure/Material/Model=linear elastic"
      "Output/Write fields=false"
  CHECKS "ratio --numerator E_S_dissipated --denominator E_S --below 1e-5"
         "ratio --numerator closure --denominator E_M --below 1e-6")

# Long: dx = 1 mm and 0.5 mm. Ruling of issue 14 (replacing "no worse than
# Yang 2012"): the story of the experiment, as at 2 mm; the tip curve inside
# the envelope of the published 12 MPa-class codes (at each experimental time
# up to 0.4 s, between the smallest and the largest of Yang et al. 2012,
# Khayyer et al. 2018 and Ng et al. 2020, widened by 3 mm for ux and 2 mm for
# uy): "our code agrees with the others for the same rubber"; the closure.
# Then, on the same output, the project's goal (RMS / peak <= 5 % for ux,
# <= 8 % for uy; Antoci's own SPH: 8.1 % and 8.7 %) as a test of its own
# (label goal), which prints the RMS / peak errors against the experiment.
foreach(level "1mm;0.001" "05mm;0.0005")
  list(GET level 0 tag)
  list(GET level 1 dx)
  fsi_add_case_test(NAME long.coupled.antoci_dx${tag}
    PRM prm/coupled/antoci_dam_break.prm
    SET "Fluid/Particle spacing=${dx}" "Output/Field output interval=0.05"
        "Output/Interface loads=true"
    CHECKS "peak --column tip_ux --min-value 0.025 --t-min 0.08 --t-max 0.25 --returns-by 0.1"
           "${antoci_envelope_x}"
           "${antoci_envelope_y}"
           "ratio --numerator closure --denominator E_M --below 1e-6")
  set_tests_properties(long.coupled.antoci_dx${tag} PROPERTIES FIXTURES_SETUP antoci_dx${tag}_output)
  set(history ${CMAKE_BINARY_DIR}/tests/output/long.coupled.antoci_dx${tag}/history.csv)
  foreach(goal "ux;${antoci_exp_x};0.05" "uy;${antoci_exp_y};0.08")
    list(GET goal 0 c)
    list(GET goal 1 ref)
    list(GET goal 2 rtol)
    fsi_add_test(NAME long.coupled.antoci_dx${tag}_goal_${c} LABELS goal
      COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_history.py experiment ${history}
              --column tip_${c} --reference ${ref} --rtol ${rtol})
    set_tests_properties(long.coupled.antoci_dx${tag}_goal_${c} PROPERTIES
      FIXTURES_REQUIRED antoci_dx${tag}_output)
  endforeach()
endforeach()

# Issue 35's targets at 1 mm (Newmark -0.3, to 0.4 s): force-conservative
# |E_interface / E_TOT| <= 1 % (the paper's value at 0.25 mm) in every row,
# on the output of long.coupled.antoci_dx1mm (measured 0.036 % with pair
# planes and step-mean loads; 2.65 % with the paper's scheme, see
# doc/validation/antoci.md), and energy-conservative <= 0.1 % with epsilon
# inside its clamp in >= 90 % of the rows.
fsi_add_test(NAME long.coupled.antoci_dx1mm_interface_energy_target
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_history.py bound
          ${CMAKE_BINARY_DIR}/tests/output/long.coupled.antoci_dx1mm/history.csv
          --column E_interface_over_E_TOT --stat maxabs --below 0.01)
set_tests_properties(long.coupled.antoci_dx1mm_interface_energy_target PROPERTIES
  FIXTURES_REQUIRED antoci_dx1mm_output)
fsi_add_case_test(NAME long.coupled.antoci_dx1mm_energy_conservative
  PRM prm/coupled/antoci_dam_break.prm
  SET "Fluid/Particle spacing=0.001" "Output/Write fields=false"
      "Coupling/Load method=energy conservative"
  CHECKS "bound --column E_interface_over_E_TOT --stat maxabs --below 0.001"
         "fraction --column epsilon --limit 0.15 --at-least 0.9")

# The paper's claim (section 4.2, Fig. 24): the interface energy vanishes
# under refinement. |E_interface / E_TOT| at t = 0.4 s (force-conservative
# loads, Newmark alpha_s = -0.3) falls from 2 to 1 to 0.5 mm (the outputs of
# the three tests above).
fsi_add_test(NAME long.coupled.antoci_interface_energy_falls
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_history.py falls
          ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_dx2mm/history.csv
          ${CMAKE_BINARY_DIR}/tests/output/long.coupled.antoci_dx1mm/history.csv
          ${CMAKE_BINARY_DIR}/tests/output/long.coupled.antoci_dx05mm/history.csv
          --numerator E_interface --denominator E_TOT --at 0.4)
set_tests_properties(long.coupled.antoci_interface_energy_falls PROPERTIES
  FIXTURES_REQUIRED "antoci_output;antoci_dx1mm_output;antoci_dx05mm_output")

# The paper's stability finding (Figs. 25-26 vs 36), with the paper's scheme
# (own-panel ghosts, first-stage loads). HHT alpha_s = -0.1:
# with averaged-pressure loads (A) E_interface grows until the gate fails
# (measured: 6.7 % of E_TOT, against 0.019 % for B at that time, and a
# Newton failure at t = 0.0161 s; 10.4 % and 0.017 s with full Newton); with
# force-conservative loads (B) it stays bounded (8.0 %; with the wet free
# end, 3.9 %) to t = 0.4 s.
# tests/tools/compare_interface.py requires A to stop or to reach twice B's
# max |E_interface / E_TOT|, and B to run to the end. dx = 2 mm.
set(antoci_paper_scheme --set "Fluid/Ghost mirror=own panel"
    --set "Coupling/Load time level=first stage")
fsi_add_test(NAME validation.coupled.antoci_hht_stability
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/compare_interface.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_hht_stability
          --set "Fluid/Particle spacing=0.002" --set "Structure/Time integration/Scheme=HHT"
          --set "Structure/Time integration/Alpha s=-0.1" ${antoci_paper_scheme}
          --a-set "Coupling/Load method=averaged pressure"
          --b-set "Coupling/Load method=force conservative")

# The shipped scheme (issue 35: pair-plane ghosts, step-mean loads) with
# HHT alpha_s = -0.1, force-conservative loads, 2 mm. With first-stage loads
# (A) the pair planes' exact exchange lets the CPS lag pump a short flexural
# wave of the gate: Newton fails at t = 0.086 s (0.1026 s with the joints rule alone, E_interface / E_TOT then 35 %);
# with step-mean loads (B) the run reaches 0.4 s with max |E_interface /
# E_TOT| 0.37 % (own panels, first stage: 3.9 %). A must stop (or reach
# twice B's max), B must finish; B's bound is checked by the next test.
fsi_add_test(NAME validation.coupled.antoci_hht_step_mean
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/compare_interface.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_hht_step_mean
          --set "Fluid/Particle spacing=0.002" --set "Structure/Time integration/Scheme=HHT"
          --set "Structure/Time integration/Alpha s=-0.1"
          --a-set "Coupling/Load time level=first stage" --a-set "Simulation/End time=0.15"
          --b-set "Coupling/Load time level=step mean")
set_tests_properties(validation.coupled.antoci_hht_step_mean PROPERTIES
  FIXTURES_SETUP antoci_hht_step_mean_output)
fsi_add_test(NAME validation.coupled.antoci_hht_step_mean_bound
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_history.py bound
          ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_hht_step_mean/B/history.csv
          --column E_interface_over_E_TOT --stat maxabs --below 0.01)
set_tests_properties(validation.coupled.antoci_hht_step_mean_bound PROPERTIES
  FIXTURES_REQUIRED antoci_hht_step_mean_output)
set_tests_properties(validation.coupled.antoci_hht_stability PROPERTIES
  FIXTURES_SETUP antoci_hht_output)

# Long: E_interface decreases under refinement with averaged-pressure loads
# (Newmark alpha_s = -0.3): measured max |E_interface / E_TOT| 80.6 % at
# dx = 2 mm (A) against 5.2 % at 1 mm (B).
fsi_add_test(NAME long.coupled.antoci_averaged_pressure_refinement
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/compare_interface.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/long.coupled.antoci_averaged_pressure_refinement
          --set "Coupling/Load method=averaged pressure" ${antoci_paper_scheme}
          --a-set "Fluid/Particle spacing=0.002" --b-set "Fluid/Particle spacing=0.001")

# ParaView: the coupled run's particle and solid series are well-formed VTK
# XML with their fields and list the same times (reads the CI case's output).
fsi_add_test(NAME app.coupled.vtu_series_same_times
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_vtu.py
          ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_dx2mm particles.pvd
          velocity pressure density volume mass id --same-times-as solid.pvd)
set_tests_properties(app.coupled.vtu_series_same_times PROPERTIES
  FIXTURES_REQUIRED antoci_output)
set_tests_properties(validation.coupled.antoci_dx2mm PROPERTIES FIXTURES_SETUP antoci_output)

# The coupling-instability warning (Coupling/Instability ..., issue 17 C):
# the averaged-pressure HHT run warns once, before its Newton failure
# (measured: at t = 8.3 ms, |E_interface| doubled in 2 ms; failure at 16.1 ms);
# the shipped force-conservative Newmark alpha_s = -0.3 run to 0.4 s never
# warns (measured: |E_interface| grows by at most 1.27 in 2 ms, its largest
# |E_interface / E_TOT| is 5.7 %, at 0.25 s).
fsi_add_test(NAME validation.coupled.instability_warning_averaged_pressure
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_instability_warning.py
          ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_hht_stability/A --expect warn)
set_tests_properties(validation.coupled.instability_warning_averaged_pressure PROPERTIES
  FIXTURES_REQUIRED antoci_hht_output)
fsi_add_test(NAME validation.coupled.instability_no_warning_force_conservative
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_instability_warning.py
          ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_dx2mm --expect none)
set_tests_properties(validation.coupled.instability_no_warning_force_conservative PROPERTIES
  FIXTURES_REQUIRED antoci_output)
# Coupling/Stop on instability: the same run stops at the warning, exit 3,
# with the state reached and a checkpoint.
fsi_add_test(NAME app.coupled.failure_coupling_unstable
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_failure.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.coupled.failure_coupling_unstable
          --regex "the coupling looks unstable at t = [0-9.e-]+ s: .*Stop on instability is set"
          --series solid.pvd --last-row at --
          --set "Fluid/Particle spacing=0.002" --set "Coupling/Load method=averaged pressure"
          --set "Structure/Time integration/Scheme=HHT" --set "Structure/Time integration/Alpha s=-0.1"
          ${antoci_paper_scheme}
          --set "Coupling/Stop on instability=true" --set "Output/Progress interval=0")

# A run that stops on a solver failure (the averaged-pressure HHT run above
# stops at t = 0.0161 s) still says where its time went, right before the error.
fsi_add_test(NAME app.coupled.log_time_on_failure
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_log_times.py
          ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_hht_stability/A
          --fluid --solid --failed)
set_tests_properties(app.coupled.log_time_on_failure PROPERTIES
  FIXTURES_REQUIRED antoci_hht_output)

# log.txt ends with where the wall time went (fluid phases, solid, output):
# the parts are there and add up to the wall time, 'other' below 5 %.
fsi_add_test(NAME app.coupled.log_time_breakdown
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_log_times.py
          ${CMAKE_BINARY_DIR}/tests/output/validation.coupled.antoci_dx2mm --fluid --solid)
set_tests_properties(app.coupled.log_time_breakdown PROPERTIES
  FIXTURES_REQUIRED antoci_output)

# Coupling/Concurrent solid moves the solid's step onto a fluid thread (no core
# to spare) or a thread of its own (a core to spare) and leaves the results
# bit-identical: three runs of the 2 mm case to 0.02 s (after the fluid, on a
# fluid thread, on its own thread) give the same history.csv byte for byte,
# and each log.txt names its mode (the tool counts the cores at test time, as
# the driver does).
fsi_add_test(NAME app.coupled.concurrent_solid_same_results
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_concurrent_solid.py
          --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/prm/coupled/antoci_dam_break.prm
          --out ${CMAKE_BINARY_DIR}/tests/output/app.coupled.concurrent_solid_same_results
          --set "Fluid/Particle spacing=0.002" --set "Simulation/End time=0.02"
          --set "Coupling/Load time level=first stage" --set "Output/History interval=0")

# The elastic wedge of Scolan (prm/coupled/scolan_wedge.prm, paper section
# 4.1, Table 1; doc/validation/scolan.md). The case file runs dx = 1 mm at the
# body; these tests coarsen every resolution level by the same factor from the
# command line (the same zones, the spacings x2 or x4).
set(scolan_data ${CMAKE_SOURCE_DIR}/tests/data/scolan)
# CI: 4 mm at the body (8121 particles, 834 steps, about 30 s). The story of
# the references (the midpoint bends into the wedge, by more than 2 mm, and
# is largest after 1.8 ms), eq. (28) closure inside the coupled run, and the
# global ledger of the paper's Fig. 13: dE_F+S = E_outside (the work of the
# imposed 30 m/s) + E_interface - E_S_dissipated (Newmark alpha_s = -0.3), at
# every row to 1e-6 of max |dE_F+S| (measured 5e-11: the history's digits);
# and |E_interface / E_TOT| below 1 % all through (force-conservative loads,
# E_P from the tank floor; measured 0.25 %; averaged pressures: 5.1 % at 2 mm).
fsi_add_case_test(NAME validation.coupled.scolan_dx4mm
  PRM prm/coupled/scolan_wedge.prm
  SET "Fluid/Particle spacing=0.064" "${scolan_zones_4mm}" "Output/Field output interval=5e-4"
  CHECKS "peak --column mid_deflection --min-value 0.002 --t-min 1.8e-3 --t-max 2.5e-3"
         "ledger --rtol 1e-6"
         "ratio --numerator closure --denominator E_M --below 1e-6"
         "bound --column E_interface_over_E_TOT --stat maxabs --below 0.01")

# Long: 2 mm and 1 mm at the body. The story and the ledger as in CI; then
# the midpoint deflection against the two other SPH-FE couplings (Fourey et
# al. 2010, Li et al. 2015) and the semi-analytic solution, RMS over each
# curve's times up to 2.2 ms over its peak (the `reference` measure; ruling
# of issue 39): against the nearer of the two SPH-FE curves (Li 2015, over
# its 34 times) <= 5.4 % at 1 mm, the case as shipped (about 16 min);
# printed, not asserted, at 2 mm; the three printed (the issue's measures:
# 1 mm 3.9 % Li, 9.5 % Fourey, 10.6 % semi-analytic; 2 mm 5.0 / 11.1 /
# 11.8 %, measured again 4.95 / 11.06 / 11.80 %). The keel pressure's mean over 0.25-2.0 ms
# within 20 % of the analytic curve's. The project's goal (2 % against the
# semi-analytic curve) is a test of its own (label goal).
set(scolan_nearest_rtol_2mm "")
set(scolan_nearest_rtol_1mm "--rtol 0.054")
foreach(level "2mm;0.032;${scolan_zones_2mm}" "1mm;0.016;")
  list(GET level 0 tag)
  list(GET level 1 far)
  list(GET level 2 zones)
  set(extra "Output/Field output interval=5e-4")
  if(zones)
    list(APPEND extra "${zones}")
  endif()
  fsi_add_case_test(NAME long.coupled.scolan_dx${tag}
    PRM prm/coupled/scolan_wedge.prm
    SET "Fluid/Particle spacing=${far}" ${extra}
    CHECKS "peak --column mid_deflection --min-value 0.002 --t-min 1.8e-3 --t-max 2.5e-3"
           "ledger --rtol 1e-6"
           "ratio --numerator closure --denominator E_M --below 1e-6"
           "nearest --column mid_deflection --t-max 2.2e-3 --nearest ${scolan_data}/midpoint_deflection_fourey2010_sph_fem.csv ${scolan_data}/midpoint_deflection_li2015_sph_fem.csv --report ${scolan_data}/midpoint_deflection_analytical.csv ${scolan_nearest_rtol_${tag}}"
           "window-mean --column a_p --from 2.5e-4 --to 2e-3 --reference ${scolan_data}/pressure_point_A_analytical.csv --scale 1e7 --rtol 0.2")
  set_tests_properties(long.coupled.scolan_dx${tag} PROPERTIES FIXTURES_SETUP scolan_dx${tag}_output)
  fsi_add_test(NAME long.coupled.scolan_dx${tag}_goal LABELS goal
    COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_history.py reference
            ${CMAKE_BINARY_DIR}/tests/output/long.coupled.scolan_dx${tag}/history.csv
            --column mid_deflection --reference ${scolan_data}/midpoint_deflection_analytical.csv
            --t-max 2.2e-3 --rtol 0.02)
  set_tests_properties(long.coupled.scolan_dx${tag}_goal PROPERTIES
    FIXTURES_REQUIRED scolan_dx${tag}_output)
endforeach()

# The alpha_s study of the paper's Figs. 14-16 (section 4.1), at 2 mm at the
# body, with the paper's averaged-pressure loads (eq. 1): Newmark and HHT,
# alpha_s = -0.05, -0.1, -0.3 (doc/validation/scolan.md, "alpha_s"). Each run
# checks the ledger and the eq. (28) closure; the paper's statements are
# tests of their own:
#  - "no influence on the solution for alpha_s < -0.05 with the Newmark
#    scheme": Newmark -0.1 and -0.3 agree, the midpoint deflection to 1 % of
#    its peak (RMS over the run; a tenth of its 11.8 % error against the
#    semi-analytic curve at this resolution), Fy to 2 % (measured 0.24 % and
#    1.12 %; -0.05 against -0.3: 1.61 % and 1.44 %);
#  - "instabilities appear" with HHT -0.05 (high-frequency Fy, Fig. 16): the
#    paper's study is at 1 mm, where it is asserted
#    (long.coupled.scolan_dx1mm_hht005_averaged_pressure, below); here at
#    2 mm the ratio of Fy's high-frequency content (RMS of Fy minus its
#    0.1 ms running mean, over RMS Fy, 1-2.5 ms) to that of HHT -0.3 is
#    printed, not asserted (ruling of issue 39). Measured 1.27 (0.0219
#    against 0.0173; HHT -0.1: 1.24, Newmark -0.3: 1.02), E_interface / E_TOT
#    -0.38 % at the end (HHT -0.3: +0.16 %): at 2 mm the run is stable;
#  - section 5: with force-conservative loads "even HHT with alpha_s = -0.05
#    provides correct results": its deflection agrees with Newmark -0.3's
#    (long.coupled.scolan_dx2mm) to 1 % (measured 0.03 %).
set(scolan_alpha_out ${CMAKE_BINARY_DIR}/tests/output)
foreach(scheme Newmark HHT)
  foreach(alpha -0.05 -0.1 -0.3)
    set(name long.coupled.scolan_alpha_${scheme}${alpha})
    fsi_add_case_test(NAME ${name}
      PRM prm/coupled/scolan_wedge.prm
      SET "Fluid/Particle spacing=0.032" "${scolan_zones_2mm}" "Output/Write fields=false"
          "Coupling/Load method=averaged pressure" "Structure/Time integration/Scheme=${scheme}"
          "Structure/Time integration/Alpha s=${alpha}"
      CHECKS "ledger --rtol 1e-6"
             "ratio --numerator closure --denominator E_M --below 1e-6")
    set_tests_properties(${name} PROPERTIES FIXTURES_SETUP ${name}_output)
  endforeach()
endforeach()
foreach(column_tol "mid_deflection;0.01" "Fy;0.02")
  list(GET column_tol 0 column)
  list(GET column_tol 1 tol)
  fsi_add_test(NAME long.coupled.scolan_alpha_newmark_insensitive_${column}
    COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_history.py agree
            ${scolan_alpha_out}/long.coupled.scolan_alpha_Newmark-0.1/history.csv
            --against ${scolan_alpha_out}/long.coupled.scolan_alpha_Newmark-0.3/history.csv
            --column ${column} --rtol ${tol})
  set_tests_properties(long.coupled.scolan_alpha_newmark_insensitive_${column} PROPERTIES
    FIXTURES_REQUIRED
    "long.coupled.scolan_alpha_Newmark-0.1_output;long.coupled.scolan_alpha_Newmark-0.3_output")
endforeach()
fsi_add_test(NAME long.coupled.scolan_alpha_hht005_roughness
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_history.py roughness
          ${scolan_alpha_out}/long.coupled.scolan_alpha_HHT-0.05/history.csv
          --column Fy --from 1e-3 --to 2.5e-3 --width 1e-4
          --against ${scolan_alpha_out}/long.coupled.scolan_alpha_HHT-0.3/history.csv)
set_tests_properties(long.coupled.scolan_alpha_hht005_roughness PROPERTIES
  FIXTURES_REQUIRED
  "long.coupled.scolan_alpha_HHT-0.05_output;long.coupled.scolan_alpha_HHT-0.3_output")
fsi_add_case_test(NAME long.coupled.scolan_force_conservative_hht005
  PRM prm/coupled/scolan_wedge.prm
  SET "Fluid/Particle spacing=0.032" "${scolan_zones_2mm}" "Output/Write fields=false"
      "Structure/Time integration/Scheme=HHT" "Structure/Time integration/Alpha s=-0.05"
  CHECKS "ledger --rtol 1e-6"
         "agree --against ${scolan_alpha_out}/long.coupled.scolan_dx2mm/history.csv --column mid_deflection --rtol 0.01")
set_tests_properties(long.coupled.scolan_force_conservative_hht005 PROPERTIES
  FIXTURES_REQUIRED scolan_dx2mm_output)

# E_interface for the three load methods at 1 mm (the case as shipped, Newmark
# alpha_s = -0.3; doc/validation/scolan.md, "Load methods"): each run checks
# the ledger and the closure; the paper's section 5 (force- and
# energy-conservative loads take the interface energy of averaged pressures
# away) is asserted as max |E_interface| of the force-conservative run
# (long.coupled.scolan_dx1mm) at most half that of averaged pressures
# (measured 394 against 16,967 J/m: 0.023), and the energy-conservative run's
# |E_interface / E_TOT| below 0.1 % all through (measured 7e-6: eq. 48 keeps
# epsilon inside its clamp at every step) with its deflection within 1 % of
# the force-conservative one (measured 0.08 %). Averaged pressures: -7.3 % at
# the end (the paper: about 7 %), the deflection 3.8 % of the peak above.
foreach(method "averaged pressure" "energy conservative")
  string(REPLACE " " "_" tag "${method}")
  set(extra_checks)
  if(method STREQUAL "energy conservative")
    set(extra_checks
        "bound --column E_interface_over_E_TOT --stat maxabs --below 0.001"
        "agree --against ${CMAKE_BINARY_DIR}/tests/output/long.coupled.scolan_dx1mm/history.csv --column mid_deflection --rtol 0.01")
  endif()
  fsi_add_case_test(NAME long.coupled.scolan_dx1mm_${tag}
    PRM prm/coupled/scolan_wedge.prm
    SET "Output/Write fields=false" "Coupling/Load method=${method}"
    CHECKS "ledger --rtol 1e-6"
           "ratio --numerator closure --denominator E_M --below 1e-6"
           ${extra_checks})
  set_tests_properties(long.coupled.scolan_dx1mm_${tag} PROPERTIES
    FIXTURES_SETUP scolan_dx1mm_${tag}_output)
  if(extra_checks)
    set_tests_properties(long.coupled.scolan_dx1mm_${tag} PROPERTIES
      FIXTURES_REQUIRED scolan_dx1mm_output)
  endif()
endforeach()
fsi_add_test(NAME long.coupled.scolan_dx1mm_force_conservative_interface_energy
  COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_history.py smaller
          ${scolan_alpha_out}/long.coupled.scolan_dx1mm/history.csv
          --against ${scolan_alpha_out}/long.coupled.scolan_dx1mm_averaged_pressure/history.csv
          --column E_interface --factor 0.5)
set_tests_properties(long.coupled.scolan_dx1mm_force_conservative_interface_energy PROPERTIES
  FIXTURES_REQUIRED "scolan_dx1mm_output;scolan_dx1mm_averaged_pressure_output")

# The paper's HHT -0.05 finding at its own resolution, 1 mm (Figs. 16-17):
# averaged-pressure loads, HHT alpha_s = -0.05 against Newmark -0.3
# (long.coupled.scolan_dx1mm_averaged_pressure): Fy's high-frequency content
# at least twice as large. Measured 10.2 times (0.0862 against 0.0084), the
# oscillations growing after 1.5 ms; the solid dissipates 763 J/m against
# 2.3; the midpoint deflection within 0.14 % all the same.
fsi_add_case_test(NAME long.coupled.scolan_dx1mm_hht005_averaged_pressure
  PRM prm/coupled/scolan_wedge.prm
  SET "Output/Write fields=false" "Coupling/Load method=averaged pressure"
      "Structure/Time integration/Scheme=HHT" "Structure/Time integration/Alpha s=-0.05"
  CHECKS "ledger --rtol 1e-6"
         "roughness --column Fy --from 1e-3 --to 2.5e-3 --width 1e-4 --against ${CMAKE_BINARY_DIR}/tests/output/long.coupled.scolan_dx1mm_averaged_pressure/history.csv --factor 2")
set_tests_properties(long.coupled.scolan_dx1mm_hht005_averaged_pressure PROPERTIES
  FIXTURES_REQUIRED scolan_dx1mm_averaged_pressure_output)

# history.h5 of a coupled run: the solid's, the fluid's and the interface's
# columns, each with its unit (doc/output.md).
fsi_add_case_test(NAME app.coupled.history_h5
  PRM prm/coupled/scolan_wedge.prm
  SET "Fluid/Particle spacing=0.064" "${scolan_zones_4mm}" "Simulation/End time=1e-4"
      "Output/History interval=0" "Output/Write fields=false"
  CHECKS "hdf5 --unit E_S=J/m --unit E_interface=J/m --unit epsilon=1 --unit Fx=N/m --unit 'Mz=N m/m' --unit mid_deflection=m")

# Dam break over an elastic obstruction (Walhorn et al. 2005, Idelsohn et al.
# 2008; prm/coupled/elastic_obstruction.prm), dx = 2 mm, to t = 0.7 s (about
# 4 min). Issue 17 B2: the water falling over the plate's free end stopped the
# run at 0.435 s with a particle through the upstream face beside the corner,
# where it met the ghosts of the water over the top face (doc/theory/sph.md,
# "Convex corners"). The run reaches 0.7 s; the tip's largest downstream
# displacement is between 35 and 60 mm and comes between 0.2 and 0.3 s (the
# issue's bounds from the published curves, which we have no digitized copy
# of; we measure 42.0 mm at 0.244 s); eq. (28) closes to round-off (3.5e-15).
fsi_add_case_test(NAME validation.coupled.elastic_obstruction
  PRM prm/coupled/elastic_obstruction.prm
  SET "Output/Write fields=false"
  CHECKS "bound --column time --stat last --above 0.7"
         "peak --column tip_ux --min-value 0.035 --max-value 0.060 --t-min 0.2 --t-max 0.3"
         "ratio --numerator closure --denominator E_M --below 1e-12")

# The same at dx = 1 mm (about 30 min). Until the wall-approach bound on the
# step (Fluid/Wall approach factor, 2026-12-17) it stopped at t = 0.366 s with a
# spray particle on the floor at the far bottom corner (d = 22 um, moving down
# at 1.95 m/s) through it by 72 um, beyond the 50 um sliver bounce; it now
# reaches 0.7 s in 14,003 steps (doc/validation/elastic_obstruction.md, "The
# 1 mm run"): peak 42.1 mm at 0.241 s, closure 4.8e-15.
fsi_add_case_test(NAME long.coupled.elastic_obstruction_dx1mm
  PRM prm/coupled/elastic_obstruction.prm
  SET "Fluid/Particle spacing=0.001" "Output/Write fields=false"
  CHECKS "bound --column time --stat last --above 0.7"
         "peak --column tip_ux --min-value 0.035 --max-value 0.060 --t-min 0.2 --t-max 0.3"
         "ratio --numerator closure --denominator E_M --below 1e-12")
