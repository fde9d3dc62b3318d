# What `cmake --install` adds beyond the libraries, headers and binary (docs/install.md): the
# run-time data under share/tactus/, the CMake package config, and the CPack settings.
include(CMakePackageConfigHelpers)

# share/tactus/ mirrors the tree: schedules name their scenes, meshes and the hand skin by paths
# relative to themselves (schedules/paper/throw.yaml: ../../models/assets/hand), so they run from
# there unchanged, or copied with the two folders side by side. The golden digests are test data.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/schedules DESTINATION ${TACTUS_INSTALL_DATADIR}
        COMPONENT tactus PATTERN golden EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/assets DESTINATION ${TACTUS_INSTALL_DATADIR}/models
        COMPONENT tactus)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples DESTINATION ${TACTUS_INSTALL_DATADIR}
        COMPONENT tactus)

install(EXPORT tactusTargets NAMESPACE tactus:: DESTINATION ${TACTUS_INSTALL_CMAKEDIR}
        COMPONENT tactus)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/tactusConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/tactusConfig.cmake
                              INSTALL_DESTINATION ${TACTUS_INSTALL_CMAKEDIR}
                              PATH_VARS TACTUS_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tactusConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tactusConfig.cmake
              ${PROJECT_BINARY_DIR}/tactusConfigVersion.cmake
        DESTINATION ${TACTUS_INSTALL_CMAKEDIR} COMPONENT tactus)

include(${CMAKE_CURRENT_LIST_DIR}/TactusCPack.cmake)
