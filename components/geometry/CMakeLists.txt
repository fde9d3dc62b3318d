add_library(tactus_geometry STATIC trimesh.cpp)
target_include_directories(tactus_geometry PUBLIC ${PROJECT_SOURCE_DIR}/components)
