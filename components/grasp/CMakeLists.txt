# Grasp analysis: contact wrenches, force closure (a small LP), the Ferrari-Canny epsilon (an
# expanding polytope) and the hull volume (qhull_r, reentrant only).
find_package(Qhull 8.0 REQUIRED CONFIG)
add_library(tactus_grasp STATIC analysis.cpp hull.cpp lp.cpp nearest_facet.cpp)
target_link_libraries(tactus_grasp PUBLIC tactus_kernel tactus_geometry Eigen3::Eigen
                      Qhull::qhull_r)
