# The BML 1.0 reader (issue 11): every rule with good and bad input, the shared corpus, docs/bml.md.
coverbal_add_test(test_bml MODULES bml
  SOURCES block_test.cpp reader_test.cpp corpus_test.cpp docs_test.cpp
  LIBS pugixml::pugixml)
