coverbal_add_test(test_motor MODULES motor
  SOURCES alloc_counter.cpp bspline_test.cpp guiding_stroke_test.cpp trajectory_test.cpp tracks_test.cpp mcp_test.cpp stroke_json_test.cpp)
