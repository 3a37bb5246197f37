coverbal_add_test(test_face MODULES face SOURCES ../support/alloc_counter.cpp face_model_test.cpp face_plan_test.cpp)
