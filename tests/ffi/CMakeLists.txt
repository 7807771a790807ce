# tests/ffi: Python loads the built libemd.so (docs/conventions.md §3, §12).
#   ffi/ctypes  test_ctypes.py, standard library only
#   ffi/cffi    test_cffi.py: share/emd/emd_cdef.h goes into ffi.cdef() as is
# Skipped (not failed) when no Python 3 (or, for ffi/cffi, no cffi) is there.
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
  if(EMD_WITH_F64)  # test_cffi.py decomposes with the double API
    add_test(NAME ffi/cffi
             COMMAND "${VTC_PYTHON}" -B "${CMAKE_CURRENT_SOURCE_DIR}/test_cffi.py"
                     --lib $<TARGET_FILE:emd> --cdef "${EMD_CDEF_HEADER}")
    set_tests_properties(ffi/cffi PROPERTIES SKIP_RETURN_CODE 77)
    vtc_sanitizer_host_env(ffi/cffi)
  endif()
else()
  add_test(NAME ffi/ctypes COMMAND sh -c "echo 'python3 not found: ffi/ctypes skipped'; exit 77")
  set_tests_properties(ffi/ctypes PROPERTIES SKIP_RETURN_CODE 77)
endif()

# libvtc: ffi/vtc/ctypes (test_ctypes_vtc.py) and ffi/vtc/cffi (test_cffi_vtc.py,
# share/vtc/vtc_cdef.h into ffi.cdef() as is).
math(EXPR _vtc_version_number
     "${VTC_VERSION_MAJOR} * 10000 + ${VTC_VERSION_MINOR} * 100 + ${VTC_VERSION_PATCH}")
if(VTC_PYTHON)
  add_test(NAME ffi/vtc/ctypes
           COMMAND "${VTC_PYTHON}" -B "${CMAKE_CURRENT_SOURCE_DIR}/test_ctypes_vtc.py"
                   --lib $<TARGET_FILE:vtc> --cdef "${VTC_CDEF_HEADER}"
                   --version ${_vtc_version_number})
  add_test(NAME ffi/vtc/cffi
           COMMAND "${VTC_PYTHON}" -B "${CMAKE_CURRENT_SOURCE_DIR}/test_cffi_vtc.py"
                   --lib $<TARGET_FILE:vtc> --cdef "${VTC_CDEF_HEADER}")
  set_tests_properties(ffi/vtc/cffi PROPERTIES SKIP_RETURN_CODE 77)
  vtc_sanitizer_host_env(ffi/vtc/ctypes ffi/vtc/cffi)
else()
  add_test(NAME ffi/vtc/ctypes
           COMMAND sh -c "echo 'python3 not found: ffi/vtc/ctypes skipped'; exit 77")
  set_tests_properties(ffi/vtc/ctypes PROPERTIES SKIP_RETURN_CODE 77)
endif()
