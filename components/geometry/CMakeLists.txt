add_library(tactus_geometry STATIC trimesh.cpp)
