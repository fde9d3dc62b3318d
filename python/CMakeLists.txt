# `import tactus` (docs/python.md): the native module tactus._tactus (pybind11) and the pure
# Python package around it, assembled in ${PROJECT_BINARY_DIR}/python/tactus so that
# PYTHONPATH=build/release/python imports it from the build tree.
pybind11_add_module(_tactus NO_EXTRAS src/module.cpp src/convert.cpp src/trace_tables.cpp)
target_link_libraries(_tactus PRIVATE tactus_cli)
target_compile_definitions(_tactus PRIVATE TACTUS_PROFILE="${TACTUS_PROFILE}"
                           TACTUS_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
set(tactus_py_dir ${PROJECT_BINARY_DIR}/python/tactus)
set_target_properties(_tactus PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${tactus_py_dir})

set(tactus_py_files __init__.py errors.py system.py trace.py sweeps.py)
set(tactus_py_outputs "")
foreach(f ${tactus_py_files})
  add_custom_command(OUTPUT ${tactus_py_dir}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/tactus/${f}
                             ${tactus_py_dir}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tactus/${f})
  list(APPEND tactus_py_outputs ${tactus_py_dir}/${f})
endforeach()
add_custom_target(tactus_python_files ALL DEPENDS ${tactus_py_outputs})
add_dependencies(_tactus tactus_python_files)

# Installed where Debian's python3 looks: /usr/lib/python3/dist-packages for the prefix /usr,
# else PREFIX/lib/python3.X/dist-packages (/usr/local/lib/python3.11/dist-packages). The prefix
# is the one of the install, not of the configure: cpack installs into a staging dir ending in
# /usr.
# TACTUS_PYTHON_INSTALL_DIR (under the prefix) overrides the choice.
set(TACTUS_PYTHON_INSTALL_DIR "" CACHE STRING
    "Where `cmake --install` puts the tactus Python package, under the prefix (default: see above)")
list(TRANSFORM tactus_py_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/tactus/ OUTPUT_VARIABLE
     tactus_py_sources)
install(CODE "
  set(dir \"${TACTUS_PYTHON_INSTALL_DIR}\")
  if(dir STREQUAL \"\" AND CMAKE_INSTALL_PREFIX MATCHES \"/usr$\")  # cpack: STAGING/usr
    set(dir lib/python3/dist-packages)
  elseif(dir STREQUAL \"\")
    set(dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
  endif()
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${dir}/tactus\" TYPE FILE
       FILES \"$<TARGET_FILE:_tactus>\" ${tactus_py_sources})
" COMPONENT tactus)

# The tests: one CTest test per file, run by Debian's python3 with pytest, from the project root.
# Not in the sanitizer profile: an instrumented module needs the sanitizers' run time loaded
# before python3 starts (it crashes otherwise).
if(TACTUS_TESTS AND NOT TACTUS_SANITIZE)
  file(GLOB tactus_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${tactus_py_tests})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
                         "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  add_test(NAME python.example_analyse_throw
           COMMAND ${Python3_EXECUTABLE} examples/analyse_throw.py
                   ${PROJECT_BINARY_DIR}/python/example-out
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.example_analyse_throw PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()
