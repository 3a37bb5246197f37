coverbal_add_test(test_production MODULES production SOURCES ../support/alloc_counter.cpp segmentation_test.cpp gesture_planner_test.cpp engine_test.cpp model_test.cpp
  LIBS nlohmann_json::nlohmann_json)
