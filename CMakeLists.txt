# octoslam's CMake project: builds the Rust crate with cargo (cmake/Cargo.cmake) and packages
# it for CMake (find_package(octoslam CONFIG), from the build tree or an installed prefix) and
# pkg-config (octoslam.pc). Consumers link one target:
#
#   find_package(octoslam CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE octoslam::octoslam)
#
# Options (all OCTOSLAM_*):
#   OCTOSLAM_CXX          build the C++ facade (cargo feature `cxx`; needs a C++ compiler)  ON
#   OCTOSLAM_LINK_STATIC  octoslam::octoslam is the static library instead of the shared one OFF
#   OCTOSLAM_BUILD_TESTS  the C and C++ API tests, run by ctest (need liboctomap, PCL)       OFF
#   OCTOSLAM_SANITIZE     build the tests with -fsanitize=address,undefined                  OFF
#   OCTOSLAM_VALGRIND     run the C tests once more under valgrind (no sanitizers)           OFF
#   OCTOSLAM_TEST_PACKAGE ctest also installs into a scratch prefix and checks the package:   OFF
#                         examples via find_package, pkg-config, maps vs liboctomap (needs
#                         OCTOSLAM_BUILD_TESTS, OCTOSLAM_CXX and octomap-tools)
# Build types: Debug -> cargo's dev profile; Release (default), RelWithDebInfo, MinSizeRel ->
# cargo's release profile.
cmake_minimum_required(VERSION 3.16)

# One version: Cargo.toml's.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" _octoslam_version_line
     REGEX "^version = \"[0-9]+\\.[0-9]+\\.[0-9]+\"" LIMIT_COUNT 1)
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" _octoslam_version "${_octoslam_version_line}")
project(octoslam VERSION ${_octoslam_version} LANGUAGES C CXX
        DESCRIPTION "OctoSLAM: 6-DoF 2D-laser SLAM on an OctoMap 1.9.7-exact occupancy octree")
# The shared library's soname major (also in build.rs: liboctoslam.so.0).
set(OCTOSLAM_SOVERSION 0)

option(OCTOSLAM_CXX "Build the C++ facade (cargo feature cxx)" ON)
option(OCTOSLAM_LINK_STATIC "octoslam::octoslam is the static library" OFF)
option(OCTOSLAM_BUILD_TESTS "Build the C and C++ API tests (ctest; need liboctomap, PCL)" OFF)
option(OCTOSLAM_SANITIZE "Build the tests with ASan + UBSan" OFF)
option(OCTOSLAM_VALGRIND "Run the C tests once more under valgrind" OFF)
option(OCTOSLAM_TEST_PACKAGE "ctest also checks the installed package and its consumers" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug, Release, RelWithDebInfo, MinSizeRel" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/Cargo.cmake)
octoslam_cargo_build()

if(OCTOSLAM_CXX)
    find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

# What a consumer needs besides the library: the include dir, Eigen for the C++ facade and, for
# the static library, the native libraries of Rust's std and the facade (`cargo rustc -- --print
# native-static-libs`; the shared library records them itself as DT_NEEDED). In this project
# the include dir sits on the (non-imported) octoslam::octoslam, so that the tests compile
# octoslam's headers as user headers, with warnings; the installed package's targets carry it.
set(OCTOSLAM_NATIVE_LIBS stdc++ pthread dl m)
set_property(TARGET octoslam::static PROPERTY INTERFACE_LINK_LIBRARIES ${OCTOSLAM_NATIVE_LIBS})
add_library(octoslam INTERFACE)
target_include_directories(octoslam INTERFACE "${PROJECT_SOURCE_DIR}/include")
if(OCTOSLAM_CXX)
    target_link_libraries(octoslam INTERFACE Eigen3::Eigen)
endif()
if(OCTOSLAM_LINK_STATIC)
    target_link_libraries(octoslam INTERFACE octoslam::static)
else()
    target_link_libraries(octoslam INTERFACE octoslam::shared)
endif()
add_library(octoslam::octoslam ALIAS octoslam)

include(cmake/Package.cmake)

if(OCTOSLAM_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
