# A tiny project that uses an installed sdomain through find_package.
cmake_minimum_required(VERSION 3.18)
project(sdomain_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(sdomain REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE sdomain::engine)
