# Text-to-speech: SSML for an intonation phrase, the espeak-ng backend, phonemes -> syllables and accents.
coverbal_module(speech
  SOURCES phrase.cpp hold.cpp text.cpp inventory.cpp ssml.cpp phonology.cpp split.cpp closures.cpp espeak.cpp recent.cpp
  LIBS PkgConfig::ESPEAK_NG nlohmann_json::nlohmann_json)
