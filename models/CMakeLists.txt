# Model import (assimp, Coin3D). Owned by the scene-import work.
find_package(assimp CONFIG REQUIRED)
find_package(Coin CONFIG REQUIRED)
add_library(tactus_models STATIC scene/import.cpp scene/import_assimp.cpp scene/import_coin.cpp)
target_include_directories(tactus_models PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(tactus_models PUBLIC tactus_geometry tactus_kernel
                      PRIVATE assimp::assimp Coin::Coin)
