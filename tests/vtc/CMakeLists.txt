# libvtc suites (Check).  check_vtc: fast unit tests (also under valgrind);
# seed_vtc: the physics evidence (seed paper, prototype, convergence), long
# runs labelled "physics", not run under valgrind (scripts/valgrind-tests
# takes only "unit" tests and programs named check_*).
function(vtc_check name label)
  add_executable(${name} ${name}.c)
  target_compile_options(${name} PRIVATE ${VTC_WARNINGS} -Wno-missing-prototypes)
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L
    VTC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/vtc)
  target_link_libraries(${name} PRIVATE vtc_static PkgConfig::CHECK m)
  add_test(NAME vtc_${name} COMMAND ${name})
  set_tests_properties(vtc_${name} PROPERTIES LABELS "${label};vtc" TIMEOUT 1800)
endfunction()

vtc_check(check_vtc unit)
vtc_check(seed_vtc physics)
# SUNDIALS integrators against Zhai (issue 5): heavy, "physics"; not named
# check_* so that scripts/valgrind-tests leaves it out
vtc_check(sun_vtc "physics;sundials")
# without SUNDIALS it returns 77: a CTest skip, not a pass
set_tests_properties(vtc_sun_vtc PROPERTIES SKIP_RETURN_CODE 77)
# ~5 min natively (287 s CPU, 211 s of it ARKODE DIRK): scripts/test runs
# it in the gcc stage only (the ASan stage excludes the label sundials; the
# SUNDIALS code runs under ASan through check_vtc's Jacobian test and the
# vtsim CLI cases)
