# hevdp_embed_sources(OUT FILE...): generates the C++ file OUT defining, for
# each FILE, `const char* hevdp_embedded_<file name, . as _>()` with its text
# (cmake/embed_sources.cmake). This is how a model's shared header reaches the
# OpenCL build (dp::KernelSource); installed with the package for users' models.
set(HEVDP_EMBED_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/embed_sources.cmake")
function(hevdp_embed_sources out)
  string(REPLACE ";" "|" files "${ARGN}")  # a list would split into several arguments
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} "-DOUT=${out}" "-DFILES=${files}" -P ${HEVDP_EMBED_SCRIPT}
    VERBATIM
    DEPENDS ${ARGN} ${HEVDP_EMBED_SCRIPT}
    COMMENT "Embedding sources into ${out}")
endfunction()
