# Fuzz targets (docs/fuzzing.md).  Each target is one file with
# LLVMFuzzerTestOneInput(); in every build it is linked with driver.c (a
# plain main that replays files and directories) as fuzz_NAME_replay, and
# the test fuzz/NAME replays its corpus (corpus/NAME): label fuzz, and unit
# so that scripts/valgrind-tests runs it under memcheck too.  With
# VTC_FUZZ=ON (cmake/fuzz.cmake, clang) it is also linked with libFuzzer as
# fuzz_NAME, which tests/fuzz/run.sh runs.
set(_fuzz_targets csv params irreg profile emd vtc)

add_library(fuzzcommon STATIC fuzz_common.c fuzz_spec.c)
target_compile_options(fuzzcommon PRIVATE ${VTC_WARNINGS})
target_link_libraries(fuzzcommon PUBLIC appvtc appcore vtc)
target_include_directories(fuzzcommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

foreach(t ${_fuzz_targets})
  set(_libs fuzzcommon appvtc appcore vtc)
  if(t STREQUAL "emd")
    set(_libs fuzzcommon emd m)
  endif()
  add_executable(fuzz_${t}_replay fuzz_${t}.c driver.c)
  target_compile_options(fuzz_${t}_replay PRIVATE ${VTC_WARNINGS})
  target_link_libraries(fuzz_${t}_replay PRIVATE ${_libs})
  add_test(NAME fuzz/${t}
           COMMAND fuzz_${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(fuzz/${t} PROPERTIES LABELS "fuzz;unit" TIMEOUT 300)
  if(VTC_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.c)
    target_compile_options(fuzz_${t} PRIVATE ${VTC_WARNINGS})
    target_link_libraries(fuzz_${t} PRIVATE ${_libs})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
