# Grasping: the classifier with its state machine, the impedance coupling, and the analysis
# library (contact wrenches, force closure by a small LP, the Ferrari-Canny epsilon by an
# expanding polytope, the hull volume by qhull_r, reentrant only).
find_package(Qhull 8.0 REQUIRED CONFIG)
add_library(tactus_grasp STATIC analysis.cpp classifier.cpp compound.cpp contact_patch.cpp coupling.cpp
  hand_velocity.cpp hull.cpp impedance.cpp lp.cpp nearest_facet.cpp register.cpp
  state_machine.cpp)
target_link_libraries(tactus_grasp PUBLIC tactus_kernel tactus_geometry tactus_physics
                      tactus_devices Eigen3::Eigen Qhull::qhull_r)

tactus_install_library(tactus_grasp grasp)
tactus_install_headers()
# The epsilon's expanding polytope and the closure LP are the classifier's cost
# (docs/performance.md, "The simulated-hand throw's real-time factor"): -O3 in Release, which
# with -ffp-contract=off and without fast-math computes the same bits.
set_source_files_properties(nearest_facet.cpp lp.cpp PROPERTIES COMPILE_OPTIONS
                            "$<$<CONFIG:Release>:-O3>")
