# libvtc: hosted C99, double only.  Zhai's explicit method needs only libm and
# SuiteSparse KLU (static equilibrium); SUNDIALS (CVODE, ARKODE) is optional, below.
configure_file(vtc_version.h.in ${PROJECT_BINARY_DIR}/include/vtc/vtc_version.h @ONLY)

find_path(VTC_KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(VTC_KLU_LIBRARY klu REQUIRED)

# bottom to top (tests/vtc/check_layers.sh holds the order and checks it)
set(VTC_SOURCES errors.c params.c csc.c psd.c irreg.c flat.c contact.c zhai_coef.c speed.c rail.c
  support.c assemble.c stability.c statics.c model.c dynamics.c integ_zhai.c integ_sundials.c
  start.c sim.c)

# SUNDIALS (CVODE, ARKODE, KLU): AUTO = when found (docs/conventions.md §8)
set(VTC_WITH_SUNDIALS AUTO CACHE STRING "Build the SUNDIALS integrators: AUTO, ON, OFF")
if(NOT VTC_WITH_SUNDIALS STREQUAL "OFF")
  if(VTC_WITH_SUNDIALS STREQUAL "ON")
    find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS cvode arkode nvecserial sunmatrixsparse sunlinsolklu)
  else()
    find_package(SUNDIALS 6.4 QUIET CONFIG COMPONENTS cvode arkode nvecserial sunmatrixsparse sunlinsolklu)
  endif()
endif()
if(SUNDIALS_FOUND)
  set(VTC_SUNDIALS_LIBS SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial
      SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu)
  message(STATUS "libvtc: SUNDIALS ${SUNDIALS_VERSION} integrators (CVODE, ARKODE, KLU)")
else()
  set(VTC_SUNDIALS_LIBS "")
  message(STATUS "libvtc: built without SUNDIALS (Zhai's method only)")
endif()

add_library(vtc_obj OBJECT ${VTC_SOURCES})
target_include_directories(vtc_obj PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${VTC_KLU_INCLUDE_DIR})
target_compile_definitions(vtc_obj PRIVATE VTC_BUILDING $<$<BOOL:${SUNDIALS_FOUND}>:VTC_HAVE_SUNDIALS>)
if(SUNDIALS_FOUND)
  target_link_libraries(vtc_obj PRIVATE ${VTC_SUNDIALS_LIBS})
endif()
target_compile_options(vtc_obj PRIVATE ${VTC_WARNINGS})
set_target_properties(vtc_obj PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

add_library(vtc_static STATIC $<TARGET_OBJECTS:vtc_obj>)
set_target_properties(vtc_static PROPERTIES OUTPUT_NAME vtc EXPORT_NAME vtc_static)
target_include_directories(vtc_static PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vtc_static PUBLIC ${VTC_SUNDIALS_LIBS} ${VTC_KLU_LIBRARY} m)
add_library(vtc::vtc_static ALIAS vtc_static)

add_library(vtc SHARED $<TARGET_OBJECTS:vtc_obj>)
target_include_directories(vtc PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vtc PRIVATE ${VTC_SUNDIALS_LIBS} ${VTC_KLU_LIBRARY} m)
set_target_properties(vtc PROPERTIES
  VERSION ${VTC_VERSION} SOVERSION ${VTC_VERSION_MAJOR}
  C_VISIBILITY_PRESET hidden
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libvtc.map)
target_link_options(vtc PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libvtc.map"
  "LINKER:--no-undefined")
add_library(vtc::vtc ALIAS vtc)

# for the install rules (cmake/install_vtc.cmake) in the parent scope
set(VTC_SUNDIALS_FOUND ${SUNDIALS_FOUND} PARENT_SCOPE)
