# SPDX-License-Identifier: LGPL-2.1-or-later
# Regression layer: short deterministic runs whose history.csv (a row per step)
# must stay byte-identical to the stored reference tests/regression/<case>.csv
# (tests/regression/README.md: why, and how to refresh the references).
# The test's name regression.<module>.<case> gives its labels and its reference's
# name; ${scolan_zones_4mm} comes from tests/case_settings.cmake.
set(every_step "Output/History interval=0")

fsi_add_regression_test(NAME regression.fluid.dam_break_riemann
  PRM prm/fluid/dam_break.prm
  SET "Fluid/Particle spacing=0.004" "Simulation/End time=0.1" "${every_step}")
fsi_add_regression_test(NAME regression.fluid.dam_break_delta_sph
  PRM prm/fluid/dam_break.prm
  SET "Fluid/Scheme=delta-SPH" "Fluid/Particle spacing=0.004" "Simulation/End time=0.1"
      "${every_step}")

fsi_add_regression_test(NAME regression.structure.cantilever_vibration_hht
  PRM prm/structure/cantilever_vibration.prm
  SET "Simulation/End time=2e-3" "Structure/Time integration/Scheme=HHT"
      "Structure/Time integration/Alpha s=-0.1" "${every_step}")
fsi_add_regression_test(NAME regression.structure.cook_membrane
  PRM prm/structure/cook_membrane.prm
  SET "${every_step}")

fsi_add_regression_test(NAME regression.coupled.antoci_2mm_0p05s
  PRM prm/coupled/antoci_dam_break.prm
  SET "Fluid/Particle spacing=0.002" "Simulation/End time=0.05" "${every_step}")
fsi_add_regression_test(NAME regression.coupled.antoci_2mm_energy_conservative_hht_0p02s
  PRM prm/coupled/antoci_dam_break.prm
  SET "Fluid/Particle spacing=0.002" "Simulation/End time=0.02" "${every_step}"
      "Coupling/Load method=energy conservative" "Structure/Time integration/Scheme=HHT"
      "Structure/Time integration/Alpha s=-0.1")
fsi_add_regression_test(NAME regression.coupled.antoci_2mm_averaged_pressure_0p02s
  PRM prm/coupled/antoci_dam_break.prm
  SET "Fluid/Particle spacing=0.002" "Simulation/End time=0.02" "${every_step}"
      "Coupling/Load method=averaged pressure" "Coupling/Load time level=first stage")
fsi_add_regression_test(NAME regression.coupled.antoci_2mm_delta_sph_0p02s
  PRM prm/coupled/antoci_dam_break.prm
  SET "Fluid/Particle spacing=0.002" "Simulation/End time=0.02" "${every_step}"
      "Fluid/Scheme=delta-SPH")
fsi_add_regression_test(NAME regression.coupled.scolan_4mm_1ms
  PRM prm/coupled/scolan_wedge.prm
  SET "Fluid/Particle spacing=0.064" "${scolan_zones_4mm}" "Simulation/End time=1e-3"
      "${every_step}")
