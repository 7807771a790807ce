# Programs (style.md B10).  apps/common is a static helper library for the
# programs only: not installed, no public headers.
include(CheckIncludeFile)
check_include_file(sysexits.h VTC_HAVE_SYSEXITS_H)

# ens_host: threaded ensembles over libemd's member functions (pthreads);
# hilbert_fft: FFT analytic signal and marginal spectrum (GSL).
find_package(Threads REQUIRED)
find_package(GSL REQUIRED)

add_library(vtc_appcommon STATIC
  common/cli.c
  common/csv.c
  common/colname.c
  common/vtspec.c
  common/vtspec_params.c
  common/vtspec_irreg.c
  common/vtspec_model.c
  common/ens_host.c
  common/hilbert_fft.c
  common/outfile.c
  common/util.c)
target_include_directories(vtc_appcommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
# vtspec.c (vtsim, vtsweep) uses libvtc's header; the programs that use it
# link vtc themselves, so iemd and vtplot do not depend on libvtc
target_include_directories(vtc_appcommon PRIVATE $<TARGET_PROPERTY:vtc,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(vtc_appcommon PRIVATE ${VTC_WARNINGS})
if(VTC_HAVE_SYSEXITS_H)
  target_compile_definitions(vtc_appcommon PUBLIC VTC_HAVE_SYSEXITS_H)
endif()
find_library(VTC_LIBM m)
target_link_libraries(vtc_appcommon PUBLIC emd Threads::Threads GSL::gsl)
if(VTC_LIBM)
  target_link_libraries(vtc_appcommon PUBLIC ${VTC_LIBM})
endif()

add_executable(iemd iemd/iemd.c iemd/iemd_args.c iemd/iemd_input.c iemd/iemd_decomp.c
  iemd/iemd_output.c common/butter.c)
target_compile_options(iemd PRIVATE ${VTC_WARNINGS})
target_compile_definitions(iemd PRIVATE VTC_VERSION="${PROJECT_VERSION}")
target_link_libraries(iemd PRIVATE vtc_appcommon emd)
install(TARGETS iemd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(vtsim vtsim/vtsim.c)
target_compile_options(vtsim PRIVATE ${VTC_WARNINGS})
target_compile_definitions(vtsim PRIVATE VTC_VERSION="${PROJECT_VERSION}")
target_link_libraries(vtsim PRIVATE vtc_appcommon vtc)
install(TARGETS vtsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(vtsweep vtsweep/vtsweep.c vtsweep/sweep_run.c vtsweep/sweep_fit_io.c
  vtsweep/fit.c)
target_compile_options(vtsweep PRIVATE ${VTC_WARNINGS})
target_compile_definitions(vtsweep PRIVATE VTC_VERSION="${PROJECT_VERSION}")
target_link_libraries(vtsweep PRIVATE vtc_appcommon vtc GSL::gsl)
install(TARGETS vtsweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(vtplot vtplot/vtplot.c vtplot/draw.c)
target_compile_options(vtplot PRIVATE ${VTC_WARNINGS})
target_compile_definitions(vtplot PRIVATE VTC_VERSION="${PROJECT_VERSION}")
target_link_libraries(vtplot PRIVATE vtc_appcommon)
install(TARGETS vtplot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
