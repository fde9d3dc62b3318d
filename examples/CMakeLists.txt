# Inside the tree (add_subdirectory from the top CMakeLists.txt), or on its own against an
# installed tactus (docs/install.md):
#   cmake -S examples -B build-embed -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-embed
cmake_minimum_required(VERSION 3.25)
set(tactus_examples_alone OFF)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(tactus_examples_alone ON)
  project(tactus_examples LANGUAGES CXX)
  find_package(tactus CONFIG REQUIRED)
endif()

add_executable(tactus_embed embed.cpp)
target_link_libraries(tactus_embed PRIVATE tactus::tactus)
set_target_properties(tactus_embed PROPERTIES OUTPUT_NAME tactus-embed)
if(NOT tactus_examples_alone)
  set_target_properties(tactus_embed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
