# tests/install: a real install into a temporary prefix, consumed by a C
# program through find_package(emd) and through pkg-config (see run.sh).
find_program(VTC_PKG_CONFIG NAMES pkg-config pkgconf REQUIRED)
add_test(NAME install/find_package_and_pkg_config
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run.sh" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_C_COMPILER}" "${CMAKE_GENERATOR}" Release "${EMD_VERSION}")
set_tests_properties(install/find_package_and_pkg_config PROPERTIES
  TIMEOUT 900 LABELS "install;slow" PROCESSORS 2)

# The same for libvtc (run_vtc.sh, consumer_vtc/): builds and installs only
# libvtc's targets and components.
add_test(NAME install/vtc_find_package_and_pkg_config
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_vtc.sh" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_C_COMPILER}" "${CMAKE_GENERATOR}" Release "${VTC_VERSION}"
                 "${PROJECT_SOURCE_DIR}/lib/vtc/libvtc.map")
set_tests_properties(install/vtc_find_package_and_pkg_config PROPERTIES
  TIMEOUT 900 LABELS "install;slow" PROCESSORS 2)
