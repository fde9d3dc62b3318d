cmake_minimum_required(VERSION 3.25)
project(tactus VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Floating point must be reproducible: no fused multiply-add contraction, no fast-math.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math)

option(TACTUS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TACTUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The profile names the build in trace headers and golden digests.
set(TACTUS_PROFILE "${CMAKE_BUILD_TYPE}")
if(TACTUS_SANITIZE)
  set(TACTUS_PROFILE "${TACTUS_PROFILE}-sanitize")
endif()

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp CONFIG REQUIRED)  # scene meshes (models/) and the skinned hand (viz/)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

# One include root for the whole tree: includes name a file by its path from here
# ("components/kernel/port.h", "models/devices/glove_model.h", "hw/serial.h").
include_directories(${PROJECT_SOURCE_DIR})
# The static libraries also link into the Python module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# install() and export rules for every library (cmake/TactusInstall.cmake, docs/install.md).
include(cmake/TactusInstall.cmake)

add_subdirectory(components)
add_subdirectory(models)
add_subdirectory(hw)
add_subdirectory(viz)
add_subdirectory(tools/app)
add_subdirectory(tools/tactus)
add_subdirectory(tools/sweep)
add_subdirectory(examples)

option(TACTUS_TESTS "Build the test suite" ON)
if(TACTUS_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

# `import tactus` (python/, docs/python.md): on by default when pybind11 and Debian's Python 3
# (/usr/bin/python3, not a pyenv or virtualenv python first on PATH) are found.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(Python3_FOUND AND pybind11_FOUND)
  option(TACTUS_PYTHON "Build the Python module" ON)
else()
  option(TACTUS_PYTHON "Build the Python module" OFF)
endif()
if(TACTUS_PYTHON)
  add_subdirectory(python)
endif()

option(TACTUS_FUZZ "Build the libFuzzer targets of the record parsers (clang)" OFF)
if(TACTUS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

option(TACTUS_BENCH "Build the benchmarks" ON)
if(TACTUS_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()

# share/tactus/, the CMake package config and the .deb (cmake/TactusPackage.cmake); last, so that
# the .deb's Depends know whether the Python module is built.
include(cmake/TactusPackage.cmake)
