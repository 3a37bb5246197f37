# The BML realizer judged on the BMLRealizerTester cases of ../shared/corpus (BML.md): every scenario
# rendered as `coverbal render` does, its feedback.xml judged by tests/bml_judge.
coverbal_add_test(test_realizer MODULES render SOURCES corpus_judge_test.cpp render_bml_test.cpp
  LIBS coverbal_bml_judge)
