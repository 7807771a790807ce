# CMake resolves a relative CMAKE_TOOLCHAIN_FILE against the build directory,
# then the source directory (firmware/): this lets the documented command
#   cmake -S firmware -B build-fw -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi-m4f.cmake
# work from the repository root.  The toolchain itself is ../../cmake/.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/arm-none-eabi-m4f.cmake)
