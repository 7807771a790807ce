# The seed study end to end (scripts/seed-study): runs the
# reproduction into a scratch folder and checks its claims (check_study.sh;
# skipped, 77, without xmllint for the figures).
# Labels: physics (several minutes), seed.
find_program(VTC_BASH bash REQUIRED)
add_test(NAME seed/study
         COMMAND ${VTC_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_study.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/study)
set_tests_properties(seed/study PROPERTIES LABELS "physics;seed" TIMEOUT 1500
                     SKIP_RETURN_CODE 77)

# scripts/flat-impact at one speed (check_flat_impact.sh, about 0.5 s;
# skipped, 77, without xmllint for the figure).
find_program(VTC_SH sh REQUIRED)
add_test(NAME seed/flat_impact
         COMMAND ${VTC_SH} ${CMAKE_CURRENT_SOURCE_DIR}/check_flat_impact.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/flat_impact)
set_tests_properties(seed/flat_impact PROPERTIES LABELS "physics;seed" TIMEOUT 60
                     SKIP_RETURN_CODE 77)
