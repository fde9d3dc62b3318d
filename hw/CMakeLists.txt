# Real hardware: POSIX serial ports, the device drivers, the adapters that bring them into
# the kernel, and the host that runs an emulator on a pseudo-terminal.
add_library(tactus_hw STATIC
  cyberglove_adapters.cpp cyberglove_link.cpp emulator_host.cpp fastrak_adapter.cpp
  fastrak_link.cpp line_link.cpp policy.cpp register.cpp serial.cpp)
target_link_libraries(tactus_hw PUBLIC tactus_devices tactus_device_models Threads::Threads)

tactus_install_library(tactus_hw hw)
tactus_install_headers()
