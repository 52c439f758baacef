# SPDX-License-Identifier: LGPL-2.1-or-later
# SPH throughput benchmark (prints key=value lines; not a test).
if(TARGET fsi_fluid)
  add_executable(sph_throughput ${CMAKE_CURRENT_LIST_DIR}/sph_throughput.cc)
  target_link_libraries(sph_throughput PRIVATE fsi_fluid)
  target_compile_options(sph_throughput PRIVATE $<$<CONFIG:Release>:-O3>)
  fsi_set_warnings(sph_throughput)
endif()
