# The MURML reader, the vocabulary on the body and the resolver (issue 3).
coverbal_module(murml
  SOURCES text.cpp reader.cpp handshape.cpp vocabulary.cpp body_vocabulary.cpp resolver.cpp docs.cpp
  DEPS body
  LIBS pugixml::pugixml nlohmann_json::nlohmann_json)
