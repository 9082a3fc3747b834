# Compiler flags shared by every deckwake target.
# -ffp-contract=off: no fused multiply-add contraction, so that the scalar and SIMD
# instantiations of the same templated physics round alike (DESIGN.md, Determinism).
add_library(deckwake_flags INTERFACE)
target_compile_options(deckwake_flags INTERFACE -Wall -Wextra -ffp-contract=off)
target_include_directories(deckwake_flags INTERFACE ${PROJECT_SOURCE_DIR})

# The SIMD instruction set of the batch kernels (kernels/: the pack width of engine/core/pack.h, avx512
# 8 lanes, avx2 4, sse2 2, portable 1). Chosen at configure time, as GROMACS does: `auto` probes the
# build machine and takes the widest it runs. Only kernels/ is compiled with it (DECKWAKE_SIMD_FLAGS):
# the rest of the build, Eigen and the Debian Ceres it shares an ABI with, stays at the baseline (an
# AVX-512 build of the Eigen code crashed in the matrix exponential here). IEEE arithmetic without
# contraction rounds the same at every width, so the kernel's scalar path equals the trial code's bit
# for bit (tests/kernels/). A binary refuses to start on a CPU without the set (studies/cli/main.cpp)
# rather than die of an illegal instruction.
set(DECKWAKE_SIMD "auto" CACHE STRING "SIMD instruction set: auto, avx512, avx2, sse2 or portable")
set_property(CACHE DECKWAKE_SIMD PROPERTY STRINGS auto avx512 avx2 sse2 portable)
set(deckwake_simd "${DECKWAKE_SIMD}")
if(deckwake_simd STREQUAL "auto")
  try_run(deckwake_probe_run deckwake_probe_compiled ${CMAKE_BINARY_DIR}/simd_probe
          ${CMAKE_CURRENT_LIST_DIR}/probes/best_simd.cpp RUN_OUTPUT_VARIABLE deckwake_probe_output)
  if(deckwake_probe_compiled AND deckwake_probe_run EQUAL 0)
    string(STRIP "${deckwake_probe_output}" deckwake_simd)
  else()
    set(deckwake_simd "portable")
  endif()
endif()
set(DECKWAKE_SIMD_FLAGS "")
if(deckwake_simd STREQUAL "avx512")
  set(DECKWAKE_SIMD_FLAGS -mavx512f -mavx512dq -mavx512vl -mavx2)
  # GCC 12's AVX-512 headers initialise their "undefined" placeholder registers from themselves, and
  # the maybe-uninitialized analysis reports it wherever such an intrinsic is inlined.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND DECKWAKE_SIMD_FLAGS -Wno-maybe-uninitialized)
  endif()
elseif(deckwake_simd STREQUAL "avx2")
  set(DECKWAKE_SIMD_FLAGS -mavx2)
elseif(NOT deckwake_simd MATCHES "^(sse2|portable)$")
  set(deckwake_simd_bad TRUE)
endif()
if(deckwake_simd_bad)
  message(FATAL_ERROR "DECKWAKE_SIMD=${DECKWAKE_SIMD}: must be auto, avx512, avx2, sse2 or portable")
endif()
message(STATUS "deckwake SIMD: ${deckwake_simd} (DECKWAKE_SIMD=${DECKWAKE_SIMD})")
