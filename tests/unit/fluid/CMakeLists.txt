# SPDX-License-Identifier: LGPL-2.1-or-later
# Unit tests of the SPH fluid: one executable that links only fsi_fluid and
# GoogleTest (which also proves that the module stands on its own).
add_executable(test_fluid
  test_block_shares.cc
  test_cell_list.cc
  test_checkpoint.cc
  test_communicator.cc
  test_count_inside.cc
  test_decomposition.cc
  test_determinism.cc
  test_distributed.cc
  test_energy.cc
  test_equation_of_state.cc
  test_exact_sum.cc
  test_halo.cc
  test_hydrostatic.cc
  test_kernel.cc
  test_panel_boundary.cc
  test_panel_sweep.cc
  test_particle_generator.cc
  test_parameters.cc
  test_riemann.cc
  test_wall_bounce.cc
  test_wall_energy.cc)
target_link_libraries(test_fluid PRIVATE fsi_fluid GTest::gtest_main)
target_compile_options(test_fluid PRIVATE $<$<CONFIG:Release>:-O3>)
fsi_set_warnings(test_fluid)
# Tests unit.fluid.<Suite>.<Test>, labels unit;fluid (cmake/fsi_tests.cmake).
fsi_add_gtest(TARGET test_fluid NAME unit.fluid
  PROPERTIES ENVIRONMENT OMP_NUM_THREADS=2
             ENVIRONMENT_MODIFICATION OMP_WAIT_POLICY=set:PASSIVE)
