# Sanitizer and fuzzing builds (issue 11; README, "Sanitizer and fuzz builds").
#
#   DECKWAKE_SANITIZE=address  AddressSanitizer + UndefinedBehaviorSanitizer on every deckwake target
#                              (the whole test suite runs under it in CI)
#   DECKWAKE_SANITIZE=thread   ThreadSanitizer (CI runs the study runner's tests under it)
#   DECKWAKE_BUILD_FUZZERS=ON  the libFuzzer targets of tests/fuzz/ (clang only, with address): the
#                              libraries get libFuzzer's coverage hooks (-fsanitize=fuzzer-no-link) so
#                              that one build serves both the test suite and the fuzzers; the
#                              solvers and the flying are left out of those hooks
#                              (.ci/sanitizers/coverage_ignorelist.txt.in).
#
# Undefined behaviour aborts (-fno-sanitize-recover) so that a test meeting it fails rather than
# printing a line nobody reads. The flags go to every target of this project through the directory
# properties; Debian's TBB, Ceres, glog and OpenMPI stay uninstrumented, and what they report is
# suppressed in .ci/sanitizers/, each suppression with its reason.
set(DECKWAKE_SANITIZE "" CACHE STRING "Sanitizer build: empty (none), address (ASan+UBSan) or thread (TSan)")
set_property(CACHE DECKWAKE_SANITIZE PROPERTY STRINGS "" address thread)
option(DECKWAKE_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang, DECKWAKE_SANITIZE=address)" OFF)

set(deckwake_sanitizer_flags "")
set(deckwake_sanitizer_slowdown 1)
if(DECKWAKE_SANITIZE STREQUAL "address")
  set(deckwake_sanitizer_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  set(deckwake_sanitizer_slowdown 10)
elseif(DECKWAKE_SANITIZE STREQUAL "thread")
  set(deckwake_sanitizer_flags -fsanitize=thread)
  set(deckwake_sanitizer_slowdown 20)
elseif(NOT DECKWAKE_SANITIZE STREQUAL "")
  message(FATAL_ERROR "DECKWAKE_SANITIZE=${DECKWAKE_SANITIZE}: must be empty, address or thread")
endif()

if(DECKWAKE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DECKWAKE_BUILD_FUZZERS=ON needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  if(NOT DECKWAKE_SANITIZE STREQUAL "address")
    message(FATAL_ERROR "DECKWAKE_BUILD_FUZZERS=ON needs DECKWAKE_SANITIZE=address (the fuzzers run under ASan+UBSan)")
  endif()
  list(APPEND deckwake_sanitizer_flags -fsanitize=fuzzer-no-link)
  # The solvers and the flying keep ASan and UBSan but not the coverage hooks (the list says why).
  configure_file(${PROJECT_SOURCE_DIR}/.ci/sanitizers/coverage_ignorelist.txt.in ${PROJECT_BINARY_DIR}/coverage_ignorelist.txt @ONLY)
  add_compile_options(-fsanitize-coverage-ignorelist=${PROJECT_BINARY_DIR}/coverage_ignorelist.txt)
endif()

if(deckwake_sanitizer_flags)
  # Frame pointers for the sanitizers' stack traces; line tables only, to keep the objects small.
  list(APPEND deckwake_sanitizer_flags -fno-omit-frame-pointer -g1)
  add_compile_options(${deckwake_sanitizer_flags})
  add_link_options(${deckwake_sanitizer_flags})
  # The tests' waits for a child process (tests/support/deckwake_process.h) are stretched by this
  # factor: an upper bound of the slowdown measured on the test suite (README).
  add_compile_definitions(DECKWAKE_SANITIZER_SLOWDOWN=${deckwake_sanitizer_slowdown})
  message(STATUS "deckwake sanitizers: ${deckwake_sanitizer_flags}")
endif()
