# coverbal_embed_data(TARGET DIR): compiles every file of DIR into TARGET, so the library carries its
# skeleton, limits, vocabularies and parameters wherever it is linked. The files in data/ stay the one
# source: editing one regenerates the table at the next build.
function(coverbal_embed_data target dir)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS RELATIVE ${dir} ${dir}/*)
  list(SORT files)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/coverbal_embedded_data.cpp)
  set(abs_files "")
  foreach(f IN LISTS files)
    list(APPEND abs_files ${dir}/${f})
  endforeach()
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DDIR=${dir} "-DFILES=${files}" -DOUT=${out} -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbedDataScript.cmake
    DEPENDS ${abs_files} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbedDataScript.cmake
    COMMENT "Embedding data/ (${CMAKE_CURRENT_FUNCTION_LIST_DIR})"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()
