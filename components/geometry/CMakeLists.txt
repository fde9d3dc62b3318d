add_library(tactus_geometry STATIC trimesh.cpp spatial.cpp)
target_link_libraries(tactus_geometry PUBLIC Eigen3::Eigen)
