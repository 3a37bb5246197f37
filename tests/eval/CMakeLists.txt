# coverbal eval: the statistics on motion whose numbers are known, and the command on a render.
coverbal_add_test(test_eval MODULES eval io body SOURCES render_eval_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_eval coverbal_cli)
