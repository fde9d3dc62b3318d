# Vibrotactile output: hand-region contact penetration to actuator amplitudes.
add_library(tactus_haptics STATIC penetration.cpp register.cpp)
target_link_libraries(tactus_haptics PUBLIC tactus_kernel tactus_devices tactus_physics)

tactus_install_library(tactus_haptics haptics)
tactus_install_headers()
