# A tiny downstream project: proves find_package(slidebeam CONFIG) works after install.
cmake_minimum_required(VERSION 3.20)
project(slidebeam_consumer LANGUAGES CXX)
find_package(slidebeam 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE slidebeam::slidebeam)
