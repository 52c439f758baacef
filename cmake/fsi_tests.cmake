# SPDX-License-Identifier: LGPL-2.1-or-later
# Helpers that define the case-running tests (tests/ and its validation, input
# error and regression lists use them).
set(FSI_PYTHON /usr/bin/python3)

# fsi_add_case_test(NAME n PRM file LABELS l... [SET "A/B=v"...] CHECKS "cmd args"...)
# Runs the case in build/tests/output/<n> and applies tests/tools/check_history.py checks.
function(fsi_add_case_test)
  cmake_parse_arguments(T "" "NAME;PRM" "LABELS;SET;CHECKS" ${ARGN})
  set(args --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/${T_PRM}
           --out ${CMAKE_BINARY_DIR}/tests/output/${T_NAME})
  foreach(s IN LISTS T_SET)
    list(APPEND args --set "${s}")
  endforeach()
  foreach(c IN LISTS T_CHECKS)
    list(APPEND args --check "${c}")
  endforeach()
  add_test(NAME ${T_NAME} COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/run_case.py ${args})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}")
endfunction()

# fsi_add_input_error_test(NAME n PRM file REGEX r): fsi --check-parameters must exit 2
# with one line on stderr matching r, and leave the output directory absent.
function(fsi_add_input_error_test)
  cmake_parse_arguments(T "" "NAME;PRM;REGEX" "ARGS" ${ARGN})
  add_test(NAME ${T_NAME}
    COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_input_error.py
            --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/tests/${T_PRM}
            --regex "${T_REGEX}" --workdir ${CMAKE_BINARY_DIR}/tests/input_errors/${T_NAME}
            ${T_ARGS})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "input_error;app")
endfunction()


# fsi_add_regression_test(NAME regression.<module>.<case> PRM file LABELS l... [SET "A/B=v"...])
# Runs a short deterministic case and compares its history.csv with
# tests/regression/<case>.csv: byte-identical by default, or to the relative
# tolerance in the environment variable FSI_REGRESSION_TOLERANCE (another
# platform). FSI_UPDATE_REFERENCES=1 rewrites the references (tests/regression/README.md).
function(fsi_add_regression_test)
  cmake_parse_arguments(T "" "NAME;PRM" "LABELS;SET" ${ARGN})
  string(REGEX REPLACE "^regression\\.[^.]+\\." "" case ${T_NAME})
  set(args --fsi $<TARGET_FILE:fsi> --prm ${CMAKE_SOURCE_DIR}/${T_PRM}
           --out ${CMAKE_BINARY_DIR}/tests/output/${T_NAME}
           --reference ${CMAKE_SOURCE_DIR}/tests/regression/${case}.csv)
  foreach(s IN LISTS T_SET)
    list(APPEND args --set "${s}")
  endforeach()
  add_test(NAME ${T_NAME} COMMAND ${FSI_PYTHON} ${CMAKE_SOURCE_DIR}/tests/tools/check_regression.py ${args})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "regression;${T_LABELS}")
endfunction()
