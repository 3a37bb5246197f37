# The coverbal command: a client of the library. Each subcommand lives in cmd_<name>.cpp and registers
# itself (cli/command.h), so subcommands are added without touching a shared list.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(coverbal_cli main.cpp ${command_sources})
set_target_properties(coverbal_cli PROPERTIES OUTPUT_NAME coverbal RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The engine and the writers; the subcommands also call module functions (headers in src/).
target_link_libraries(coverbal_cli PRIVATE coverbal_writers coverbal coverbal_internal CLI11::CLI11)
if(BUILD_SHARED_LIBS)
  set_target_properties(coverbal_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
