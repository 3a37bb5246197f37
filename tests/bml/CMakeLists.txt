# BML 1.0: the reader (every rule with good and bad input, the shared corpus, docs/bml.md), the scheduler and
# the feedback.
coverbal_add_test(test_bml MODULES bml
  SOURCES block_test.cpp change_test.cpp reader_test.cpp corpus_test.cpp docs_test.cpp schedule_test.cpp feedback_test.cpp
          pipeline_test.cpp translate_test.cpp
  LIBS pugixml::pugixml coverbal_bml_judge)
# The gestuary: every shipped lexeme instantiated, validated on the builtin model, some performed.
coverbal_add_test(test_bml_gestuary MODULES bml production SOURCES gestuary_test.cpp)
