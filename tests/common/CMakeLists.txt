# The lowest layer (src/common): UTF-8, the spec enumerations' names, curve shapes, the JSON data reader; and
# the two modules that decode UTF-8 by it (murml, speech), checked to give the same verdict on the same bytes.
coverbal_add_test(test_common MODULES murml speech
  SOURCES utf8_test.cpp spec_names_test.cpp curve_shape_test.cpp json_reader_test.cpp)
