cmake_minimum_required(VERSION 3.20)
project(deckwake VERSION 0.1.0 LANGUAGES CXX)

# deckwake: batched Monte Carlo study engine for helicopter operations in a ship's air-wake.
# One library target per top-level folder that holds code; the `deckwake` executable lives in studies/.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DECKWAKE_BUILD_TESTS "Build the test suite" ON)
option(DECKWAKE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

include(cmake/DeckwakeSanitizers.cmake)
include(cmake/DeckwakeCompilerFlags.cmake)
include(cmake/DeckwakeVersion.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(Ceres REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
add_library(Random123 INTERFACE)
target_include_directories(Random123 SYSTEM INTERFACE ${RANDOM123_INCLUDE_DIR})

add_subdirectory(engine)
add_subdirectory(kernels)
add_subdirectory(fits)
add_subdirectory(reports)
add_subdirectory(studies)

if(DECKWAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
