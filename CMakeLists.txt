cmake_minimum_required(VERSION 3.21)
project(strata VERSION 0.1.0 LANGUAGES CXX)

# strata: reconstruction of solids from parallel cross-section contours
# (Boissonnat & Geiger 1992). No dependencies beyond the C++17 standard library.

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(STRATA_WERROR "Treat compiler warnings as errors" OFF)
option(STRATA_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# Tests, benchmarks and fuzzers are on when strata is the top-level project, off when it
# is pulled into another project as a subdirectory (add_subdirectory, or fetched).
option(STRATA_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(STRATA_BUILD_BENCH "Build strata-bench" ${PROJECT_IS_TOP_LEVEL})
option(STRATA_BUILD_FUZZ "Build the fuzz targets (libFuzzer when the compiler is Clang)" ${PROJECT_IS_TOP_LEVEL})

include(cmake/StrataFlags.cmake)

# One library, strata::strata, assembled from the modules (geom -> delaunay2d -> slab3d -> io).
add_library(strata)
add_library(strata::strata ALIAS strata)
target_link_libraries(strata PRIVATE $<BUILD_INTERFACE:strata_flags>)
find_package(Threads REQUIRED)
target_link_libraries(strata PUBLIC Threads::Threads)
set_target_properties(strata PROPERTIES VERSION ${PROJECT_VERSION} POSITION_INDEPENDENT_CODE ON)
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/strata/version.h @ONLY)
target_include_directories(strata PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
                                         $<INSTALL_INTERFACE:include>)

add_subdirectory(geom)
add_subdirectory(delaunay2d)
add_subdirectory(slab3d)
add_subdirectory(io)

add_subdirectory(bench)  # phantoms always (tests use them); strata-bench if STRATA_BUILD_BENCH
if(STRATA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STRATA_BUILD_FUZZ AND STRATA_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

# ---- Installation and the CMake package (consumers link strata::strata) ---------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS strata EXPORT strataTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS strata_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(module geom delaunay2d slab3d io)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${module}/include)
    install(DIRECTORY ${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/strata/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/strata)
install(EXPORT strataTargets NAMESPACE strata:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strata)
configure_package_config_file(cmake/strataConfig.cmake.in
  ${PROJECT_BINARY_DIR}/strataConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strata)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/strataConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/strataConfig.cmake ${PROJECT_BINARY_DIR}/strataConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strata)
