coverbal_add_test(test_body MODULES body SOURCES skeleton_test.cpp limits_test.cpp fk_test.cpp)
