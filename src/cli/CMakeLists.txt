# The coverbal command: a client of the library. Each subcommand lives in cmd_<name>.cpp and registers
# itself (cli/command.h), so subcommands are added without touching a shared list.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(coverbal_cli main.cpp ${command_sources})
set_target_properties(coverbal_cli PROPERTIES OUTPUT_NAME coverbal RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(coverbal_cli PRIVATE coverbal CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(coverbal_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
