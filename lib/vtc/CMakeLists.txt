# libvtc: hosted C99, double only.  Zhai's explicit method needs only libm and
# SuiteSparse KLU (static equilibrium); SUNDIALS comes with the integrator issue.
configure_file(vtc_version.h.in ${PROJECT_BINARY_DIR}/include/vtc/vtc_version.h @ONLY)

find_path(VTC_KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(VTC_KLU_LIBRARY klu REQUIRED)

set(VTC_SOURCES errors.c params.c model.c irreg.c sim.c csc.c)

add_library(vtc_obj OBJECT ${VTC_SOURCES})
target_include_directories(vtc_obj PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${VTC_KLU_INCLUDE_DIR})
target_compile_definitions(vtc_obj PRIVATE VTC_BUILDING)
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
target_link_libraries(vtc_static PUBLIC ${VTC_KLU_LIBRARY} m)
add_library(vtc::vtc_static ALIAS vtc_static)

add_library(vtc SHARED $<TARGET_OBJECTS:vtc_obj>)
target_include_directories(vtc PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vtc PRIVATE ${VTC_KLU_LIBRARY} m)
set_target_properties(vtc PROPERTIES
  VERSION ${VTC_VERSION} SOVERSION ${VTC_VERSION_MAJOR}
  C_VISIBILITY_PRESET hidden
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libvtc.map)
target_link_options(vtc PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libvtc.map"
  "LINKER:--no-undefined")
add_library(vtc::vtc ALIAS vtc)
