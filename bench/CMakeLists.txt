# Phantom generators: a small library used by strata-bench, the tests and examples/.
file(GLOB strata_phantom_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/phantoms/*.cpp)
add_library(strata_phantoms STATIC ${strata_phantom_sources} ${CMAKE_CURRENT_SOURCE_DIR}/phantoms/phantoms.hpp)
set_target_properties(strata_phantoms PROPERTIES LINKER_LANGUAGE CXX)
target_include_directories(strata_phantoms PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_phantoms PUBLIC strata::strata PRIVATE strata_flags)

if(NOT STRATA_BUILD_BENCH)
  return()
endif()

# strata-bench: one subcommand per bench_*.cpp, each registering itself (bench.hpp).
file(GLOB strata_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(strata_bench main.cpp ${strata_bench_sources})
set_target_properties(strata_bench PROPERTIES OUTPUT_NAME strata-bench)
target_link_libraries(strata_bench PRIVATE strata::strata strata_phantoms strata_flags)
target_include_directories(strata_bench PRIVATE ${PROJECT_SOURCE_DIR}/geom/src
  ${PROJECT_SOURCE_DIR}/delaunay2d/src ${PROJECT_SOURCE_DIR}/slab3d/src ${PROJECT_SOURCE_DIR}/io/src)
