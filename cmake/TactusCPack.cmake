# `cpack -G DEB` in the build directory makes tactus_VERSION_ARCH.deb (docs/install.md): the
# binary, the share/tactus/ data, and the static libraries, headers and CMake package config.
set(CPACK_PACKAGE_NAME tactus)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "tactus project")
set(CPACK_PACKAGE_CONTACT "Tactus maintainers <maintainers@users.noreply.tactus.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "deterministic co-simulation of physics-based grasping with a data glove and haptics")
set(CPACK_PACKAGE_DESCRIPTION
    "A CyberTouch glove and a FASTRAK tracker (real, emulated on a pseudo-terminal, simulated or replayed) drive a 22-DOF hand in an ODE world; a force-closure classifier, an impedance coupling and vibrotactile output, wired by YAML schedules and run on integer time, so the same schedule and seed give the same digest. Contains the tactus command, the paper's schedules and assets (/usr/share/tactus), and the static libraries, headers and CMake package (find_package(tactus)).")
set(CPACK_PACKAGE_INSTALL_DIRECTORY tactus)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Depends: the shared libraries the binary links, as dpkg-shlibdeps finds them, and those the
# renderer opens with dlopen (OSMesa for --frames and --video, EGL for --backend egl), which
# dpkg-shlibdeps cannot see; and, for the Python module it installs (python/, built for
# Debian 12's python3 3.11), python3 of that minor version and numpy.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, libegl1")
if(TARGET _tactus)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS
         ", python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}.99), python3-numpy")
endif()
# Suggests: ffmpeg (--video), gnuplot-nox (sweep report plots), and the -dev packages the
# CMake package config finds (libraries linked into a program built against tactus).
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "python3-pandas, ffmpeg, gnuplot-nox, cmake, pkg-config, libyaml-cpp-dev, libxxhash-dev, libeigen3-dev, libassimp-dev, libode-dev, libsimbody-dev, libqhull-dev, libcoin-dev, libsundials-dev, libpng-dev, libglfw3-dev")
include(CPack)
