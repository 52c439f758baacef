# Test suite. Labels: unit, validation, long (not in CI), input_error, prm, lint.
include(GoogleTest)

if(TARGET fsi_fluid AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/fluid/CMakeLists.txt)
  add_subdirectory(unit/fluid)
endif()

add_test(NAME lint.fluid_has_no_dealii
  COMMAND sh -c "! grep -rnE 'deal\\.II|dealii' ${CMAKE_SOURCE_DIR}/fluid")
set_tests_properties(lint.fluid_has_no_dealii PROPERTIES LABELS "lint;fluid")

if(NOT FSI_FLUID_ONLY)
  include(${CMAKE_CURRENT_SOURCE_DIR}/structure.cmake)
endif()
