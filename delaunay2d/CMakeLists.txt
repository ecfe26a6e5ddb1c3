# Module delaunay2d: its sources are part of the single strata library.
file(GLOB delaunay2d_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
target_sources(strata PRIVATE ${delaunay2d_sources})
target_include_directories(strata PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(strata PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
