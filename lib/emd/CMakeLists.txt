# libemd: freestanding C99, no malloc, no stdio.
configure_file(emd_version.h.in ${PROJECT_BINARY_DIR}/include/emd/emd_version.h @ONLY)

set(EMD_SOURCES emd_common.c ens_common.c hht_common.c)
if(EMD_WITH_F32)
  list(APPEND EMD_SOURCES emd_f32.c)
endif()
if(EMD_WITH_F64)
  list(APPEND EMD_SOURCES emd_f64.c)
endif()

add_library(emd_obj OBJECT ${EMD_SOURCES})
target_include_directories(emd_obj PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
target_compile_definitions(emd_obj PRIVATE EMD_BUILDING
  $<$<BOOL:${EMD_WITH_F32}>:EMD_HAVE_F32> $<$<BOOL:${EMD_WITH_F64}>:EMD_HAVE_F64>)
foreach(opt IN LISTS EMD_LEAVE_OUT)
  if(NOT opt MATCHES "^(EFM|SEGMENTS|COUNT_STOPS|SIMPLE_ENDS|PYEMD)$")
    message(FATAL_ERROR "EMD_LEAVE_OUT: unknown option ${opt}")
  endif()
  target_compile_definitions(emd_obj PRIVATE EMD_WITH_${opt}=0)
endforeach()
target_compile_options(emd_obj PRIVATE ${VTC_WARNINGS} ${EMD_EXTRA_WARNINGS}
  -ffreestanding -fno-math-errno)
set_target_properties(emd_obj PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

add_library(emd_static STATIC $<TARGET_OBJECTS:emd_obj>)
set_target_properties(emd_static PROPERTIES OUTPUT_NAME emd EXPORT_NAME emd_static)
target_include_directories(emd_static PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(emd::emd_static ALIAS emd_static)

if(NOT EMD_ONLY)
  add_library(emd SHARED $<TARGET_OBJECTS:emd_obj>)
  target_include_directories(emd PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(emd PROPERTIES
    VERSION ${EMD_VERSION} SOVERSION ${EMD_VERSION_MAJOR}
    C_VISIBILITY_PRESET hidden
    LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libemd.map)
  target_link_options(emd PRIVATE
    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libemd.map"
    "LINKER:--no-undefined")
  add_library(emd::emd ALIAS emd)
endif()
