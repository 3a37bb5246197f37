coverbal_add_test(test_common MODULES data SOURCES json_reader_test.cpp)
