coverbal_add_test(test_bml MODULES bml
  SOURCES schedule_test.cpp)
