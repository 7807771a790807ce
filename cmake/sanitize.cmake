# Sanitizer builds (docs/conventions.md §9: the tests also run under ASan and UBSan).
#
#   cmake -S . -B build-asan -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DCMAKE_BUILD_TYPE=Debug -DVTC_SANITIZE=address,undefined
#
# The flags go on every target of the project (add_compile_options), so the
# library, the apps and the tests are all instrumented.  Sanitized code is
# compiled with VTC_SANITIZE_OPT (default -O1, after the build type's flags;
# measured once against -O0 in CPU time: check_vtc 1.4, vtsim's default run
# 2.4, iemd --stats 3 times faster; every check, stack traces and assert()
# stay; -DVTC_SANITIZE_OPT= keeps the build type's level, e.g. -O0 for a
# debugger).  Variables for tests:
#   VTC_SANITIZE_FLAGS       compile+link flags, for tests that run a compiler
#   VTC_SANITIZER_PRELOAD    runtime to LD_PRELOAD into an uninstrumented host
#                            (python3 loading libemd.so with ctypes)
#   vtc_sanitizer_host_env(<test>...)  sets that environment on the tests
set(VTC_SANITIZE "" CACHE STRING
    "Comma-separated -fsanitize= list for all targets, e.g. address,undefined (empty: off)")

set(VTC_SANITIZE_FLAGS "")
set(VTC_SANITIZER_PRELOAD "")

set(VTC_SANITIZE_OPT "-O1" CACHE STRING
    "Optimisation flag of sanitized builds, after the build type's (empty: the build type's)")

if(VTC_SANITIZE)
  set(VTC_SANITIZE_FLAGS -fsanitize=${VTC_SANITIZE} -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  if(VTC_SANITIZE_OPT)
    add_compile_options(${VTC_SANITIZE_OPT})
  endif()
  if(CMAKE_C_COMPILER_ID MATCHES "Clang")
    # clang links its sanitizer runtime into executables only, so a shared
    # library linked with --no-undefined (libemd.so) fails.  The shared
    # runtime resolves those symbols; put its directory in the RUNPATH.
    list(APPEND VTC_SANITIZE_FLAGS -shared-libsan)
  endif()
  add_compile_options(${VTC_SANITIZE_FLAGS})
  add_link_options(${VTC_SANITIZE_FLAGS})

  # The runtime library that must come first in an uninstrumented process.
  if(VTC_SANITIZE MATCHES "address")
    if(CMAKE_C_COMPILER_ID MATCHES "Clang")
      set(_vtc_rt libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so)
    else()
      set(_vtc_rt libasan.so)
    endif()
  elseif(VTC_SANITIZE MATCHES "undefined")
    if(CMAKE_C_COMPILER_ID MATCHES "Clang")
      set(_vtc_rt libclang_rt.ubsan_standalone-${CMAKE_SYSTEM_PROCESSOR}.so)
    else()
      set(_vtc_rt libubsan.so)
    endif()
  endif()
  if(_vtc_rt)
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=${_vtc_rt}
                    OUTPUT_VARIABLE _vtc_rt_path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(IS_ABSOLUTE "${_vtc_rt_path}" AND EXISTS "${_vtc_rt_path}")
      get_filename_component(_vtc_rt_path "${_vtc_rt_path}" REALPATH)
      set(VTC_SANITIZER_PRELOAD "${_vtc_rt_path}")
      if(CMAKE_C_COMPILER_ID MATCHES "Clang")
        get_filename_component(_vtc_rt_dir "${_vtc_rt_path}" DIRECTORY)
        add_link_options("LINKER:-rpath,${_vtc_rt_dir}")
        list(APPEND VTC_SANITIZE_FLAGS "-Wl,-rpath,${_vtc_rt_dir}")
      endif()
    else()
      message(WARNING "VTC_SANITIZE: ${_vtc_rt} not found (Debian: libclang-rt-14-dev)")
    endif()
  endif()
  message(STATUS "Sanitizers: ${VTC_SANITIZE}, ${VTC_SANITIZE_OPT} (preload for hosts: ${VTC_SANITIZER_PRELOAD})")
endif()

# Environment for a test whose process is not instrumented (python3) but
# loads instrumented code: preload the runtime, and do not report the host's
# own leaks.
function(vtc_sanitizer_host_env)
  if(VTC_SANITIZER_PRELOAD)
    set_property(TEST ${ARGN} APPEND PROPERTY ENVIRONMENT
                 "LD_PRELOAD=${VTC_SANITIZER_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
endfunction()
