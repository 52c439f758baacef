# SPDX-License-Identifier: LGPL-2.1-or-later
# Test suite. Labels: a kind (unit: GoogleTest only; app: short runs of the driver and
# its input checks; input_error; prm; lint; regression; validation; long, not in CI)
# and a module (fluid, structure, coupled). E.g. ctest -L structure, ctest -L regression.
include(GoogleTest)
include(${CMAKE_SOURCE_DIR}/cmake/fsi_tests.cmake)

add_subdirectory(unit/fluid)

add_test(NAME lint.fluid_has_no_dealii
  COMMAND sh -c "! grep -rnE 'deal\\.II|dealii' ${CMAKE_SOURCE_DIR}/fluid")
set_tests_properties(lint.fluid_has_no_dealii PROPERTIES LABELS "lint;fluid")

add_test(NAME lint.header_guards
  COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_header_guards.py ${CMAKE_SOURCE_DIR})
set_tests_properties(lint.header_guards PROPERTIES LABELS "lint")

if(FSI_FLUID_ONLY)
  return()
endif()

add_subdirectory(unit/structure)
add_subdirectory(unit/coupling)
add_subdirectory(unit/app)

include(${CMAKE_CURRENT_SOURCE_DIR}/validation/structure/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/validation/fluid/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/validation/coupled/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/input_errors/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/input_errors/fluid_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/input_errors/coupled_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/regression/tests.cmake)

# Every shipped case file passes --check-parameters.
file(GLOB_RECURSE shipped_prm RELATIVE ${CMAKE_SOURCE_DIR}/prm ${CMAKE_SOURCE_DIR}/prm/*.prm)
foreach(f IN LISTS shipped_prm)
  string(REPLACE "/" "." n ${f})
  string(REGEX REPLACE "\\.prm$" "" n ${n})
  add_test(NAME prm.check.${n} COMMAND fsi --check-parameters ${CMAKE_SOURCE_DIR}/prm/${f})
  set_tests_properties(prm.check.${n} PROPERTIES LABELS "prm;app")
endforeach()

# The parameter reference in the repository matches the binary
# (regenerate: build/bin/fsi --print-parameters prm > prm/templates/all_parameters.prm,
#  build/bin/fsi --print-parameters description > doc/parameters/all_parameters.txt).
add_test(NAME doc.parameters_up_to_date
  COMMAND sh -c "$<TARGET_FILE:fsi> --print-parameters prm | diff -u ${CMAKE_SOURCE_DIR}/prm/templates/all_parameters.prm - && $<TARGET_FILE:fsi> --print-parameters description | diff -u ${CMAKE_SOURCE_DIR}/doc/parameters/all_parameters.txt -")
set_tests_properties(doc.parameters_up_to_date PROPERTIES LABELS "lint;app")
