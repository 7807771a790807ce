# libemd unit and ground-truth suites (Check), one executable per module.
function(emd_check name)
  add_executable(${name} ${name}.c ${ARGN})
  target_compile_options(${name} PRIVATE ${VTC_WARNINGS} -Wno-missing-prototypes)
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L _ISOC11_SOURCE)
  target_link_libraries(${name} PRIVATE PkgConfig::CHECK m)
  add_test(NAME emd_${name} COMMAND ${name})
  set_tests_properties(emd_${name} PROPERTIES LABELS "unit;emd" TIMEOUT 600)
endfunction()

# public API, linked against the shared library as a user would
emd_check(check_api)
target_link_libraries(check_api PRIVATE emd)
target_compile_definitions(check_api PRIVATE VTC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# ground truth of docs/emd-algorithms.md §5 through the public API
emd_check(check_truth)
target_link_libraries(check_truth PRIVATE emd)

# building blocks (extrema, spline, end conditions, EFM, segmentation):
# the templates (lib/emd/emd_inst.h) are instantiated inside the test so their
# static functions are reachable; nothing extra is exported from the library
# for tests
emd_check(check_blocks ${PROJECT_SOURCE_DIR}/lib/emd/emd_common.c
  ${PROJECT_SOURCE_DIR}/lib/emd/ens_common.c ${PROJECT_SOURCE_DIR}/lib/emd/hht_common.c)
target_include_directories(check_blocks PRIVATE ${PROJECT_SOURCE_DIR}/lib/emd
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)

# ensembles (EEMD, CEEMDAN) and their noise through the public API; reads
# the PyEMD golden files data/golden/emd/ens_pyemd_*.csv
emd_check(check_ens)
target_link_libraries(check_ens PRIVATE emd)
target_compile_definitions(check_ens PRIVATE VTC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# the golden files above against PyEMD itself (skipped, exit 77, when
# VTC_PYTHON has no numpy/PyEMD; -DVTC_PYTHON=<venv with emd-signal 1.10>)
if(VTC_PYTHON)
  add_test(NAME emd_ens_pyemd_live
           COMMAND ${VTC_PYTHON} ${PROJECT_SOURCE_DIR}/data/gen/ens_pyemd_golden.py --check)
  set_tests_properties(emd_ens_pyemd_live PROPERTIES LABELS "pyemd" SKIP_RETURN_CODE 77
                       TIMEOUT 600)
endif()

# the CEEMDAN noise-mode cache: the same bits for every cache budget
emd_check(check_ens_cache)
target_link_libraries(check_ens_cache PRIVATE emd)

# Hilbert spectral analysis (NHT + direct quadrature) and the IMF metrics
emd_check(check_hht)
target_link_libraries(check_hht PRIVATE emd)

# the compile-time sizes of include/emd/emd_static.h against the run-time
# functions (exact), static buffers of those sizes in use; lib/emd for
# emd_static_check.h (the header numbers, checked at compile time)
emd_check(check_static_sizes)
target_link_libraries(check_static_sizes PRIVATE emd)
target_include_directories(check_static_sizes PRIVATE ${PROJECT_SOURCE_DIR}/lib/emd)

# the lean workspace (EMD_F_LEAN) against the full one, bit for bit
emd_check(check_lean)
target_link_libraries(check_lean PRIVATE emd)

# the elementary functions of lib/emd/emd_math_tmpl.h (sqrt, log, sincos,
# atan2), instantiated in the test for float and double, against libm
emd_check(check_math)
target_include_directories(check_math PRIVATE ${PROJECT_SOURCE_DIR}/lib/emd)

# the generalized IMFs of emd_regroup_* (opts.regroup) through the public API
emd_check(check_regroup)
target_link_libraries(check_regroup PRIVATE emd)

# the host-only speed-ups keep every bit: fast_bits (hashes of EMD, lean,
# EEMD and CEEMDAN rows for many signals and presets, f32 and f64) linked
# against libemd as shipped (its AVX-512 twins on an AVX-512 machine, else
# its AVX2 twins on an AVX2 one), against libemd built with
# -DEMDI_AVX512_OFF (the AVX2 twins on either), against libemd built with
# -DEMDI_SIMD_OFF (the host code's baseline twins alone) and against libemd
# built with -DEMDI_HOST_FAST=0 (the firmware's small code) print the same
# lines
set(_emd_srcs ${PROJECT_SOURCE_DIR}/lib/emd/emd_common.c
  ${PROJECT_SOURCE_DIR}/lib/emd/ens_common.c ${PROJECT_SOURCE_DIR}/lib/emd/hht_common.c
  ${PROJECT_SOURCE_DIR}/lib/emd/emd_f32.c ${PROJECT_SOURCE_DIR}/lib/emd/emd_f64.c)
foreach(v small nosimd noavx512)
  add_library(emd_${v}_obj OBJECT ${_emd_srcs})
  target_include_directories(emd_${v}_obj PRIVATE ${PROJECT_SOURCE_DIR}/include
    ${PROJECT_BINARY_DIR}/include)
  target_compile_definitions(emd_${v}_obj PRIVATE EMD_BUILDING EMD_HAVE_F32 EMD_HAVE_F64)
  target_compile_options(emd_${v}_obj PRIVATE ${VTC_WARNINGS} ${EMD_EXTRA_WARNINGS}
    -ffreestanding -fno-math-errno)
endforeach()
target_compile_definitions(emd_small_obj PRIVATE EMDI_HOST_FAST=0)
target_compile_definitions(emd_nosimd_obj PRIVATE EMDI_SIMD_OFF)
target_compile_definitions(emd_noavx512_obj PRIVATE EMDI_AVX512_OFF)
foreach(v fast small nosimd noavx512)
  add_executable(fast_bits_${v} fast_bits.c)
  target_compile_options(fast_bits_${v} PRIVATE ${VTC_WARNINGS} -Wno-missing-prototypes)
  target_compile_definitions(fast_bits_${v} PRIVATE _POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
  target_include_directories(fast_bits_${v} PRIVATE ${PROJECT_SOURCE_DIR}/include
    ${PROJECT_BINARY_DIR}/include)
endforeach()
target_link_libraries(fast_bits_fast PRIVATE emd_static m)
target_sources(fast_bits_small PRIVATE $<TARGET_OBJECTS:emd_small_obj>)
target_link_libraries(fast_bits_small PRIVATE m)
target_sources(fast_bits_nosimd PRIVATE $<TARGET_OBJECTS:emd_nosimd_obj>)
target_link_libraries(fast_bits_nosimd PRIVATE m)
target_sources(fast_bits_noavx512 PRIVATE $<TARGET_OBJECTS:emd_noavx512_obj>)
target_link_libraries(fast_bits_noavx512 PRIVATE m)
add_test(NAME emd_fast_bits
  COMMAND sh -c "\"$1\" > \"$5\" && \"$2\" > \"$6\" && \"$3\" > \"$7\" && \"$4\" > \"$8\" && test $(wc -l < \"$5\") -ge 200 && cmp \"$5\" \"$6\" && cmp \"$5\" \"$7\" && cmp \"$5\" \"$8\""
          fast_bits $<TARGET_FILE:fast_bits_fast> $<TARGET_FILE:fast_bits_small>
          $<TARGET_FILE:fast_bits_nosimd> $<TARGET_FILE:fast_bits_noavx512>
          ${CMAKE_CURRENT_BINARY_DIR}/fast_bits_fast.txt
          ${CMAKE_CURRENT_BINARY_DIR}/fast_bits_small.txt
          ${CMAKE_CURRENT_BINARY_DIR}/fast_bits_nosimd.txt
          ${CMAKE_CURRENT_BINARY_DIR}/fast_bits_noavx512.txt)
set_tests_properties(emd_fast_bits PROPERTIES LABELS "unit;emd" TIMEOUT 120)
