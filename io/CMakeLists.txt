# Module io: its sources are part of the single strata library.
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
target_sources(strata PRIVATE ${io_sources})
target_include_directories(strata PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(strata PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

# The strata command.
file(GLOB strata_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(strata_cli main.cpp ${strata_cli_sources})
target_include_directories(strata_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(strata_cli PROPERTIES OUTPUT_NAME strata)
target_link_libraries(strata_cli PRIVATE strata::strata strata_flags)
