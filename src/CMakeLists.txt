# Each module folder defines coverbal_<module> with coverbal_module(); a module depends only on those below
# it (../shared/DESIGN.md): body, ik <- motor <- production; murml, speech, face <- production <- io.
# src/cli (the command, a client of the library) is added by the top level after the modules.
file(GLOB module_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d IN LISTS module_dirs)
  get_filename_component(n ${d} NAME)
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt AND NOT n STREQUAL "cli")
    add_subdirectory(${d})
  endif()
endforeach()
