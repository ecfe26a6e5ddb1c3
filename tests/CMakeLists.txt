# Every tests/test_*.cpp is one test executable, registered with CTest under its name;
# test_*_slow.cpp get the label "slow" (the sanitizer job of .ci/run skips them).
# Shared helpers (oracles, generators, the harness) live in tests/support/.
file(GLOB strata_test_support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(strata_test_support STATIC ${strata_test_support_sources}
            ${CMAKE_CURRENT_SOURCE_DIR}/support/check.hpp)
set_target_properties(strata_test_support PROPERTIES LINKER_LANGUAGE CXX)
target_include_directories(strata_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(strata_test_support PUBLIC strata::strata strata_phantoms PRIVATE strata_flags)
target_compile_definitions(strata_test_support PUBLIC
  STRATA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRATA_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  STRATA_CLI_PATH="$<TARGET_FILE:strata_cli>")

file(GLOB strata_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${strata_test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE strata_test_support strata_flags)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/geom/src
    ${PROJECT_SOURCE_DIR}/delaunay2d/src ${PROJECT_SOURCE_DIR}/slab3d/src ${PROJECT_SOURCE_DIR}/io/src)
  add_dependencies(${name} strata_cli)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
  if(name MATCHES "_slow$")
    set_tests_properties(${name} PROPERTIES LABELS slow)
  endif()
endforeach()

# Shell-level tests of the command (exit codes, messages) live in tests/cli/*.cmake.
file(GLOB strata_cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cmake)
foreach(script ${strata_cli_tests})
  include(${script})
endforeach()

# The C API, from C.
enable_language(C)
add_executable(test_c_api ${CMAKE_CURRENT_SOURCE_DIR}/c_api/test_c_api.c)
target_link_libraries(test_c_api PRIVATE strata::strata)
set_target_properties(test_c_api PROPERTIES LINKER_LANGUAGE CXX C_STANDARD 99)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(test_c_api PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${STRATA_WERROR}>:-Werror>)
  if(STRATA_SANITIZE)
    target_compile_options(test_c_api PRIVATE -fsanitize=address,undefined)
    target_link_options(test_c_api PRIVATE -fsanitize=address,undefined)
  endif()
endif()
add_test(NAME test_c_api COMMAND test_c_api)
