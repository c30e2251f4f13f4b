# octoslam with a native octomap::OcTree (include/octoslam/octomap.hpp): the consumer links
# liboctomap itself. Two programs: cpp_octomap (octoslam map -> octomap::OcTree -> .bt) and
# octomap_reference (the same scan inserted by liboctomap, for comparison).
cmake_minimum_required(VERSION 3.16)
project(octoslam_cpp_octomap LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(octoslam 0.1 CONFIG REQUIRED)
find_package(octomap REQUIRED)

add_executable(cpp_octomap main.cpp)
target_include_directories(cpp_octomap SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(cpp_octomap PRIVATE octoslam::octoslam ${OCTOMAP_LIBRARIES})

add_executable(octomap_reference reference.cpp)
target_include_directories(octomap_reference SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(octomap_reference PRIVATE ${OCTOMAP_LIBRARIES})
