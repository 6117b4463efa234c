# A project that uses the installed remesh package: find_package(remesh), then link remesh::remesh.
cmake_minimum_required(VERSION 3.20)
project(remesh_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(remesh 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE remesh::remesh)
