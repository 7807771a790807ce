# The whole tree follows .clang-format (check_format.sh; skipped, 77, without
# clang-format 14).  A planted misformatted file must be refused (selftest).
find_program(VTC_SH sh REQUIRED)
add_test(NAME format/clang-format
         COMMAND ${VTC_SH} ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format/clang-format PROPERTIES LABELS "format" SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME format/selftest
         COMMAND ${VTC_SH} ${CMAKE_CURRENT_SOURCE_DIR}/selftest.sh ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh
                 ${PROJECT_SOURCE_DIR}/.clang-format ${CMAKE_CURRENT_BINARY_DIR}/selftest)
set_tests_properties(format/selftest PROPERTIES LABELS "format" SKIP_RETURN_CODE 77 TIMEOUT 60)
