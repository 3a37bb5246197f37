coverbal_add_test(test_io_wav MODULES io SOURCES wav_test.cpp)
