# tests/ffi: Python ctypes loads the built libemd.so (style.md B12).
# Skipped (not failed) when no Python 3 is available, as B12 allows.
math(EXPR _emd_version_number
     "${EMD_VERSION_MAJOR} * 10000 + ${EMD_VERSION_MINOR} * 100 + ${EMD_VERSION_PATCH}")
set(_args --lib $<TARGET_FILE:emd> --cdef "${EMD_CDEF_HEADER}" --version ${_emd_version_number})
if(NOT EMD_WITH_F32)
  list(APPEND _args --no-f32)
endif()
if(NOT EMD_WITH_F64)
  list(APPEND _args --no-f64)
endif()

if(VTC_PYTHON)
  add_test(NAME ffi/ctypes
           COMMAND "${VTC_PYTHON}" -B "${CMAKE_CURRENT_SOURCE_DIR}/test_ctypes.py" ${_args})
  vtc_sanitizer_host_env(ffi/ctypes)
else()
  add_test(NAME ffi/ctypes COMMAND sh -c "echo 'python3 not found: ffi/ctypes skipped'; exit 77")
  set_tests_properties(ffi/ctypes PROPERTIES SKIP_RETURN_CODE 77)
endif()
