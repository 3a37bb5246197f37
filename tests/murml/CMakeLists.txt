coverbal_add_test(test_murml MODULES murml
  SOURCES reader_test.cpp errors_test.cpp vocabulary_test.cpp handshape_test.cpp handshape_form_test.cpp resolver_test.cpp corpus_test.cpp
          docs_test.cpp cli_test.cpp fuzz_regression_test.cpp read_input_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_murml PRIVATE COVERBAL_MURML_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}")
# cli_test runs the coverbal command.
if(TARGET coverbal_cli)
  add_dependencies(test_murml coverbal_cli)
endif()
