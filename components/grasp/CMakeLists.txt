# Grasp analysis: contact wrenches, force closure, the Ferrari-Canny epsilon (qhull_r).
find_package(Qhull 8.0 REQUIRED CONFIG)
add_library(tactus_grasp STATIC analysis.cpp)
target_link_libraries(tactus_grasp PUBLIC tactus_kernel tactus_geometry Eigen3::Eigen
                      Qhull::qhull_r)
