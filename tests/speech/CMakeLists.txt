coverbal_add_test(test_speech MODULES speech SOURCES ssml_test.cpp split_test.cpp phonology_test.cpp closures_test.cpp synthesize_test.cpp hold_test.cpp recent_test.cpp)
