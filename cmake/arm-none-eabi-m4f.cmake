# CMake toolchain file: Cortex-M4F (FPv4-SP, hard-float ABI), arm-none-eabi-gcc
# (Debian gcc-arm-none-eabi 12.2 + libnewlib-arm-none-eabi).  Used by the
# firmware project:
#   cmake -S firmware -B build-fw -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi-m4f.cmake
# Extra flags go in the CFLAGS environment variable: -DCMAKE_C_FLAGS=... would
# replace CMAKE_C_FLAGS_INIT and drop the MCU flags.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
# compiler checks build a static library: no linker script needed there
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(VTC_MCU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${VTC_MCU_FLAGS} -ffunction-sections -fdata-sections")
# -Os for every build type (firmware size is the point)
foreach(cfg RELEASE MINSIZEREL RELWITHDEBINFO DEBUG)
  set(CMAKE_C_FLAGS_${cfg}_INIT "-Os")
endforeach()
set(CMAKE_EXE_LINKER_FLAGS_INIT "${VTC_MCU_FLAGS} -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)

# binutils of the same triplet (used by the firmware checks)
foreach(tool nm size objdump)
  string(TOUPPER ${tool} TOOL)
  find_program(VTC_ARM_${TOOL} arm-none-eabi-${tool})
endforeach()
