# End-to-end: `coverbal render` on the examples, and checks of what it wrote (the output files alone).
coverbal_add_test(test_render MODULES render SOURCES render_test.cpp output_folder_test.cpp render_edges_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_render coverbal_cli)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
