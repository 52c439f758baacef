# Benchmarks: executables that print figures; never run as timed tests.
if(TARGET fsi_fluid)
  include(sph.cmake OPTIONAL)
endif()
if(TARGET fsi_structure AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/structure_step.cc)
  add_executable(structure_step structure_step.cc)
  target_link_libraries(structure_step fsi_structure)
  target_include_directories(structure_step PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  deal_ii_setup_target(structure_step)
  fsi_set_warnings(structure_step)

  # The element condensation by hand against FullMatrix::triple_product.
  add_executable(condensation condensation.cc)
  target_link_libraries(condensation fsi_structure)
  deal_ii_setup_target(condensation)
  fsi_set_warnings(condensation)

  # The band Cholesky against the system LAPACK's dpbtrf (and UMFPACK).
  find_package(LAPACK REQUIRED)
  add_executable(band_cholesky band_cholesky.cc)
  target_link_libraries(band_cholesky fsi_structure ${LAPACK_LIBRARIES})
  deal_ii_setup_target(band_cholesky)
  fsi_set_warnings(band_cholesky)
endif()
