# Benchmarks: executables that print figures; never run as timed tests.
if(TARGET fsi_fluid)
  include(sph.cmake OPTIONAL)
endif()
if(TARGET fsi_structure AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/structure_step.cc)
  add_executable(structure_step structure_step.cc)
  target_link_libraries(structure_step fsi_structure)
  fsi_set_warnings(structure_step)
endif()
