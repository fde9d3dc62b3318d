# The application layer: the one registry of every module (tools/app/registry.h), above
# components/, models/, hw/ and viz/. The command line, tests, benchmarks and examples link it.
add_library(tactus_app STATIC registry.cpp)
target_link_libraries(tactus_app PUBLIC tactus_kernel tactus_signal tactus_physics tactus_devices
                      tactus_device_models tactus_hw tactus_haptics tactus_hand tactus_grasp
                      tactus_models tactus_viz tactus_users)

tactus_install_library(tactus_app app)
tactus_install_headers()

# tactus::tactus, everything at once: the registry and every module below it
# (examples/embed.cpp links it alone).
add_library(tactus_all INTERFACE)
target_link_libraries(tactus_all INTERFACE tactus_app)
set_target_properties(tactus_all PROPERTIES EXPORT_NAME tactus)
add_library(tactus::tactus ALIAS tactus_all)
install(TARGETS tactus_all EXPORT tactusTargets COMPONENT tactus)
