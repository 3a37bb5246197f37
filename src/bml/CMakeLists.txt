# The BML 1.0 reader (issue 11): a <bml> block to bml::Block, with the MURML reader's machinery.
coverbal_module(bml
  SOURCES block.cpp behaviors.cpp reader.cpp docs.cpp
  DEPS murml
  LIBS pugixml::pugixml)
