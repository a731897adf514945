# A user's project: finds the installed nanfsmc and builds a controller with it.
cmake_minimum_required(VERSION 3.16)
project(nanfsmc_consumer LANGUAGES CXX)
find_package(nanfsmc 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE nanfsmc::nanfsmc)
