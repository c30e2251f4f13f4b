cmake_minimum_required(VERSION 3.16)
project(octoslam_cpp_eigen LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(octoslam 0.1 CONFIG REQUIRED)  # brings Eigen3::Eigen along
add_executable(cpp_eigen main.cpp)
target_link_libraries(cpp_eigen PRIVATE octoslam::octoslam)
