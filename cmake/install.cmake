# Install rules and package files for libemd (docs/conventions.md §9 "Packaging").
# Included from the top-level CMakeLists.txt right after lib/emd.
#
#   include/emd/emd.h, include/emd/emd_static.h (compile-time workspace sizes),
#   include/emd/emd_version.h (generated)
#   lib/libemd.so.0 (SONAME), lib/libemd.so.0.1.0, lib/libemd.so, lib/libemd.a
#   lib/cmake/emd/emd{Config,ConfigVersion,Targets*}.cmake -> emd::emd, emd::emd_static
#   lib/pkgconfig/libemd.pc
#   share/emd/emd_cdef.h   (the header after cpp -P -DEMD_FFI_CDEF, for cffi & co.)
#
# Components: emd (runtime: the .so) and emd_dev (everything else), so that
# `cmake --install build --component emd` installs only the shared library.

# Installed programs find the installed shared libraries through a relative
# RUNPATH ($ORIGIN/../lib), so a prefix can be moved; not for system dirs.
# Set before apps/ creates its targets.
if(NOT DEFINED CMAKE_INSTALL_RPATH AND NOT IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  list(FIND CMAKE_C_IMPLICIT_LINK_DIRECTORIES "${CMAKE_INSTALL_FULL_LIBDIR}" _emd_sys)
  if(_emd_sys EQUAL -1)
    file(RELATIVE_PATH _emd_bin2lib "/p/${CMAKE_INSTALL_BINDIR}" "/p/${CMAKE_INSTALL_LIBDIR}")
    set(CMAKE_INSTALL_RPATH "$ORIGIN/${_emd_bin2lib}")
  endif()
endif()

set(EMD_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/emd" CACHE STRING
    "Where emdConfig.cmake is installed, relative to the prefix")
mark_as_advanced(EMD_INSTALL_CMAKEDIR)

# --- emd_cdef.h: generated at build time with the C compiler's preprocessor ---
set(EMD_CDEF_HEADER "${PROJECT_BINARY_DIR}/share/emd/emd_cdef.h")
add_custom_command(
  OUTPUT "${EMD_CDEF_HEADER}"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${PROJECT_BINARY_DIR}/share/emd"
  COMMAND "${CMAKE_C_COMPILER}" -E -P -x c -DEMD_FFI_CDEF
          "-I${PROJECT_SOURCE_DIR}/include" "-I${PROJECT_BINARY_DIR}/include"
          "${PROJECT_SOURCE_DIR}/include/emd/emd.h" -o "${EMD_CDEF_HEADER}"
  DEPENDS "${PROJECT_SOURCE_DIR}/include/emd/emd.h"
  COMMENT "Preprocessing emd.h into share/emd/emd_cdef.h (FFI declarations)"
  VERBATIM)
add_custom_target(emd_cdef ALL DEPENDS "${EMD_CDEF_HEADER}")

# --- libraries and headers ---
set(_emd_install_targets emd_static)
if(TARGET emd)
  list(APPEND _emd_install_targets emd)
endif()
install(TARGETS ${_emd_install_targets} EXPORT emdTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT emd_dev
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT emd
          NAMELINK_COMPONENT emd_dev
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT emd
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

file(GLOB _emd_public_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/emd/*.h")
install(FILES ${_emd_public_headers} "${PROJECT_BINARY_DIR}/include/emd/emd_version.h"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/emd" COMPONENT emd_dev)
install(FILES "${EMD_CDEF_HEADER}"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/emd" COMPONENT emd_dev)

# --- CMake package: find_package(emd) ---
install(EXPORT emdTargets NAMESPACE emd:: FILE emdTargets.cmake
  DESTINATION "${EMD_INSTALL_CMAKEDIR}" COMPONENT emd_dev)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/emdConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/cmake/emdConfig.cmake"
  INSTALL_DESTINATION "${EMD_INSTALL_CMAKEDIR}"
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_DATADIR)
# Before 1.0 a MINOR bump may break the ABI (docs/conventions.md §9), so only the same
# MAJOR.MINOR is compatible; from 1.0 on, SameMajorVersion.
if(EMD_VERSION_MAJOR EQUAL 0)
  set(_emd_compat SameMinorVersion)
else()
  set(_emd_compat SameMajorVersion)
endif()
write_basic_package_version_file("${PROJECT_BINARY_DIR}/cmake/emdConfigVersion.cmake"
  VERSION ${EMD_VERSION} COMPATIBILITY ${_emd_compat})
install(FILES "${PROJECT_BINARY_DIR}/cmake/emdConfig.cmake"
              "${PROJECT_BINARY_DIR}/cmake/emdConfigVersion.cmake"
  DESTINATION "${EMD_INSTALL_CMAKEDIR}" COMPONENT emd_dev)

# --- pkg-config: libemd.pc, relocatable through ${pcfiledir} ---
set(_emd_pcdir "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(EMD_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  # ${pcfiledir}/../.. (one ".." per component of LIBDIR/pkgconfig)
  file(RELATIVE_PATH _emd_up "/prefix/${_emd_pcdir}" "/prefix")
  string(REGEX REPLACE "/$" "" _emd_up "${_emd_up}")
  set(EMD_PC_PREFIX "\${pcfiledir}/${_emd_up}")
endif()
foreach(_v LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${_v}}")
    set(EMD_PC_${_v} "${CMAKE_INSTALL_${_v}}")
  else()
    set(EMD_PC_${_v} "\${prefix}/${CMAKE_INSTALL_${_v}}")
  endif()
endforeach()
configure_file("${PROJECT_SOURCE_DIR}/lib/emd/libemd.pc.in"
               "${PROJECT_BINARY_DIR}/lib/pkgconfig/libemd.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/lib/pkgconfig/libemd.pc"
  DESTINATION "${_emd_pcdir}" COMPONENT emd_dev)
