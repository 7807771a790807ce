cmake_minimum_required(VERSION 3.25)
project(vtc VERSION 0.1.0 LANGUAGES C
        DESCRIPTION "Vehicle-track coupled dynamics and EMD toolkit")

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(VTC_WERROR "Treat warnings as errors (CI)" OFF)
option(EMD_ONLY "Build only libemd (firmware builds)" OFF)
option(EMD_WITH_F32 "Build the float API of libemd" ON)
option(EMD_WITH_F64 "Build the double API of libemd" ON)
# libemd's compile-time options left out (EMD_WITH_<name>=0, emd_internal.h):
# any of EFM;SEGMENTS;COUNT_STOPS;SIMPLE_ENDS;PYEMD, a logger's library
# (docs/libemd.md "Firmware (Cortex-M4F)"); only with EMD_ONLY, since the
# apps and the tests need the whole library
set(EMD_LEAVE_OUT "" CACHE STRING "libemd EMD_WITH_* options left out (with EMD_ONLY)")
if(EMD_LEAVE_OUT AND NOT EMD_ONLY)
  message(FATAL_ERROR "EMD_LEAVE_OUT=${EMD_LEAVE_OUT} needs EMD_ONLY=ON")
endif()
option(VTC_BUILD_TESTS "Build the test suite" ON)

# libemd version (MAJOR = ABI; SONAME libemd.so.MAJOR)
set(EMD_VERSION_MAJOR 0)
set(EMD_VERSION_MINOR 1)
set(EMD_VERSION_PATCH 0)
set(EMD_VERSION "${EMD_VERSION_MAJOR}.${EMD_VERSION_MINOR}.${EMD_VERSION_PATCH}")

# libvtc version (same rules)
set(VTC_VERSION_MAJOR 0)
set(VTC_VERSION_MINOR 1)
set(VTC_VERSION_PATCH 0)
set(VTC_VERSION "${VTC_VERSION_MAJOR}.${VTC_VERSION_MINOR}.${VTC_VERSION_PATCH}")

include(cmake/warnings.cmake)
include(cmake/sanitize.cmake)   # VTC_SANITIZE=address,undefined (CI sanitizer job)
include(cmake/fuzz.cmake)       # VTC_FUZZ=ON: the libFuzzer targets of tests/fuzz

if(VTC_BUILD_TESTS AND NOT EMD_ONLY)
  # Interpreter for the Python tests (ctypes smoke test, PyEMD cross-check).
  # scripts/test passes a venv that has PyEMD; otherwise any python3 will do.
  if(NOT VTC_PYTHON)
    find_program(VTC_PYTHON NAMES python3 DOC "Python 3 interpreter used by the tests")
  endif()
endif()

add_subdirectory(lib/emd)
include(cmake/install.cmake)    # headers, libs, emd::emd package, libemd.pc, emd_cdef.h
# The programs use both precisions of libemd (iemd --float, the f32 and f64
# ensembles), and so does most of the test suite: a build with one precision
# is a library build (libemd, libvtc, man pages) whose tests are tests/abi
# and tests/ffi, the suites written for either precision.
if(EMD_WITH_F32 AND EMD_WITH_F64)
  set(VTC_BOTH_PRECISIONS ON)
else()
  set(VTC_BOTH_PRECISIONS OFF)
endif()
if(NOT EMD_ONLY)
  add_subdirectory(lib/vtc)
  include(cmake/install_vtc.cmake)  # headers, libs, vtc::vtc package, libvtc.pc, vtc_cdef.h
  if(VTC_BOTH_PRECISIONS)
    add_subdirectory(apps)
  else()
    message(STATUS "apps: not built (they need EMD_WITH_F32 and EMD_WITH_F64)")
  endif()
  add_subdirectory(man)
  if(VTC_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  add_subdirectory(bench EXCLUDE_FROM_ALL)
endif()
