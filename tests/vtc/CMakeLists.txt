# libvtc suites (Check).  check_vtc: fast unit tests (also under valgrind);
# seed_vtc: the physics evidence (seed paper, prototype, convergence), long
# runs labelled "physics", not run under valgrind (scripts/valgrind-tests
# takes only "unit" tests and programs named check_*).
function(vtc_check_program name)
  add_executable(${name} ${name}.c)
  target_compile_options(${name} PRIVATE ${VTC_WARNINGS} -Wno-missing-prototypes)
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L
    VTC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/vtc)
  target_link_libraries(${name} PRIVATE vtc_static PkgConfig::CHECK m)
endfunction()
function(vtc_check name label)
  vtc_check_program(${name})
  add_test(NAME vtc_${name} COMMAND ${name})
  set_tests_properties(vtc_${name} PROPERTIES LABELS "${label};vtc" TIMEOUT 1800)
endfunction()

vtc_check(check_vtc unit)
# the per-step loops' fast paths (split support loop, AVX2 copies) against
# their references, bit for bit (~0.3 s, 6 s under valgrind)
vtc_check(check_kern unit)
# its case "sundials" (the SUNDIALS Jacobian against finite differences) as a
# test of its own: skipped (77), not passed, without SUNDIALS; no label
# sundials, so that the ASan stage runs it
add_test(NAME vtc_check_vtc_sundials COMMAND check_vtc sundials)
set_tests_properties(vtc_check_vtc_sundials PROPERTIES LABELS "unit;vtc" TIMEOUT 600
                     SKIP_RETURN_CODE 77)
# the contact Jacobian (plain CSC, no SUNDIALS needed) against central
# differences of vtc_model_force and of the right-hand side
vtc_check(check_contact unit)
# random profiles from PSDs: the spectra, the band variance, 20 km samples
# (variance, Welch PSD, no repetition), seeds, windows, rms (~1 s)
vtc_check(check_psd unit)
# the same source's case over seeds (the ensemble autocorrelation of TB/T 3352
# over 12 seeds of 20 km: no revival at the lag of the line spacing; ~1.5 s),
# built as psd_seeds, a name that scripts/valgrind-tests leaves out
add_executable(psd_seeds check_psd.c)
target_compile_options(psd_seeds PRIVATE ${VTC_WARNINGS} -Wno-missing-prototypes)
target_compile_definitions(psd_seeds PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(psd_seeds PRIVATE vtc_static PkgConfig::CHECK m)
add_test(NAME vtc_psd_seeds COMMAND psd_seeds seeds)
set_tests_properties(vtc_psd_seeds PROPERTIES LABELS "physics;vtc" TIMEOUT 600)
# wheel flats: shapes, errors, walking speed, impact, causality (docs/vtc-model.md §10.5)
vtc_check(check_flat unit)
# support defects: deflection over a hanging sleeper, force change, errors (docs/vtc-model.md §10.6)
vtc_check(check_support unit)
# the SUNDIALS Jacobian with support defects against finite differences
# (case jacobian, ~0.3 s), and CVODE vs Zhai over a hanging sleeper and a flat
# (case physics, ~2 s: run by the same source built as sun_support_jac, a
# name that scripts/valgrind-tests leaves out); skipped (77) without SUNDIALS
vtc_check_program(check_support_jac)
add_test(NAME vtc_check_support_jac COMMAND check_support_jac jacobian)
set_tests_properties(vtc_check_support_jac PROPERTIES LABELS "unit;vtc" TIMEOUT 600
                     SKIP_RETURN_CODE 77)
add_executable(sun_support_jac check_support_jac.c)
target_compile_options(sun_support_jac PRIVATE ${VTC_WARNINGS} -Wno-missing-prototypes)
target_compile_definitions(sun_support_jac PRIVATE _POSIX_C_SOURCE=200809L)
target_include_directories(sun_support_jac PRIVATE ${PROJECT_SOURCE_DIR}/lib/vtc)
target_link_libraries(sun_support_jac PRIVATE vtc_static PkgConfig::CHECK m)
add_test(NAME vtc_check_support_jac_physics COMMAND sun_support_jac physics)
set_tests_properties(vtc_check_support_jac_physics PROPERTIES LABELS "physics;sundials;vtc"
                     TIMEOUT 1800 SKIP_RETURN_CODE 77)
# rail elements (Euler, Timoshenko) against closed forms: beam frequencies,
# the pinned-pinned mode of the track model, the pitch stiffness of the
# longitudinal elements (docs/vtc-model.md §3.4, §3.5; ~0.2 s)
vtc_check(check_rail unit)
# its case "sundials" (Jacobian vs finite differences and CVODE vs Zhai on the
# Timoshenko rail) as a test of its own, skipped (77) without SUNDIALS
add_test(NAME vtc_check_rail_sundials COMMAND check_rail sundials)
set_tests_properties(vtc_check_rail_sundials PROPERTIES LABELS "unit;vtc" TIMEOUT 600
                     SKIP_RETURN_CODE 77)
# moving loads and impacts against closed forms: the Winkler beam under
# moving loads, the P2 force at a dipped joint (Jenkins), the simply
# supported beam under moving loads (Fryba) (docs/vtc-model.md §12, V12,
# V23, V24; ~0.3 s natively, ~10 s under valgrind)
vtc_check(check_closed unit)
# the track's point and transfer receptance from the model's M, C, K against an
# independent FE written in the test, and the pinned-pinned peak (docs/vtc-model.md
# §12, V26; ~0.2 s natively, ~7 s under valgrind)
vtc_check(check_receptance unit)
# label seed as for tests/seed: natively only (scripts/test's ASan stage
# leaves the labels seed and sundials out but in its long mode)
vtc_check(seed_vtc "physics;seed")
# SUNDIALS integrators against Zhai: heavy, "physics"; not named
# check_* so that scripts/valgrind-tests leaves it out
vtc_check_program(sun_vtc)
# without SUNDIALS each part returns 77: a CTest skip, not a pass.  One CTest
# test per method (and per case for ARKODE DIRK, the slowest) so that the
# parts run side by side: sun_vtc METHOD [CASE] runs one part; "general" the
# error paths and the counters; no argument, everything.
foreach(part general cvode-bdf arkode-erk "arkode-dirk single" "arkode-dirk bi" "arkode-dirk dip")
  string(REPLACE " " "/" _name "${part}")
  separate_arguments(_args UNIX_COMMAND "${part}")
  add_test(NAME vtc_sun_vtc/${_name} COMMAND sun_vtc ${_args})
  set_tests_properties(vtc_sun_vtc/${_name} PROPERTIES LABELS "physics;sundials;vtc"
                       TIMEOUT 1800 SKIP_RETURN_CODE 77)
endforeach()
# ~5 min of CPU natively in all (287 s measured once under load, 211 s of it
# ARKODE DIRK): scripts/test runs it in the gcc stage only (the ASan stage
# excludes the label sundials; the SUNDIALS code runs under ASan through
# vtc_check_vtc_sundials and the vtsim CLI cases)

# lib/vtc's include and call graphs (nm on the objects of vtc_static):
# no cycle, every edge down the layer table kept in the script; and the
# script's own self-test on synthetic input with planted cycles and edges
# up the layers (not "unit": a shell script, not for valgrind)
add_test(NAME vtc_check_layers
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR}/lib/vtc
          $<TARGET_FILE:vtc_static>)
add_test(NAME vtc_check_layers_selftest
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh --self-test)
set_tests_properties(vtc_check_layers vtc_check_layers_selftest PROPERTIES
  LABELS "layers;vtc" TIMEOUT 120)
if(CMAKE_NM)
  set_tests_properties(vtc_check_layers PROPERTIES ENVIRONMENT "NM=${CMAKE_NM}")
endif()
