# SPDX-License-Identifier: LGPL-2.1-or-later
# Top-level build of the SPH-FE fluid-structure interaction code.
cmake_minimum_required(VERSION 3.16)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release by default)" FORCE)
endif()

project(fsi LANGUAGES CXX)

option(FSI_FLUID_ONLY "Build only the deal.II-free SPH library, its tests and benchmarks" OFF)
# AddressSanitizer and UndefinedBehaviorSanitizer on the project's code (not
# on deal.II's library): scripts/sanitize builds it in build-asan/ and runs
# the unit and input_error tests under it.
option(FSI_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(FSI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)

include(cmake/fsi_warnings.cmake)

enable_testing()

add_subdirectory(fluid)

if(NOT FSI_FLUID_ONLY)
  find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
  add_subdirectory(structure)
  if(EXISTS ${CMAKE_SOURCE_DIR}/coupling/CMakeLists.txt)
    add_subdirectory(coupling)
  endif()
  add_subdirectory(app)
endif()

add_subdirectory(tests)
add_subdirectory(bench)
