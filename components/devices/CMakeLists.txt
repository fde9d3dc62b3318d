# Device contracts, their value types, glove calibration and the two serial protocols
# (shared by the real adapters in hw/ and the emulators in models/devices/).
add_library(tactus_devices STATIC
  contracts.cpp calibration.cpp cyberglove_protocol.cpp fastrak_fields.cpp fastrak_record.cpp
  fastrak_commands.cpp fastrak_replies.cpp fastrak_parser.cpp)
target_link_libraries(tactus_devices PUBLIC tactus_kernel tactus_geometry)

tactus_install_library(tactus_devices devices)
tactus_install_headers()
