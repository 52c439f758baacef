# Structure validation cases: analytic solutions and conservation properties.

# Table-1 plate, first mode: frequency within 1.5 % of plane-strain Timoshenko
# (the 2D-vs-beam model difference is about 0.3 %; see doc/validation/structure.md),
# and E_S_kin + E_S_el constant to 1e-9 (average-acceleration Newmark conserves
# the energy of a linear system exactly; what remains is round-off).
fsi_add_case_test(NAME validation.structure.cantilever_vibration
  PRM prm/structure/cantilever_vibration.prm
  LABELS validation structure
  SET "Output/Field output interval=0.01"
  CHECKS "frequency --column tip_uy --E 67.5e9 --nu 0.34 --rho 2700 --L 0.6 --e 0.04 --rtol 0.015"
         "constant --columns E_S_kin+E_S_el --rtol 1e-9")
