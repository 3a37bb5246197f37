coverbal_add_test(test_spec MODULES data SOURCES spec_test.cpp)
