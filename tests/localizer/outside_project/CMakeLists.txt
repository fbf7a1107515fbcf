# A tiny outside project built against an installed spanbench (tests/localizer/install_test.cmake).
cmake_minimum_required(VERSION 3.22)
project(spanbench_consumer LANGUAGES CXX)
find_package(spanbench 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE spanbench::localizer)
