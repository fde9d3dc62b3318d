# libFuzzer targets (clang only). Either the top-level option
# (cmake -DTACTUS_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++) or standalone, which is what the test
# suite does (tests/fuzz/run_fuzz.sh, a few seconds per target from its seed corpus):
#   cmake -G Ninja -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++
# Each target compiles only the sources it exercises, with ASan and UBSan:
#   cyberglove_fuzz  the CyberGlove record parser (components/devices/cyberglove_protocol.h)
#   fastrak_fuzz     the FASTRAK record and reply parser (components/devices/fastrak_parser.h)
#   schedule_fuzz    a schedule file parsed and elaborated against the kernel's and the signal
#                    module's implementations, as `tactus validate` does (nothing runs)
#   scene_fuzz       a scene file parsed and built into an ODE world that takes three steps;
#                    meshes come from tests/fuzz/fuzz_model.h (a cube), not the importers
#   grasp_fuzz       `tactus grasp -` on the input: JSON read, validated and analysed (LP,
#                    epsilon, qhull volume); object meshes from fuzz_model.h
# The device targets check their parsers' invariants; the loaders count a SpecError (exit 2)
# as handled and anything else as a finding: a crash, abort, sanitizer report, leak, other
# exception, or a hang (-timeout). Seeds: corpus/<target without _fuzz>/; reproducers of
# findings left to another change: findings/ (README.md there).
cmake_minimum_required(VERSION 3.25)
project(tactus_fuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang's libFuzzer; configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (Debian: apt-get install clang)")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Qhull 8.0 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZ_ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(FUZZ_XXHASH REQUIRED IMPORTED_TARGET libxxhash)
get_filename_component(TACTUS_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(devices ${TACTUS_ROOT}/components/devices)
set(kernel ${TACTUS_ROOT}/components/kernel)
set(geometry ${TACTUS_ROOT}/components/geometry/spatial.cpp
    ${TACTUS_ROOT}/components/geometry/trimesh.cpp)
set(model ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_model.cpp)

# The sources each target exercises, and the libraries they need.
set(cyberglove_sources ${devices}/cyberglove_protocol.cpp ${geometry})
set(cyberglove_libraries Eigen3::Eigen)
set(fastrak_sources ${devices}/fastrak_fields.cpp ${devices}/fastrak_record.cpp
    ${devices}/fastrak_commands.cpp ${devices}/fastrak_replies.cpp ${devices}/fastrak_parser.cpp
    ${geometry})
set(fastrak_libraries Eigen3::Eigen)
set(schedule_sources ${kernel}/component.cpp ${kernel}/config.cpp ${kernel}/elaborate.cpp
    ${kernel}/port.cpp ${kernel}/register.cpp ${kernel}/registry.cpp ${kernel}/replay.cpp
    ${kernel}/rng.cpp ${kernel}/schedule.cpp ${kernel}/suggest.cpp ${kernel}/time.cpp
    ${kernel}/trace.cpp ${kernel}/value.cpp ${kernel}/yaml_util.cpp
    ${TACTUS_ROOT}/components/signal/filters.cpp ${TACTUS_ROOT}/components/signal/math.cpp
    ${TACTUS_ROOT}/components/signal/register.cpp ${TACTUS_ROOT}/components/signal/sinks.cpp
    ${TACTUS_ROOT}/components/signal/sources.cpp)
set(schedule_libraries yaml-cpp PkgConfig::FUZZ_XXHASH)
set(physics ${TACTUS_ROOT}/components/physics)
set(scene_sources ${physics}/scene.cpp ${physics}/ode_world.cpp ${physics}/ode_world_build.cpp
    ${kernel}/yaml_util.cpp ${geometry} ${model})
set(scene_libraries yaml-cpp Eigen3::Eigen PkgConfig::FUZZ_ODE)
set(grasp ${TACTUS_ROOT}/components/grasp)
set(grasp_sources ${TACTUS_ROOT}/tools/tactus/grasp.cpp ${TACTUS_ROOT}/tools/tactus/json.cpp
    ${grasp}/analysis.cpp ${grasp}/hull.cpp ${grasp}/lp.cpp ${grasp}/nearest_facet.cpp
    ${kernel}/value.cpp ${kernel}/yaml_util.cpp ${geometry} ${model})
set(grasp_libraries yaml-cpp Eigen3::Eigen Qhull::qhull_r)

foreach(target cyberglove fastrak schedule scene grasp)
  add_executable(${target}_fuzz ${target}_fuzz.cpp ${${target}_sources})
  target_include_directories(${target}_fuzz PRIVATE ${TACTUS_ROOT})
  target_link_libraries(${target}_fuzz PRIVATE ${${target}_libraries})
  target_compile_options(${target}_fuzz PRIVATE -g -O1 -Wall -Wextra
                         -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
