cmake_minimum_required(VERSION 3.25)
project(tooluse VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: experiments are the main use.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every build directory gets bin/tooluse (and bin/ for tests and benchmarks).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic)
# Results must not depend on whether the compiler fuses a*b+c (docs/architecture.md §4):
# keep the contraction off for every target, whatever -march a user adds.
add_compile_options(-ffp-contract=off)

option(TOOLUSE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TOOLUSE_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(TOOLUSE_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz configures it)" OFF)

find_package(box2d 2.4 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# The report runs on Debian's interpreter: another python3 may come first on
# PATH without matplotlib, pandas and scipy (docs/architecture.md §3). Checked here.
set(TOOLUSE_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with matplotlib, pandas, scipy, numpy")
execute_process(COMMAND ${TOOLUSE_PYTHON} -c "import matplotlib, pandas, scipy, numpy"
                RESULT_VARIABLE tooluse_python_ok OUTPUT_QUIET ERROR_QUIET)
if(NOT tooluse_python_ok EQUAL 0)
  message(FATAL_ERROR "${TOOLUSE_PYTHON} lacks matplotlib, pandas, scipy or numpy: run "
                      "scripts/install-deps (or apt-get install python3-matplotlib "
                      "python3-pandas python3-scipy python3-numpy python3-pytest)")
endif()

# Where the profiles and the scene's colours live; TOOLUSE_ASSETS overrides at run time.
set(TOOLUSE_ASSETS_DIR ${CMAKE_SOURCE_DIR}/assets)
# Installed (`cmake --install`): the command in bin/, the assets and the
# report's Python code under share/tooluse/, where the installed command and
# Python package look for them relative to themselves.
include(GNUInstallDirs)
set(TOOLUSE_ASSETS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/tooluse/assets)

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(learning)
add_subdirectory(render)
add_subdirectory(apps)

# nanoflann (header only): the yardstick of the nearest-neighbour index, which
# its agreement test and its benchmark run beside it; the library does without
# it (README, "Layout"), so only the tests and benchmarks look for it.
if(TOOLUSE_BUILD_TESTS OR TOOLUSE_BUILD_BENCHMARKS)
  find_package(nanoflann 1.4 QUIET)
  if(NOT nanoflann_FOUND)
    message(FATAL_ERROR "nanoflann 1.4 or later not found (Debian's libnanoflann-dev): the "
                        "tests and benchmarks of the nearest-neighbour index need it. Run "
                        "scripts/install-deps (or apt-get install libnanoflann-dev), or "
                        "configure with -DTOOLUSE_BUILD_TESTS=OFF -DTOOLUSE_BUILD_BENCHMARKS=OFF")
  endif()
endif()

if(TOOLUSE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TOOLUSE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(TOOLUSE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TOOLUSE_FUZZ needs clang (libFuzzer): use scripts/fuzz")
  endif()
  add_subdirectory(tests/fuzz)
endif()

# The Python module (docs/python.md), when pybind11 and python3-dev are found.
add_subdirectory(python)

# The Debian package (`cpack -G DEB`): after every subdirectory, so it sees
# what they built (the Python module or not).
include(cmake/packaging.cmake)
