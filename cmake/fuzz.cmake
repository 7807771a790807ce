# Fuzzing (docs/fuzzing.md): VTC_FUZZ=ON builds the libFuzzer binaries of
# tests/fuzz (fuzz_csv, fuzz_params, ...) next to their plain replay
# drivers.  clang only, with the sanitizers:
#
#   cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DCMAKE_BUILD_TYPE=Debug -DVTC_SANITIZE=address,undefined -DVTC_FUZZ=ON
#
# Every target is compiled with -fsanitize=fuzzer-no-link (coverage for the
# fuzzer in the libraries and the apps' helpers too); the fuzz binaries are
# linked with -fsanitize=fuzzer (libFuzzer's main).  tests/fuzz/run.sh does
# all of this.
option(VTC_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, with VTC_SANITIZE)" OFF)

if(VTC_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VTC_FUZZ needs clang (libFuzzer): -DCMAKE_C_COMPILER=clang")
  endif()
  if(NOT VTC_SANITIZE MATCHES "address")
    message(FATAL_ERROR "VTC_FUZZ needs -DVTC_SANITIZE=address,undefined")
  endif()
  include(CheckCSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
  check_c_source_compiles("
    #include <stddef.h>
    #include <stdint.h>
    int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }"
    VTC_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  if(NOT VTC_HAVE_LIBFUZZER)
    message(FATAL_ERROR "VTC_FUZZ: clang cannot link -fsanitize=fuzzer "
                        "(Debian: libclang-rt-14-dev)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  message(STATUS "Fuzzing: libFuzzer targets in tests/fuzz")
endif()
