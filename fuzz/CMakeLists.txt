# Fuzz targets: fuzz/fuzz_*.cpp each define LLVMFuzzerTestOneInput. With Clang they are
# built as libFuzzer binaries (fuzz_NAME); with every compiler they are also built as a
# replay executable (replay_NAME) registered with CTest, which runs fuzz/corpus/NAME/*.
#
# libFuzzer only sees the code compiled with coverage instrumentation. The fuzz_NAME
# sources get it from -fsanitize=fuzzer; the library and the test support (brute forces,
# exact evaluator) get it only with STRATA_FUZZ_COVERAGE (Clang + STRATA_SANITIZE, whose
# runtime supplies the coverage callbacks for the executables that do not link libFuzzer).
# Without it the fuzzers mutate blind: they see only the fuzz file and inlined headers.
option(STRATA_FUZZ_COVERAGE "Clang + STRATA_SANITIZE: coverage-instrument the library for the fuzzers" OFF)
if(STRATA_FUZZ_COVERAGE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND STRATA_SANITIZE)
  foreach(lib strata strata_test_support)
    target_compile_options(${lib} PRIVATE -fsanitize-coverage=inline-8bit-counters,pc-table,trace-cmp)
  endforeach()
elseif(STRATA_FUZZ_COVERAGE)
  message(WARNING "STRATA_FUZZ_COVERAGE needs Clang and STRATA_SANITIZE=ON; ignored")
endif()
file(GLOB strata_fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${strata_fuzz_sources})
  get_filename_component(target ${source} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" name ${target})
  add_executable(replay_${name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
  target_link_libraries(replay_${name} PRIVATE strata::strata strata_test_support strata_flags)
  target_include_directories(replay_${name} PRIVATE ${PROJECT_SOURCE_DIR}/geom/src
    ${PROJECT_SOURCE_DIR}/delaunay2d/src ${PROJECT_SOURCE_DIR}/slab3d/src ${PROJECT_SOURCE_DIR}/io/src)
  add_test(NAME replay_${name} COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(name STREQUAL "reconstruct")
    # Inputs where the manifold repair still leaves a defect (issue 4): they must not
    # crash, and the defect must be reported by the statistics (never silent).
    add_test(NAME replay_reconstruct_open
             COMMAND replay_${name} ${PROJECT_SOURCE_DIR}/tests/data/regress/reconstruct_open)
    set_tests_properties(replay_reconstruct_open PROPERTIES ENVIRONMENT STRATA_FUZZ_REPORTED_OK=1)
  endif()
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(fuzz_${name} ${source})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${name} PRIVATE strata::strata strata_test_support strata_flags)
    target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/geom/src
      ${PROJECT_SOURCE_DIR}/delaunay2d/src ${PROJECT_SOURCE_DIR}/slab3d/src ${PROJECT_SOURCE_DIR}/io/src)
  endif()
endforeach()
