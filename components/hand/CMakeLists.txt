# The virtual hand: the 22-DOF model on Simbody, the glove-to-joint mapping, hand velocities.
find_package(Simbody 3.7 REQUIRED CONFIG)
add_library(tactus_hand STATIC hand_model.cpp joint_mapping.cpp kinematics.cpp register.cpp
  scene_proxies.cpp velocity.cpp)
target_link_libraries(tactus_hand PUBLIC tactus_kernel tactus_devices tactus_physics Eigen3::Eigen
                      SimTKsimbody SimTKmath SimTKcommon)

tactus_install_library(tactus_hand hand)
tactus_install_headers()
