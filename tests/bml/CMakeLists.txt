coverbal_add_test(test_bml MODULES bml
  SOURCES schedule_test.cpp feedback_test.cpp
  LIBS pugixml::pugixml)
