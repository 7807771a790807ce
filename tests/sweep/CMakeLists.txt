# vtsweep's power-law fit (apps/vtsweep/fit.c) and the column-name
# vocabulary with its _km_h unit (apps/common/colname.c), compiled into
# the test (nothing is exported for it).
find_package(GSL REQUIRED)
add_executable(check_fit check_fit.c ${PROJECT_SOURCE_DIR}/apps/vtsweep/fit.c
  ${PROJECT_SOURCE_DIR}/apps/common/colname.c)
target_include_directories(check_fit PRIVATE ${PROJECT_SOURCE_DIR}/apps/vtsweep
  ${PROJECT_SOURCE_DIR}/apps/common)
target_compile_options(check_fit PRIVATE ${VTC_WARNINGS} -Wno-missing-prototypes)
target_compile_definitions(check_fit PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(check_fit PRIVATE PkgConfig::CHECK GSL::gsl m)
add_test(NAME sweep_check_fit COMMAND check_fit)
set_tests_properties(sweep_check_fit PROPERTIES LABELS "unit;sweep" TIMEOUT 300)
