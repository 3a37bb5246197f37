# The judge of BMLRealizerTester cases (README.md): a support library for tests that run the realizer, its
# own tests, and a developer's command (not installed).
add_library(coverbal_bml_judge STATIC case.cpp feedback.cpp scenario.cpp judge.cpp)
target_include_directories(coverbal_bml_judge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(coverbal_bml_judge PUBLIC pugixml::pugixml)

add_executable(coverbal-bml-judge judge_main.cpp)
target_link_libraries(coverbal-bml-judge PRIVATE coverbal_bml_judge)

coverbal_add_test(test_bml_judge
  SOURCES case_test.cpp scenario_test.cpp feedback_test.cpp judge_test.cpp
  LIBS coverbal_bml_judge)
