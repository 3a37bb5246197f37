coverbal_add_test(test_ik MODULES ik SOURCES arm_ik_test.cpp)
