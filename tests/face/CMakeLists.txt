coverbal_add_test(test_face MODULES face SOURCES face_model_test.cpp face_plan_test.cpp)
