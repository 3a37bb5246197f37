# End-to-end tests of the coverbal command: they run the built binary and read what it writes.
coverbal_add_test(test_cli MODULES io ik SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli coverbal_cli)
