add_library(tactus_kernel STATIC
  checkpoint.cpp component.cpp config.cpp elaborate.cpp executor.cpp expect.cpp file_roles.cpp
  external.cpp input_file.cpp output_file.cpp overrides.cpp port.cpp records.cpp register.cpp
  registry.cpp
  replay.cpp rng.cpp schedule.cpp schema.cpp suggest.cpp time.cpp trace.cpp value.cpp yaml_util.cpp)
target_link_libraries(tactus_kernel PUBLIC yaml-cpp PkgConfig::XXHASH)

tactus_install_library(tactus_kernel kernel)
tactus_install_headers()
