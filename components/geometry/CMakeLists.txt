add_library(tactus_geometry STATIC trimesh.cpp spatial.cpp)
target_link_libraries(tactus_geometry PUBLIC Eigen3::Eigen)

tactus_install_library(tactus_geometry geometry)
tactus_install_headers()
