# BML 1.0: the block as read and its timing (issue 11).
coverbal_module(bml
  SOURCES block.cpp schedule.cpp feedback.cpp
  DEPS murml
  LIBS pugixml::pugixml)
