# Manual pages (mdoc, style.md B11), installed into ${CMAKE_INSTALL_MANDIR}.
# libemd.3 documents every function; each function name gets a one-line
# ".so man3/libemd.3" page so that `man emd_init_f64` works.
set(VTC_MAN_PAGES
  man1/iemd.1
  man1/vtsim.1
  man3/libemd.3
  man5/vtc-csv.5)
set(VTC_MAN_PAGES ${VTC_MAN_PAGES} PARENT_SCOPE)

set(LIBEMD_MAN_LINKS
  emd_opts_init emd_opts_preset emd_opts_check
  emd_workspace_size_f32 emd_workspace_size_f64 emd_max_rows
  emd_init_f32 emd_init_f64 emd_attach_f32 emd_attach_f64
  emd_length_f32 emd_length_f64 emd_begin_f32 emd_begin_f64
  emd_next_f32 emd_next_f64 emd_residual_f32 emd_residual_f64
  emd_decompose_f32 emd_decompose_f64
  emd_strerror emd_version_number emd_version_string)
set(LIBEMD_MAN_LINKS ${LIBEMD_MAN_LINKS} PARENT_SCOPE)

foreach(page ${VTC_MAN_PAGES})
  get_filename_component(dir ${page} DIRECTORY)
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/${dir} COMPONENT doc)
endforeach()

set(_so_dir ${CMAKE_CURRENT_BINARY_DIR}/man3)
file(MAKE_DIRECTORY ${_so_dir})
foreach(fn ${LIBEMD_MAN_LINKS})
  file(CONFIGURE OUTPUT ${_so_dir}/${fn}.3 CONTENT ".so man3/libemd.3\n")
  install(FILES ${_so_dir}/${fn}.3 DESTINATION ${CMAKE_INSTALL_MANDIR}/man3 COMPONENT doc)
endforeach()
