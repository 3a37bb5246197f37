# BML 1.0 (issue 11): the reader (a <bml> block to bml::Block, with the MURML reader's machinery), the
# scheduler (every sync point timed), the feedback a realizer sends, and the gestuary (lexemes as MURML
# templates, data/bml/gestuary.xml), the scene's targets (data/bml/targets.json), the
# stances of postureShift (data/bml/postures.json).
coverbal_module(bml
  SOURCES block.cpp behaviors.cpp change.cpp reader.cpp docs.cpp schedule.cpp feedback.cpp layout.cpp translate.cpp
    block_feedback.cpp gestuary.cpp targets.cpp postures.cpp pointing.cpp
  DEPS murml
  LIBS pugixml::pugixml)
