# libFuzzer targets. Configure with clang (scripts/fuzz.sh does): -DCMAKE_CXX_COMPILER=clang++
# -DCOVERBAL_FUZZ=ON, ideally with -DCOVERBAL_SANITIZE=ON and -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link so
# the library under test is instrumented too.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "COVERBAL_FUZZ needs clang for libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# fuzz_murml: the MURML reader and resolver, and the BML reader, on arbitrary bytes.
add_executable(fuzz_murml fuzz_murml.cpp)
target_link_libraries(fuzz_murml PRIVATE coverbal_murml coverbal_bml)
target_compile_options(fuzz_murml PRIVATE -fsanitize=fuzzer,address)
target_link_options(fuzz_murml PRIVATE -fsanitize=fuzzer,address)
