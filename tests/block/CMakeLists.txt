# Block processing of streams (libemd emd_block_*, iemd --block).
#   emd_check_block   the API's contract (Check): exactness for one block,
#                     reconstruction, push/move invariance, locality, errors
#   block/stitch      the stitching error of iemd --block against the whole
#                     decomposition on the seed's records and white noise
#                     (check_stitch.sh, with stitch_error.c); also writes the
#                     table of docs/libemd.md section 11
add_executable(check_block check_block.c)
target_compile_options(check_block PRIVATE ${VTC_WARNINGS} -Wno-missing-prototypes)
target_compile_definitions(check_block PRIVATE _POSIX_C_SOURCE=200809L _ISOC11_SOURCE)
target_link_libraries(check_block PRIVATE emd PkgConfig::CHECK m)
add_test(NAME emd_check_block COMMAND check_block)
set_tests_properties(emd_check_block PROPERTIES LABELS "unit;emd" TIMEOUT 600)

add_executable(stitch_error stitch_error.c)
target_compile_options(stitch_error PRIVATE ${VTC_WARNINGS} -Wno-missing-prototypes)
target_compile_definitions(stitch_error PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(stitch_error PRIVATE emd m)
find_program(VTC_BASH bash REQUIRED)
add_test(NAME block/stitch
         COMMAND ${VTC_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_stitch.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE_DIR:vtsim> $<TARGET_FILE:stitch_error>
                 ${CMAKE_CURRENT_BINARY_DIR}/stitch)
set_tests_properties(block/stitch PROPERTIES LABELS "physics;block" TIMEOUT 900)
