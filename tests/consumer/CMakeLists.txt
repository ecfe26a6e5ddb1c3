# A project outside strata that uses it as an embedding application would. CI builds it
# twice: against the installed package (find_package, with CMAKE_PREFIX_PATH), and with
# the source tree added directly (-DSTRATA_SOURCE_DIR=..., as add_subdirectory does, and
# CMake's content fetching after it).
cmake_minimum_required(VERSION 3.21)
project(strata_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
if(STRATA_SOURCE_DIR)
  add_subdirectory(${STRATA_SOURCE_DIR} strata)
else()
  find_package(strata 0.1 REQUIRED)  # strata's own installed package: the thing under test
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE strata::strata)
