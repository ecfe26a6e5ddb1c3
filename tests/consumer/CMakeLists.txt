# A project outside strata that uses the installed package, as an embedding application
# would: CI installs strata to a prefix and builds this against it.
cmake_minimum_required(VERSION 3.20)
project(strata_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(strata 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE strata::strata)
