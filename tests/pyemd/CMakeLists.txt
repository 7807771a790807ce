# PyEMD compatibility: libemd's EMD_PRESET_PYEMD against PyEMD 1.10
# EMD(FIXE=10), IMFs equal to <= 1e-10 absolute (data/golden/emd/pyemd_*.meta).
#
# pyemd_<case>         against PyEMD run live; skipped (77) when VTC_PYTHON
#                      cannot `import numpy, PyEMD`.
# pyemd_<case>_golden  against the golden file (plain python3, no numpy).
#
# Configure with -DVTC_PYTHON=<venv>/bin/python to use a venv with PyEMD.

find_package(Python3 COMPONENTS Interpreter)
set(VTC_PYTHON "${Python3_EXECUTABLE}" CACHE FILEPATH
    "Python interpreter for tests/pyemd and bench (PyEMD is used when importable)")

if(NOT EMD_WITH_F64)
  message(STATUS "tests/pyemd: skipped (EMD_WITH_F64=OFF)")
  return()
endif()

add_executable(pyemd_driver pyemd_driver.c)
target_compile_options(pyemd_driver PRIVATE ${VTC_WARNINGS})
if(TARGET emd)
  target_link_libraries(pyemd_driver PRIVATE emd)
else()
  target_link_libraries(pyemd_driver PRIVATE emd_static)
endif()

if(NOT VTC_PYTHON)
  message(STATUS "tests/pyemd: no Python interpreter, comparison tests not registered")
  return()
endif()

set(_pyemd_golden_dir ${PROJECT_SOURCE_DIR}/data/golden/emd)
set(_pyemd_cases sines_1000 sines_10000 noise_1000 noise_10000 quant_2000 chirp_3000)
foreach(c IN LISTS _pyemd_cases)
  set(_g ${_pyemd_golden_dir}/pyemd_${c}.csv)
  add_test(NAME pyemd_${c}
           COMMAND ${VTC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pyemd_compare.py
                   --driver $<TARGET_FILE:pyemd_driver> --golden ${_g} --mode live
                   --diagnose --tmpdir ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(pyemd_${c} PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME pyemd_${c}_golden
           COMMAND ${VTC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pyemd_compare.py
                   --driver $<TARGET_FILE:pyemd_driver> --golden ${_g} --mode golden)
  set_tests_properties(pyemd_${c} pyemd_${c}_golden PROPERTIES
                       LABELS "pyemd" TIMEOUT 600)
endforeach()
