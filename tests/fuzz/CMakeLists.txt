# libFuzzer targets (clang only). Either the top-level option
# (cmake -DTACTUS_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++) or standalone, which is what the test
# suite does (tests/fuzz/run_fuzz.sh, a few seconds per target from its seed corpus):
#   cmake -G Ninja -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++
# Each target links only the sources it exercises, all built with ASan and UBSan:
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
# exception, or a hang (-timeout). Seeds: corpus/<target without _fuzz>/, where a fixed
# finding's reproducer stays as a seed.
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
set(instrument -g -O1 -Wall -Wextra -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=undefined)

# The kernel and the geometry module as two instrumented libraries that the loaders share (the
# linker takes only what each target uses); the other sources as each target needs them.
file(GLOB kernel_sources CONFIGURE_DEPENDS ${TACTUS_ROOT}/components/kernel/*.cpp)
set(geometry ${TACTUS_ROOT}/components/geometry/spatial.cpp
    ${TACTUS_ROOT}/components/geometry/trimesh.cpp)
add_library(fuzz_kernel STATIC ${kernel_sources})
target_link_libraries(fuzz_kernel PUBLIC yaml-cpp PkgConfig::FUZZ_XXHASH)
add_library(fuzz_geometry STATIC ${geometry})
target_link_libraries(fuzz_geometry PUBLIC Eigen3::Eigen)
foreach(library fuzz_kernel fuzz_geometry)
  target_include_directories(${library} PUBLIC ${TACTUS_ROOT})
  target_compile_options(${library} PRIVATE ${instrument})
endforeach()

set(devices ${TACTUS_ROOT}/components/devices)
set(cyberglove_sources ${devices}/cyberglove_protocol.cpp)
set(cyberglove_libraries fuzz_geometry)
set(fastrak_sources ${devices}/fastrak_fields.cpp ${devices}/fastrak_record.cpp
    ${devices}/fastrak_commands.cpp ${devices}/fastrak_replies.cpp ${devices}/fastrak_parser.cpp)
set(fastrak_libraries fuzz_geometry)
set(signal ${TACTUS_ROOT}/components/signal)
set(schedule_sources ${signal}/filters.cpp ${signal}/math.cpp ${signal}/register.cpp
    ${signal}/sinks.cpp ${signal}/sources.cpp)
set(schedule_libraries fuzz_kernel)
set(physics ${TACTUS_ROOT}/components/physics)
set(model ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_model.cpp)
set(scene_sources ${physics}/scene.cpp ${physics}/ode_world.cpp ${physics}/ode_world_build.cpp
    ${physics}/ode_world_checkpoint.cpp ${physics}/ode_world_collide.cpp
    ${physics}/ode_world_contact_joints.cpp ${physics}/ode_world_islands.cpp
    ${physics}/ode_world_sleep.cpp ${physics}/mesh_hand_contact.cpp
    ${physics}/substeps.cpp ${physics}/ccd.cpp ${physics}/contact_model.cpp ${physics}/spin.cpp
    ${physics}/anchor.cpp
    ${model})
set(scene_libraries fuzz_kernel fuzz_geometry PkgConfig::FUZZ_ODE)
set(grasp ${TACTUS_ROOT}/components/grasp)
set(cli ${TACTUS_ROOT}/tools/tactus)
set(grasp_sources ${cli}/grasp.cpp ${cli}/json.cpp ${cli}/json_check.cpp ${grasp}/analysis.cpp
    ${grasp}/hull.cpp ${grasp}/lp.cpp ${grasp}/nearest_facet.cpp ${model})
set(grasp_libraries fuzz_kernel fuzz_geometry Qhull::qhull_r)

foreach(target cyberglove fastrak schedule scene grasp)
  add_executable(${target}_fuzz ${target}_fuzz.cpp ${${target}_sources})
  target_link_libraries(${target}_fuzz PRIVATE ${${target}_libraries})
  target_compile_options(${target}_fuzz PRIVATE ${instrument})
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
