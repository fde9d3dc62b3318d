# Observers that draw. OSMesa is opened at run time (dlopen), so only its headers are needed to
# build; libpng writes the frames.
find_package(PNG REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
add_library(tactus_viz STATIC camera.cpp draw.cpp frames.cpp gl_api.cpp osmesa_context.cpp
            overlays.cpp png.cpp register.cpp wiring.cpp)
target_include_directories(tactus_viz PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(tactus_viz PUBLIC tactus_physics tactus_devices PRIVATE PNG::PNG
                      ${CMAKE_DL_LIBS})
