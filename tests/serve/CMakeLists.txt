# coverbal serve and coverbal view (src/serve): HTTP, /bml, /stream and shutdown through a real loopback
# client.
coverbal_add_test(test_serve MODULES serve SOURCES http_test.cpp bml_test.cpp stream_test.cpp)
# The BMLRealizerTester cases performed live and judged by tests/bml_judge: on the wall clock, so not again
# under the sanitizers (a Debug build with them plans many times slower than any agent may).
coverbal_add_test(test_serve_live MODULES serve SOURCES live_judge_test.cpp LIBS coverbal_bml_judge LABEL live)
# The Python client of examples/clients (Debian's python3-websockets) against the built server.
if(EXISTS /usr/bin/python3)
  add_test(NAME serve_python_client COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.sh
    $<TARGET_FILE:coverbal_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(serve_python_client PROPERTIES LABELS live TIMEOUT 120)
endif()
