# `strata info` at the shell level: the text summary of a known file, and the help.
# (Exit statuses and exact error messages are checked by tests/test_cnt_bad.cpp.)
add_test(NAME cli_cnt_info_text
         COMMAND strata_cli info ${CMAKE_CURRENT_SOURCE_DIR}/data/cnt/nested.cnt)
set_tests_properties(cli_cnt_info_text PROPERTIES PASS_REGULAR_EXPRESSION
  "sections   3\ncontours   6 \\(outer 3, holes 2, islands 1; nesting depth up to 3\\)\npoints     23\nz range    0 \\.\\. 5\nspacing    mean 2\\.5 \\(min 2\\.5, max 2\\.5\\)\nbounds     x 0 \\.\\. 210, y 0 \\.\\. 100\nwarnings   0\n")
add_test(NAME cli_cnt_info_help COMMAND strata_cli info --help)
set_tests_properties(cli_cnt_info_help PROPERTIES PASS_REGULAR_EXPRESSION "^usage: strata info IN\\.cnt \\[--json\\]")
add_test(NAME cli_cnt_info_warns_on_repeats
         COMMAND strata_cli info ${CMAKE_CURRENT_SOURCE_DIR}/data/cnt/repeated_vertices.cnt)
set_tests_properties(cli_cnt_info_warns_on_repeats PROPERTIES PASS_REGULAR_EXPRESSION
  "warning: .*repeated_vertices\\.cnt:5: section 0, contour 0: vertex \\(0, 0\\) repeats the vertex before it; removed")

# A structure with contours on one plane only: reconstructed (an empty surface) with a
# warning that says why, not a cryptic failed check.
add_test(NAME cli_reconstruct_single_plane_warns
         COMMAND strata_cli reconstruct ${CMAKE_CURRENT_SOURCE_DIR}/data/rtstruct/rtutils_rt.dcm
                 -o ${CMAKE_CURRENT_BINARY_DIR}/single_plane_out)
set_tests_properties(cli_reconstruct_single_plane_warns PROPERTIES PASS_REGULAR_EXPRESSION
  "warning: ROI-1: contours on a single plane bound no solid"
  FAIL_REGULAR_EXPRESSION "fails a check")

# --min-area sets the area below which RT contours are dropped (default 0.1 mm^2).
add_test(NAME cli_reconstruct_min_area
         COMMAND strata_cli reconstruct ${CMAKE_CURRENT_SOURCE_DIR}/data/rtstruct/dicompyler_rtss.dcm
                 --roi "Lt Lung" --min-area 0.01 -o ${CMAKE_CURRENT_BINARY_DIR}/min_area_out)
set_tests_properties(cli_reconstruct_min_area PROPERTIES
  PASS_REGULAR_EXPRESSION "contour 12 \\(item at byte [0-9]+\\) of area 0\\.0018 mm\\^2 is below 0\\.01 mm\\^2; dropped"
  FAIL_REGULAR_EXPRESSION "of area 0\\.0104 mm")
add_test(NAME cli_reconstruct_min_area_bad
         COMMAND strata_cli reconstruct x.dcm -o out --min-area -1)
set_tests_properties(cli_reconstruct_min_area_bad PROPERTIES WILL_FAIL TRUE)
