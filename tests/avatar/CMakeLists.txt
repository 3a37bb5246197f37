coverbal_add_test(test_avatar MODULES avatar SOURCES avatar_test.cpp glb_test.cpp viewer_test.cpp LIBS TinyGLTF::TinyGLTF)
