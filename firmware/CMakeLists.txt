# Firmware side of vtc: libemd for a Cortex-M4F and its checks.
#
#   cmake -S firmware -B build-fw -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi-m4f.cmake
#   cmake --build build-fw -j2 && ctest --test-dir build-fw
#
# Builds ONLY libemd (the lib/emd sources of the host build) plus the test
# firmware: libemd.a (f32 + f64), libemd_f32.a (EMD_WITH_F64=OFF, what a
# float-only logger links), a footprint image, test_vectors.elf, which runs
# the libemd test vectors under qemu-system-arm -M mps2-an386, and example.elf
# (example_main.c: one block decomposed in static buffers sized with
# emd/emd_static.h, what a logger copies).
cmake_minimum_required(VERSION 3.25)
project(vtc_firmware C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE MinSizeRel CACHE STRING "Build type" FORCE)
endif()
if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "firmware/: configure with -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi-m4f.cmake")
endif()

get_filename_component(VTC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(EMD_DIR ${VTC_ROOT}/lib/emd)
enable_testing()

# libemd version from the top-level CMakeLists.txt (one place)
file(STRINGS ${VTC_ROOT}/CMakeLists.txt _ver REGEX "^set\\(EMD_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(l IN LISTS _ver)
  string(REGEX MATCH "EMD_VERSION_([A-Z]+) ([0-9]+)" _m "${l}")
  set(EMD_VERSION_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
set(EMD_VERSION "${EMD_VERSION_MAJOR}.${EMD_VERSION_MINOR}.${EMD_VERSION_PATCH}")
configure_file(${EMD_DIR}/emd_version.h.in ${PROJECT_BINARY_DIR}/include/emd/emd_version.h @ONLY)

include(${VTC_ROOT}/cmake/warnings.cmake)
set(EMD_INCLUDE ${VTC_ROOT}/include ${PROJECT_BINARY_DIR}/include)
# -fstack-usage / -fcallgraph-info=su: per-function frames and the call graph
# (.su and .ci files next to the objects) for check_lib.sh
# -ffp-contract=off: no fused multiply-adds (the FPv4 has them), as in the
# host build (ISO C mode): the results then equal the host's bit for bit; with
# contraction the f32 axlebox EMD ends 12 % of max|x| away (firmware section
# of docs/libemd.md)
set(EMD_FW_FLAGS ${VTC_WARNINGS} ${EMD_EXTRA_WARNINGS} -ffreestanding -fno-math-errno
    -ffp-contract=off -fstack-usage -fcallgraph-info=su)

function(emd_fw_objects name)
  add_library(${name} OBJECT ${ARGN})
  target_include_directories(${name} PUBLIC ${EMD_INCLUDE})
  target_compile_definitions(${name} PRIVATE EMD_BUILDING EMD_HAVE_F32 EMD_HAVE_F64)
  target_compile_options(${name} PRIVATE ${EMD_FW_FLAGS})
endfunction()
emd_fw_objects(emd_fw_common ${EMD_DIR}/emd_common.c ${EMD_DIR}/ens_common.c
               ${EMD_DIR}/hht_common.c)
emd_fw_objects(emd_fw_f32 ${EMD_DIR}/emd_f32.c)
emd_fw_objects(emd_fw_f64 ${EMD_DIR}/emd_f64.c)

add_library(emd STATIC $<TARGET_OBJECTS:emd_fw_common> $<TARGET_OBJECTS:emd_fw_f32>
            $<TARGET_OBJECTS:emd_fw_f64>)
target_include_directories(emd PUBLIC ${EMD_INCLUDE})
add_library(emd_f32 STATIC $<TARGET_OBJECTS:emd_fw_common> $<TARGET_OBJECTS:emd_fw_f32>)
target_include_directories(emd_f32 PUBLIC ${EMD_INCLUDE})

# the logger library: libemd_f32.a again (in build-fw/logger/), built with
# the compile-time options of EMD_LOGGER_OFF at 0 (emd_internal.h: the
# extremum-field mean, the IEMD segmentation and merge, the SD and S-number
# stops, the Wu-Huang / end-point / no-knot ends, PyEMD's plateau and
# spline conventions): what a float logger running the default method
# (EMD_PRESET_IEMD) and classic EMD links; the rest returns EMD_ENOTBUILT
set(EMD_LOGGER_OFF "EFM;SEGMENTS;COUNT_STOPS;SIMPLE_ENDS;PYEMD" CACHE STRING
    "EMD_WITH_* options left out of the logger library (build-fw/logger/libemd_f32.a)")
set(EMD_LOGGER_DEFS)
foreach(opt IN LISTS EMD_LOGGER_OFF)
  list(APPEND EMD_LOGGER_DEFS EMD_WITH_${opt}=0)
endforeach()
emd_fw_objects(emd_fw_logger_common ${EMD_DIR}/emd_common.c ${EMD_DIR}/ens_common.c
               ${EMD_DIR}/hht_common.c)
emd_fw_objects(emd_fw_logger_f32 ${EMD_DIR}/emd_f32.c)
target_compile_definitions(emd_fw_logger_common PRIVATE ${EMD_LOGGER_DEFS})
target_compile_definitions(emd_fw_logger_f32 PRIVATE ${EMD_LOGGER_DEFS})
add_library(emd_logger_f32 STATIC $<TARGET_OBJECTS:emd_fw_logger_common>
            $<TARGET_OBJECTS:emd_fw_logger_f32>)
set_target_properties(emd_logger_f32 PROPERTIES OUTPUT_NAME emd_f32
  ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/logger)
target_include_directories(emd_logger_f32 PUBLIC ${EMD_INCLUDE})

# bare-metal images: own start-up (startup_m4f.c), the mps2-an386 memory map,
# newlib + rdimon semihosting (printf, exit status)
set(FW_LINK --specs=rdimon.specs -nostartfiles -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)

# footprint: an image that calls every EMD/IEMD entry point of the f32 API and
# nothing else; check_lib.sh counts the libemd code the linker kept
add_executable(footprint_f32 footprint.c startup_m4f.c)
set_target_properties(footprint_f32 PROPERTIES SUFFIX .elf
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
target_link_libraries(footprint_f32 PRIVATE emd_f32)
target_link_options(footprint_f32 PRIVATE ${FW_LINK} -Wl,-Map=$<TARGET_FILE:footprint_f32>.map)

# footprint of the logger library (the same calls as footprint_f32: every
# EMD/IEMD entry point): the default method and classic EMD
add_executable(footprint_logger footprint.c startup_m4f.c)
set_target_properties(footprint_logger PROPERTIES SUFFIX .elf
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
target_link_libraries(footprint_logger PRIVATE emd_logger_f32)
target_link_options(footprint_logger PRIVATE ${FW_LINK} -Wl,-Map=$<TARGET_FILE:footprint_logger>.map)

# footprint of the lean path alone (emd_decompose_lean_f32, EMD_F_LEAN):
# what a float logger that only runs classic EMD in the lean workspace pays
add_executable(footprint_lean_f32 footprint_lean.c startup_m4f.c)
set_target_properties(footprint_lean_f32 PROPERTIES SUFFIX .elf
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
target_link_libraries(footprint_lean_f32 PRIVATE emd_f32)
target_link_options(footprint_lean_f32 PRIVATE ${FW_LINK}
  -Wl,-Map=$<TARGET_FILE:footprint_lean_f32>.map)

# footprint of a typical float logger: a preset, its workspace, one
# emd_decompose_f32 per block (footprint_decompose.c); no emd_attach,
# emd_next by hand, emd_residual, ...
add_executable(footprint_decompose_f32 footprint_decompose.c startup_m4f.c)
set_target_properties(footprint_decompose_f32 PROPERTIES SUFFIX .elf
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
target_link_libraries(footprint_decompose_f32 PRIVATE emd_f32)
target_link_options(footprint_decompose_f32 PRIVATE ${FW_LINK}
  -Wl,-Map=$<TARGET_FILE:footprint_decompose_f32>.map)

# the test vectors, generated on the host with the host libemd (same sources,
# the host C compiler) at build time
find_program(VTC_HOST_CC NAMES cc gcc clang DOC "host C compiler for gen_vectors")
if(NOT VTC_HOST_CC)
  message(FATAL_ERROR "firmware/: no host C compiler (cc) for gen_vectors")
endif()
set(GEN ${PROJECT_BINARY_DIR}/gen_vectors)
file(GLOB EMD_LIB_SOURCES CONFIGURE_DEPENDS ${EMD_DIR}/*.c ${EMD_DIR}/*.h)
add_custom_command(OUTPUT ${GEN}
  COMMAND ${VTC_HOST_CC} -std=c99 -O2 -fno-math-errno -DEMD_BUILDING -DEMD_HAVE_F32
          -DEMD_HAVE_F64 -I${VTC_ROOT}/include -I${PROJECT_BINARY_DIR}/include
          ${CMAKE_CURRENT_SOURCE_DIR}/gen_vectors.c ${EMD_DIR}/emd_common.c
          ${EMD_DIR}/ens_common.c ${EMD_DIR}/hht_common.c ${EMD_DIR}/emd_f32.c
          ${EMD_DIR}/emd_f64.c -lm -o ${GEN}
  DEPENDS gen_vectors.c ${EMD_LIB_SOURCES} ${PROJECT_BINARY_DIR}/include/emd/emd_version.h
  COMMENT "host libemd: building gen_vectors" VERBATIM)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/gen/emd_vectors.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/gen
  COMMAND ${GEN} ${VTC_ROOT}/data/signals/axlebox_x_m.csv > ${PROJECT_BINARY_DIR}/gen/emd_vectors.h
  DEPENDS ${GEN} ${VTC_ROOT}/data/signals/axlebox_x_m.csv
  COMMENT "host libemd: generating the expected decompositions" VERBATIM)

add_executable(test_vectors test_vectors.c startup_m4f.c ${PROJECT_BINARY_DIR}/gen/emd_vectors.h)
set_target_properties(test_vectors PROPERTIES SUFFIX .elf
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
target_include_directories(test_vectors PRIVATE ${PROJECT_BINARY_DIR}/gen)
target_compile_options(test_vectors PRIVATE -Wall -Wextra -Wno-double-promotion)
target_link_libraries(test_vectors PRIVATE emd)
target_link_options(test_vectors PRIVATE ${FW_LINK})

# the same vectors against the logger library (f32; the presets it left out
# must be refused with EMD_ENOTBUILT)
add_executable(test_vectors_logger test_vectors.c startup_m4f.c
               ${PROJECT_BINARY_DIR}/gen/emd_vectors.h)
set_target_properties(test_vectors_logger PROPERTIES SUFFIX .elf
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
target_include_directories(test_vectors_logger PRIVATE ${PROJECT_BINARY_DIR}/gen)
target_compile_definitions(test_vectors_logger PRIVATE FW_LOGGER=1 ${EMD_LOGGER_DEFS})
target_compile_options(test_vectors_logger PRIVATE -Wall -Wextra -Wno-double-promotion)
target_link_libraries(test_vectors_logger PRIVATE emd_logger_f32)
target_link_options(test_vectors_logger PRIVATE ${FW_LINK})

# the example firmware: static workspace and rows sized at compile time with
# emd/emd_static.h, float API only (libemd_f32.a), checks its own results
add_executable(example example_main.c startup_m4f.c)
set_target_properties(example PROPERTIES SUFFIX .elf
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
target_compile_options(example PRIVATE ${VTC_WARNINGS} ${EMD_EXTRA_WARNINGS}
                       -Wno-missing-prototypes)
target_link_libraries(example PRIVATE emd_f32)
target_link_options(example PRIVATE ${FW_LINK})

# emd_static.h's header sizes against the library's structs, compiled for
# the target (lib/emd/emd_static_check.h: a negative array size when they
# drift, so the build fails); compiled, never linked; no -fstack-usage (the
# frame checks look at the emd_fw_* objects)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/gen/static_check.c
     CONTENT "#include \"emd_static_check.h\"\ntypedef int vtc_fw_static_check;\n")
add_library(fw_static_check OBJECT ${PROJECT_BINARY_DIR}/gen/static_check.c)
target_include_directories(fw_static_check PRIVATE ${EMD_DIR} ${EMD_INCLUDE})
target_compile_options(fw_static_check PRIVATE ${VTC_WARNINGS} ${EMD_EXTRA_WARNINGS}
                       -ffreestanding)

# ---------------------------------------------------------------- tests
# frame budgets: 256 B for the float API (what a float logger links: the f32
# object and the shared code) and for everything (the f64 engine is
# soft-float on the M4F, its doubles spill from core registers, so its
# helpers are split out of line; docs/libemd.md "Firmware (Cortex-M4F)")
set(STACK_BUDGET_F32 256 CACHE STRING "largest stack frame of the float API of libemd, bytes")
set(STACK_BUDGET_ALL 256 CACHE STRING "largest stack frame of any libemd function, bytes")
# deepest call chains (frames added along the longest call path): 1208 B for
# the float API, 1432 B with f64 at the time of writing
set(CHAIN_BUDGET_F32 1280 CACHE STRING "deepest call chain of the float API of libemd, bytes")
set(CHAIN_BUDGET_ALL 1536 CACHE STRING "deepest call chain of libemd, bytes")
# .text of libemd_f32.a kept by an image (f32 object + shared code + libgcc):
# every EMD/IEMD entry point (footprint_f32), a typical logger calling
# emd_decompose_f32 alone (footprint_decompose_f32), the lean path alone
# (footprint_lean_f32).  Measured 17 444 B, 17 154 B and 9 142 B (18 224,
# 17 808 and 9 596 B before the size work of docs/libemd.md "Firmware
# (Cortex-M4F)"; 17 438, 17 156 and 9 144 B with the EMD_WITH_* options,
# all on here); the budgets are those plus 220, 254 and 202 B.  Where the
# bytes go: sh firmware/text_table.sh build-fw/footprint_f32.elf.map
set(TEXT_BUDGET_F32 17664 CACHE STRING "largest .text of the f32 EMD + IEMD code, bytes")
set(TEXT_BUDGET_DECOMPOSE 17408 CACHE STRING
    "largest .text of the f32 code an emd_decompose_f32-only image keeps, bytes")
set(TEXT_BUDGET_LEAN 9344 CACHE STRING "largest .text of the f32 lean EMD code, bytes")
# the logger library (EMD_LOGGER_OFF) in footprint_logger.elf, every EMD/IEMD
# entry point: 12 KB; measured 12 072 B (the budget is that + 216 B)
set(TEXT_BUDGET_LOGGER 12288 CACHE STRING
    "largest .text of the f32 logger library (EMD_LOGGER_OFF) in footprint_logger.elf, bytes")
set(CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_lib.sh)
separate_arguments(_mcu UNIX_COMMAND "${CMAKE_C_FLAGS}")
execute_process(COMMAND ${CMAKE_C_COMPILER} ${_mcu} -print-libgcc-file-name
                OUTPUT_VARIABLE VTC_LIBGCC OUTPUT_STRIP_TRAILING_WHITESPACE)
set(CHECK_ENV VTC_NM=${VTC_ARM_NM} VTC_SIZE=${VTC_ARM_SIZE} VTC_OBJDUMP=${VTC_ARM_OBJDUMP}
    VTC_LIBGCC=${VTC_LIBGCC})
function(fw_check name what sbudget tbudget)
  set(_img footprint_f32)
  set(_lib emd)
  set(_lib32 emd_f32)
  if(name STREQUAL "text_lean")
    set(_img footprint_lean_f32)
  elseif(name STREQUAL "text_decompose")
    set(_img footprint_decompose_f32)
  elseif(name MATCHES "_logger$")
    # the logger library (float only) in both library places
    set(_img footprint_logger)
    set(_lib emd_logger_f32)
    set(_lib32 emd_logger_f32)
  endif()
  add_test(NAME fw/${name}
    COMMAND ${CMAKE_COMMAND} -E env ${CHECK_ENV} ${ARGN} sh ${CHECK} ${what}
            $<TARGET_FILE:${_lib}> $<TARGET_FILE:${_lib32}> ${PROJECT_BINARY_DIR}
            $<TARGET_FILE:${_img}>.map ${sbudget} ${tbudget})
  set_tests_properties(fw/${name} PROPERTIES LABELS firmware TIMEOUT 60)
endfunction()
fw_check(undefined undefined 0 0)
fw_check(double double 0 0)
fw_check(stack_f32 stack ${STACK_BUDGET_F32} 0 "VTC_STACK_OBJS=emd_fw_(f32|common)"
         "VTC_CHAIN_BUDGET=${CHAIN_BUDGET_F32}")
fw_check(stack stack ${STACK_BUDGET_ALL} 0 "VTC_CHAIN_BUDGET=${CHAIN_BUDGET_ALL}")
fw_check(text text 0 ${TEXT_BUDGET_F32})
# the lean path alone (footprint_lean_f32.elf)
fw_check(text_lean text 0 ${TEXT_BUDGET_LEAN})
# a typical logger: emd_decompose_f32 alone (footprint_decompose_f32.elf)
fw_check(text_decompose text 0 ${TEXT_BUDGET_DECOMPOSE})
# the logger library (EMD_LOGGER_OFF): every EMD/IEMD entry point
# (footprint_logger.elf), its symbols, soft-double use and frames
fw_check(text_logger text 0 ${TEXT_BUDGET_LOGGER})
fw_check(undefined_logger undefined 0 0)
fw_check(double_logger double 0 0)
fw_check(stack_logger stack ${STACK_BUDGET_F32} 0 "VTC_STACK_OBJS=emd_fw_logger_"
         "VTC_CHAIN_BUDGET=${CHAIN_BUDGET_F32}")

# QEMU: skip (77) when it is missing; the exit status comes through semihosting
find_program(VTC_QEMU_ARM qemu-system-arm)
add_test(NAME fw/qemu_test_vectors
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.sh "${VTC_QEMU_ARM}" $<TARGET_FILE:test_vectors>)
set_tests_properties(fw/qemu_test_vectors PROPERTIES LABELS "firmware;qemu" TIMEOUT 300
  SKIP_RETURN_CODE 77)
add_test(NAME fw/qemu_test_vectors_logger
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.sh "${VTC_QEMU_ARM}"
          $<TARGET_FILE:test_vectors_logger>)
set_tests_properties(fw/qemu_test_vectors_logger PROPERTIES LABELS "firmware;qemu" TIMEOUT 300
  SKIP_RETURN_CODE 77)
add_test(NAME fw/qemu_example
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.sh "${VTC_QEMU_ARM}" $<TARGET_FILE:example>)
set_tests_properties(fw/qemu_example PROPERTIES LABELS "firmware;qemu" TIMEOUT 300
  SKIP_RETURN_CODE 77)
