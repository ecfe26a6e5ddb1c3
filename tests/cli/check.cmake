# Tests of `strata check`: exit status and output. Included by tests/CMakeLists.txt to
# register the tests; each test runs this same file in script mode (cmake -P) to run the
# command and compare its exit status and output.
if(CMAKE_SCRIPT_MODE_FILE)
  string(REPLACE "|" ";" args "${ARGS}")
  execute_process(COMMAND "${CLI}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT "${rc}" STREQUAL "${EXPECT_CODE}")
    message(FATAL_ERROR "exit status ${rc}, expected ${EXPECT_CODE}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  if(DEFINED STDOUT_REGEX AND NOT out MATCHES "${STDOUT_REGEX}")
    message(FATAL_ERROR "stdout does not match '${STDOUT_REGEX}':\n${out}")
  endif()
  if(DEFINED STDERR_REGEX AND NOT err MATCHES "${STDERR_REGEX}")
    message(FATAL_ERROR "stderr does not match '${STDERR_REGEX}':\n${err}")
  endif()
  return()
endif()

set(strata_check_script ${CMAKE_CURRENT_LIST_FILE})
set(strata_meshes ${CMAKE_CURRENT_SOURCE_DIR}/data/meshes)
set(strata_golden ${CMAKE_CURRENT_SOURCE_DIR}/data/golden)

# strata_check_cli_test(NAME CODE ARGS args... [STDOUT regex] [STDERR regex])
function(strata_check_cli_test name code)
  cmake_parse_arguments(PARSE_ARGV 2 T "" "STDOUT;STDERR" "ARGS")
  string(REPLACE ";" "|" joined "${T_ARGS}")
  set(defs -DCLI=$<TARGET_FILE:strata_cli> "-DARGS=${joined}" -DEXPECT_CODE=${code})
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DSTDOUT_REGEX=${T_STDOUT}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DSTDERR_REGEX=${T_STDERR}")
  endif()
  add_test(NAME cli_check_${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${strata_check_script})
endfunction()

strata_check_cli_test(cube_passes 0 ARGS check ${strata_meshes}/cube.obj
  STDOUT "\"closed\": true,.*\"genus\": 0,.*\"passed\": true")
strata_check_cli_test(open_cube_fails 2 ARGS check ${strata_meshes}/cube_open.obj
  STDOUT "\"closed\": false,.*\"boundary_edges\": 3,.*\"passed\": false")
strata_check_cli_test(flipped_triangle_fails 2 ARGS check ${strata_meshes}/cube_flipped.obj
  STDOUT "\"oriented\": false,.*\"misoriented_edges\": 3,")
strata_check_cli_test(inside_out_fails 2 ARGS check ${strata_meshes}/cube_inside_out.obj
  STDOUT "\"outward\": false,.*\"volume\": -1,")
strata_check_cli_test(golden_stl_passes 0 ARGS check ${strata_golden}/tetra.stl STDOUT "\"passed\": true")
strata_check_cli_test(golden_ply_passes 0 ARGS check ${strata_golden}/tetra.ply STDOUT "\"passed\": true")
strata_check_cli_test(golden_ascii_ply_passes 0 ARGS check ${strata_golden}/tetra_ascii.ply
  STDOUT "\"volume\": 0.0833333333333333[0-9]*,")
strata_check_cli_test(golden_off_passes 0 ARGS check ${strata_golden}/tetra.off STDOUT "\"passed\": true")
strata_check_cli_test(bad_index 2 ARGS check ${strata_meshes}/bad_index.obj
  STDERR "bad_index.obj: line 4: vertex index 7 but the file defines 3 vertices")
strata_check_cli_test(missing_file 2 ARGS check ${strata_meshes}/no_such_mesh.obj
  STDERR "no_such_mesh.obj: cannot open file")
strata_check_cli_test(unknown_format 2 ARGS check ${strata_meshes}/cube.xyz STDERR "unknown surface format")
# --contours: slice consistency of the unit cube against small stacks (tests/data/slices).
set(strata_slices ${CMAKE_CURRENT_SOURCE_DIR}/data/slices)
strata_check_cli_test(slices_cube_consistent 0 ARGS check ${strata_meshes}/cube.obj --contours ${strata_slices}/cube.cnt
  STDOUT "\"slice_consistent\": true,.*\"boundary_edges\": 4,.*\"passed\": true")
strata_check_cli_test(slices_mid_plane_crossed 2
  ARGS check ${strata_meshes}/cube.obj --contours ${strata_slices}/cube_mid_plane.cnt
  STDOUT "\"slice_consistent\": false,.*\"problem\": \"crossing_triangle\",.*\"passed\": false"
  STDERR "section 1 \\(z=0.5\\): triangle [0-9]+ crosses the plane")
strata_check_cli_test(slices_one_ulp 2 ARGS check ${strata_meshes}/cube.obj --contours ${strata_slices}/cube_one_ulp.cnt
  STDOUT "\"problem\": \"missing_contour_vertex\",.*\"contour\": 0,.*\"vertex\": 1,"
  STDERR "section 0 \\(z=0\\): contour 0, vertex 1 \\(1.0000000000000002, 0\\) is not a mesh vertex")
strata_check_cli_test(slices_extra_section 2
  ARGS check ${strata_meshes}/cube.obj --contours ${strata_slices}/cube_extra_section.cnt
  STDERR "section 2 \\(z=2\\): no mesh vertex lies on this plane")
strata_check_cli_test(slices_hole_missing 2
  ARGS check ${strata_meshes}/cube.obj --contours ${strata_slices}/cube_with_hole.cnt
  STDOUT "\"problem\": \"missing_contour_vertex\"" STDERR "contour 1, vertex 0 \\(0.25, 0.25\\)")
strata_check_cli_test(slices_top_not_in_stack 2
  ARGS check ${strata_meshes}/cube.obj --contours ${strata_slices}/cube_no_top.cnt
  STDOUT "\"problem\": \"extra_boundary\"" STDERR "section 1 \\(z=1\\): the slice boundary edge")
strata_check_cli_test(slices_inside_out 2
  ARGS check ${strata_meshes}/cube_inside_out.obj --contours ${strata_slices}/cube.cnt
  STDERR "contour 0, segment 0 [^:]*: the slice boundary stops at \\(0, 0\\)")
strata_check_cli_test(slices_open_mesh 2 ARGS check ${strata_meshes}/cube_open.obj --contours ${strata_slices}/cube.cnt
  STDOUT "\"mesh_problem\": \"not_closed\"" STDERR "the mesh is not closed: edge")
strata_check_cli_test(slices_missing_cnt 2 ARGS check ${strata_meshes}/cube.obj --contours ${strata_slices}/nothing.cnt
  STDERR "nothing.cnt")
strata_check_cli_test(slices_bad_cnt 2
  ARGS check ${strata_meshes}/cube.obj --contours ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/contours_cross.cnt
  STDERR "contours_cross.cnt:[0-9]+: section")
strata_check_cli_test(slices_no_file 2 ARGS check ${strata_meshes}/cube.obj --contours STDERR "--contours needs a file")
strata_check_cli_test(slices_null_without_contours 0 ARGS check ${strata_meshes}/cube.obj
  STDOUT "\"slice_consistent\": null,")
strata_check_cli_test(help 0 ARGS check --help STDOUT "usage: strata check MESH")
strata_check_cli_test(no_mesh 2 ARGS check STDERR "no mesh given")
strata_check_cli_test(two_meshes 2 ARGS check a.obj b.obj STDERR "more than one mesh")
strata_check_cli_test(unknown_option 2 ARGS check --frobnicate STDERR "unknown option")
strata_check_cli_test(listed_in_help 0 ARGS --help STDOUT "check +check a surface mesh")
