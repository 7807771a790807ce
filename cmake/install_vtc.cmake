# Install rules and package files for libvtc (docs/conventions.md §9 "Packaging"), the
# twin of cmake/install.cmake for libemd.  Included from the top-level
# CMakeLists.txt right after lib/vtc.
#
#   include/vtc/vtc.h, include/vtc/vtc_version.h (generated)
#   lib/libvtc.so.0 (SONAME), lib/libvtc.so.0.1.0, lib/libvtc.so, lib/libvtc.a
#   lib/cmake/vtc/vtc{Config,ConfigVersion,Targets*}.cmake -> vtc::vtc, vtc::vtc_static
#   lib/pkgconfig/libvtc.pc
#   share/vtc/vtc_cdef.h   (the header after cpp -P -DVTC_FFI_CDEF, for cffi & co.)
#
# Components: vtc (runtime: the .so) and vtc_dev (everything else), so that
# `cmake --install build --component vtc` installs only the shared library.
#
# libvtc.so links SuiteSparse KLU privately (DT_NEEDED libklu.so.N); libvtc.a
# leaves it to its consumers: vtcConfig.cmake finds KLU as vtc::klu, and
# libvtc.pc lists it in Requires.private or Libs.private.
# The installed programs' RUNPATH is set in cmake/install.cmake.

set(VTC_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/vtc" CACHE STRING
    "Where vtcConfig.cmake is installed, relative to the prefix")
mark_as_advanced(VTC_INSTALL_CMAKEDIR)

# --- vtc_cdef.h: generated at build time with the C compiler's preprocessor ---
set(VTC_CDEF_HEADER "${PROJECT_BINARY_DIR}/share/vtc/vtc_cdef.h")
add_custom_command(
  OUTPUT "${VTC_CDEF_HEADER}"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${PROJECT_BINARY_DIR}/share/vtc"
  COMMAND "${CMAKE_C_COMPILER}" -E -P -x c -DVTC_FFI_CDEF
          "-I${PROJECT_SOURCE_DIR}/include" "-I${PROJECT_BINARY_DIR}/include"
          "${PROJECT_SOURCE_DIR}/include/vtc/vtc.h" -o "${VTC_CDEF_HEADER}"
  DEPENDS "${PROJECT_SOURCE_DIR}/include/vtc/vtc.h"
  COMMENT "Preprocessing vtc.h into share/vtc/vtc_cdef.h (FFI declarations)"
  VERBATIM)
add_custom_target(vtc_cdef ALL DEPENDS "${VTC_CDEF_HEADER}")

# --- KLU in the exported link interface of vtc_static ---
# lib/vtc links vtc_static PUBLIC to the absolute path of libklu found on
# this machine; the installed package names vtc::klu instead, which
# vtcConfig.cmake defines where the package is used.
get_target_property(_vtc_iface vtc_static INTERFACE_LINK_LIBRARIES)
if(_vtc_iface)
  set(_vtc_iface_new "")
  foreach(_l IN LISTS _vtc_iface)
    if(_l STREQUAL VTC_KLU_LIBRARY)
      list(APPEND _vtc_iface_new "$<BUILD_INTERFACE:${_l}>" "$<INSTALL_INTERFACE:vtc::klu>")
    else()
      list(APPEND _vtc_iface_new "${_l}")
    endif()
  endforeach()
  set_property(TARGET vtc_static PROPERTY INTERFACE_LINK_LIBRARIES "${_vtc_iface_new}")
endif()
get_filename_component(VTC_KLU_LIBDIR "${VTC_KLU_LIBRARY}" DIRECTORY)

# --- libraries and headers ---
# cmake/install.cmake sets CMAKE_INSTALL_RPATH ($ORIGIN/../lib, for the
# programs) before lib/vtc creates its targets.  The library needs no such
# entry, and CMake cannot add one to a .so built without any RPATH ("file
# RPATH_CHANGE could not write new RPATH"): keep only KLU's directory when
# it is outside the linker's default search path.
set_target_properties(vtc PROPERTIES INSTALL_RPATH "" INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS vtc vtc_static EXPORT vtcTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT vtc_dev
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT vtc
          NAMELINK_COMPONENT vtc_dev
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT vtc
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

file(GLOB _vtc_public_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/vtc/*.h")
install(FILES ${_vtc_public_headers} "${PROJECT_BINARY_DIR}/include/vtc/vtc_version.h"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtc" COMPONENT vtc_dev)
install(FILES "${VTC_CDEF_HEADER}"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/vtc" COMPONENT vtc_dev)

# --- CMake package: find_package(vtc) ---
install(EXPORT vtcTargets NAMESPACE vtc:: FILE vtcTargets.cmake
  DESTINATION "${VTC_INSTALL_CMAKEDIR}" COMPONENT vtc_dev)
# built with the SUNDIALS integrators (lib/vtc): vtcConfig finds SUNDIALS for
# libvtc.a, libvtc.pc lists its libraries in Libs.private
if(VTC_SUNDIALS_FOUND)
  set(VTC_PKG_SUNDIALS 1)
else()
  set(VTC_PKG_SUNDIALS 0)
endif()
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/vtcConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/cmake/vtcConfig.cmake"
  INSTALL_DESTINATION "${VTC_INSTALL_CMAKEDIR}"
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_DATADIR)
# Before 1.0 a MINOR bump may break the ABI (docs/conventions.md §9), so only the same
# MAJOR.MINOR is compatible; from 1.0 on, SameMajorVersion.
if(VTC_VERSION_MAJOR EQUAL 0)
  set(_vtc_compat SameMinorVersion)
else()
  set(_vtc_compat SameMajorVersion)
endif()
write_basic_package_version_file("${PROJECT_BINARY_DIR}/cmake/vtcConfigVersion.cmake"
  VERSION ${VTC_VERSION} COMPATIBILITY ${_vtc_compat})
install(FILES "${PROJECT_BINARY_DIR}/cmake/vtcConfig.cmake"
              "${PROJECT_BINARY_DIR}/cmake/vtcConfigVersion.cmake"
  DESTINATION "${VTC_INSTALL_CMAKEDIR}" COMPONENT vtc_dev)

# --- pkg-config: libvtc.pc, relocatable through ${pcfiledir} ---
set(_vtc_pcdir "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(VTC_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  # ${pcfiledir}/../.. (one ".." per component of LIBDIR/pkgconfig)
  file(RELATIVE_PATH _vtc_up "/prefix/${_vtc_pcdir}" "/prefix")
  string(REGEX REPLACE "/$" "" _vtc_up "${_vtc_up}")
  set(VTC_PC_PREFIX "\${pcfiledir}/${_vtc_up}")
endif()
foreach(_v LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${_v}}")
    set(VTC_PC_${_v} "${CMAKE_INSTALL_${_v}}")
  else()
    set(VTC_PC_${_v} "\${prefix}/${CMAKE_INSTALL_${_v}}")
  endif()
endforeach()
# KLU for static linking: "Requires.private: KLU" where SuiteSparse ships
# KLU.pc (7.x) for the same library; otherwise (Debian 12's SuiteSparse 5.12
# has no .pc files) "Libs.private: -lklu", with -L when libklu is not in a
# directory the linker searches anyway.
set(VTC_PC_REQUIRES_PRIVATE "")
set(VTC_PC_LIBS_PRIVATE "-lklu -lm")
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(_vtc_pc_klu QUIET KLU)
  if(_vtc_pc_klu_FOUND)
    pkg_get_variable(_vtc_pc_klu_libdir KLU libdir)
    get_filename_component(_a "${_vtc_pc_klu_libdir}" REALPATH)
    get_filename_component(_b "${VTC_KLU_LIBDIR}" REALPATH)
    if(_a STREQUAL _b)
      set(VTC_PC_REQUIRES_PRIVATE "KLU")
      set(VTC_PC_LIBS_PRIVATE "-lm")
    endif()
  endif()
endif()
if(NOT VTC_PC_REQUIRES_PRIVATE)
  list(FIND CMAKE_C_IMPLICIT_LINK_DIRECTORIES "${VTC_KLU_LIBDIR}" _vtc_klu_sys)
  if(_vtc_klu_sys EQUAL -1)
    set(VTC_PC_LIBS_PRIVATE "-L${VTC_KLU_LIBDIR} ${VTC_PC_LIBS_PRIVATE}")
  endif()
endif()
if(VTC_SUNDIALS_FOUND)
  set(VTC_PC_LIBS_PRIVATE "-lsundials_cvode -lsundials_arkode -lsundials_nvecserial -lsundials_sunmatrixsparse -lsundials_sunlinsolklu ${VTC_PC_LIBS_PRIVATE}")
endif()
configure_file("${PROJECT_SOURCE_DIR}/lib/vtc/libvtc.pc.in"
               "${PROJECT_BINARY_DIR}/lib/pkgconfig/libvtc.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/lib/pkgconfig/libvtc.pc"
  DESTINATION "${_vtc_pcdir}" COMPONENT vtc_dev)
