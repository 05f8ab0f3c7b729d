# A tiny application that consumes the installed package.
cmake_minimum_required(VERSION 3.18)
project(symmetry_detection_consumer LANGUAGES CXX)
find_package(CGAL_Symmetry_detection 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL::Symmetry_detection)
