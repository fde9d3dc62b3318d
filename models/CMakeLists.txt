# Model import (assimp, Coin3D). Owned by the scene-import work.
find_package(Coin CONFIG REQUIRED)
add_library(tactus_models STATIC scene/import.cpp scene/import_assimp.cpp scene/import_coin.cpp
            scene/import_guard.cpp)
target_link_libraries(tactus_models PUBLIC tactus_geometry tactus_kernel
                      PRIVATE assimp::assimp Coin::Coin)

# Simulated devices: the scripted virtual user, sensor and motor models, byte-level emulators.
find_package(SUNDIALS CONFIG REQUIRED)
add_library(tactus_device_models STATIC
  devices/virtual_user.cpp devices/postures.cpp devices/glove_model.cpp devices/tracker_model.cpp
  devices/vibration_motor.cpp devices/cyberglove_emulator.cpp devices/fastrak_emulator.cpp
  devices/emulator_variants.cpp
  devices/register.cpp)
# SUNDIALS goes into the executables whole and static. Simbody's libSimTKmath carries an old
# SUNDIALS of its own and exports the same names (N_VNew_Serial, N_VClone, ...) with other
# layouts; linked against the shared CVODE 6, or with only some archive members pulled in,
# calls bind to Simbody's copies depending on link order (ASan caught the crash). With every
# member in the executable, our calls bind to CVODE 6; `--exclude-libs` keeps those copies out
# of the dynamic symbol table, so Simbody keeps its own.
target_link_libraries(tactus_device_models PUBLIC tactus_devices tactus_kernel
                      PRIVATE Eigen3::Eigen "$<LINK_LIBRARY:WHOLE_ARCHIVE,SUNDIALS::cvode_static>")
target_link_options(tactus_device_models INTERFACE "LINKER:--exclude-libs,ALL")

# Virtual users: the population and the task-driven user (models/users/CMakeLists.txt).
add_subdirectory(users)

tactus_install_library(tactus_models models)
tactus_install_library(tactus_device_models device_models)
tactus_install_headers(scene devices)
