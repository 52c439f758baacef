# SPDX-License-Identifier: LGPL-2.1-or-later
# The SPH solver under mpirun (label mpi, in CI): the MPI communicator's
# collectives and the solver on N = 1, 2, 3 ranks against one rank, bit for
# bit (doc/theory/parallel.md). One OpenMP thread per rank: N = 3 runs
# oversubscribed on two cores.
find_program(FSI_MPIEXEC NAMES mpirun mpiexec)
if(FSI_MPIEXEC)
  add_executable(test_mpi_fluid test_mpi_fluid.cc)
  target_link_libraries(test_mpi_fluid fsi_app GTest::gtest)
  target_compile_options(test_mpi_fluid PRIVATE $<$<CONFIG:Release>:-O3>)
  deal_ii_setup_target(test_mpi_fluid)
  fsi_set_warnings(test_mpi_fluid)
  foreach(n 1 2 3)
    add_test(NAME mpi.fluid.np${n}
      COMMAND ${FSI_MPIEXEC} -q --oversubscribe -np ${n} $<TARGET_FILE:test_mpi_fluid>)
    set_tests_properties(mpi.fluid.np${n} PROPERTIES LABELS "mpi;unit" PROCESSORS 2
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  endforeach()
endif()
