# SPDX-License-Identifier: LGPL-2.1-or-later
# fsi_fluid: the SPH fluid library (C++17 + OpenMP; no FE library inside).
add_library(fsi_fluid STATIC
  cell_list.cc
  decomposition.cc
  energy_ledger.cc
  kernel_wendland_c2.cc
  panel_boundary.cc
  panel_sweep.cc
  parameters.cc
  particle_generator.cc
  particle_set.cc
  solver.cc
  solver_checkpoint.cc
  solver_sweeps.cc)
target_include_directories(fsi_fluid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsi_fluid PUBLIC OpenMP::OpenMP_CXX)
target_compile_features(fsi_fluid PUBLIC cxx_std_17)
# -fno-math-errno lets sqrt inline, -fno-trapping-math lets the vectorizer
# evaluate both sides of a select; IEEE results are unchanged (no errno or FP
# trap users). Measured about 5 % faster on the peer case.
target_compile_options(fsi_fluid PRIVATE $<$<CONFIG:Release>:-O3> -fno-math-errno
                                         -fno-trapping-math)
# The particle sweeps run under `omp simd`: compiled for the build machine's
# vector units (AVX2/AVX-512 and FMA instead of SSE2) they are 25-40 % faster
# (measured on the peer case, doc/theory/sph.md section 8). Results stay
# bit-identical between thread counts; they may differ in the last bits from
# a build without the option. Switch it off for a binary that must run on
# other CPUs.
option(FSI_FLUID_NATIVE_ARCH "Compile the SPH library for the build machine's CPU (-march=native)" ON)
if(FSI_FLUID_NATIVE_ARCH)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native FSI_FLUID_HAVE_MARCH_NATIVE)
  if(FSI_FLUID_HAVE_MARCH_NATIVE)
    target_compile_options(fsi_fluid PRIVATE -march=native)
  endif()
endif()
# With FMA units the compiler fuses a*b + c where the code's shape lets it
# (-ffp-contract=fast, GCC's default), so a refactoring that leaves every
# formula as it was can still move the last bits of a result. FSI_STRICT_FP
# turns the fusion off: build the code before and after a refactoring with it
# to prove that the two compute the same numbers (tests/regression/README.md).
# Off by default: it costs 5-15 % of the pair throughput (bench/sph_throughput).
option(FSI_STRICT_FP "Compile the SPH library without floating-point contraction (-ffp-contract=off)" OFF)
if(FSI_STRICT_FP)
  target_compile_options(fsi_fluid PRIVATE -ffp-contract=off)
endif()
fsi_set_warnings(fsi_fluid)
