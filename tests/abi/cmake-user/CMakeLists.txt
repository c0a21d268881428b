# SPDX-License-Identifier: GPL-3.0-or-later
# A CMake project using the installed library through pkg-config, as a user's would:
#   cmake -S tests/abi/cmake-user -B build-cmake && cmake --build build-cmake
# (PKG_CONFIG_PATH pointing at the installed libquasifluid.pc when it is not in a default
# place). It builds the C and the C++ outside programs of tests/abi.
cmake_minimum_required(VERSION 3.16)
project(quasifluid_cmake_user C CXX)

find_package(PkgConfig REQUIRED)
pkg_check_modules(QUASIFLUID REQUIRED IMPORTED_TARGET libquasifluid)

add_executable(outside_c ../outside.c)
set_property(TARGET outside_c PROPERTY C_STANDARD 11)
target_link_libraries(outside_c PRIVATE PkgConfig::QUASIFLUID)

add_executable(outside_cxx ../outside.cc)
set_property(TARGET outside_cxx PROPERTY CXX_STANDARD 11)
target_link_libraries(outside_cxx PRIVATE PkgConfig::QUASIFLUID)
