# Test suite: every test is a CTest test.  Each subdirectory is owned by one
# module; add_subdirectory only those that exist.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)

foreach(sub emd block vtc host cli man headers abi install ffi pyemd seed docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
add_subdirectory(sweep)
