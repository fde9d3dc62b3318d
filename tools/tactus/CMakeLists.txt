add_library(tactus_cli STATIC devices.cpp grasp.cpp inspect.cpp json.cpp json_check.cpp options.cpp pacer.cpp profile.cpp run.cpp trace_tools.cpp
            trace_table.cpp export_csv.cpp export_hdf5.cpp plot_cmd.cpp view.cpp)
# `tactus trace export --hdf5` (Debian's libhdf5-dev, the serial library).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)
target_link_libraries(tactus_cli PUBLIC tactus_app CLI11::CLI11 PRIVATE PkgConfig::HDF5 tactus_plot)
target_compile_definitions(tactus_cli PRIVATE TACTUS_PROFILE="${TACTUS_PROFILE}")

add_executable(tactus main.cpp)
target_link_libraries(tactus PRIVATE tactus_cli tactus_sweep)
set_target_properties(tactus PROPERTIES OUTPUT_NAME tactus-bin
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Installed as `tactus`: in the tree that name is the launcher script (./tactus).
install(PROGRAMS $<TARGET_FILE:tactus> DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME tactus
        COMPONENT tactus)
