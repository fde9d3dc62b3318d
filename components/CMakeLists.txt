add_subdirectory(kernel)
add_subdirectory(geometry)
add_subdirectory(physics)
add_subdirectory(signal)
add_subdirectory(devices)
add_subdirectory(hand)
add_subdirectory(haptics)
add_subdirectory(grasp)

add_library(tactus_components STATIC register_all.cpp)
target_link_libraries(tactus_components PUBLIC tactus_kernel tactus_signal tactus_physics
                      tactus_devices tactus_device_models tactus_hw tactus_haptics tactus_hand
                      tactus_grasp tactus_models)
