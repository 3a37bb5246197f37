coverbal_add_test(test_io_svg MODULES io SOURCES svg_test.cpp LIBS pugixml::pugixml)
