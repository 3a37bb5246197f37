# Motion form (issue 13): gestures rendered by `coverbal render` and measured from animation.bvh alone.
coverbal_add_test(test_motion_form MODULES render SOURCES collision_test.cpp curves_test.cpp orientation_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_motion_form coverbal_cli)
target_include_directories(test_motion_form PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
