# SPDX-License-Identifier: LGPL-2.1-or-later
# SPH throughput benchmark (prints key=value lines; not a test). It runs
# under mpirun too (fsi_app's MPI communicator).
if(TARGET fsi_fluid AND TARGET fsi_app)
  add_executable(sph_throughput ${CMAKE_CURRENT_LIST_DIR}/sph_throughput.cc)
  target_link_libraries(sph_throughput fsi_app)
  target_compile_options(sph_throughput PRIVATE $<$<CONFIG:Release>:-O3>)
  deal_ii_setup_target(sph_throughput)
  fsi_set_warnings(sph_throughput)
endif()
