# The repository explains itself (docs/conventions.md §12): no tracked file
# cites a document outside the repository or an issue-tracker number, and
# every citation of docs/NAME.md (and of its sections) resolves.  Fast (well
# under a second); needs only sh, grep, awk and, in a git checkout, git.
find_program(VTC_SH sh REQUIRED)
add_test(NAME docs/citations
         COMMAND ${VTC_SH} ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.sh ${PROJECT_SOURCE_DIR})
# the checker refuses a tree with one offence of each kind and accepts a clean one
add_test(NAME docs/citations_selftest
         COMMAND ${VTC_SH} ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.sh --selftest)
set_tests_properties(docs/citations docs/citations_selftest PROPERTIES LABELS "docs" TIMEOUT 60)
