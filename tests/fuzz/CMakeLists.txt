# libFuzzer targets for the two record parsers (clang only). Either the top-level option
# (cmake -DTACTUS_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++) or standalone, which is what the test
# suite does (tests/fuzz/run_fuzz.sh):
#   cmake -G Ninja -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.25)
project(tactus_fuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang's libFuzzer; configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (Debian: apt-get install clang)")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
get_filename_component(TACTUS_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(devices ${TACTUS_ROOT}/components/devices)
# The protocol sources each target exercises, and the spatial module the device types use.
set(cyberglove_sources ${devices}/cyberglove_protocol.cpp)
set(fastrak_sources ${devices}/fastrak_fields.cpp ${devices}/fastrak_record.cpp
    ${devices}/fastrak_commands.cpp ${devices}/fastrak_replies.cpp ${devices}/fastrak_parser.cpp)
foreach(device cyberglove fastrak)
  add_executable(${device}_fuzz ${device}_fuzz.cpp ${${device}_sources}
                 ${TACTUS_ROOT}/components/geometry/spatial.cpp)
  target_include_directories(${device}_fuzz PRIVATE ${TACTUS_ROOT})
  target_link_libraries(${device}_fuzz PRIVATE Eigen3::Eigen)
  target_compile_options(${device}_fuzz PRIVATE -g -O1 -Wall -Wextra
                         -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(${device}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
