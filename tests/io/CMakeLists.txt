coverbal_add_test(test_io MODULES io SOURCES bvh_test.cpp atomic_file_test.cpp)
