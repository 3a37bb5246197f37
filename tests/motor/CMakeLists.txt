coverbal_add_test(test_motor MODULES motor
  SOURCES ../support/alloc_counter.cpp bspline_test.cpp guiding_stroke_test.cpp trajectory_test.cpp tracks_test.cpp mcp_test.cpp keyframe_mcp_test.cpp stroke_json_test.cpp)
# End-to-end: the coverbal figures command (runs the built binary).
coverbal_add_test(test_figures MODULES io SOURCES figures_test.cpp LIBS pugixml::pugixml)
add_dependencies(test_figures coverbal_cli)
