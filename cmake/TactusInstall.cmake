# Install rules shared by every library directory (docs/install.md). Included by the top
# CMakeLists.txt before the subdirectories; cmake/TactusPackage.cmake writes the export set
# `tactusTargets` and the package config at the end.
include(GNUInstallDirs)

# Headers install below include/tactus/ keeping the tree's include root, so a consumer writes
# `#include "components/kernel/executor.h"` as the tree does.
set(TACTUS_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/tactus")
set(TACTUS_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/tactus")
set(TACTUS_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/tactus")

# tactus_install_library(TARGET NAME): install the static library TARGET into the export set as
# tactus::NAME (with the alias tactus::NAME in the tree too). An installed consumer gets the
# include root, C++20 and the tree's floating-point flags (the headers' inline arithmetic must
# round as the library's does for the digests to match); inside the tree the generator
# expressions are empty, so the tree's own command lines do not change.
function(tactus_install_library target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(tactus::${name} ALIAS ${target})
  target_include_directories(${target} INTERFACE
    "$<INSTALL_INTERFACE:${TACTUS_INSTALL_INCLUDEDIR}>")
  target_compile_features(${target} INTERFACE cxx_std_20)
  target_compile_options(${target} INTERFACE "$<INSTALL_INTERFACE:-ffp-contract=off>"
                         "$<INSTALL_INTERFACE:-fno-fast-math>")
  install(TARGETS ${target} EXPORT tactusTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT tactus)
endfunction()

# tactus_install_headers([SUBDIR...]): install the *.h of this source directory (or of the
# given subdirectories of it) at their path from the project root below include/tactus/.
function(tactus_install_headers)
  set(subdirs ${ARGN})
  if(NOT subdirs)
    set(subdirs .)
  endif()
  file(RELATIVE_PATH here ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(subdir ${subdirs})
    file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${subdir}/*.h)
    cmake_path(APPEND here ${subdir} OUTPUT_VARIABLE destination)
    cmake_path(NORMAL_PATH destination)
    install(FILES ${headers} DESTINATION ${TACTUS_INSTALL_INCLUDEDIR}/${destination}
            COMPONENT tactus)
  endforeach()
endfunction()
