coverbal_add_test(test_production MODULES production SOURCES ../support/alloc_counter.cpp segmentation_test.cpp gesture_planner_test.cpp engine_test.cpp bml_engine_test.cpp bml_composition_test.cpp model_test.cpp validation_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_production coverbal_cli)
target_include_directories(test_production PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
