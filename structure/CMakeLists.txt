# fsi_structure: the deal.II plane-strain solid. Knows faces and forces, never particles.
add_library(fsi_structure
  parameters.cc
  banded_cholesky.cc
  material.cc
  material_fit.cc
  solid_setup.cc
  solid_checkpoint.cc
  solid_assembly.cc
  solid_solve.cc
  solid_output.cc
  distributed_algebra.cc
  time_integrator.cc
  newton_solver.cc
  static_condensation.cc)
target_include_directories(fsi_structure PUBLIC ${CMAKE_SOURCE_DIR})
deal_ii_setup_target(fsi_structure)

fsi_set_warnings(fsi_structure)
