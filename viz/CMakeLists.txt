# Observers that draw. OSMesa and EGL are opened at run time (dlopen), so only their headers are
# needed to build; libpng writes the frames, GLFW opens the window.
find_package(PNG REQUIRED)
find_package(glfw3 REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
add_library(tactus_viz STATIC
  camera.cpp draw.cpp egl_context.cpp frame.cpp frame_writer.cpp frames.cpp gl_api.cpp
  hand_skin.cpp orbit.cpp osmesa_context.cpp overlays.cpp png.cpp register.cpp
  render_context.cpp video.cpp window.cpp wiring.cpp)
target_include_directories(tactus_viz PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(tactus_viz PUBLIC tactus_physics tactus_devices tactus_grasp tactus_hand
                      PRIVATE PNG::PNG glfw Threads::Threads assimp::assimp ${CMAKE_DL_LIBS})

tactus_install_library(tactus_viz viz)
tactus_install_headers()
