# CLI golden tests, zstd style (docs/conventions.md §12): one CTest test per case
# tests/cli/<app>/<case>.sh.  EXEC_PREFIX in the environment wraps every
# program (e.g. EXEC_PREFIX='valgrind -q --error-exitcode=125 --leak-check=full').
# Re-bless expectations: tests/cli/run.sh --set-exact-output --bin-dir <build>/apps \
#   --data-dir data tests/cli/iemd/<case>.sh
find_program(VTC_SH sh REQUIRED)

foreach(app iemd vtsim vtsweep vtplot)
  file(GLOB cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/*.sh)
  foreach(case_file ${cases})
    get_filename_component(case ${case_file} NAME_WE)
    add_test(NAME cli/${app}/${case}
      COMMAND ${VTC_SH} ${CMAKE_CURRENT_SOURCE_DIR}/run.sh
              --bin-dir $<TARGET_FILE_DIR:${app}>
              --data-dir ${PROJECT_SOURCE_DIR}/data
              ${case_file})
    set_tests_properties(cli/${app}/${case} PROPERTIES LABELS "cli;${app}" TIMEOUT 300
                         SKIP_RETURN_CODE 77)
    if(VTC_SANITIZE)
      set_property(TEST cli/${app}/${case} APPEND PROPERTY ENVIRONMENT VTC_SANITIZED=1)
    endif()
  endforeach()
endforeach()
